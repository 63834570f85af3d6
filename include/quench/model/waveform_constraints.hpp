#pragma once
// The semi-infinite constraints of waveform design, for an odd-harmonic series
// g(t) = Σ_j b_j sin((2j+1)t), j = 0…K−1. Every constraint is linear in b and, because
// g(π − t) = g(t) for odd harmonics, it suffices to impose it for t ∈ [0, π/2]:
//   positivity (assumption 5):  q(t) = g(t)/sin t ≥ 0   (q(0) = Σ k b_k, so g'(0) ≥ 0 is included)
//   unit peak:                  g(t) ≤ 1
//   slew rate (optional):       |g'(t)| ≤ s
// The rms normalisation ½ Σ b_k² = 1 and coefficient bounds |b_k| ≤ c are finite constraints.
#include <optional>
#include <span>
#include <vector>

#include "quench/model/waveform.hpp"

namespace quench {

struct WaveformConstraints {
  Normalisation normalisation = Normalisation::unit_peak;  ///< unit_peak or unit_rms
  std::optional<double> slew_rate;          ///< bound s on |g'(t)| (> 0), none by default
  std::optional<double> coefficient_bound;  ///< bound c on |b_k| (> 0), none by default
  void validate() const;                    ///< throws InputError
};

/// One linear constraint row c(t)·b ≤ rhs at a point t (a "cut" of the semi-infinite set).
enum class ConstraintFamily { positivity, peak, slew_up, slew_down };
template <>
struct EnumNames<ConstraintFamily> {
  static constexpr std::array<std::pair<ConstraintFamily, std::string_view>, 4> table{
      {{ConstraintFamily::positivity, "positivity"},
       {ConstraintFamily::peak, "peak"},
       {ConstraintFamily::slew_up, "slew_up"},
       {ConstraintFamily::slew_down, "slew_down"}}};
};
struct ConstraintCut {
  ConstraintFamily family;
  double t;  ///< in [0, π/2]
};

/// The families a constraint spec imposes.
std::vector<ConstraintFamily> constraint_families(const WaveformConstraints& c);
/// Row coefficients a_j (size K) and right-hand side of the cut: Σ a_j b_j ≤ rhs.
double constraint_row(const ConstraintCut& cut, const WaveformConstraints& c, std::span<double> row);
/// Violation of one cut for coefficients b (> 0 means violated).
double constraint_violation(const ConstraintCut& cut, const WaveformConstraints& c, std::span<const double> b);

/// The worst violations on the continuum [0, π/2]: every local maximum of every family's
/// violation function found by a dense scan (64K + 257 nodes) refined by Brent to ~1e-13 in t.
struct ContinuumCheck {
  double worst = 0.0;                   ///< largest violation (≤ 0 when feasible)
  std::vector<ConstraintCut> maxima;    ///< local maxima, most violated first
  std::vector<double> maxima_violation; ///< their violations
};
ContinuumCheck check_continuum(std::span<const double> b, const WaveformConstraints& c);

/// Why no K-harmonic series can meet the constraints together with its normalisation, from
/// bounds that hold for every odd-harmonic series (the same reason at every K it applies to);
/// "" when none of them rules the normalisation out (a solve may still find no feasible point).
///   unit peak: max g ≤ Σ|b_k| ≤ K c, and g(0) = 0 with |g'| ≤ s gives g(t) ≤ s t on [0, π/2],
///              so max g ≤ s π/2: needs K c ≥ 1 and s ≥ 2/π;
///   unit rms:  ½ Σ b_k² ≤ K c²/2, and |g(t)| ≤ s t on [0, π/2] (g is symmetric about π/2)
///              gives rms ≤ s π/(2√3) (the triangle of slope s): needs K c²/2 ≥ 1 and s ≥ 2√3/π.
std::string normalisation_contradiction(const WaveformConstraints& c, int harmonics);

/// Largest |b_k| bound violation and rms-normalisation residual (|½Σb² − 1| for unit_rms, else 0).
double finite_constraint_violation(std::span<const double> b, const WaveformConstraints& c);

}  // namespace quench
