#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "paper_params.hpp"
#include "sim_cases.hpp"
#include "test_laws.hpp"
#include "quench/averaging/averaging.hpp"
#include "quench/simulate/growth_rate.hpp"
#include "quench/simulate/sim_observers.hpp"
#include "quench/simulate/simulate.hpp"

using namespace quench;
using quench::test::LinearLaw;
using std::numbers::pi;

namespace {
using test::fig11_model;

}  // namespace

TEST_CASE("a slip phase with a linear law matches the matrix-exponential solution", "[simulate]") {
  // Positive slip throughout (v0 large): x'' = −2ζx' − x + F(μ0 + c(v0 − x')), i.e.
  // z' = A z + b with z = (x, x'), A = [[0, 1], [−1, −2ζ − Fc]], b = (0, F(μ0 + c v0)).
  const test::LinearSlipCase slip;
  const double t1 = 7.0;
  const auto s = simulate(slip.model(), slip.start(), t1);
  REQUIRE(s.termination == SimTermination::completed);
  REQUIRE(s.stick_events + s.reversal_events == 0);
  const Eigen::Vector2d z = slip.exact(t1);
  CHECK(s.final_state.x == Approx(z(0)).epsilon(1e-9));
  CHECK(s.final_state.y == Approx(z(1)).epsilon(1e-9));
}

TEST_CASE("hard case: a start exactly at zero slip inside the static band sticks, and the stick ends where the "
          "required force reaches the static level",
          "[simulate][hard]") {
  // Undithered, stuck at x0: f_req = 2ζv0 + x0 + v0 t reaches μ_s F at t* = (μ_s F − 2ζ v0 − x0)/v0.
  SimulationModel m;
  m.law = &test::stribeck;
  m.v0 = 0.05;
  test::Events ev;
  const double x0 = 0.1;
  simulate(m, {0.0, x0, m.v0, Phase::stick}, 20.0, {}, &ev);
  REQUIRE(!ev.events.empty());
  CHECK(ev.events.front().kind == SimEventKind::unstick);
  const double t_star = (0.4 - 2 * 0.005 * 0.05 - x0) / 0.05;
  CHECK(ev.events.front().t == Approx(t_star).epsilon(1e-12));
  CHECK(ev.events.front().x == Approx(x0 + 0.05 * t_star).epsilon(1e-12));
}

TEST_CASE("undithered Stribeck stick-slip limit cycle near 0.666 omega0 (paper, section 5)", "[simulate][paper]") {
  SimulationModel m;
  m.law = &test::stribeck;
  m.v0 = 0.05;
  test::Events ev;
  const auto s = simulate(m, {}, 400.0, {}, &ev);
  REQUIRE(s.termination == SimTermination::completed);
  std::vector<double> unstick;
  for (const auto& e : ev.events)
    if (e.kind == SimEventKind::unstick) unstick.push_back(e.t);
  REQUIRE(unstick.size() > 10);
  const double period = (unstick.back() - unstick[unstick.size() - 6]) / 5;
  CHECK(2 * pi / period == Approx(0.666).margin(0.001));
  // Every stick ends at the static level: f_req = 2ζ v0 + x = μ_s F (no dither).
  for (const auto& e : ev.events)
    if (e.kind == SimEventKind::unstick && e.t > 0) CHECK(2 * 0.005 * 0.05 + e.x == Approx(0.4).epsilon(1e-12));
}

TEST_CASE("energy balance closes over a dithered stick-slip run", "[simulate]") {
  for (const Waveform& w : {Waveform::sine(), Waveform::triangle(), Waveform::square()}) {
    SimulationModel m;
    m.law = &test::stribeck;
    m.v0 = 0.05;
    m.tangential = TangentialDither{w, 0.4, 10.0};
    IntegratorOptions o;
    o.energy_balance = true;
    const auto s = simulate(m, {}, 300.0, o);
    INFO(to_string(w.kind()) << " " << s.message);
    REQUIRE(s.termination == SimTermination::completed);
    REQUIRE(s.energy);
    CHECK(std::abs(s.energy->residual()) <= 1e-8 * s.energy->scale());
  }
}

TEST_CASE("bad simulation input throws", "[simulate]") {
  SimulationModel m;
  CHECK_THROWS_AS(simulate(m, {}, 1.0), InputError);  // no law
  m.law = &test::stribeck;
  m.zeta = -1;
  CHECK_THROWS_AS(simulate(m, {}, 1.0), InputError);
  m.zeta = 0.005;
  CHECK_THROWS_AS(simulate(m, {}, -1.0), InputError);
}

TEST_CASE("simulated growth rate and slow equilibrium approach averaging's -D/2 and F mu_bar(v0) as R_T grows",
          "[simulate][verify]") {
  // Decreasing law, v0 = 1, triangle: a_T = 0.3 is stable and a_T = 0.8 unstable under averaging
  // (Fig. 9a: the unstable a_T interval at v0 = 1 is 0.554 to 1.273). The slow motion obeys
  // z'' + D z' + z = 0, so a small perturbation grows like exp(−D t/2).
  for (double a : {0.3, 0.8}) {
    const EffectiveFriction ef(test::decreasing, Waveform::triangle(), a);
    const double D = 2 * 0.005 + ef.slope(1.0), Z = ef.value(1.0);
    double previous_error = HUGE_VAL;
    for (double R : {10.0, 20.0, 50.0}) {
      SimulationModel m;
      m.law = &test::decreasing;
      m.v0 = 1.0;
      m.tangential = TangentialDither{Waveform::triangle(), a * R, R};
      GrowthRateOptions o;
      o.duration = 150.0;
      const GrowthRate g = estimate_growth_rate(m, Z, o);
      INFO("a_T " << a << " R_T " << R << ": " << g.message);
      REQUIRE(g.fitted());
      CHECK((g.rate > 0) == (D < 0));  // the verdicts agree
      const double error = std::abs(g.rate + D / 2);
      CHECK(error < previous_error);   // and converge
      previous_error = error;
      CHECK(g.fixed_point_x == Approx(Z).epsilon(2e-3));
    }
    CHECK(previous_error <= 0.01 * std::abs(D / 2));  // within 1% at R_T = 50
  }
}

TEST_CASE("energy balance closes to 1e-9 over a long decreasing-law run at rel_tol 1e-12", "[simulate][hard]") {
  // The residual grows like (steps × tolerance): 5e-8 of the work at 1e-10, 5e-10 at 1e-12.
  const SimulationModel m = fig11_model(8.0);
  IntegratorOptions o;
  o.rel_tol = 1e-12;
  o.abs_tol = 1e-14;
  o.energy_balance = true;
  const auto s = simulate(m, {}, 2000.0, o);
  REQUIRE(s.termination == SimTermination::completed);
  CHECK(s.stick_events + s.reversal_events > 100);  // a stick-slip run, not pure slip
  REQUIRE(s.energy);
  CHECK(std::abs(s.energy->residual()) <= 1e-9 * s.energy->scale());
}

TEST_CASE("square-wave jumps are step boundaries", "[simulate]") {
  test::SegmentEnds ends;
  const SimulationModel m = test::fig11_model(3.0, Waveform::square());
  simulate(m, {}, 20.0, {}, &ends);
  // jumps at R t = nπ, i.e. t = nπ/10
  for (int n = 1; n * pi / 10 < 20.0; ++n) {
    const double tj = n * pi / 10;
    const bool found = std::any_of(ends.ends.begin(), ends.ends.end(),
                                   [&](double e) { return std::abs(e - tj) <= 1e-10 * tj; });
    INFO("jump at " << tj);
    CHECK(found);
  }
}

TEST_CASE("Fig. 11 gap explained: stable steady sliding coexists with a stick-slip oscillation near D_T = 4.5",
          "[simulate][verify][paper]") {
  // Decreasing law, v0 = 1, triangle, R_T = 10. Averaging: unstable for 5.4 < D_T < 12.7; the
  // paper's runs from rest oscillate from D_T ≈ 4. At D_T = 4.5 the linearised Poincaré map of
  // steady sliding is stable (negative growth rate), yet the run from zero initial conditions
  // ends on a large oscillation: two attractors, and the paper's onset at 4 is the other one's.
  const auto model = [](double DT) { return fig11_model(DT); };
  auto spread_from_rest = [&](double DT) {
    PoincareObserver p(10.0);
    simulate(model(DT), {}, 2000.0, {}, &p);
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (const auto& q : p.points())
      if (q.t > 1600) {
        lo = std::min(lo, q.x);
        hi = std::max(hi, q.x);
      }
    return hi - lo;
  };
  auto rate = [&](double DT) {
    const EffectiveFriction ef(test::decreasing, Waveform::triangle(), DT / 10.0);
    GrowthRateOptions o;
    o.duration = 300.0;
    return estimate_growth_rate(model(DT), ef.value(1.0), o).rate;
  };
  CHECK(rate(4.5) < 0.0);
  CHECK(spread_from_rest(4.5) > 0.5);  // oscillating on the Poincaré section
  CHECK(rate(8.0) > 0.0);
  CHECK(spread_from_rest(8.0) > 0.5);
  CHECK(rate(14.0) < 0.0);
  CHECK(spread_from_rest(14.0) < 1e-6);  // back to steady sliding (paper: restabilised at ≈ 13)
}

TEST_CASE("no event is missed at loose tolerances: the final state converges with the tolerance", "[simulate][hard]") {
  // test::Events are bracketed on the monotone pieces of the dense quartic, not on samples: at rel_tol
  // 1e-8 a Fig. 11 stick-slip run still follows the 1e-12 trajectory (sampled detection lost it).
  const SimulationModel m = fig11_model(8.0);
  const IntegratorOptions loose = test::at_tolerances(1e-8, 1e-10), tight = test::at_tolerances(1e-12, 1e-14);
  const auto a = simulate(m, {}, 2000.0, loose), b = simulate(m, {}, 2000.0, tight);
  CHECK(std::hypot(a.final_state.x - b.final_state.x, a.final_state.y - b.final_state.y) <= 1e-6);
  CHECK(a.stick_events == b.stick_events);
  CHECK(a.reversal_events == b.reversal_events);
}

TEST_CASE("DOPRI5 and DOP853 agree on square-wave stick-slip at late times (jump sides under rounding)",
          "[simulate][hard]") {
  // At t ~ 10³ the phase R·t carries ~1e-13 of rounding: a stage placed 1e-13·h past a jump
  // could sample its other side. Both pairs agreeing to their tolerance shows every jump is taken
  // on the integrated side (they disagreed by 3e-8 when the offset was relative to h).
  SimulationModel m = fig11_model(8.0);
  m.tangential->waveform = Waveform::square();
  IntegratorOptions a, b;
  a.method = IntegrationMethod::dopri5;
  b.method = IntegrationMethod::dop853;
  a.rel_tol = b.rel_tol = 1e-10;  // both within ~1e-10 of a 1e-13 run on the triangle (integrator_bench)
  const auto sa = simulate(m, {}, 2000.0, a), sb = simulate(m, {}, 2000.0, b);
  REQUIRE(sa.termination == SimTermination::completed);
  REQUIRE(sb.termination == SimTermination::completed);
  CHECK(sa.stick_events == sb.stick_events);
  CHECK(sa.reversal_events == sb.reversal_events);
  CHECK(std::abs(sa.final_state.x - sb.final_state.x) < 1e-9);
  CHECK(sb.rejected < sb.steps);  // no cascade of rejections at the jumps
}

TEST_CASE("an energy balance is computed only when asked for", "[simulate]") {
  const SimulationModel m = fig11_model(8.0);
  for (IntegrationMethod method : {IntegrationMethod::dop853, IntegrationMethod::taylor}) {
    INFO(to_string(method));
    IntegratorOptions o;
    o.method = method;
    const auto without = simulate(m, {}, 50.0, o);
    o.energy_balance = true;
    const auto with = simulate(m, {}, 50.0, o);
    CHECK_FALSE(without.energy.has_value());
    REQUIRE(with.energy.has_value());
    if (method == IntegrationMethod::dop853) {
      // the work integrals ride along but do not steer DOP853's steps: the motion is the same
      CHECK(without.steps == with.steps);
      CHECK(without.final_state.x == with.final_state.x);
    } else {
      // Taylor steps are sized on every series they carry, the works' included (a work series is
      // a product and needs shorter steps): the motion is the same to the tolerance
      CHECK(std::abs(without.final_state.x - with.final_state.x) < 1e-9);
      CHECK(std::abs(without.final_state.y - with.final_state.y) < 1e-9);
    }
  }
}

TEST_CASE("a run that hits max_steps says so, naming the limit and where it stopped", "[simulate][summary]") {
  // Fig. 11 at D_T = 8 needs thousands of steps for t = 100 (the dither period is 0.63): 50 cannot do
  IntegratorOptions o;
  o.max_steps = 50;
  const SimulationSummary s = simulate(fig11_model(8.0), {}, 100.0, o);
  CHECK(s.termination == SimTermination::max_steps);
  CHECK(s.steps + s.rejected == 50);
  CHECK(s.final_state.t < 100.0);
  CHECK_THAT(s.message, Catch::StartsWith("max_steps reached at t = "));
  CHECK_THAT(s.brief_report(), Catch::StartsWith("simulation: max_steps — max_steps reached at t = ") &&
                                   Catch::Contains("; " + std::to_string(s.steps) + " steps, "));
  // the same run with room to finish: completed, and the report says where it ended
  const SimulationSummary full = simulate(fig11_model(8.0), {}, 100.0);
  CHECK(full.termination == SimTermination::completed);
  CHECK(full.message.empty());
  CHECK_THAT(full.brief_report(), Catch::StartsWith("simulation: completed — reached t = 100; "));
}
