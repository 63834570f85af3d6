// Robust (worst-case) waveform design (robust.hpp): the smooth maximum's worst case against a
// closed form, one scenario reducing to the nominal optimum, and the option checks.
#include <catch2/catch.hpp>

#include <cmath>

#include "paper_system.hpp"
#include "quench/core/error.hpp"
#include "quench/optimize/robust.hpp"

using namespace quench;

namespace {

ObjectiveContext speeds_context(double v_max) {
  ObjectiveContext c;
  c.law = &test::stribeck;
  c.system = test::paper;
  for (int i = 0; i < 9; ++i) c.belt_speeds.push_back(0.02 + (v_max - 0.02) * i / 8.0);
  return c;
}

Scenario scenario(const std::string& law, double v_m) { return {law, {{"mu_s", 0.4}, {"mu_m", 0.29}, {"v_m", v_m}}, 0.005}; }

OptimizerOptions rms_strength(int K) {
  OptimizerOptions o;
  o.harmonics = K;
  o.objective = ObjectiveKind::required_strength;
  o.constraints.normalisation = Normalisation::unit_rms;
  return o;
}

}  // namespace

TEST_CASE("robust: over Stribeck and decreasing laws the worst case is v0_max/G_max, minimised by b_k ~ 1/k", "[robust]") {
  // For the decreasing law every speed below v_2^D is unstable until a_T G_max reaches it, so its
  // required strength over speeds up to v0_max is v0_max/G_max; the Stribeck law's is never more.
  // The minimax optimum is then the unit-rms G_max optimum b_k ~ 1/k, G_max = sqrt(2 sum 1/k^2).
  const int K = 4;
  std::vector<Scenario> sc{scenario("stribeck", 0.2), scenario("stribeck", 0.25), scenario("decreasing", 0.2)};
  const ObjectiveContext c = speeds_context(0.17);
  const ScenarioSet set(ObjectiveKind::required_strength, c, sc);
  RobustOptions ro;
  ro.scenarios = sc;
  const RobustResult r = optimize_robust(rms_strength(K), set, ro);
  INFO(r.result.summary.brief_report());
  REQUIRE(r.result.optimal());
  double sum = 0.0;
  for (int j = 0; j < K; ++j) sum += 1.0 / ((2.0 * j + 1) * (2.0 * j + 1));
  const double expected = 0.17 / std::sqrt(2.0 * sum);
  // the smoothing bound (tau log N, 2.2e-7 relative here) plus the solver's tolerance
  CHECK(r.result.objective == Approx(expected).epsilon(1e-6));
  CHECK(r.result.objective >= expected * (1 - 1e-9));  // nothing beats the minimax optimum
  // tau_final = smoothing x the worst case at the start, the sine sqrt(2) sin t: 0.17/sqrt(2)
  CHECK(r.smoothing_bound == Approx(1e-6 * 0.17 / std::sqrt(2.0) * std::log(3.0)).epsilon(1e-9));
  CHECK(r.scenario_values.size() == 3);
  CHECK(r.scenario_values[r.worst] == r.result.objective);
  CHECK(r.stages_run == 3);
}

TEST_CASE("robust: one scenario equal to the nominal law gives the nominal optimum", "[robust]") {
  const ObjectiveContext c = speeds_context(0.17);
  const std::vector<Scenario> sc{scenario("stribeck", 0.2)};  // the paper's law itself
  const ScenarioSet set(ObjectiveKind::required_strength, c, sc);
  RobustOptions ro;
  ro.scenarios = sc;
  const RobustResult r = optimize_robust(rms_strength(4), set, ro);
  const OptimizationResult nominal = optimize_waveform(rms_strength(4), c);
  REQUIRE(r.result.optimal());
  REQUIRE(nominal.optimal());
  // log N = 0: the smooth max of one scenario is that scenario exactly
  CHECK(r.smoothing_bound == 0.0);
  CHECK(r.result.objective == Approx(nominal.objective).epsilon(1e-9));
}

TEST_CASE("robust: bad options and objectives are refused", "[robust]") {
  const ObjectiveContext c = speeds_context(0.17);
  CHECK_THROWS_AS(ScenarioSet(ObjectiveKind::gmax, c, {scenario("stribeck", 0.2)}), InputError);
  CHECK_THROWS_AS(ScenarioSet(ObjectiveKind::required_strength, c, {scenario("nonesuch", 0.2)}), InputError);
  RobustOptions ro;
  CHECK_THROWS_AS(ro.validate(), InputError);  // no scenarios
  ro.scenarios = {scenario("stribeck", 0.2)};
  ro.smoothing = 0.0;
  CHECK_THROWS_AS(ro.validate(), InputError);
  ro.smoothing = 1e-6;
  ro.stages = 0;
  CHECK_THROWS_AS(ro.validate(), InputError);
}
