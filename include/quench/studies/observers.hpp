#pragma once
// App-side simulation observers: a fan-out to several observers (simulate() takes one), and the
// outputs the library's observers do not compute (slow envelope, unstick times).
#include <vector>

#include "quench/simulate/sim_observers.hpp"
#include "quench/simulate/simulate.hpp"

namespace quench::studies {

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

/// Unstick times after `t_from` (the unstick period of the frequency output).
class UnstickObserver final : public SimObserver {
 public:
  explicit UnstickObserver(double t_from) : t_from_(t_from) {}
  void on_event(const SimEvent& e) override;
  const std::vector<double>& unstick_times() const { return unsticks_; }

 private:
  double t_from_;
  std::vector<double> unsticks_;
};

}  // namespace quench::studies
