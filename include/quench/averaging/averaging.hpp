#pragma once
// The effective (averaged) friction law (13) and its slope:
//   μ̄(v)  = (1/2π) ∫_0^{2π} μ(v + a_T G(τ)) dτ = (1/π) ∫_0^π μ(v + a_T G(τ)) dτ,
//   μ̄'(v) = (1/π) ∫_0^π μ'(v + a_T G) dτ + 2 μ(0+) / (π a_T g(τ1))   for |v| < a_T G_max,
// where τ1 ∈ (0, π) is the sign change of u = v + a_T G (31), found as H(τ1) = G_max − v/a_T.
// μ̄ is odd and μ̄' even in v, so every kernel works on |v|.
//
// Branches. For |v| ≥ a_T G_max, u keeps one sign; at |v| = a_T G_max exactly the evaluator
// returns this branch (the right-hand slope for v > 0), which is finite. For |v| < a_T G_max the
// jump term is finite but grows like 1/g(τ1) as |v| → a_T G_max⁻ (→ +∞ for sine and triangle).
// At a_T = 0 the law itself is returned; v = 0 with a_T = 0 is set-valued and throws. A jump
// term too large for a double (subnormal a_T, below ~1e-300) throws InputError too.
//
// Nearly discontinuous laws (a_T ≫ v_m): below a_T G_max the integrands have layers of width
// ~v_m/(a_T g(τ1)) around τ1, which approach the double-precision resolution of τ. μ̄ stays exact
// to rounding, μ̄' loses roughly 3e-17·a_T/v_m relative (1e-9 at a_T/v_m = 1e8, 1e-5 at 1e12;
// μ̄' then tends to the Coulomb limit 2μ_m/(π a_T g(τ1))); a_T/v_m above 1e12 throws InputError.
//
// Kernels (chosen by `AveragingMethod::automatic`):
//   stribeck    — exact for any waveform: μ̄ = μ_s⟨sign u⟩ + (a1 + 3a3 a_T²⟨G²⟩)v + a3 v³;
//   decreasing  — closed forms for exact sine/triangle/square shapes (modified Bessel I0, Dawson,
//                 erf, exponentials, all in overflow-free scaled forms), and for any other shape a
//                 composite Gauss–Legendre rule with per-a_T log-domain prefix sums (one fast-time
//                 quadrature serves every v of an a_T column); where that rule would need more
//                 than 16384 panels (a_T/v_m ≳ 10⁴, nearly discontinuous laws) the column uses
//                 `quadrature` instead;
//   quadrature  — any law, any waveform: GSL adaptive Gauss–Kronrod split at τ1 and at the
//                 waveform's breakpoints. The oracle the others are tested against.
// Accuracy: every kernel agrees with `quadrature` to 1e-10 relative (tests/averaging/averaging_test.cpp);
// `quadrature` itself is asked for 1e-13 relative.
#include <memory>

#include "quench/model/friction.hpp"
#include "quench/core/quadrature.hpp"
#include "quench/model/waveform.hpp"

namespace quench {

/// Largest a_T / v_m (law's velocity scale) EffectiveFriction accepts.
inline constexpr double kMaxDitherToVelocityScale = 1e12;

enum class AveragingMethod {
  automatic,   ///< closed form or structured kernel where one exists, else quadrature
  quadrature,  ///< always the general adaptive quadrature
};
template <>
struct EnumNames<AveragingMethod> {
  static constexpr std::array<std::pair<AveragingMethod, std::string_view>, 2> table{
      {{AveragingMethod::automatic, "automatic"}, {AveragingMethod::quadrature, "quadrature"}}};
};

struct AveragingOptions {
  AveragingMethod method = AveragingMethod::automatic;
  /// For the general kernel. Its abs_tol is raised to rel_tol·|μ₊(0)| (value) and rel_tol·|μ₊'(0)|
  /// (slope), the integrands' own scale, so a smaller abs_tol is inactive (study
  /// evaluator_quadrature_abs_tol).
  QuadratureOptions quadrature{};
  /// Gauss–Legendre nodes per panel of the structured decreasing-law kernel, 2…64.
  int panel_nodes = 10;
  /// Panel length bound: h ≤ panel_resolution / (rate + 1), where rate = a_T·peak/v_m + 2K − 1 is
  /// the integrand's fastest variation (K harmonics), in (0, 4]. With 10 nodes, 2.0 gives ~1e-14
  /// relative in μ̄' and 3.0 ~ 2e-12 (`quench accuracy --only evaluator`: studies
  /// evaluator_panel_nodes and evaluator_panel_resolution; tested to 1e-10).
  double panel_resolution = 2.0;
  /// InputError naming the field: panel_nodes outside 2…64, panel_resolution outside (0, 4], or
  /// a quadrature option its own validate() rejects (keys "rel_tol", "abs_tol", ...).
  void validate() const;
};

/// One evaluation of the effective friction at slow slip velocity v.
struct EffectiveFrictionPoint {
  double value = 0.0;          ///< μ̄(v)
  double slope = 0.0;          ///< μ̄'(v)
  double jump_term = 0.0;      ///< the part of μ̄' from the jump of μ at zero slip (≥ 0)
  double tau1 = 0.0;           ///< sign change τ1 in [0, π] (0 when u keeps one sign)
  bool sign_change = false;    ///< |v| < a_T G_max
  double abs_error = 0.0;      ///< quadrature error estimate of the slope (0 for closed forms)
  /// Of its quadratures (converged for closed forms). A point of a function evaluated in hot
  /// loops, not a solver run: it carries no message (integrate() has the details).
  QuadratureTermination termination = QuadratureTermination::converged;
};

/// Kernel interface: one (law, waveform, a_T) column, evaluated at w = |v| ≥ 0.
class AveragingKernel {
 public:
  virtual ~AveragingKernel() = default;
  virtual EffectiveFrictionPoint evaluate_nonnegative(double w) const = 0;
  virtual const char* name() const = 0;
};

/// μ̄ and μ̄' for one friction law, waveform and dither strength a_T ≥ 0 (the law and waveform
/// must outlive this object). Construction does the per-a_T precomputation.
class EffectiveFriction {
 public:
  EffectiveFriction(const FrictionLaw& law, const Waveform& waveform, double a_T,
                    const AveragingOptions& options = {});
  ~EffectiveFriction();
  EffectiveFriction(EffectiveFriction&&) noexcept;
  EffectiveFriction& operator=(EffectiveFriction&&) noexcept;

  EffectiveFrictionPoint evaluate(double v) const;
  double value(double v) const { return evaluate(v).value; }
  double slope(double v) const { return evaluate(v).slope; }
  double a_T() const { return a_T_; }
  /// Which kernel serves this column ("stribeck", "decreasing_closed_form", "decreasing_panels",
  /// "quadrature", "law" for a_T = 0).
  const char* kernel_name() const;

 private:
  const FrictionLaw* law_;
  double a_T_;
  std::unique_ptr<AveragingKernel> kernel_;
};

/// ln I for I = ∫_0^π exp(−κ G(τ)) dτ, κ = a_T/v_m ≥ 0 — the decreasing law's fast-time
/// integral (41). Closed forms for sine (π I0(κ)), square and triangle (Dawson, erf), panels for
/// any other waveform; overflow-free for any κ (I itself overflows past κ G_max ≈ 700).
double decreasing_log_integral(const Waveform& waveform, double kappa, const AveragingOptions& options = {});

/// Sign change τ1 ∈ [0, π/2] of u = w + a_T G(τ) for 0 ≤ w < a_T G_max (H(τ1) = G_max − w/a_T).
double sign_change_time(const Waveform& waveform, double a_T, double w);

/// True when the averaging dispatcher has a structured kernel for the law's family (Stribeck,
/// decreasing: fast enough for full maps), false when it falls back on general quadrature.
bool has_structured_kernel(const FrictionLaw& law);

}  // namespace quench
