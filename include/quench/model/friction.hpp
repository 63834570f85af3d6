#pragma once
// Friction laws μ(v_r) of the slip velocity v_r = v0 − x'. Every law is odd, μ(−v) = −μ(v), with
// a jump of height 2·μ(0+) at v = 0 (the static level: sticking holds while |f| ≤ μ(0+) F).
// A law therefore implements only its slip-positive branch μ₊(w), w ≥ 0, and its derivative.
//
// Extension point: a new law is one subclass (its own .hpp/.cpp) plus one line in
// friction_registry.cpp that names it and lists its scene keys.
#include <functional>
#include <memory>
#include <map>
#include <string>
#include <vector>

namespace quench {

/// A named scalar parameter of a law, for scenes, validation and reports.
struct LawParameter {
  std::string name;
  double value = 0.0;
  std::string doc;  ///< meaning, unit and valid range
};

class FrictionLaw {
 public:
  virtual ~FrictionLaw() = default;
  virtual std::string name() const = 0;  ///< registry name, e.g. "stribeck"
  /// μ₊(w) for w ≥ 0: the branch for positive slip, continued to w = 0 (μ₊(0) = static level).
  virtual double mu_plus(double w) const = 0;
  /// dμ₊/dw for w ≥ 0.
  virtual double dmu_plus(double w) const = 0;
  /// μ₊ continued smoothly to small w < 0 (μ₊(w) itself for w ≥ 0). The integrator evaluates
  /// it a fraction of a step past a zero of the slip velocity, before the event is located: a
  /// smooth continuation keeps that step's error estimate honest (clamping at w = 0 puts a kink
  /// in the right-hand side and forces steps of order tol^(1/2) at every event). Default: the
  /// tangent line μ₊(0) + μ₊'(0) w (C¹); a law with an analytic formula should override.
  virtual double mu_plus_continued(double w) const;
  /// d/dw of mu_plus_continued (the variational equations need it at the same points).
  virtual double dmu_plus_continued(double w) const;
  /// A velocity scale of the law (v_m for the built-in laws): used to size scans and tolerances.
  virtual double velocity_scale() const = 0;
  virtual std::vector<LawParameter> parameters() const = 0;

  double static_level() const { return mu_plus(0.0); }
  /// μ(v) for v ≠ 0 (odd extension). At v = 0 friction is set-valued; this returns 0.
  double mu(double v) const;
  /// μ'(v) for v ≠ 0 (even).
  double dmu(double v) const;
};

/// The two built-in laws share their parameters: static level μ_s, limiting level μ_m and a
/// velocity scale v_m. Requires 0 ≤ μ_m ≤ μ_s, μ_s > 0, v_m > 0, all finite (InputError). Each is
/// one analytic formula in w, so its continuation past w = 0 is the formula itself.
class LevelsLaw : public FrictionLaw {
 public:
  double mu_plus_continued(double w) const override { return mu_plus(w); }
  double dmu_plus_continued(double w) const override { return dmu_plus(w); }
  double velocity_scale() const override { return v_m_; }
  std::vector<LawParameter> parameters() const override;
  double mu_s() const { return mu_s_; }
  double mu_m() const { return mu_m_; }
  double v_m() const { return v_m_; }

 protected:
  LevelsLaw(double mu_s, double mu_m, double v_m);
  double mu_s_, mu_m_, v_m_;
};

/// Stribeck law (3): μ₊(w) = μ_s − (3/2)(μ_s − μ_m)[w/v_m − (w/v_m)³/3]; minimum μ_m at w = v_m.
class StribeckLaw final : public LevelsLaw {
 public:
  StribeckLaw(double mu_s, double mu_m, double v_m) : LevelsLaw(mu_s, mu_m, v_m) {}
  std::string name() const override { return "stribeck"; }
  double mu_plus(double w) const override;
  double dmu_plus(double w) const override;
  double a1() const { return -1.5 * (mu_s_ - mu_m_) / v_m_; }                  ///< (22)
  double a3() const { return 0.5 * (mu_s_ - mu_m_) / (v_m_ * v_m_ * v_m_); }  ///< (22)
};

/// Decreasing exponential law (4): μ₊(w) = μ_m + (μ_s − μ_m) exp(−w/v_m).
class DecreasingLaw final : public LevelsLaw {
 public:
  DecreasingLaw(double mu_s, double mu_m, double v_m) : LevelsLaw(mu_s, mu_m, v_m) {}
  std::string name() const override { return "decreasing"; }
  double mu_plus(double w) const override;
  double dmu_plus(double w) const override;
};

/// Registry entry: a law's name, its scene keys with defaults, and its factory.
struct FrictionLawInfo {
  std::string name;
  std::string doc;
  std::vector<LawParameter> defaults;  ///< every key the law accepts, with its default value
  std::function<std::unique_ptr<FrictionLaw>(const std::map<std::string, double>&)> make;
};

/// All registered laws (friction_registry.cpp).
const std::vector<FrictionLawInfo>& friction_laws();
/// Looks a law up by name; throws InputError listing the registered names.
const FrictionLawInfo& friction_law_info(const std::string& name);
/// Builds a law from a name and parameters; missing keys take the defaults; unknown keys throw.
std::unique_ptr<FrictionLaw> make_friction_law(const std::string& name, const std::map<std::string, double>& params);

}  // namespace quench
