// The finite-R_T design: its optimum against its own starts and the shapes, its required amplitude
// checked on both sides by Floquet and by a run from rest, and its R_T → ∞ limit.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "paper_params.hpp"
#include "quench/averaging/averaging.hpp"
#include "quench/core/error.hpp"
#include "quench/studies/finite_rt_design.hpp"

using namespace quench;
using namespace quench::studies;

namespace {

/// The Fig. 11 system at belt speed 1 (decreasing law, ζ = 0.005), unit peak.
FiniteRtDesignOptions fig11_design() {
  FiniteRtDesignOptions o;
  o.evaluator.law = &quench::test::decreasing;
  o.evaluator.system = {0.005, 1.0};
  o.evaluator.belt_speeds = {1.0};
  o.a_T_max = 1.6;
  o.optimizer.constraints.normalisation = Normalisation::unit_peak;
  o.random_starts = 1;
  o.verify_t_end = 300.0;
  return o;
}

const FiniteRtCandidate& named(const FiniteRtDesign& d, const std::string& name) {
  for (const FiniteRtCandidate& c : d.candidates)
    if (c.name == name) return c;
  FAIL("no candidate " << name);
  return d.candidates.front();
}

}  // namespace

TEST_CASE("finite-R_T design: the optimum is no worse than any start, and its amplitude is checked on both sides",
          "[studies][finite_rt]") {
  const RunContext ctx;
  const FiniteRtDesign d = design_at_finite_rt(fig11_design(), 5.0, 4, ctx);
  INFO(d.optimum.summary.brief_report());
  REQUIRE(d.optimal());
  CHECK(d.starts == 4);  // averaging's optimum, sine, square series, one random
  const FiniteRtCandidate& opt = named(d, "optimum");
  const FiniteRtCandidate& avg = named(d, "averaging_optimum");
  CHECK(opt.objective == Approx(d.optimum.objective).epsilon(1e-12));
  // Averaging's optimum was a start: the optimum cannot be worse than it at this R_T.
  CHECK(opt.objective <= avg.objective + 1e-9);
  for (const FiniteRtCandidate& c : d.candidates) {
    INFO(c.name << ": " << c.objective << " at R_T, " << c.averaging_objective << " by averaging");
    CHECK(c.stable_at_top);
    // Just above the required amplitude: a stable orbit, and a run from rest that settles.
    CHECK(c.verified());
  }
  // Just below it the orbit is unstable (the amplitude is the edge, not a bound on it).
  const Waveform w = Waveform::fourier(d.optimum.b);
  const double D = 0.98 * opt.objective * d.R_T;
  SimulationModel m;
  m.law = &quench::test::decreasing;
  m.zeta = 0.005;
  m.v0 = 1.0;
  m.tangential = TangentialDither{w, D, d.R_T};
  const FloquetResult below = floquet_stability(m, EffectiveFriction(quench::test::decreasing, w, D / d.R_T).value(1.0));
  REQUIRE(below.converged());
  CHECK_FALSE(below.stable);
  // The work is accounted for: pictures and gradients were computed, none denied.
  CHECK(d.work.evaluations > 0);
  CHECK(d.work.gradients > 0);
  CHECK(d.work.gradient_failures == 0);
  CHECK(d.objective_seconds <= d.optimizer_seconds);
}

TEST_CASE("finite-R_T design: at large R_T the optimum's value approaches averaging's optimum", "[studies][finite_rt]") {
  // Averaging's required strength at v0 = 1 is the cut 1/G_max; K = 2 unit peak. The finite-R_T
  // value differs by O(1/R_T²): ~1.3 % at R_T = 10 for the triangle (finite_rt_test), so within
  // 0.2 % at R_T = 40.
  FiniteRtDesignOptions o = fig11_design();
  o.random_starts = 0;
  o.verify_t_end = 0.0;
  const FiniteRtDesign d = design_at_finite_rt(o, 40.0, 2, RunContext{});
  REQUIRE(d.optimal());
  const FiniteRtCandidate& avg = named(d, "averaging_optimum");
  CHECK(named(d, "optimum").objective == Approx(avg.averaging_objective).epsilon(2e-3));
  CHECK(named(d, "square").objective == Approx(2 / std::numbers::pi).epsilon(2e-3));
}

TEST_CASE("finite-R_T design: a range that cannot stabilise ends infeasible, and bad options name their field",
          "[studies][finite_rt]") {
  FiniteRtDesignOptions o = fig11_design();
  o.a_T_max = 0.8;  // inside every unit-peak K = 2 design's unstable set at v0 = 1 (it ends near 1/G_max > 0.8)
  o.random_starts = 0;
  o.verify_t_end = 0.0;
  const FiniteRtDesign d = design_at_finite_rt(o, 10.0, 2, RunContext{});
  CHECK(d.optimum.summary.termination == Termination::infeasible);
  CHECK_THAT(d.optimum.summary.message, Catch::Contains("D_T_max"));
  CHECK_FALSE(d.optimal());
  o.objective = ObjectiveKind::gmax;
  CHECK_THROWS_WITH(design_at_finite_rt(o, 10.0, 2, RunContext{}), Catch::Contains("objective"));
  o = fig11_design();
  CHECK_THROWS_WITH(design_at_finite_rt(o, -1.0, 2, RunContext{}), Catch::Contains("R_T"));
}

TEST_CASE("finite-R_T design: a belt speed without a periodic orbit found ends infeasible and says why",
          "[studies][finite_rt]") {
  // With damping a T-periodic orbit exists, so "no orbit" is in practice an orbit Newton cannot
  // find: a tolerance below rounding makes every search fail, as a search that never converges
  // would. The orbits then count as unstable, so no design is stable at D_T_max.
  FiniteRtDesignOptions o = fig11_design();
  o.random_starts = 0;
  o.verify_t_end = 0.0;
  o.evaluator.floquet.tolerance = 1e-300;
  const FiniteRtDesign d = design_at_finite_rt(o, 10.0, 2, RunContext{});
  CHECK(d.optimum.summary.termination == Termination::infeasible);
  CHECK_THAT(d.optimum.summary.message, Catch::Contains("no periodic orbit found"));
  const FiniteRtCandidate& best = named(d, "optimum");
  CHECK(best.orbits_unfound > 0);
  CHECK_FALSE(best.stable_at_top);
  CHECK(best.objective == o.a_T_max);  // the range's end, not an edge
}
