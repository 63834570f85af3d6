#pragma once
// Waveform optimisation: choose b = (b_1, b_3, …, b_{2K−1}) (K = the actuator's bandwidth in odd
// harmonics) to minimise an objective (objectives.hpp) subject to assumption 5 and a unit-peak or
// unit-rms normalisation, plus optional slew-rate and coefficient bounds (waveform_constraints.hpp).
//
// The semi-infinite constraints are solved by exchange: solve on a grid of cuts, find the true
// local maxima of every violation on the continuum, add the violated ones, re-solve (warm start),
// until the worst violation is ≤ feasibility_tol or max_exchange_rounds is hit. A unit-peak
// result is finally divided by its true peak when that exceeds 1 (an exact projection: every
// other constraint is invariant or tightened by a factor ≤ 1) — the Summary says so.
//
// Backends: NLopt (SLSQP, MMA, COBYLA, or multistart = SLSQP from `starts` random points with a
// fixed seed) and Ipopt (TNLP, exact first derivatives; the exact Hessian for a linear
// objective, else limited-memory). A run that did not converge says so in `termination` and is
// never reported as optimal.
#include <optional>
#include <string>
#include <vector>

#include "quench/core/checkpoint.hpp"
#include "quench/optimize/objectives.hpp"
#include "quench/model/waveform_constraints.hpp"

namespace quench {

enum class SolverKind { nlopt, ipopt };
template <>
struct EnumNames<SolverKind> {
  static constexpr std::array<std::pair<SolverKind, std::string_view>, 2> table{
      {{SolverKind::nlopt, "nlopt"}, {SolverKind::ipopt, "ipopt"}}};
};

enum class NloptAlgorithm { slsqp, mma, cobyla, multistart };
template <>
struct EnumNames<NloptAlgorithm> {
  static constexpr std::array<std::pair<NloptAlgorithm, std::string_view>, 4> table{
      {{NloptAlgorithm::slsqp, "slsqp"},
       {NloptAlgorithm::mma, "mma"},
       {NloptAlgorithm::cobyla, "cobyla"},
       {NloptAlgorithm::multistart, "multistart"}}};
};

/// Starting point: a named waveform (normalised to the constraint) or random coefficients. Under
/// unit peak the start is scaled to peak 0.95, strictly inside the constraints (an SQP started on
/// a degenerate active set — the sine touches 1 along a flat top — can stall at once).
enum class StartKind { sine, square_series, triangle_series, random };
template <>
struct EnumNames<StartKind> {
  static constexpr std::array<std::pair<StartKind, std::string_view>, 4> table{
      {{StartKind::sine, "sine"},
       {StartKind::square_series, "square_series"},
       {StartKind::triangle_series, "triangle_series"},
       {StartKind::random, "random"}}};
};

/// How an optimisation ended (OptimizerSummary::termination): the optimiser's termination.
enum class Termination {
  converged,               ///< solver reports convergence and the continuum check passes
  roundoff_limited,        ///< the solver stopped on rounding: feasible, but optimality is unproven
  max_iterations,          ///< an evaluation or exchange-round limit was hit
  time_limit,              ///< OptimizerOptions::max_seconds ran out (the best point so far is kept)
  infeasible,              ///< constraints cannot all hold (or the solver could not find a feasible point)
  failed,                  ///< the solver stopped with an error
};
template <>
struct EnumNames<Termination> {
  static constexpr std::array<std::pair<Termination, std::string_view>, 6> table{
      {{Termination::converged, "converged"},
       {Termination::roundoff_limited, "roundoff_limited"},
       {Termination::max_iterations, "max_iterations"},
       {Termination::time_limit, "time_limit"},
       {Termination::infeasible, "infeasible"},
       {Termination::failed, "failed"}}};
};

struct OptimizerOptions {
  int harmonics = 8;  ///< K, 1…256
  ObjectiveKind objective = ObjectiveKind::gmax;
  WaveformConstraints constraints{};
  SolverKind solver = SolverKind::nlopt;
  NloptAlgorithm algorithm = NloptAlgorithm::slsqp;
  StartKind start = StartKind::sine;
  std::vector<double> start_coefficients;  ///< when not empty, overrides `start` (may be infeasible)
  unsigned seed = 1;                       ///< random start and multistart
  int starts = 16;                         ///< multistart: local solves from random points, ≥ 1
  double x_tol_rel = 1e-12;                ///< solver tolerance on b (relative), > 0
  double f_tol_rel = 1e-15;                ///< solver tolerance on the objective (relative), ≥ 0
  int max_evaluations = 5000;              ///< per local solve, ≥ 10
  double feasibility_tol = 1e-11;          ///< target worst violation on the continuum, > 0
  int max_exchange_rounds = 40;            ///< ≥ 1
  int initial_cuts = 0;                    ///< grid cuts per family on [0, π/2]; 0 = 4K + 16
  /// Wall-time limit of the whole optimisation (all rounds and starts), seconds, in (0, 1e6]:
  /// every local solve gets what is left (NLopt maxtime, Ipopt max_cpu_time), and a run that
  /// uses it up ends with Termination::time_limit and the best point found so far.
  double max_seconds = 300.0;
  /// ε-constraint of a Pareto front (pareto.hpp): also require G_max = Σ b_k/k ≥ this. A finite
  /// linear constraint; NLopt only (Ipopt's warm start carries multipliers by cut). None by default.
  std::optional<double> min_G_max;
  /// When set, called between exchange rounds and local solves and, at most every 10 ms, from
  /// the solvers' objective callbacks; what it throws ends the optimisation and propagates
  /// (Pareto fronts, robust designs and certificates run their solves with it too).
  Checkpoint checkpoint{};
  void validate() const;                   ///< throws InputError
};

/// How an optimisation ended, with its counts (the Summary contract of quench/core/summary.hpp).
struct OptimizerSummary {
  Termination termination = Termination::failed;
  std::string message;             ///< readable: the solver's own code and what it means
  std::string solver;              ///< "nlopt slsqp", "ipopt", …
  int exchange_rounds = 0;
  int evaluations = 0;             ///< objective evaluations, all rounds and starts
  int cuts = 0;                    ///< constraint cuts in the final round
  double worst_violation = 0.0;    ///< on the continuum (dense independent scan), ≤ feasibility_tol when converged
  double peak_rescale = 1.0;       ///< factor applied by the final unit-peak projection (1 = none)
  double seconds = 0.0;            ///< wall time
  double objective_seconds = 0.0;  ///< of which spent evaluating the objective and its gradient
  std::string gradient;            ///< how the objective's gradient was obtained
  /// One line: solver, termination, message, rounds, cuts, evaluations, violation, and the peak
  /// projection when there was one. Never the wall times (seconds, objective_seconds), so that
  /// result.json, which stores it, is reproducible.
  std::string brief_report() const;
};

struct OptimizationResult {
  std::vector<double> b;       ///< b_1, b_3, … of the result (empty if no point was produced)
  double objective = 0.0;      ///< reported (natural-sign) value at b
  WaveformMoments moments{};   ///< of the waveform b describes
  /// The objective's closed-form condition checked at the result (stribeck_area, full_quench:
  /// (32), Objective::closed_form_condition); when it fails the value is not the physical figure.
  std::optional<StribeckBandCheck> condition_32;
  OptimizerSummary summary;
  bool optimal() const { return summary.termination == Termination::converged; }
};

/// Runs the optimisation. Throws InputError only for misuse (bad options, missing context);
/// numerical outcomes are in the summary.
OptimizationResult optimize_waveform(const OptimizerOptions& options, const ObjectiveContext& context = {});
/// The same for an objective built by the caller (a robust worst case, robust.hpp); options.objective
/// is then only a label.
OptimizationResult optimize_waveform(const OptimizerOptions& options, const Objective& objective);

/// Coefficients of a named starting waveform with K harmonics, normalised to the constraint.
std::vector<double> start_coefficients(StartKind kind, int K, Normalisation normalisation, unsigned seed);

}  // namespace quench
