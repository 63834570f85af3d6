#pragma once
// App-side simulation observers: a fan-out to several observers (simulate() takes one), and the
// outputs the library's observers do not compute (slow envelope, late-window events).
#include <vector>

#include "quench/sim_observers.hpp"
#include "quench/simulate.hpp"

namespace quench::app {

/// Forwards every segment and event to each attached observer, in order.
class MultiObserver final : public SimObserver {
 public:
  void add(SimObserver* o) {
    if (o != nullptr) observers_.push_back(o);
  }
  bool empty() const { return observers_.empty(); }
  std::size_t size() const { return observers_.size(); }
  void on_segment(const SimSegment& s) override;
  void on_event(const SimEvent& e) override;

 private:
  std::vector<SimObserver*> observers_;
};

/// Slow envelope: the mean of x over each dither period [2π(n−1)/R, 2πn/R], reported at the
/// Poincaré times t_n = 2πn/R (Gauss–Legendre on the dense output, exact for its polynomials).
class EnvelopeObserver final : public SimObserver {
 public:
  explicit EnvelopeObserver(double dither_frequency);
  void on_segment(const SimSegment& s) override;
  struct Point {
    double t, x;
  };
  const std::vector<Point>& points() const { return points_; }

 private:
  void integrate(const SimSegment& s, double a, double b);
  double period_;
  long next_ = 1;      ///< index of the period boundary being accumulated towards
  double sum_ = 0.0;   ///< ∫ x dt since the last boundary
  std::vector<Point> points_;
};

/// Stick events after `t_late` (the long-run state) and unstick times after `t_unstick` (the
/// unstick period).
class LateEventObserver final : public SimObserver {
 public:
  LateEventObserver(double t_late, double t_unstick) : t_late_(t_late), t_unstick_(t_unstick) {}
  void on_event(const SimEvent& e) override;
  long stick_events() const { return sticks_; }
  const std::vector<double>& unstick_times() const { return unsticks_; }

 private:
  double t_late_, t_unstick_;
  long sticks_ = 0;
  std::vector<double> unsticks_;
};

}  // namespace quench::app
