#include "quench/studies/observers.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace quench::studies {

void MultiObserver::on_segment(const SimSegment& s) {
  for (SimObserver* o : observers_) o->on_segment(s);
}
void MultiObserver::on_event(const SimEvent& e) {
  for (SimObserver* o : observers_) o->on_event(e);
}

EnvelopeObserver::EnvelopeObserver(double dither_frequency) : period_(2.0 * std::numbers::pi / dither_frequency) {}

void EnvelopeObserver::integrate(const SimSegment& s, double a, double b) {
  // 4-point Gauss–Legendre: exact for the dense output's degree-5 polynomials.
  static constexpr std::array<double, 4> node{-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                              0.8611363115940526};
  static constexpr std::array<double, 4> weight{0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                                0.3478548451374538};
  if (!(b > a)) return;
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  double acc = 0.0;
  for (std::size_t i = 0; i < node.size(); ++i) {
    double x = 0.0, y = 0.0;
    s.at(mid + half * node[i], x, y);
    acc += weight[i] * x;
  }
  sum_ += half * acc;
}

void EnvelopeObserver::on_segment(const SimSegment& s) {
  double a = s.t0;
  while (true) {
    const double boundary = period_ * static_cast<double>(next_);
    if (boundary > s.t1) {
      integrate(s, a, s.t1);
      return;
    }
    integrate(s, a, boundary);
    points_.push_back({boundary, sum_ / period_});
    sum_ = 0.0;
    a = boundary;
    ++next_;
  }
}

void UnstickObserver::on_event(const SimEvent& e) {
  if (e.kind == SimEventKind::unstick && e.t >= t_from_) unsticks_.push_back(e.t);
}

}  // namespace quench::studies
