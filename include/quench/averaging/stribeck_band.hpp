#pragma once
// The condition behind the Stribeck closed forms (35)–(37): steady sliding is stable wherever u =
// v0 + a_T G changes sign, i.e. for |v0| < a_T G_max. There the slope of μ̄ is (32)
//   μ̄'(v) = 2μ_s/(π a_T g(τ1)) + a1 + 3a3 a_T² ⟨G²⟩ + 3a3 v²,   v + a_T G(τ1) = 0, τ1 ∈ (0, π/2],
// and the band (35), the area of the unstable region and a_T^L (37) count only the belt speeds
// above a_T G_max. They are the unstable region only when D = 2ζ + F μ̄' > 0 in the band below it.
// Parametrised by τ = τ1 (v = −a_T G(τ), even in v):
//   D(a_T, τ) = 2ζ + F [ c(τ)/a_T + a1 + b(τ) a_T² ],  c = 2μ_s/(π g(τ)),  b = 3a3 (⟨G²⟩ + G(τ)²),
// convex in a_T > 0 with its least value at a_T³ = c/(2b); clipped to the range asked, that leaves
// a one-dimensional minimisation over τ (see stribeck_condition_32).
#include <string>

#include "quench/averaging/stability.hpp"

namespace quench {

/// The least D over the sign-changing region {0 ≤ v0 < a_T G_max, a_T_lo ≤ a_T ≤ a_T_hi}, and where.
struct StribeckBandCheck {
  double min_D = 0.0;  ///< least D found (finite; +HUGE_VAL only if g vanishes on the whole scan)
  double a_T = 0.0;    ///< where: dither strength,
  double tau = 0.0;    ///< sign change τ1 in [0, π/2],
  double v = 0.0;      ///< belt speed v0 = −a_T G(τ1) in [0, a_T G_max],
  double g_tau = 0.0;  ///< and g(τ1) there
  double a_T_lo = 0.0, a_T_hi = 0.0;  ///< the range checked (a_T_hi may be +∞)
  int evaluations = 0;                 ///< evaluations of g and G
  /// (32) positive: no instability below a_T G_max in the range, so the closed forms hold.
  bool holds() const { return min_D > 0.0; }
};

/// Checks (32) for a waveform satisfying assumptions 1–5 over 0 ≤ a_T_lo ≤ a_T ≤ a_T_hi (a_T_hi >
/// 0, may be +∞; a_T_lo = 0 means a_T → 0+). The a_T minimisation is exact; over τ, a scan of
/// max(2048, 32K) nodes (K harmonics; sampled shapes at least 4 per sample interval) spread over
/// the smooth pieces between the waveform's breakpoints, refined by Brent around the best node
/// (core/quadrature.hpp find_extremum), so min_D is attained at the point returned and is within
/// ~1e-12 relative of the least value near it. A dip narrower than the scan spacing can be missed.
/// Throws InputError for a bad range or system.
StribeckBandCheck stribeck_condition_32(const StribeckLaw& law, const Waveform& waveform, const SystemParams& system,
                                        double a_T_lo, double a_T_hi);

/// "D = <min> < 0 at a_T = <a>, v0 = <v> (g(τ1) = <g>)": where the check fails, for notes.
std::string condition_32_failure_text(const StribeckBandCheck& check);

}  // namespace quench
