// The Poincaré and time-series observers on segments whose state is known in closed form: each
// sample time is taken once (also where it falls on the boundary of two segments), in order, with
// the state the segment gives there.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "quench/core/error.hpp"
#include "quench/simulate/sim_observers.hpp"

using namespace quench;
using std::numbers::pi;

namespace {
// x = sin t, y = cos t on [t0, t1]
SimSegment harmonic(double t0, double t1) {
  return {t0, t1, Phase::slip_positive, [](double t, double& x, double& y) {
            x = std::sin(t);
            y = std::cos(t);
          }};
}
void feed(SimObserver& obs, const std::vector<double>& ends) {
  for (std::size_t i = 0; i + 1 < ends.size(); ++i) obs.on_segment(harmonic(ends[i], ends[i + 1]));
}
}  // namespace

TEST_CASE("Poincare samples at R t = 2 pi n + phase, once each, with the segment's state", "[sim_observers]") {
  const double R = 2.0, phase = 0.5;  // t_n = (0.5 + 2πn)/2 = 0.25 + πn
  PoincareObserver obs(R, phase);
  feed(obs, {0.0, 1.0, 0.25 + pi, 5.0, 0.25 + 3 * pi, 12.0});  // t_1 and t_3 end segments
  const auto& p = obs.points();
  REQUIRE(p.size() == 4);  // 0.25, 3.39, 6.53, 9.67 in [0, 12]
  for (std::size_t n = 0; n < p.size(); ++n) {
    const double t = 0.25 + pi * static_cast<double>(n);
    CHECK(p[n].t == Approx(t).epsilon(1e-15));
    CHECK(p[n].x == Approx(std::sin(p[n].t)).epsilon(1e-15));
    CHECK(p[n].y == Approx(std::cos(p[n].t)).epsilon(1e-15));
  }
}

TEST_CASE("the time series samples every interval, a shared segment end once", "[sim_observers]") {
  TimeSeriesObserver obs(0.5);
  feed(obs, {0.0, 1.0, 2.0, 2.2, 3.0});
  const auto& s = obs.samples();
  REQUIRE(s.size() == 7);  // 0, 0.5, …, 3
  for (std::size_t n = 0; n < s.size(); ++n) {
    CHECK(s[n].t == 0.5 * static_cast<double>(n));
    CHECK(s[n].x == std::sin(s[n].t));
  }
}

TEST_CASE("observers refuse a non-positive frequency or interval", "[sim_observers]") {
  CHECK_THROWS_AS(PoincareObserver(0.0), InputError);
  CHECK_THROWS_AS(PoincareObserver(-1.0), InputError);
  CHECK_THROWS_AS(TimeSeriesObserver(0.0), InputError);
}
