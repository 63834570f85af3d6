#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "paper_params.hpp"
#include "sim_cases.hpp"
#include "test_laws.hpp"
#include "quench/core/error.hpp"
#include "quench/simulate/sim_observers.hpp"
#include "quench/simulate/smoothed_friction.hpp"

using namespace quench;
using quench::test::LinearLaw;

namespace {
// max x − min x from t_from on, from the segments' ends and a few interior samples (a coarse
// amplitude: enough to compare two models to ~1e-4 when the steps are short).
struct Span final : SimObserver {
  explicit Span(double t_from) : from(t_from) {}
  void on_segment(const SimSegment& s) override {
    if (s.t1 < from) return;
    for (int i = 0; i <= 8; ++i) {
      const double t = std::max(from, s.t0) + (s.t1 - std::max(from, s.t0)) * i / 8;
      double x = 0.0, y = 0.0;
      s.at(t, x, y);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  double from, lo = HUGE_VAL, hi = -HUGE_VAL;
};
}  // namespace

TEST_CASE("smoothed friction in pure slip converges to the exact solution as eps -> 0", "[smoothed]") {
  // v0 = 5 and small motion: w = v0 − x' stays near 5, where tanh(w/ε) = 1 − O(e^{−2w/ε}); the
  // exact stick-slip model is then a linear ODE, z' = A z + b (as in simulate_test).
  const test::LinearSlipCase slip;
  const SimulationModel m = slip.model();
  const double t1 = 7.0;
  const Eigen::Vector2d z = slip.exact(t1);
  auto error = [&](double eps) {
    FrictionSmoothing sm;
    sm.epsilon = eps;
    const auto s = simulate_smoothed(m, sm, slip.start(), t1);
    INFO("eps " << eps << ": " << s.message);
    REQUIRE(s.termination == SimTermination::completed);
    CHECK(s.final_state.t == t1);
    if (10.0 * eps < 4.0) CHECK(s.creep_time == 0.0);  // w ≈ 5 never comes within the creep band 10 eps
    return std::hypot(s.final_state.x - z(0), s.final_state.y - z(1));
  };
  // 1 − tanh(w/ε) ≈ 2 e^{−2w/ε} at w ≈ 5: the error falls exponentially with 1/ε ...
  const double e3 = error(3.0), e1 = error(1.0), e05 = error(0.5);
  CHECK(e1 < 0.1 * e3);
  CHECK(e05 < 0.1 * e1);
  // ... down to the integrator's tolerance: tanh(w/0.01) = 1 to rounding, the exact solution
  CHECK(error(0.01) <= 1e-9);
}

TEST_CASE("smoothed friction approaches the exact stick-slip cycle (undithered Stribeck, v0 = 0.05)", "[smoothed]") {
  SimulationModel m;
  m.law = &test::stribeck;
  m.v0 = 0.05;
  Span exact_span(50.0);
  const auto exact = simulate(m, {}, 100.0, {}, &exact_span);
  REQUIRE(exact.termination == SimTermination::completed);
  const double A = exact_span.hi - exact_span.lo, stick = exact.stick_time / 100.0;
  REQUIRE(A > 0.2);  // a stick-slip cycle
  double previous = HUGE_VAL, previous_stick = HUGE_VAL;
  for (double eps : {1e-2, 1e-3, 1e-4}) {
    FrictionSmoothing sm;
    sm.epsilon = eps;
    Span span(50.0);
    const auto s = simulate_smoothed(m, sm, {}, 100.0, {}, &span);
    INFO("eps " << eps << ": " << s.message);
    REQUIRE(s.termination == SimTermination::completed);
    const double err = std::abs((span.hi - span.lo) - A), err_stick = std::abs(s.creep_time / 100.0 - stick);
    CHECK(err < previous);
    CHECK(err_stick < previous_stick);
    previous = err;
    previous_stick = err_stick;
  }
  CHECK(previous <= 0.01 * A);       // measured: 0.5% at eps = 1e-4
  CHECK(previous_stick <= 0.03);     // creep fraction within 0.03 of the stick fraction (measured 0.018)
}

TEST_CASE("a stiff smoothed run stops at max_steps with a clear status instead of hanging", "[smoothed]") {
  SimulationModel m;
  m.law = &test::stribeck;
  m.v0 = 0.05;
  FrictionSmoothing sm;
  sm.epsilon = 1e-9;  // steps of ~1e-8 in the creep: ~1e10 for the run
  IntegratorOptions o;
  o.max_steps = 20000;
  const auto t0 = std::chrono::steady_clock::now();
  const auto s = simulate_smoothed(m, sm, {}, 100.0, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(s.termination == SimTermination::max_steps);
  CHECK(s.steps + s.rejected == o.max_steps);
  CHECK(s.final_state.t < 100.0);
  CHECK_THAT(s.message, Catch::StartsWith("max_steps (20000) reached at t = "));
  CHECK_THAT(s.brief_report(), Catch::StartsWith("smoothed simulation: max_steps — max_steps (20000)"));
  CHECK(seconds < 5.0);  // bounded work (20000 steps take milliseconds)
}

TEST_CASE("smoothed friction lands on the kinks and jumps of the dither", "[smoothed]") {
  test::SegmentEnds ends;
  const SimulationModel m = test::fig11_model(3.0, Waveform::square());
  FrictionSmoothing sm;
  sm.epsilon = 1e-3;
  const auto s = simulate_smoothed(m, sm, {}, 5.0, {}, &ends);
  REQUIRE(s.termination == SimTermination::completed);
  for (int n = 1; n * std::numbers::pi / 10 < 5.0; ++n) {
    const double tj = n * std::numbers::pi / 10;
    INFO("jump at " << tj);
    CHECK(std::any_of(ends.ends.begin(), ends.ends.end(), [&](double e) { return std::abs(e - tj) <= 1e-12 * tj; }));
  }
}

TEST_CASE("bad smoothed-friction input throws", "[smoothed]") {
  SimulationModel m;
  m.law = &test::stribeck;
  FrictionSmoothing sm;
  sm.epsilon = 0.0;
  CHECK_THROWS_AS(simulate_smoothed(m, sm, {}, 1.0), InputError);
  sm.epsilon = std::nan("");
  CHECK_THROWS_AS(simulate_smoothed(m, sm, {}, 1.0), InputError);
  sm.epsilon = 1e-3;
  sm.creep_velocity = -1.0;
  CHECK_THROWS_AS(simulate_smoothed(m, sm, {}, 1.0), InputError);
  sm.creep_velocity = 0.0;
  IntegratorOptions o;
  o.energy_balance = true;
  CHECK_THROWS_AS(simulate_smoothed(m, sm, {}, 1.0, o), InputError);
  CHECK_THROWS_AS(simulate_smoothed(m, sm, {}, -1.0), InputError);
  SimulationModel no_law;
  CHECK_THROWS_AS(simulate_smoothed(no_law, sm, {}, 1.0), InputError);
}
