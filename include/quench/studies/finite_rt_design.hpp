#pragma once
// Waveform design at the dither frequency a user has: for one R_T and K, the finite-R_T objective
// (quench/optimize/finite_rt.hpp) minimised from several starts — averaging's optimum of the same
// objective and K among them — and compared with averaging's optimum, the square, the sine and
// the triangle scored at that R_T, each checked by Floquet and by a run from rest just above its
// required amplitude.
#include <optional>
#include <string>
#include <vector>

#include "quench/optimize/finite_rt.hpp"
#include "quench/optimize/optimize.hpp"
#include "quench/simulate/long_run.hpp"
#include "quench/studies/run_context.hpp"

namespace quench::studies {

struct FiniteRtDesignOptions {
  ObjectiveKind objective = ObjectiveKind::required_strength;  ///< required_strength or unstable_width
  /// Law, system, belt speeds, scan and tolerances; R_T and D_T_max are set per design.
  FiniteRtContext evaluator{};
  double a_T_max = 2.0;     ///< scanned amplitudes: D_T_max = a_T_max·R_T, > 0
  /// Normalisation, solver, tolerances, time limit (harmonics set per design). The tolerances
  /// default to x 1e-7 and f 1e-10 relative: the objective's own accuracy is ~edge_tol/D_T, and
  /// tighter ones only make SLSQP chase that noise to its evaluation limit.
  OptimizerOptions optimizer = default_optimizer();
  int random_starts = 2;    ///< starts beyond averaging's optimum, the sine and the square series, 0 … 64
  /// > 0: each candidate's required amplitude checked by a run from rest to this time at
  /// (1 + verify_margin)·D*, which must end steady or decaying (long_run.hpp); 0 = no runs.
  double verify_t_end = 0.0;
  double verify_margin = 0.05;  ///< in (0, 1)
  void validate() const;        ///< throws InputError naming the field

  static OptimizerOptions default_optimizer() {
    OptimizerOptions o;
    o.x_tol_rel = 1e-7;
    o.f_tol_rel = 1e-10;
    return o;
  }
};

/// One waveform scored at the design's R_T.
struct FiniteRtCandidate {
  std::string name;              ///< optimum, averaging_optimum, square, sine, triangle
  std::vector<double> b;         ///< its coefficients (empty for the exact shapes)
  double objective = 0.0;        ///< at R_T, units of a_T
  double averaging_objective = 0.0;  ///< the same waveform scored by averaging
  double v0 = 0.0;               ///< the belt speed that sets it
  bool stable_at_top = false;    ///< stabilised within D_T_max (else objective is the range's end)
  /// Orbit searches of the deciding picture that Newton could not converge (counted unstable):
  /// where they reach D_T_max, no periodic orbit was found there, and the message says so.
  int orbits_unfound = 0;
  int orbit_solves = 0;  ///< orbit searches of the deciding picture
  /// The checks at (1 + margin)·D* (absent when D* = 0, or at the range's end, or no runs asked for).
  std::optional<FloquetResult> floquet_above;
  std::optional<LongRun> verdict_above;
  /// Both checks present: the orbit stable, and the run steady or still decaying (not a
  /// sustained oscillation: that would be another attractor the run from rest fell into).
  bool verified() const;
};

/// What every objective value of a design is accurate to, in a_T units: its deciding edge is
/// bisected to `edge` (edge_tol/R_T), from multipliers of orbits integrated at `integrator_rel_tol`;
/// an unstable set narrower than `grid_spacing` (D_T_max/scan_points/R_T) can be missed.
struct FiniteRtAccuracy {
  double edge = 0.0;
  double grid_spacing = 0.0;
  double integrator_rel_tol = 0.0;
};

struct FiniteRtDesign {
  double R_T = 0.0;
  int harmonics = 0;
  FiniteRtAccuracy accuracy;     ///< of the objective values below
  OptimizationResult optimum;    ///< the best local solve (its summary says how it ended)
  int starts = 0, starts_converged = 0;
  std::optional<double> best_start, worst_start;  ///< spread of the converged starts' optima
  std::vector<FiniteRtCandidate> candidates;      ///< optimum first, then averaging_optimum, shapes
  FiniteRtWork work;             ///< of every start's objective
  double seconds = 0.0;          ///< wall time of the whole design
  double optimizer_seconds = 0.0;  ///< of the local solves, objective included
  double objective_seconds = 0.0;  ///< of which in the objective and its gradient
  double verify_seconds = 0.0;     ///< the candidates' scores and checks
  bool optimal() const { return optimum.optimal(); }
};

/// The design at one (R_T, K). Throws InputError for bad options; numerical outcomes are in the
/// result (an optimum whose deciding picture is still unstable at D_T_max ends `infeasible`).
FiniteRtDesign design_at_finite_rt(const FiniteRtDesignOptions& options, double R_T, int K, const RunContext& ctx);

}  // namespace quench::studies
