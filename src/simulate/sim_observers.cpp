#include "quench/simulate/sim_observers.hpp"

#include <cmath>
#include <numbers>

#include "quench/core/error.hpp"

namespace quench {

PoincareObserver::PoincareObserver(double dither_frequency, double phase)
    : period_(2 * std::numbers::pi / dither_frequency), phase_time_(phase / dither_frequency) {
  require_positive(dither_frequency, "R_T");
}

void PoincareObserver::on_segment(const SimSegment& s) {
  // every t_n = phase_time + n·period in (t0, t1]; the first segment also takes t0 itself
  for (;;) {
    const double t = phase_time_ + static_cast<double>(next_) * period_;
    if (t > s.t1) break;
    if (t >= s.t0) {
      Point p{t, 0.0, 0.0};
      s.at(t, p.x, p.y);
      points_.push_back(p);
    }
    ++next_;
  }
}

TimeSeriesObserver::TimeSeriesObserver(double interval) : interval_(interval) { require_positive(interval, "interval"); }

void TimeSeriesObserver::on_segment(const SimSegment& s) {
  for (;;) {
    const double t = static_cast<double>(next_) * interval_;
    if (t > s.t1) break;
    if (t >= s.t0) {
      PoincareObserver::Point p{t, 0.0, 0.0};
      s.at(t, p.x, p.y);
      samples_.push_back(p);
    }
    ++next_;
  }
}

}  // namespace quench
