#pragma once
// Basin stability: the fraction of a region of initial conditions (x, x') whose runs settle to
// each long-run state (long_run.hpp), with its binomial standard error sqrt(p(1 − p)/N).
// Initial conditions are drawn uniformly at random by a counter-based generator (point i depends
// only on the seed and i: the set is reproducible and independent of the thread count) or placed
// at the cell centres of an nx × ny grid. Every initial condition is one run, classified by a
// LongRunObserver on that run; runs go in parallel (parallel.hpp), so results are bit-identical
// for any thread count. A sweep repeats the same initial conditions at each parameter value
// (common random numbers: the differences between values carry less sampling noise).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "quench/simulate/long_run.hpp"
#include "quench/core/parallel.hpp"

namespace quench {

enum class BasinSampling { random, grid };
template <>
struct EnumNames<BasinSampling> {
  static constexpr std::array<std::pair<BasinSampling, std::string_view>, 2> table{
      {{BasinSampling::random, "random"}, {BasinSampling::grid, "grid"}}};
};

/// The region of initial conditions: x ∈ [x_lo, x_hi], x' ∈ [v_lo, v_hi] (lo < hi, finite).
struct BasinRegion {
  double x_lo = -1.0, x_hi = 1.0;
  double v_lo = -1.0, v_hi = 1.0;
};

/// The integrator settings of basin runs: rel_tol 1e-8, abs_tol 1e-10 (simulate's default is
/// 1e-10). A basin run only has to be classified (long_run.hpp), and on the 5000 initial
/// conditions of the bSTAB scene (problems/basin_friction_bstab.toml) every state at 1e-8 is the
/// state at 1e-10, for 0.6 times the time; tests/simulate/basin_test.cpp checks it on a sample.
inline IntegratorOptions basin_integrator_defaults() {
  IntegratorOptions o;
  o.rel_tol = 1e-8;
  o.abs_tol = 1e-10;
  return o;
}

struct BasinOptions {
  BasinRegion region;
  BasinSampling sampling = BasinSampling::random;
  long points = 1000;       ///< random: N, 1 … 10^7
  std::uint64_t seed = 1;   ///< random: any value; the same seed gives the same points
  int nx = 20, ny = 20;     ///< grid: cells in x and x', 1 … 2000 each (N = nx·ny)
  double t_end = 500.0;     ///< simulated time of every run (from t = 0), > 0
  IntegratorOptions integrator = basin_integrator_defaults();
  LongRunOptions long_run{};
  /// The states that count as reaching the attractor of interest (the basin fraction); not empty.
  std::vector<LongRunState> reached{LongRunState::steady_sliding, LongRunState::dither_locked_stick};
  void validate() const;      ///< throws InputError naming the option
  std::size_t count() const;  ///< N: points, or nx·ny
};

struct BasinPoint {
  double x = 0.0, v = 0.0;  ///< initial displacement and velocity
};

/// The N initial conditions, in order (grid: x-major, [i·ny + j]).
std::vector<BasinPoint> basin_initial_conditions(const BasinOptions& options);
/// u ∈ [0, 1) from a seed and a counter: splitmix64 of the pair, top 53 bits (portable, stateless).
double counter_uniform(std::uint64_t seed, std::uint64_t counter);

/// count of n, p = count/n, standard error sqrt(p(1 − p)/n) (binomial; for a grid it is a scale
/// of the discretisation error, not a statistical one).
struct BasinFraction {
  long count = 0;
  double fraction = 0.0;
  double standard_error = 0.0;
};
BasinFraction basin_fraction(long count, long n);

/// The basin of a set of runs. A run without a verdict (long-run state undecided: it stopped
/// before t_end, or its tail was too short for the classifier) is never counted as a value: the
/// decided states' fractions and `reached` are over the decided runs, `undecided` counts the
/// rest beside them, and a basin whose runs are mostly undecided has no fraction at all.
struct BasinStability {
  std::vector<BasinPoint> initial;  ///< the initial conditions
  std::vector<LongRun> outcomes;    ///< one per initial condition
  /// Per long-run state, in EnumNames order (every state, counts may be 0): the decided states
  /// over the decided runs; the entry of `undecided`, its count over all runs.
  std::array<BasinFraction, EnumNames<LongRunState>::table.size()> states{};
  std::vector<LongRunState> reached_states;  ///< BasinOptions::reached
  BasinFraction reached;                     ///< of the reached states together, over the decided runs
  long runs = 0;       ///< N, every run
  long undecided = 0;  ///< runs without a verdict
  /// Of the undecided, the runs that stopped before t_end (max_steps, zeno, failed); the others
  /// ran to t_end with a tail too short for the classifier (tail_too_short).
  long stopped = 0;
  bool counts_as_reached(LongRunState s) const;
  /// True when at least half of the runs have a verdict: only then are the fractions an answer.
  bool decided() const { return runs > 0 && 2 * undecided <= runs; }
  /// "" when every run is decided, else why runs are undecided: "3 of 20 runs undecided: 2
  /// stopped before t_end, 1 too short for the long-run classifier".
  std::string undecided_text() const;
};

/// The basin of `model`: every initial condition run to t_end and classified.
/// progress(done, N) on the calling thread.
BasinStability basin_stability(const SimulationModel& model, const BasinOptions& options,
                               const ParallelOptions& parallel = {},
                               const std::function<void(std::size_t, std::size_t)>& progress = {});

/// The basin at each of `values`, model_at(value) building the model (called once per value, on
/// the calling thread). The same initial conditions at every value; all runs in one parallel
/// loop. keep_outcomes = false drops initial conditions and outcomes (fractions only).
std::vector<BasinStability> basin_sweep(const std::function<SimulationModel(double)>& model_at,
                                        const std::vector<double>& values, const BasinOptions& options,
                                        bool keep_outcomes = false, const ParallelOptions& parallel = {},
                                        const std::function<void(std::size_t, std::size_t)>& progress = {});

/// The seed of cell `cell` of a basin map: every cell draws its own random initial conditions,
/// fixed by (seed, cell) alone (splitmix64 of the pair), below 2^63 (a scene's seed holds it).
std::uint64_t basin_cell_seed(std::uint64_t seed, std::size_t cell);

/// The basin in each cell of a parameter map, cells[c] its model: cell c's initial conditions are
/// basin_initial_conditions of `options` with seed basin_cell_seed(options.seed, c) (a grid is
/// the same in every cell). Fractions only (no initial conditions or outcomes kept). Work item
/// k = (cell k / N, initial condition k % N) is a pure function of k; all in one parallel loop.
std::vector<BasinStability> basin_map(const std::vector<SimulationModel>& cells, const BasinOptions& options,
                                      const ParallelOptions& parallel = {},
                                      const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace quench
