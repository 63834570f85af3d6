#include "quench/long_run.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quench/error.hpp"
#include "quench/sim_observers.hpp"

namespace quench {

namespace {
// Poincaré samples and the stick events of the tail.
class TailObserver final : public SimObserver {
 public:
  TailObserver(double frequency, double tail_start) : section_(frequency), tail_start_(tail_start) {}
  void on_segment(const SimSegment& s) override { section_.on_segment(s); }
  void on_event(const SimEvent& e) override {
    if (e.kind == SimEventKind::stick && e.t >= tail_start_) ++sticks_;
  }
  const PoincareObserver& section() const { return section_; }
  long sticks() const { return sticks_; }

 private:
  PoincareObserver section_;
  double tail_start_;
  long sticks_ = 0;
};
}  // namespace

LongRun classify_long_run(const SimulationModel& model, const SimState& initial, const LongRunOptions& o) {
  require_positive(o.t_end, "t_end");
  require(o.tail > 0.0 && o.tail < 1.0, "tail", "must be in (0, 1)");
  require_positive(o.steady_spread, "steady_spread");
  const double frequency = model.tangential ? model.tangential->frequency : 1.0;
  const double tail_start = initial.t + (1.0 - o.tail) * (o.t_end - initial.t);
  TailObserver obs(frequency, tail_start);
  const SimulationSummary s = simulate(model, initial, o.t_end, o.integrator, &obs);
  LongRun r;
  r.status = s.status;
  // Spread of x_n over the two halves of the tail: a slowly decaying perturbation is steady
  // sliding still approaching, not an oscillation.
  const double mid = 0.5 * (tail_start + o.t_end);
  double lo1 = HUGE_VAL, hi1 = -HUGE_VAL, lo2 = HUGE_VAL, hi2 = -HUGE_VAL;
  for (const auto& p : obs.section().points()) {
    if (p.t < tail_start) continue;
    if (p.t < mid) {
      lo1 = std::min(lo1, p.x);
      hi1 = std::max(hi1, p.x);
    } else {
      lo2 = std::min(lo2, p.x);
      hi2 = std::max(hi2, p.x);
    }
  }
  const double early = hi1 >= lo1 ? hi1 - lo1 : 0.0, late = hi2 >= lo2 ? hi2 - lo2 : 0.0;
  r.spread = std::max(early, late);
  r.tail_sticks = obs.sticks();
  const bool decaying = late <= o.steady_spread || late < 0.9 * early;
  if (r.tail_sticks > 0 && !(late <= o.steady_spread)) r.state = LongRunState::stick_slip;
  else if (!decaying) r.state = LongRunState::pure_slip_oscillation;
  else r.state = LongRunState::steady_sliding;
  return r;
}

BasinStability basin_stability(const SimulationModel& model, double x_lo, double x_hi, double y_lo, double y_hi, int nx,
                               int ny, const LongRunOptions& o, const ParallelOptions& parallel) {
  require(nx >= 1 && ny >= 1 && nx <= 2000 && ny <= 2000, "cells", "must be in 1..2000");
  require(x_hi > x_lo && y_hi > y_lo, "region", "needs lo < hi");
  BasinStability b;
  const std::size_t n = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  b.states = parallel_map<LongRunState>(
      n,
      [&](std::size_t c) {
        const double x = x_lo + (x_hi - x_lo) * (static_cast<double>(c / static_cast<std::size_t>(ny)) + 0.5) / nx;
        const double y = y_lo + (y_hi - y_lo) * (static_cast<double>(c % static_cast<std::size_t>(ny)) + 0.5) / ny;
        return classify_long_run(model, {0.0, x, y, Phase::slip_positive}, o).state;
      },
      parallel);
  const auto steady = std::count(b.states.begin(), b.states.end(), LongRunState::steady_sliding);
  b.fraction_steady = static_cast<double>(steady) / static_cast<double>(n);
  return b;
}

}  // namespace quench
