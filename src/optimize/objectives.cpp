// The objectives that are functions of G_max and ⟨G²⟩ alone, with analytic gradients through
//   ∂G_max/∂b_k = 1/k,   ∂⟨G²⟩/∂b_k = b_k/k²,
// and the factory. The numerical objectives are in objective_numerical.cpp.
#include "quench/optimize/objectives.hpp"

#include <cmath>
#include <numbers>

#include "objective_numerical.hpp"
#include "quench/core/error.hpp"
#include "quench/averaging/thresholds.hpp"

namespace quench {

namespace {

struct Moments {
  double G = 0.0, m = 0.0;
};
Moments moments_of(std::span<const double> b) {
  Moments r;
  for (std::size_t j = 0; j < b.size(); ++j) {
    const double k = static_cast<double>(2 * j + 1);
    r.G += b[j] / k;
    r.m += 0.5 * (b[j] / k) * (b[j] / k);
  }
  return r;
}

// φ(G, m) with its partial derivatives; the chain rule is shared.
class MomentObjective : public Objective {
 public:
  double evaluate(std::span<const double> b, std::span<double> grad) const final {
    const Moments mo = moments_of(b);
    double dG = 0.0, dm = 0.0;
    const double value = phi(mo.G, mo.m, dG, dm);
    for (std::size_t j = 0; j < grad.size(); ++j) {
      const double k = static_cast<double>(2 * j + 1);
      grad[j] = dG / k + dm * b[j] / (k * k);
    }
    return value;
  }
  double reported_for(const Waveform& w) const final { return *reported_for_moments(w.G_max(), w.mean_G2()); }
  std::optional<double> reported_for_moments(double G_max, double mean_G2) const final {
    double dG = 0.0, dm = 0.0;
    return reported(phi(G_max, mean_G2, dG, dm));
  }

 protected:
  virtual double phi(double G, double m, double& dG, double& dm) const = 0;
};

class GmaxObjective final : public MomentObjective {
 public:
  ObjectiveKind kind() const override { return ObjectiveKind::gmax; }
  double reported(double v) const override { return -v; }
  bool linear() const override { return true; }
  double phi(double G, double, double& dG, double& dm) const override {
    dG = -1.0;
    dm = 0.0;
    return -G;
  }
};

class G2Objective final : public MomentObjective {
 public:
  ObjectiveKind kind() const override { return ObjectiveKind::g2; }
  double reported(double v) const override { return -v; }
  double phi(double, double m, double& dG, double& dm) const override {
    dG = 0.0;
    dm = -1.0;
    return -m;
  }
};

// A = v2² atan(√m/G)/(2√m): ∂A/∂G = −v2²/(2(G² + m)),
// ∂A/∂m = (v2²/(4m)) [ G/(G² + m) − atan(√m/G)/√m ].
// The Stribeck closed forms need (32) positive; the base holds the law for that check.
class StribeckMomentObjective : public MomentObjective {
 public:
  StribeckMomentObjective(const StribeckLaw& law, const SystemParams& system) : law_(&law), system_(system) {}

 protected:
  StribeckBandCheck check(const Waveform& w, double a_T_lo) const {
    return stribeck_condition_32(*law_, w, system_, a_T_lo, HUGE_VAL);
  }

 private:
  const StribeckLaw* law_;
  SystemParams system_;
};

class StribeckAreaObjective final : public StribeckMomentObjective {
 public:
  StribeckAreaObjective(const StribeckLaw& law, const SystemParams& system, double v2)
      : StribeckMomentObjective(law, system), v2sq_(v2 * v2) {}
  ObjectiveKind kind() const override { return ObjectiveKind::stribeck_area; }
  // The area counts the band above a_T G_max at every a_T: (32) must hold for all a_T > 0.
  std::optional<StribeckBandCheck> closed_form_condition(const Waveform& w) const override { return check(w, 0.0); }
  double phi(double G, double m, double& dG, double& dm) const override {
    const double s = std::sqrt(std::max(m, 1e-300));
    const double at = std::atan2(s, G);  // atan(√m/G) for G > 0, continuous through G ≤ 0
    const double r = G * G + m;
    dG = -v2sq_ / (2.0 * r);
    dm = v2sq_ / (4.0 * m) * (G / r - at / s);
    return v2sq_ * at / (2.0 * s);
  }

 private:
  double v2sq_;
};

// a_T^L = v2 / √(G² + m).
class FullQuenchObjective final : public StribeckMomentObjective {
 public:
  FullQuenchObjective(const StribeckLaw& law, const SystemParams& system, double v2)
      : StribeckMomentObjective(law, system), v2_(v2) {}
  ObjectiveKind kind() const override { return ObjectiveKind::full_quench; }
  // a_T^L is the least strength beyond which all is stable: (32) must hold for a_T ≥ a_T^L.
  std::optional<StribeckBandCheck> closed_form_condition(const Waveform& w) const override {
    return check(w, v2_ / std::sqrt(w.G_max() * w.G_max() + w.mean_G2()));
  }
  double phi(double G, double m, double& dG, double& dm) const override {
    const double r = G * G + m;
    const double p = v2_ / (r * std::sqrt(r));
    dG = -p * G;
    dm = -0.5 * p;
    return v2_ / std::sqrt(r);
  }

 private:
  double v2_;
};

const StribeckLaw& stribeck_law(const ObjectiveContext& c, const char* objective) {
  const auto* law = dynamic_cast<const StribeckLaw*>(c.law);
  require(law != nullptr, "friction.law", std::string(objective) + " is defined for the Stribeck law (35)-(37)");
  return *law;
}

double stribeck_v2(const ObjectiveContext& c, const char* objective) {
  const StribeckLaw* law = &stribeck_law(c, objective);
  const double v2 = stribeck_thresholds(*law, Waveform::sine(), c.system).v2;  // v2 does not depend on g
  if (v2 > 0.0) return v2;
  // Name the cause: a flat law has no velocity weakening at all; otherwise damping outweighs it.
  const double weakening = 3.0 * (law->mu_s() - law->mu_m()) * c.system.F, damping = 4.0 * c.system.zeta * law->v_m();
  if (!(weakening > 0.0))
    throw InputError("friction.mu_m", std::string(objective) + ": no unstable band to quench: mu_s - mu_m = " +
                                          format_number(law->mu_s() - law->mu_m(), 6) + " (F = " + format_number(c.system.F, 6) +
                                          "), so the Stribeck law does not weaken with speed and undithered sliding is "
                                          "stable at every speed");
  throw InputError("system.zeta", std::string(objective) + ": no unstable band to quench: the damping outweighs the "
                                      "friction's weakening, 4 zeta v_m = " + format_number(damping, 6) +
                                      " >= 3 F (mu_s - mu_m) = " + format_number(weakening, 6) +
                                      " (the radicand of (36) is <= 0), so undithered sliding is stable at every speed");
}

}  // namespace

double l2_distance_to_square(std::span<const double> b) {
  // Parseval over the odd harmonics; the square's energy beyond the series, ½Σ_{j≥K} 16/(π²k²),
  // is 1 − (8/π²) Σ_{j<K} 1/(2j+1)² (since Σ_{all odd} 1/k² = π²/8).
  double inside = 0.0, covered = 0.0;
  for (std::size_t j = 0; j < b.size(); ++j) {
    const double k = static_cast<double>(2 * j + 1);
    const double d = b[j] - 4.0 / (std::numbers::pi * k);
    inside += 0.5 * d * d;
    covered += 1.0 / (k * k);
  }
  const double tail = std::max(0.0, 1.0 - 8.0 / (std::numbers::pi * std::numbers::pi) * covered);
  return std::sqrt(inside + tail);
}

std::unique_ptr<Objective> make_objective(ObjectiveKind kind, const ObjectiveContext& context) {
  switch (kind) {
    case ObjectiveKind::gmax: return std::make_unique<GmaxObjective>();
    case ObjectiveKind::g2: return std::make_unique<G2Objective>();
    case ObjectiveKind::stribeck_area: {
      const double v2 = stribeck_v2(context, "stribeck_area");
      return std::make_unique<StribeckAreaObjective>(stribeck_law(context, "stribeck_area"), context.system, v2);
    }
    case ObjectiveKind::full_quench: {
      const double v2 = stribeck_v2(context, "full_quench");
      return std::make_unique<FullQuenchObjective>(stribeck_law(context, "full_quench"), context.system, v2);
    }
    case ObjectiveKind::required_strength: return detail::make_required_strength(context);
    case ObjectiveKind::window_area: return detail::make_window_area(context);
    case ObjectiveKind::unstable_width: return detail::make_unstable_width(context);
  }
  throw InputError("objective", "unknown objective");
}

}  // namespace quench
