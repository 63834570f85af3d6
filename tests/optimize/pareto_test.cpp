// Pareto fronts of (G_max, <G^2>) (pareto.hpp): the unit-rms family front's ends, order,
// concavity and feasibility; the unit-peak epsilon-constraint front's ends against the separately
// optimised (and certified) gmax and g2 optima, its floors, and that independently optimised
// moment objectives land on it.
#include <catch2/catch.hpp>

#include <cmath>

#include "paper_system.hpp"
#include "quench/optimize/certificate.hpp"
#include "quench/core/error.hpp"
#include "quench/optimize/pareto.hpp"

using namespace quench;

TEST_CASE("pareto: the unit-rms front is the family, from the sine to the square series, concave and positive", "[pareto]") {
  ParetoOptions o;
  o.optimizer.constraints.normalisation = Normalisation::unit_rms;
  o.points = 33;
  const ParetoFront f = pareto_front(8, o);
  CHECK(f.method == ParetoMethod::family);
  REQUIRE(f.points.size() == 33);
  CHECK(f.points.front().moments.G_max == Approx(std::sqrt(2.0)).epsilon(1e-14));  // the sine
  CHECK(f.points.front().moments.mean_G2 == Approx(1.0).epsilon(1e-14));
  double sum = 0.0;  // the square series under unit rms: G_max = sqrt(2 sum 1/k^2)
  for (int j = 0; j < 8; ++j) sum += 1.0 / ((2.0 * j + 1) * (2.0 * j + 1));
  CHECK(f.points.back().moments.G_max == Approx(std::sqrt(2.0 * sum)).epsilon(1e-14));
  for (std::size_t i = 1; i < f.points.size(); ++i) {
    CHECK(f.points[i].moments.G_max > f.points[i - 1].moments.G_max);
    CHECK(f.points[i].moments.mean_G2 < f.points[i - 1].moments.mean_G2);
  }
  for (const auto& p : f.points) CHECK(p.worst_violation <= 1e-13);
  CHECK(f.non_concave.empty());
  CHECK(f.not_converged == 0);
}

TEST_CASE("pareto: the unit-peak front runs between the g2 and the certified gmax optima; optima land on it", "[pareto]") {
  ParetoOptions o;
  o.optimizer.constraints.normalisation = Normalisation::unit_peak;
  o.points = 11;
  const int K = 6;
  const ParetoFront f = pareto_front(K, o);
  CHECK(f.method == ParetoMethod::epsilon_constraint);
  REQUIRE(f.points.size() == 11);
  CHECK(f.not_converged == 0);
  CHECK(f.gaps == 0);
  CHECK(f.non_concave.empty());
  // the G_max end: within the dual-LP bound's gap of the best any unit-peak K = 6 waveform reaches
  OptimizerOptions g;
  g.harmonics = K;
  g.objective = ObjectiveKind::gmax;
  const OptimizationResult top = optimize_waveform(g);
  const Certificate c = certify(g, {}, top.b, top.objective);
  CHECK(f.points.back().moments.G_max <= *c.bound + 1e-12);
  CHECK(f.points.back().moments.G_max >= *c.bound - 1e-8);
  for (std::size_t i = 1; i + 1 < f.points.size(); ++i) {
    const ParetoPoint& p = f.points[i];
    CHECK(p.moments.G_max >= p.parameter - 1e-10);  // the floor holds
    CHECK(p.worst_violation <= 1e-9);
    CHECK(p.floor_active);
  }
  // each independently optimised Stribeck objective (a monotone function of the two moments)
  // is Pareto-optimal: the front's own subproblem at its G_max (maximise <G^2> subject to
  // G_max >= that, multistart) reaches its <G^2> and no more, to the solvers' tolerance
  ObjectiveContext ctx;
  ctx.law = &test::stribeck;
  ctx.system = test::paper;
  for (ObjectiveKind k : {ObjectiveKind::stribeck_area, ObjectiveKind::full_quench}) {
    OptimizerOptions q = g;
    q.objective = k;
    q.algorithm = NloptAlgorithm::multistart;
    const OptimizationResult r = optimize_waveform(q, ctx);
    REQUIRE(r.optimal());
    OptimizerOptions e = g;
    e.objective = ObjectiveKind::g2;
    e.algorithm = NloptAlgorithm::multistart;
    e.min_G_max = r.moments.G_max;
    const OptimizationResult front = optimize_waveform(e);
    REQUIRE(front.optimal());
    INFO(to_string(k) << ": G_max " << r.moments.G_max << ", <G^2> " << r.moments.mean_G2 << ", front " << front.moments.mean_G2);
    CHECK(front.moments.mean_G2 == Approx(r.moments.mean_G2).epsilon(1e-8));
    CHECK(r.moments.G_max >= f.points.front().moments.G_max);  // between the front's ends
    CHECK(r.moments.G_max <= f.points.back().moments.G_max);
  }
}

TEST_CASE("pareto: the G_max floor is an NLopt constraint; bad options are refused", "[pareto]") {
  OptimizerOptions o;
  o.harmonics = 4;
  o.objective = ObjectiveKind::g2;
  o.min_G_max = 1.376;
  const OptimizationResult r = optimize_waveform(o);
  REQUIRE(r.optimal());
  CHECK(r.moments.G_max >= 1.376 - 1e-10);
  o.solver = SolverKind::ipopt;
  CHECK_THROWS_AS(optimize_waveform(o), InputError);
  ParetoOptions p;
  p.points = 2;
  CHECK_THROWS_AS(pareto_front(4, p), InputError);
  p.points = 5;
  p.starts = 0;
  CHECK_THROWS_AS(pareto_front(4, p), InputError);
  CHECK(from_string<ParetoMethod>("epsilon_constraint") == ParetoMethod::epsilon_constraint);
}
