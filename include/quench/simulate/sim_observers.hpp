#pragma once
// Observers for the simulation: each computes one requested output from the segments and
// events it is shown (an unrequested output is simply not attached, so it costs nothing).
#include <vector>

#include "quench/simulate/simulate.hpp"

namespace quench {

/// Poincaré section at R_T t = 2πn: the state once per dither period (phase-locked samples).
class PoincareObserver final : public SimObserver {
 public:
  explicit PoincareObserver(double dither_frequency, double phase = 0.0);
  void on_segment(const SimSegment& s) override;
  struct Point {
    double t, x, y;
  };
  const std::vector<Point>& points() const { return points_; }

 private:
  double period_, phase_time_;
  long next_ = 0;
  std::vector<Point> points_;
};

/// The state every `interval` time units (decimated time series).
class TimeSeriesObserver final : public SimObserver {
 public:
  explicit TimeSeriesObserver(double interval);
  void on_segment(const SimSegment& s) override;
  const std::vector<PoincareObserver::Point>& samples() const { return samples_; }

 private:
  double interval_;
  long next_ = 0;
  std::vector<PoincareObserver::Point> samples_;
};

}  // namespace quench
