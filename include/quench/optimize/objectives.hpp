#pragma once
// Objectives of waveform design, functions of the sine coefficients b = (b_1, b_3, …, b_{2K−1}).
// Each is MINIMISED by the optimizer (a maximisation is written as the minimisation of its
// negative) and reports its natural value. With G_max = Σ b_k/k (38) and m = ⟨G²⟩ = ½Σ(b_k/k)² (39):
//   gmax               minimise −G_max                       (raises the lower boundary v0 = a_T G_max)
//   g2                 minimise −⟨G²⟩                        (lowers the Stribeck upper boundary (35))
//   stribeck_area      minimise A = v2² atan(√m / G_max) / (2√m), the exact area of the Stribeck
//                      unstable region {a_T G_max < v0 < √(v2² − a_T² m)} (from (35)–(37); v2 = v_2^S)
//   full_quench        minimise a_T^L = v2 / √(G_max² + m)   (37)
//   required_strength  minimise max over belt speeds v0 of a*(v0), the least a_T beyond which v0 is
//                      stable (the top of its unstable a_T set, 0 if none) — numerical, any law
//   window_area        minimise the area of {D < 0} inside an (a_T, v0) window — numerical, any law
//   unstable_width     minimise the measure of the unstable a_T set in [0, a_T_max] at one belt
//                      speed — numerical, any law (its finite-R_T twin: finite_rt.hpp)
// Gradients: analytic for the first four (chain rule through G_max and m). For the numerical two,
// each boundary point is either a cut (a_T = v0/G_max: analytic) or a root of D, differentiated by
// the implicit function theorem with ∂D/∂b and ∂D/∂a_T from central differences of D; tested
// against finite differences of the objective (tests/optimize/objectives_test.cpp).
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "quench/averaging/stability.hpp"
#include "quench/averaging/stribeck_band.hpp"

namespace quench {

enum class ObjectiveKind { gmax, g2, stribeck_area, full_quench, required_strength, window_area, unstable_width };
template <>
struct EnumNames<ObjectiveKind> {
  static constexpr std::array<std::pair<ObjectiveKind, std::string_view>, 7> table{
      {{ObjectiveKind::gmax, "gmax"},
       {ObjectiveKind::g2, "g2"},
       {ObjectiveKind::stribeck_area, "stribeck_area"},
       {ObjectiveKind::full_quench, "full_quench"},
       {ObjectiveKind::required_strength, "required_strength"},
       {ObjectiveKind::window_area, "window_area"},
       {ObjectiveKind::unstable_width, "unstable_width"}}};
};

/// What the physical objectives need: the system, the law, the speeds or window.
struct ObjectiveContext {
  const FrictionLaw* law = nullptr;  ///< required by stribeck_area/full_quench (a StribeckLaw) and the numerical ones
  SystemParams system{};
  std::vector<double> belt_speeds;   ///< required_strength: the speeds v0 (≥ 1 value, > 0); unstable_width: one
  double a_T_max = 4.0;              ///< required_strength, unstable_width: search range of a_T, (0, ∞)
  Window window{};                   ///< window_area
  int window_nodes = 48;             ///< window_area: Gauss–Legendre nodes over a_T (fixed, so the gradient is exact for the rule)
  StabilityOptions stability{};
};

class Objective {
 public:
  virtual ~Objective() = default;
  virtual ObjectiveKind kind() const = 0;
  /// Value to minimise; fills `grad` (size K) when it is not empty.
  virtual double evaluate(std::span<const double> b, std::span<double> grad) const = 0;
  /// The value in its natural sign (G_max, ⟨G²⟩, area, a_T^L, strength, area) from the minimised one.
  virtual double reported(double minimised) const { return minimised; }
  /// "analytic" or how the gradient is obtained.
  virtual const char* gradient_method() const { return "analytic"; }
  /// Whether the objective improves when b is scaled up (so a norm bound is active at the optimum).
  virtual bool monotone_in_scale() const { return true; }
  /// Whether the objective is linear in b (gmax): its Hessian is zero, so Ipopt can use the exact
  /// Hessian of the Lagrangian instead of a quasi-Newton one.
  virtual bool linear() const { return false; }
  /// The reported value for any waveform (exact shapes included), for comparison tables.
  virtual double reported_for(const Waveform& w) const = 0;
  /// The condition its closed form needs, checked for w (stribeck_area: (32) for every a_T > 0;
  /// full_quench: for a_T ≥ a_T^L of w); empty for objectives that assume none.
  virtual std::optional<StribeckBandCheck> closed_form_condition(const Waveform& w) const {
    (void)w;
    return std::nullopt;
  }
  /// The reported value as a function of (G_max, ⟨G²⟩) alone, for the moment objectives (gmax,
  /// g2, stribeck_area, full_quench); empty for the others.
  virtual std::optional<double> reported_for_moments(double G_max, double mean_G2) const {
    (void)G_max, (void)mean_G2;
    return std::nullopt;
  }
};

/// rms distance over a period between the series b and the exact unit square wave,
/// √((1/2π)∫(g − square)²) = √(½Σ(b_k − 4/(πk))² + ½Σ_{k>2K−1}(4/(πk))²), the tail exactly.
double l2_distance_to_square(std::span<const double> b);

/// Builds an objective; throws InputError when the context lacks what it needs.
std::unique_ptr<Objective> make_objective(ObjectiveKind kind, const ObjectiveContext& context);

}  // namespace quench
