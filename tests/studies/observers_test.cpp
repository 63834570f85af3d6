// The studies layer's observers on segments known in closed form: the fan-out forwards in order,
// the slow envelope is the exact mean of x over each dither period, and only unsticks after the
// start time are kept.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "quench/studies/observers.hpp"

using namespace quench;
using namespace quench::studies;
using std::numbers::pi;

namespace {
// x = c + t³ on [t0, t1]: a cubic, which the envelope's 4-point Gauss–Legendre rule integrates exactly
SimSegment cubic(double t0, double t1, double c) {
  return {t0, t1, Phase::slip_positive, [c](double t, double& x, double& y) {
            x = c + t * t * t;
            y = 3 * t * t;
          }};
}
struct Recorder final : SimObserver {
  std::vector<double> seen;
  void on_segment(const SimSegment& s) override { seen.push_back(s.t0); }
  void on_event(const SimEvent& e) override { seen.push_back(-e.t); }
};
}  // namespace

TEST_CASE("MultiObserver forwards every segment and event to each observer, in order", "[observers]") {
  Recorder a, b;
  MultiObserver multi;
  CHECK(multi.empty());
  multi.add(&a);
  multi.add(nullptr);  // an unrequested output: ignored
  multi.add(&b);
  CHECK(multi.size() == 2);
  multi.on_segment(cubic(1.0, 2.0, 0.0));
  multi.on_event({3.0, SimEventKind::stick, 0.0, 0.0});
  CHECK(a.seen == std::vector<double>{1.0, -3.0});
  CHECK(b.seen == a.seen);
}

TEST_CASE("the envelope is the mean of x over each dither period, across segment ends", "[observers]") {
  const double R = 4.0, T = 2 * pi / R;  // boundaries at nT
  EnvelopeObserver env(R);
  const double c = 0.25;
  // segments that end inside periods and one that spans a whole period
  for (auto [t0, t1] : std::vector<std::pair<double, double>>{{0.0, 0.3}, {0.3, 2.0}, {2.0, 2.1}, {2.1, 3.3}})
    env.on_segment(cubic(t0, t1, c));
  const auto& p = env.points();
  REQUIRE(p.size() == 2);  // boundaries T = 1.571 and 2T = 3.142 lie in [0, 3.3]
  for (std::size_t n = 0; n < p.size(); ++n) {
    const double a = T * static_cast<double>(n), b = T * static_cast<double>(n + 1);
    const double mean = c + (std::pow(b, 4) - std::pow(a, 4)) / (4 * T);  // (1/T)∫_a^b (c + t³) dt
    CHECK(p[n].t == Approx(b).epsilon(1e-15));
    CHECK(p[n].x == Approx(mean).epsilon(1e-13));
  }
}

TEST_CASE("UnstickObserver keeps the unsticks from t_from on, and no other event", "[observers]") {
  UnstickObserver obs(5.0);
  obs.on_event({4.9, SimEventKind::unstick, 0.0, 0.0});
  obs.on_event({5.0, SimEventKind::unstick, 0.0, 0.0});
  obs.on_event({6.0, SimEventKind::stick, 0.0, 0.0});
  obs.on_event({7.5, SimEventKind::reversal, 0.0, 0.0});
  obs.on_event({8.0, SimEventKind::unstick, 0.0, 0.0});
  CHECK(obs.unstick_times() == std::vector<double>{5.0, 8.0});
}
