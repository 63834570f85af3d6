#pragma once
// The Pareto front of (G_max, ⟨G²⟩) at bandwidth K: the waveforms for which neither number can
// grow without the other falling. The unstable area and a_T^L improve when either number grows,
// so the front holds the optimum of each of them at once. v_1^S = a_T^L G_max does not: it rises
// with G_max but falls with ⟨G²⟩, so its optimum need not lie on the front.
//
// Two methods, chosen by the constraints:
//   family              unit rms without slew or coefficient bounds: the exact front, the
//                       one-parameter family of moment_front.hpp (points evenly spaced in s; each
//                       is the global maximiser of G_max + μ⟨G²⟩ for its μ, so the front is
//                       proven, concave and without gaps). Each member's positivity is checked.
//   epsilon_constraint  every other case (unit peak): the ends are the gmax optimum and the g2
//                       optimum (multistart), and in between each point maximises ⟨G²⟩ subject
//                       to G_max ≥ ε, for ε = lo + (hi − lo)(1 − (1 − t)²), t evenly spaced (the
//                       floors crowd towards the G_max end, where ⟨G²⟩ falls steeply); each solve starts from
//                       the previous point and `starts − 1` seeded random points, the best kept.
//                       A floor that is not active (G_max > ε) marks a gap in the front; a
//                       non-concave stretch is one where ⟨G²⟩(G_max) bends upwards.
// Points come in ascending G_max: from the ⟨G²⟩ end to the G_max end.
#include <functional>
#include <string>
#include <vector>

#include "quench/optimize/moment_front.hpp"
#include "quench/optimize/optimize.hpp"

namespace quench {

enum class ParetoMethod { family, epsilon_constraint };
template <>
struct EnumNames<ParetoMethod> {
  static constexpr std::array<std::pair<ParetoMethod, std::string_view>, 2> table{
      {{ParetoMethod::family, "family"}, {ParetoMethod::epsilon_constraint, "epsilon_constraint"}}};
};

struct ParetoOptions {
  int points = 41;  ///< front points per K, 3…2001 (ends included)
  int starts = 4;   ///< epsilon_constraint: solves per point (the previous optimum + starts − 1 random), 1…1000
  /// epsilon_constraint: normalisation, constraints, tolerances, seed and time limit of every
  /// solve (objective, harmonics, algorithm and the G_max floor are set per point; NLopt).
  OptimizerOptions optimizer{};
  void validate() const;  ///< throws InputError
};

struct ParetoPoint {
  double parameter = 0.0;  ///< s of the family, or ε (the G_max floor; the ends: their G_max)
  std::vector<double> b;   ///< b_1, b_3, … (empty if the solve produced none)
  MomentPair moments;      ///< (G_max, ⟨G²⟩) of b
  double worst_violation = 0.0;  ///< on the continuum and of the finite constraints (≤ 0: feasible)
  Termination termination = Termination::converged;
  bool floor_active = true;      ///< epsilon_constraint: G_max ≤ ε(1 + 1e-9): the point is on the front's ε
  std::string message;           ///< the solver's, or how the point was obtained
};

struct ParetoFront {
  int harmonics = 0;
  ParetoMethod method = ParetoMethod::family;
  std::vector<ParetoPoint> points;  ///< ascending G_max
  int not_converged = 0;            ///< points whose solve did not converge (kept, flagged)
  int gaps = 0;                     ///< epsilon_constraint: points whose floor was not active
  /// Stretches where the front is not concave, as pairs of G_max (the second difference of
  /// ⟨G²⟩ against G_max above 1e-9 of its scale): empty for a concave front.
  std::vector<std::pair<double, double>> non_concave;
  double seconds = 0.0;
};

/// The front at K harmonics. `progress(done, total)` is called after each point (may be empty).
/// Throws InputError for bad options; solver outcomes are in the points.
ParetoFront pareto_front(int K, const ParetoOptions& options,
                         const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace quench
