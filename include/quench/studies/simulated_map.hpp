#pragma once
// A stability map by simulation: at every cell (a_T, v0) the growth rate of a perturbation of
// steady sliding (growth_rate.hpp) with D_T = a_T R_T, next to averaging's −D/2. Cells run in
// parallel (parallel.hpp), so the map is bit-identical for any thread count.
#include <vector>

#include "quench/simulate/growth_rate.hpp"
#include "quench/core/parallel.hpp"
#include "quench/averaging/stability.hpp"

namespace quench {

struct SimulatedMapOptions {
  double R_T = 10.0;  ///< dither frequency ratio, > 0
  GrowthRateOptions growth{};
  ParallelOptions parallel{};
};

struct SimulatedMap {
  std::vector<double> a_T, v0;        ///< cell centres
  std::vector<double> rate;           ///< simulated growth rate per cell, [i * v0.size() + j]
  std::vector<double> averaging_rate; ///< −D/2 from the averaging evaluator
  std::vector<char> valid;            ///< 1 where the growth-rate fit was possible
  double agreement = 0.0;             ///< fraction of valid cells where the two verdicts agree
};

SimulatedMap simulated_stability_map(const FrictionLaw& law, const Waveform& waveform, const SystemParams& system,
                                     const Window& window, int n_a, int n_v, const SimulatedMapOptions& options = {},
                                     const ProgressCallback& progress = {});

/// The growth rate of perturbed steady sliding at (a_T, v0) with D_T = a_T R_T, started from
/// averaging's slow equilibrium F μ̄(v0): what one map cell and one boundary probe compute.
GrowthRate simulated_growth_rate(const FrictionLaw& law, const Waveform& waveform, const SystemParams& system, double a_T,
                                 double v0, const SimulatedMapOptions& options = {});

/// The simulated unstable a_T set at belt speed v0 (growth rate > 0): a scan of `scan_points`
/// values of a_T on [a_lo, a_hi], each sign change refined by bisection to `a_tol`. Compare with
/// StabilityProblem::unstable_a_T (averaging); the two converge as R_T grows. `stopped` (when
/// given) receives, ascending, the a_T of every probe (scan or bisection) whose perturbation run
/// stopped before its duration (max_steps, …): no rate there, counted as not unstable, so the set
/// is undecided around them.
std::vector<Interval> simulated_unstable_a_T(const FrictionLaw& law, const Waveform& waveform, const SystemParams& system,
                                            double v0, double a_lo, double a_hi, const SimulatedMapOptions& options = {},
                                            int scan_points = 16, double a_tol = 1e-3, std::vector<double>* stopped = nullptr);

}  // namespace quench
