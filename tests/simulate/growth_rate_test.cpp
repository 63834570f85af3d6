// The growth-rate fit on the Poincaré map, as a second method next to the Floquet multipliers.
#include <catch2/catch.hpp>

#include <cmath>

#include "paper_params.hpp"
#include "sim_cases.hpp"
#include "quench/averaging/averaging.hpp"
#include "quench/core/error.hpp"
#include "quench/simulate/floquet.hpp"
#include "quench/simulate/growth_rate.hpp"

using namespace quench;

namespace {
// The Fig. 11 system at dither amplitude D_T, and its averaged equilibrium Z = mu_bar(v0).
struct Fig11 {
  SimulationModel model;
  double Z;
};
Fig11 fig11_case(double D_T) {
  return {test::fig11_model(D_T), EffectiveFriction(test::decreasing, Waveform::triangle(), D_T / 10.0).value(1.0)};
}
}  // namespace

TEST_CASE("a perturbation of 1e-6 gives the same linear verdict and rate as 1e-3", "[growth_rate]") {
  // Fig. 11 system (decreasing law, v0 = 1, triangle, R_T = 10). The fit is centred on the forced
  // periodic orbit, so the linear rate cannot depend on the perturbation's size; before, a
  // perturbation below averaging's O(1/R_T²) offset from the orbit (~1e-4) gave no rate at all.
  // Reference: ln|λ|/T of the Floquet multipliers (an independent method, no fit). D_T = 3 and
  // 8 are far from any bifurcation; 12.4 is 0.2 below grazing (the orbit's slip margin 0.016).
  for (double D : {3.0, 8.0, 12.4}) {
    const auto [m, Z] = fig11_case(D);
    const FloquetResult fl = floquet_stability(m, Z);
    REQUIRE(fl.converged());
    GrowthRateOptions big, small;
    big.perturbation = 1e-3;
    small.perturbation = 1e-6;
    const GrowthRate a = estimate_growth_rate(m, Z, big), b = estimate_growth_rate(m, Z, small);
    INFO("D_T = " << D << ": " << a.message << " | " << b.message);
    REQUIRE(b.fitted());
    CHECK((b.rate > 0.0) == !fl.stable);
    CHECK(b.rate == Approx(*fl.growth_rate).epsilon(0.02).margin(2e-5));
    if (a.fitted()) {  // 1e-3 sticks within a few periods at 12.4, where the slip margin is 0.016
      CHECK((a.rate > 0.0) == (b.rate > 0.0));
      CHECK(a.rate == Approx(b.rate).epsilon(0.02).margin(2e-5));
    }
  }
}

TEST_CASE("a perturbation run that stops early gives no rate and says it stopped", "[growth_rate]") {
  // 200 steps cannot cover 200 time units at R_T = 10 (the dither period alone is 0.63, and the
  // steps resolve it): the fit has no rate, and the termination tells "stopped" from "no fit possible".
  const auto [m, Z] = fig11_case(8.0);
  GrowthRateOptions o;
  o.integrator.max_steps = 200;
  const GrowthRate g = estimate_growth_rate(m, Z, o);
  CHECK(g.termination == GrowthRateTermination::run_stopped);
  CHECK_FALSE(g.fitted());
  CHECK(g.run_termination == SimTermination::max_steps);
  CHECK_THAT(g.message, Catch::Contains("did not complete") && Catch::Contains("max_steps"));
  CHECK_THAT(g.brief_report(), Catch::StartsWith("growth rate: run_stopped — ") && !Catch::Contains("; rate "));
  const GrowthRate full = estimate_growth_rate(m, Z);
  CHECK(full.termination == GrowthRateTermination::fitted);
  CHECK(full.run_termination == SimTermination::completed);
  CHECK_THAT(full.brief_report(), Catch::StartsWith("growth rate: fitted — ") &&
                                      Catch::Contains("fitted on " + std::to_string(full.points) + " section points; rate "));
}

TEST_CASE("a run too short for the section fit gives no_fit, not a rate", "[growth_rate][summary]") {
  // 2 time units at R_T = 10 hold 4 section points: each half of the fit needs 4 on its own
  const auto [m, Z] = fig11_case(8.0);
  GrowthRateOptions o;
  o.duration = 2.0;
  o.skip = 0.0;
  const GrowthRate g = estimate_growth_rate(m, Z, o);
  CHECK(g.run_termination == SimTermination::completed);
  CHECK(g.termination == GrowthRateTermination::no_fit);
  CHECK_THAT(g.message, Catch::EndsWith("too few section points for a fit"));
  CHECK_THAT(g.brief_report(), Catch::StartsWith("growth rate: no_fit — "));
}

TEST_CASE("growth rate options: validate names the field and the rule", "[growth_rate]") {
  GrowthRateOptions o;
  CHECK_NOTHROW(o.validate());
  o.skip = o.duration;  // the fit needs time after the transient
  CHECK_THROWS_WITH(o.validate(), Catch::Contains("skip") && Catch::Contains("[0, duration)"));
  o = {};
  o.perturbation = 0.0;
  CHECK_THROWS_AS(o.validate(), InputError);
  o = {};
  o.integrator.rel_tol = 0.5;  // the integrator's own rule, under its field name
  try {
    o.validate();
    FAIL("accepted rel_tol = 0.5");
  } catch (const InputError& e) {
    CHECK(e.key() == "integrator.rel_tol");
  }
}
