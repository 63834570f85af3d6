#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "paper_params.hpp"
#include "tolerances.hpp"
#include "quench/simulate/long_run.hpp"

using namespace quench;
using std::numbers::pi;

namespace {

// The paper's Fig. 11 system: decreasing law, v0 = 1, triangle dither at R_T = 10 (D_T = 0: none).
SimulationModel fig11_at(double D_T) {
  SimulationModel m;
  m.law = &test::decreasing;
  m.v0 = 1.0;
  if (D_T > 0.0) m.tangential = TangentialDither{Waveform::triangle(), D_T, 10.0};
  return m;
}

// The paper's undithered Stribeck system at belt speed v0.
SimulationModel stribeck(double v0) {
  SimulationModel m;
  m.law = &test::stribeck;
  m.v0 = v0;
  return m;
}

// Steady sliding of the undithered system at v0 displaced by dx: x* = F μ(v0), x' = 0.
SimState displaced(const SimulationModel& m, double dx) { return {0.0, m.F * m.law->mu_plus(m.v0) + dx, 0.0, Phase::slip_positive}; }

// Linear damping of undithered steady sliding, D = 2ζ + F μ'(v0): small motions decay like exp(−D t/2).
double damping(const SimulationModel& m) { return 2.0 * m.zeta + m.F * m.law->dmu_plus(m.v0); }

}  // namespace

TEST_CASE("long-run states: steady sliding at a linearly stable point", "[long_run]") {
  // Stribeck, v0 = 0.25 > v_2^S = 0.1988: D = 2ζ + F μ'(v0) = 0.474 > 0, a 0.01 offset decays like
  // exp(−0.237 t): 1e-35 by the tail at t = 320, far below any threshold, and nothing sticks.
  const SimulationModel m = stribeck(0.25);
  REQUIRE(damping(m) == Approx(0.474).margin(1e-3));
  const LongRun r = classify_long_run(m, displaced(m, 0.01), 400.0);
  INFO(r.message);
  CHECK(r.state == LongRunState::steady_sliding);
  CHECK(r.termination == LongRunTermination::decided);
  CHECK_THAT(r.brief_report(), Catch::StartsWith("long run: decided — steady_sliding: section converged: spread "));
  CHECK(r.tail_sticks == 0);
  CHECK(r.spread <= r.threshold);
  // Fig. 11 at D_T = 14 from rest: restabilised (paper: from about 13), and pure slip.
  const LongRun f = classify_long_run(fig11_at(14.0), {}, 1000.0);
  INFO(f.message);
  CHECK(f.state == LongRunState::steady_sliding);
}

TEST_CASE("long-run states: D_T = 12.65 is dither-locked, sticking once per dither period, at every t_end",
          "[long_run]") {
  // Fig. 11 (decreasing law, v0 = 1, triangle, R_T = 10) from rest at D_T = 12.65: the fast velocity
  // peaks at a_T G_max = 1.265 · π/4 = 0.9935, just short of the belt speed 1, so the slip velocity
  // nearly vanishes once per dither period and the mass sticks there, every period; the section
  // is a fixed point. This run used to be called steady sliding (stick events were not looked at).
  const double peak = 1.265 * Waveform::triangle().G_max();
  REQUIRE(peak == Approx(0.9935).margin(1e-4));
  for (double t_end : {400.0, 1000.0, 2000.0}) {
    const LongRun r = classify_long_run(fig11_at(12.65), {}, t_end);
    INFO("t_end " << t_end << ": " << r.message);
    CHECK(r.state == LongRunState::dither_locked_stick);
    CHECK(r.period == Approx(2 * pi / 10.0).epsilon(1e-15));
    // one stick per period, up to the one event a tail boundary can cut
    const double periods = (r.t_end - r.t_tail) / r.period;
    CHECK(r.sticks_per_period == Approx(1.0).margin(1.0 / periods + 1e-12));
  }
}

TEST_CASE("long-run states: a pure-slip limit cycle where averaging predicts one below the belt speed", "[long_run]") {
  // Stribeck near its undithered stability limit, v0 = 0.19 < v_2^S: the cubic law makes the slow
  // motion a Rayleigh oscillator z'' + (D + κ z'²) z' + z = 0 with κ = F (μ_s − μ_m)/(2 v_m³)
  // (the z'³ term of F μ(v0 − z')), so first-order averaging gives a limit cycle of velocity
  // amplitude A = sqrt(−4D/(3κ)) = 0.117: below v0, so the cycle never sticks.
  const SimulationModel m = stribeck(0.19);
  const double D = damping(m), kappa = m.F * (0.4 - 0.29) / (2 * 0.2 * 0.2 * 0.2);
  REQUIRE(D < 0.0);
  const double A = std::sqrt(-4 * D / (3 * kappa));
  REQUIRE(A < m.v0);
  const LongRun r = classify_long_run(m, displaced(m, 0.01), 1000.0);
  INFO(r.message);
  CHECK(r.state == LongRunState::pure_slip_oscillation);
  CHECK(r.tail_sticks == 0);
  // Without dither the envelope is the motion's range, 2A in x' (and in x: ω ≈ 1).
  CHECK(r.envelope_second == Approx(2 * A).epsilon(test::averaging_amplitude_rel));
}

TEST_CASE("long-run states: the undithered Stribeck stick-slip cycle", "[long_run][paper]") {
  // v0 = 0.05 from rest: the paper's stick-slip limit cycle at 0.666 ω0, one stick per cycle, so
  // 0.666 stick events per 2π section period (section period without dither: 2π).
  const LongRun r = classify_long_run(stribeck(0.05), {}, 1000.0);
  INFO(r.message);
  CHECK(r.state == LongRunState::stick_slip_oscillation);
  CHECK(r.period == Approx(2 * pi).epsilon(1e-15));
  const double periods = (r.t_end - r.t_tail) / r.period;
  CHECK(r.sticks_per_period == Approx(0.666).margin(1.0 / periods));
}

TEST_CASE("long-run states: a slowly decaying run is decaying at a short t_end and steady at a long one", "[long_run]") {
  // Fig. 11 without dither: D = 2ζ + F μ'(1) = 0.0063 > 0, so steady sliding is stable but the
  // offset from rest (0.3) decays only like exp(−0.00315 t): 0.1 at the tail of a t_end = 400 run,
  // shrinking by exp(−D/2 · 40) = 0.88 < decay_ratio across each half (40 time units) of the tail.
  const SimulationModel m = fig11_at(0.0);
  const double D = damping(m);
  REQUIRE(D == Approx(0.01 - 0.11 / 0.2 * std::exp(-5.0)).epsilon(1e-12));
  const LongRun r = classify_long_run(m, {}, 400.0);
  INFO(r.message);
  CHECK(r.state == LongRunState::decaying);
  // The envelope of a decaying oscillation shrinks at the decay rate (to the O(σπ) = 1% a half
  // cycle's offset between the two extremes makes).
  CHECK(r.spread_second / r.spread_first == Approx(std::exp(-D / 2 * 40.0)).epsilon(test::envelope_ratio_rel));
  // At t_end = 8000 the offset is 0.3 · exp(−0.00315 · 6400) = 5e-10: converged.
  const LongRun l = classify_long_run(m, {}, 8000.0);
  INFO(l.message);
  CHECK(l.state == LongRunState::steady_sliding);
}

TEST_CASE("long-run states: a run that stops early is undecided, and says where and why", "[long_run]") {
  IntegratorOptions few;
  few.max_steps = 200;
  const LongRun r = classify_long_run(fig11_at(8.0), {}, 400.0, {}, few);
  CHECK(r.state == LongRunState::undecided);
  CHECK(r.termination == LongRunTermination::run_stopped);
  CHECK(r.run_termination == SimTermination::max_steps);
  CHECK_THAT(r.message, Catch::Contains("stopped at t = ") && Catch::Contains("max_steps"));
  CHECK_THAT(r.brief_report(), Catch::StartsWith("long run: run_stopped — undecided: the run stopped at t = "));
  // a tail with fewer than 3 section points per half: t_end = 20 undithered, tail [16, 20]
  const LongRun s = classify_long_run(stribeck(0.05), {}, 20.0);
  CHECK(s.state == LongRunState::undecided);
  CHECK(s.termination == LongRunTermination::tail_too_short);
  CHECK(s.run_termination == SimTermination::completed);
  CHECK_THAT(s.message, Catch::Contains("each half needs 3"));
  CHECK_THAT(s.brief_report(), Catch::StartsWith("long run: tail_too_short — undecided: the tail ["));
}

TEST_CASE("long-run states: a converged run keeps its verdict from t_end = 400 to t_end = 1000", "[long_run]") {
  // Each of these is on its attractor well before t = 320 (the tail of the shorter run).
  struct Case {
    const char* name;
    SimulationModel model;
    SimState initial;
    LongRunState state;
  };
  const SimulationModel slip = stribeck(0.19), steady = stribeck(0.25);
  const std::vector<Case> cases{{"steady sliding, Stribeck v0 = 0.25", steady, displaced(steady, 0.01), LongRunState::steady_sliding},
                                {"steady sliding, Fig. 11 D_T = 14", fig11_at(14.0), {}, LongRunState::steady_sliding},
                                {"dither-locked, Fig. 11 D_T = 12.65", fig11_at(12.65), {}, LongRunState::dither_locked_stick},
                                {"pure slip, Stribeck v0 = 0.19", slip, displaced(slip, 0.01), LongRunState::pure_slip_oscillation},
                                {"stick-slip, Stribeck v0 = 0.05", stribeck(0.05), {}, LongRunState::stick_slip_oscillation},
                                {"stick-slip, Fig. 11 D_T = 8", fig11_at(8.0), {}, LongRunState::stick_slip_oscillation}};
  for (const Case& c : cases) {
    const LongRun a = classify_long_run(c.model, c.initial, 400.0), b = classify_long_run(c.model, c.initial, 1000.0);
    INFO(c.name << "\n  400: " << a.message << "\n  1000: " << b.message);
    CHECK(a.state == c.state);
    CHECK(b.state == c.state);
  }
}

TEST_CASE("long-run states: scaling the whole problem does not change a verdict", "[long_run]") {
  // x → λx with v0, v_m, F scaled by λ maps solutions onto solutions exactly (μ is a function of
  // v_r/v_m), so the verdict must not depend on λ: the spread test is relative to the motion's
  // size. With the former absolute threshold 1e-6, the λ = 1e-6 stick-slip cycle (spread 3e-7)
  // was called steady.
  for (double lambda : {1e-6, 1.0, 1e4}) {
    const StribeckLaw law(0.4, 0.29, 0.2 * lambda);
    for (double v0 : {0.05, 0.25}) {
      SimulationModel m;
      m.law = &law;
      m.v0 = v0 * lambda;
      m.F = lambda;
      IntegratorOptions o;
      o.abs_tol = 1e-12 * lambda;  // the error control scaled with the state
      const SimState start = v0 == 0.05 ? SimState{} : displaced(m, 0.01 * lambda);
      const LongRun r = classify_long_run(m, start, 400.0, {}, o);
      INFO("lambda " << lambda << ", v0 " << v0 << ": " << r.message);
      CHECK(r.state == (v0 == 0.05 ? LongRunState::stick_slip_oscillation : LongRunState::steady_sliding));
    }
  }
}

TEST_CASE("long-run options are checked", "[long_run]") {
  const auto bad = [](auto change) {
    LongRunOptions o;
    change(o);
    return o;
  };
  CHECK_THROWS_AS(bad([](LongRunOptions& o) { o.late_fraction = 1.0; }).validate(), InputError);
  CHECK_THROWS_AS(bad([](LongRunOptions& o) { o.steady_spread = 1.0; }).validate(), InputError);
  CHECK_THROWS_AS(bad([](LongRunOptions& o) { o.spread_floor = 0.0; }).validate(), InputError);
  CHECK_THROWS_AS(bad([](LongRunOptions& o) { o.decay_ratio = 1.5; }).validate(), InputError);
  CHECK_NOTHROW(LongRunOptions{}.validate());
  CHECK_THROWS_AS(LongRunObserver(fig11_at(0.0), 10.0, 10.0), InputError);  // empty run
}
