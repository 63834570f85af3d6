#pragma once
// The long-run state of a simulated motion, and basin stability (the fraction of a region of
// initial conditions that ends in steady sliding: sliding and stick-slip can coexist).
#include <vector>

#include "quench/parallel.hpp"
#include "quench/simulate.hpp"

namespace quench {

enum class LongRunState { steady_sliding, pure_slip_oscillation, stick_slip };
template <>
struct EnumNames<LongRunState> {
  static constexpr std::array<std::pair<LongRunState, std::string_view>, 3> table{
      {{LongRunState::steady_sliding, "steady_sliding"},
       {LongRunState::pure_slip_oscillation, "pure_slip_oscillation"},
       {LongRunState::stick_slip, "stick_slip"}}};
};

struct LongRunOptions {
  double t_end = 2000.0;        ///< simulated time, > 0
  double tail = 0.2;            ///< the last fraction of the run that is judged, (0, 1)
  /// Poincaré spread (max − min of x_n) below which the motion is steady; a spread that shrinks by
  /// 10% or more between the two halves of the tail (without sticking) is steady sliding still
  /// being approached.
  double steady_spread = 1e-6;
  IntegratorOptions integrator{};
};

struct LongRun {
  LongRunState state = LongRunState::steady_sliding;
  double spread = 0.0;     ///< Poincaré spread of x over the tail (the oscillation's size)
  long tail_sticks = 0;    ///< stick events in the tail
  SimStatus status = SimStatus::completed;
};

/// Classifies the motion from `initial` (the model needs tangential dither: its period defines
/// the section; without dither a section of period 2π is used).
LongRun classify_long_run(const SimulationModel& model, const SimState& initial, const LongRunOptions& options = {});

struct BasinStability {
  double fraction_steady = 0.0;         ///< of the initial conditions tried
  std::vector<LongRunState> states;     ///< per initial condition, [i * ny + j]
};

/// Initial conditions on an nx × ny grid over [x_lo, x_hi] × [y_lo, y_hi] (cell centres), run in parallel.
BasinStability basin_stability(const SimulationModel& model, double x_lo, double x_hi, double y_lo, double y_hi, int nx,
                               int ny, const LongRunOptions& options = {}, const ParallelOptions& parallel = {});

}  // namespace quench
