#pragma once
// Waveform objectives at a finite dither frequency R_T, scored by the forced periodic orbit and
// its Floquet multipliers (quench/simulate/floquet.hpp) instead of by averaging.
//
// At one belt speed v0 the dither amplitude D_T is scanned on a grid of (0, D_T_max], the orbit
// continued from one grid point to the next (Newton started from the previous orbit, or from
// averaging's equilibrium when that fails), and every change of the stability flag (max |λ| < 1)
// is bisected to `edge_tol`. An orbit that Newton cannot find is counted unstable: a design is
// never called stable on an orbit nobody found. Two kinds of edge appear:
//   stability  max |λ| crosses 1 continuously (a complex pair leaving the unit circle);
//   grazing    the sliding orbit's least slip velocity reaches 0 and it starts to stick, where
//              the multipliers jump (the saltation matrix of the new stick event).
// Objectives (minimised; natural values in units of a_T = D_T/R_T, so that they compare with
// averaging's objectives of the same name, their R_T → ∞ limits):
//   required_strength  max over belt speeds of the top of the unstable D_T set, divided by R_T
//                      (0 when stable everywhere below D_T_max; D_T_max/R_T when still unstable there)
//   unstable_width     the measure of the unstable D_T set at one belt speed, divided by R_T
// Gradients: implicit function theorem at each edge, φ(D*(b), b) = 0, dD*/db = −φ_b/φ_D, with
// φ = max|λ| − 1 at a stability edge and φ = least slip velocity of the sliding orbit at a grazing
// edge, both partials by central differences (tests/optimize/finite_rt_test.cpp checks them
// against finite differences of the bisected objective).
// Accuracy: an edge is bisected to edge_tol in D_T; an unstable set narrower than the grid
// spacing D_T_max/scan_points can be missed; multipliers are accurate to ~10·rel_tol of the map's
// integrator (floquet.hpp).
#include <memory>
#include <optional>
#include <vector>

#include "quench/core/parallel.hpp"
#include "quench/optimize/objectives.hpp"
#include "quench/simulate/floquet.hpp"

namespace quench {

/// What scores a waveform: averaging (R_T → ∞) or the periodic orbit at a finite R_T.
enum class EvaluatorKind { averaging, floquet };
template <>
struct EnumNames<EvaluatorKind> {
  static constexpr std::array<std::pair<EvaluatorKind, std::string_view>, 2> table{
      {{EvaluatorKind::averaging, "averaging"}, {EvaluatorKind::floquet, "floquet"}}};
};

struct FiniteRtContext {
  const FrictionLaw* law = nullptr;  ///< required
  SystemParams system{};
  double R_T = 10.0;                 ///< dither frequency ratio, > 0
  /// required_strength: the speeds it maximises over (≥ 1); unstable_width: exactly one.
  std::vector<double> belt_speeds;
  double D_T_max = 0.0;              ///< top of the scanned amplitudes, > 0
  int scan_points = 24;              ///< grid of (0, D_T_max], 4 … 10000
  double edge_tol = 1e-7;            ///< bisection tolerance of each edge in D_T, > 0
  /// Relative step of the central differences of φ (in D_T and in the coefficients), (0, 0.1).
  double difference_step = 1e-4;
  /// The orbit search. Its integrator's rel_tol sets the noise of φ; the default 1e-12 keeps the
  /// differences of a 1e-4 step to ~1e-7 relative.
  FloquetOptions floquet = default_floquet();
  ParallelOptions parallel{};  ///< the belt speeds' pictures run in parallel with these threads
  void validate() const;  ///< throws InputError naming the field

  static FloquetOptions default_floquet() {
    FloquetOptions o;
    o.integrator.rel_tol = 1e-12;
    o.integrator.abs_tol = 1e-14;
    return o;
  }
};

/// One bisected change of the stability flag along the D_T scan.
struct FiniteRtEdge {
  enum class Kind { stability, grazing };
  Kind kind = Kind::stability;
  double D_T = 0.0;          ///< midpoint of the final bracket
  /// A stability edge: the final bracket's width (≤ edge_tol). A grazing edge: the distance from
  /// the sliding orbit at the root to the non-sliding orbit found past it (at least 10·edge_tol;
  /// the root itself comes from secant steps on the least slip velocity, to within edge_tol).
  double bracket = 0.0;
  bool stable_below = false; ///< the side with smaller D_T is stable
  /// A stability edge's orbit kind (its gradient differentiates orbits of this kind only);
  /// unset for grazing edges and for edges only bisected.
  std::optional<OrbitKind> branch;
};

/// The Floquet picture of one waveform at one belt speed.
struct FiniteRtPicture {
  double v0 = 0.0;
  std::vector<FiniteRtEdge> edges;     ///< ascending D_T
  std::vector<Interval> unstable_D_T;  ///< max |λ| ≥ 1 or orbit not found, within (0, D_T_max]
  int orbit_solves = 0;                ///< Floquet solves, grid and bisections
  int unfound = 0;                     ///< of which Newton did not converge (counted unstable)
  double scan_seconds = 0.0;           ///< wall time of the grid's orbit solves
  double edge_seconds = 0.0;           ///< of the bisections and grazing refinements
  bool stable_at_top = false;          ///< the orbit at D_T_max is stable
  /// The least D_T above which every scanned orbit is stable: the top of the unstable set (0 if
  /// there is none; D_T_max when the orbit at D_T_max is unstable).
  double required_D_T() const { return unstable_D_T.empty() ? 0.0 : unstable_D_T.back().hi; }
  double unstable_width() const;
};

/// What a finite-R_T objective has spent, summed over its evaluations (wall seconds; the belt
/// speeds' pictures run in parallel, so their seconds add up to more than the elapsed time).
struct FiniteRtWork {
  long evaluations = 0, gradients = 0;
  long orbit_solves = 0;            ///< of the pictures (grid, bisections, refinements)
  double scan_seconds = 0.0;        ///< the grids' orbit solves
  double edge_seconds = 0.0;        ///< bisections and grazing refinements
  double gradient_seconds = 0.0;    ///< the implicit-function differences
  long gradient_failures = 0;       ///< gradients an orbit search denied (left at zero)
  long unstable_at_top = 0;         ///< evaluations whose deciding picture was unstable at D_T_max
};

/// A finite-R_T objective: an Objective with the work it has done.
class FiniteRtObjectiveBase : public Objective {
 public:
  virtual FiniteRtWork work() const = 0;
  virtual const FiniteRtContext& context() const = 0;
};

/// The scan and bisections at one belt speed (the waveform as given: no normalisation).
FiniteRtPicture finite_rt_picture(const Waveform& waveform, double v0, const FiniteRtContext& context);

/// The finite-R_T objective of `kind` (required_strength or unstable_width; others throw
/// InputError with what they would need).
std::unique_ptr<FiniteRtObjectiveBase> make_finite_rt_objective(ObjectiveKind kind, const FiniteRtContext& context);

}  // namespace quench
