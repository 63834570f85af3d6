#pragma once
// Named figures of the paper: v_2^S, a_T^L, v_1^S (Stribeck), v_2^D (decreasing), the closed-form
// boundaries (35) and (41), and the same figures found numerically from D by StabilityProblem.
#include <optional>
#include <string>

#include "quench/averaging/stability.hpp"
#include "quench/averaging/stribeck_band.hpp"

namespace quench {

/// Closed forms of the Stribeck case, (35)–(37), valid when the band |v0| < a_T G_max is stable
/// (the paper's assumption that (32) is positive; the numerical versions below do not assume it).
struct StribeckThresholds {
  double v2 = 0.0;   ///< v_2^S (36): undithered sliding unstable for 0 < v0 < v_2^S
  double aL = 0.0;   ///< a_T^L (37): every belt speed stable for a_T > a_T^L
  double v1 = 0.0;   ///< v_1^S = a_T^L G_max: the belt speed that needs the largest a_T
  /// (32) checked for a_T ≥ a_T^L, what aL and v1 rely on (v2 is undithered and needs no check).
  /// When it fails, sliding is unstable somewhere below a_T G_max beyond a_T^L: aL and v1 are not
  /// the thresholds, and numerical_thresholds gives them.
  StribeckBandCheck condition_32;
};
StribeckThresholds stribeck_thresholds(const StribeckLaw& law, const Waveform& waveform, const SystemParams& system);
/// Upper boundary (35) of the Stribeck unstable band at a_T (NaN-free: returns nullopt when the
/// radicand is negative, i.e. no band). The band is the whole unstable set at a_T only while
/// stribeck_condition_32(law, waveform, system, a_T, a_T).holds().
std::optional<double> stribeck_upper_boundary(const StribeckLaw& law, const Waveform& waveform,
                                              const SystemParams& system, double a_T);

/// v_2^D (45): undithered sliding unstable for v0 < v_2^D under the decreasing law; nullopt when
/// there is no finite boundary: ζ = 0 (unstable at every speed) or F(μ_s − μ_m) ≤ 2ζ v_m
/// (stable at every speed).
std::optional<double> decreasing_v2(const DecreasingLaw& law, const SystemParams& system);
/// Upper boundary of the decreasing-law unstable region at a_T, from (41):
///   v_up = v_m ln( F(μ_s − μ_m) I(a_T) / (2π ζ v_m) ),  I = ∫_0^π exp(−a_T G/v_m) dτ,
/// valid where v_up ≥ a_T G_max; nullopt when there is no such boundary (or ζ = 0).
std::optional<double> decreasing_upper_boundary(const DecreasingLaw& law, const Waveform& waveform,
                                                const SystemParams& system, double a_T);

/// Thresholds found numerically from D by the general machinery (any law).
struct NumericalThresholds {
  std::optional<double> v_upper_undithered;  ///< sup of the unstable v0 set at a_T = 0 (v_2)
  std::optional<double> a_full_quench;       ///< least a_T above which no v0 in range is unstable
  std::optional<double> v_nose;              ///< v0 of the last unstable interval at a_full_quench
  /// Why a_full_quench is absent: "" when found, else e.g. that the region leaves the v0 range
  /// (it is then not quenched, only out of sight, as for the decreasing law's rising boundary).
  std::string note;
};
NumericalThresholds numerical_thresholds(const StabilityProblem& problem, double v_lo, double v_hi, double a_hi);

}  // namespace quench
