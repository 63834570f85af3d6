#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "paper_system.hpp"
#include "spiky_waveform.hpp"
#include "quench/optimize/objectives.hpp"
#include "quench/optimize/optimize.hpp"
#include "quench/averaging/thresholds.hpp"
#include "tolerances.hpp"

using namespace quench;
using std::numbers::pi;

namespace {
// A positive waveform that is not one of the named shapes.
const std::vector<double> b_test{1.1, 0.12, 0.03, -0.01};

ObjectiveContext stribeck_context() {
  ObjectiveContext c;
  c.law = &test::stribeck;
  c.system = test::paper;
  c.belt_speeds = {0.05, 0.1, 0.15};
  c.a_T_max = 1.0;
  c.window = {0.0, 0.3, 0.0, 0.3};
  return c;
}

void check_gradient(const Objective& f, const std::vector<double>& b, double rel) {
  std::vector<double> g(b.size());
  f.evaluate(b, g);
  for (std::size_t j = 0; j < b.size(); ++j) {
    std::vector<double> up = b, down = b;
    const double h = 1e-5;
    up[j] += h;
    down[j] -= h;
    const double fd = (f.evaluate(up, {}) - f.evaluate(down, {})) / (2 * h);
    INFO(to_string(f.kind()) << " component " << j);
    CHECK(g[j] == Approx(fd).epsilon(rel).margin(rel * 1e-2));
  }
}
}  // namespace

TEST_CASE("analytic gradients of the moment objectives match central differences", "[objectives]") {
  const ObjectiveContext c = stribeck_context();
  for (ObjectiveKind k : {ObjectiveKind::gmax, ObjectiveKind::g2, ObjectiveKind::stribeck_area, ObjectiveKind::full_quench})
    check_gradient(*make_objective(k, c), b_test, 1e-7);
}

TEST_CASE("numerical objectives: implicit-function gradients match differences of the objective", "[objectives]") {
  ObjectiveContext c = stribeck_context();
  // Stribeck, the speeds' strengths are set by the upper boundary (root of D) or the cut
  check_gradient(*make_objective(ObjectiveKind::required_strength, c), b_test, 1e-4);
  c.window_nodes = 16;
  check_gradient(*make_objective(ObjectiveKind::window_area, c), b_test, 1e-4);
  // decreasing law, speeds on both sides of v_2^D = 0.8015
  ObjectiveContext d = c;
  d.law = &test::decreasing;
  d.belt_speeds = {0.5, 1.0};
  d.a_T_max = 3.0;
  check_gradient(*make_objective(ObjectiveKind::required_strength, d), b_test, 1e-4);
  // unstable_width at one speed: Stribeck (both ends roots of D) and decreasing (a root and the cut)
  c.belt_speeds = {0.1};
  check_gradient(*make_objective(ObjectiveKind::unstable_width, c), b_test, 1e-4);
  d.belt_speeds = {1.0};
  check_gradient(*make_objective(ObjectiveKind::unstable_width, d), b_test, 1e-4);
}

TEST_CASE("unstable_width is the length of the unstable a_T set at its one belt speed", "[objectives]") {
  // Stribeck: sliding is unstable where a_T G_max < v0 < √(v2² − a_T² m) ((35), v2 = v_2^S,
  // m = ⟨G²⟩; b_test satisfies (32), stribeck_area's test above), so at one v0 < v2 the unstable
  // a_T set is [0, min(v0/G_max, √((v2² − v0²)/m))).
  ObjectiveContext c = stribeck_context();
  c.belt_speeds = {0.1};
  const Waveform w = Waveform::fourier(b_test);
  const double v2 = stribeck_thresholds(test::stribeck, w, test::paper).v2;
  const double width = std::min(0.1 / w.G_max(), std::sqrt((v2 * v2 - 0.01) / w.mean_G2()));
  CHECK(make_objective(ObjectiveKind::unstable_width, c)->evaluate(b_test, {}) == Approx(width).epsilon(1e-6));
  c.belt_speeds = {0.1, 0.2};
  CHECK_THROWS_WITH(make_objective(ObjectiveKind::unstable_width, c), Catch::Contains("belt_speeds"));
}

TEST_CASE("exact Stribeck area formula vs the evaluator's numerical area", "[objectives]") {
  // A = v2² atan(√m/G)/(2√m) against ∫ (unstable length) da_T by adaptive quadrature of the
  // bracketed boundaries of D for the same (non-named) waveform.
  const ObjectiveContext c = stribeck_context();
  const double exact = make_objective(ObjectiveKind::stribeck_area, c)->evaluate(b_test, {});
  StabilityOptions o;
  o.area_rel_tol = 1e-9;
  const StabilityProblem problem(test::stribeck, Waveform::fourier(b_test), test::paper, o);
  const AreaResult numeric = problem.unstable_area({0.0, 0.4, 0.0, 0.3});
  CHECK(numeric.termination == QuadratureTermination::converged);
  CHECK(exact == Approx(numeric.area).epsilon(test::area_rel));
}

TEST_CASE("full_quench is a_T^L (37) and needs the Stribeck law", "[objectives]") {
  const ObjectiveContext c = stribeck_context();
  const Waveform w = Waveform::fourier(b_test);
  CHECK(make_objective(ObjectiveKind::full_quench, c)->evaluate(b_test, {}) ==
        Approx(stribeck_thresholds(test::stribeck, w, test::paper).aL).epsilon(1e-14));
  ObjectiveContext d = c;
  d.law = &test::decreasing;
  CHECK_THROWS_AS(make_objective(ObjectiveKind::full_quench, d), InputError);
  ObjectiveContext none;
  CHECK_THROWS_AS(make_objective(ObjectiveKind::required_strength, none), InputError);
}

TEST_CASE("required_strength of the decreasing law is the cut v0/G_max at the fastest speed", "[objectives]") {
  // Below a_T G_max the jump term keeps sliding stable, so each speed is stabilised exactly when
  // a_T G_max reaches it (independent of the upper boundary): a* = max v0 / G_max.
  ObjectiveContext d = stribeck_context();
  d.law = &test::decreasing;
  d.belt_speeds = {0.5, 1.0};
  d.a_T_max = 3.0;
  const double G = Waveform::fourier(b_test).G_max();
  CHECK(make_objective(ObjectiveKind::required_strength, d)->evaluate(b_test, {}) == Approx(1.0 / G).epsilon(1e-11));
}

TEST_CASE("L2 distance to the square wave: zero in the limit, exact for its own series", "[objectives]") {
  // The K-term square series differs from the square by its tail only: distance² = tail energy
  // = 1 − (8/π²) Σ_{j<K} 1/(2j+1)², which → 0 like 4/(π² K).
  for (int K : {1, 8, 64}) {
    const auto b = Waveform::square_series(K).sine_coefficients();
    double s = 0.0;
    for (int j = 0; j < K; ++j) s += 1.0 / ((2.0 * j + 1) * (2.0 * j + 1));
    CHECK(l2_distance_to_square(b) == Approx(std::sqrt(1.0 - 8.0 / (pi * pi) * s)).epsilon(1e-12));
  }
  CHECK(l2_distance_to_square(Waveform::square_series(4096).sine_coefficients()) < 0.011);
}

TEST_CASE("objectives evaluate named waveforms consistently with their coefficients", "[objectives]") {
  const ObjectiveContext c = stribeck_context();
  const Waveform w = Waveform::fourier(b_test);
  for (ObjectiveKind k : {ObjectiveKind::gmax, ObjectiveKind::g2, ObjectiveKind::stribeck_area,
                          ObjectiveKind::full_quench, ObjectiveKind::required_strength}) {
    const auto f = make_objective(k, c);
    CHECK(f->reported_for(w) == Approx(f->reported(f->evaluate(b_test, {}))).epsilon(1e-12));
  }
}

TEST_CASE("objectives: a Stribeck system without an unstable band names the cause, not the damping alone", "[objectives]") {
  // (36): v_2^S = v_m sqrt(1 - 4 zeta v_m / (3 (mu_s - mu_m) F)) exists only while the friction's
  // weakening 3F(mu_s - mu_m) exceeds the damping 4 zeta v_m. A flat law (mu_m = mu_s) has no
  // weakening at all: the message used to blame "this damping" for it.
  const StribeckLaw flat(0.4, 0.4, 0.2);
  ObjectiveContext c;
  c.law = &flat;
  try {
    (void)make_objective(ObjectiveKind::full_quench, c);
    FAIL("a flat law has no band to quench");
  } catch (const InputError& e) {
    CHECK(std::string(e.key()) == "friction.mu_m");
    CHECK_THAT(e.what(), Catch::Contains("mu_s - mu_m = 0") && Catch::Contains("does not weaken with speed"));
  }
  // zeta = 0.2: 4 zeta v_m = 0.16 >= 3 F (mu_s - mu_m) = 0.33 is false; zeta = 0.5 gives 0.4 >= 0.33
  const StribeckLaw paper(0.4, 0.29, 0.2);
  c.law = &paper;
  c.system.zeta = 0.5;
  try {
    (void)make_objective(ObjectiveKind::stribeck_area, c);
    FAIL("damping above the weakening leaves no band");
  } catch (const InputError& e) {
    CHECK(std::string(e.key()) == "system.zeta");
    CHECK_THAT(e.what(), Catch::Contains("4 zeta v_m = 0.4 >= 3 F (mu_s - mu_m) = 0.33"));
  }
}

TEST_CASE("stribeck_area and full_quench check (32) over the a_T their closed forms cover", "[objectives][condition_32]") {
  const ObjectiveContext c = stribeck_context();
  const auto area = make_objective(ObjectiveKind::stribeck_area, c);
  const auto fq = make_objective(ObjectiveKind::full_quench, c);
  CHECK_FALSE(make_objective(ObjectiveKind::gmax, c)->closed_form_condition(Waveform::square()).has_value());
  CHECK_FALSE(make_objective(ObjectiveKind::required_strength, c)->closed_form_condition(Waveform::square()).has_value());
  // The square wave keeps (32) at every a_T (least D 1.135887 at a_T = 0.1958, v0 = 0, by hand).
  REQUIRE(area->closed_form_condition(Waveform::square()).has_value());
  CHECK(area->closed_form_condition(Waveform::square())->min_D == Approx(1.135887).margin(1e-6));
  CHECK(fq->closed_form_condition(Waveform::square())->holds());
  // Unit-rms sin^81 t: least D over a_T > 0 is -0.271909 at a_T = 0.1760; over a_T >= a_T^L =
  // 0.25849 it is -0.177873 at a_T^L (both at v0 = 0; an independent numpy scan of the series).
  const Waveform spike = Waveform::fourier(test::sine_power_coefficients(81)).normalised(Normalisation::unit_rms);
  const auto a = area->closed_form_condition(spike);
  const auto q = fq->closed_form_condition(spike);
  REQUIRE(a.has_value());
  REQUIRE(q.has_value());
  CHECK(a->min_D == Approx(-0.271909).margin(1e-6));
  CHECK(a->a_T == Approx(0.17596).margin(1e-5));
  CHECK(q->min_D == Approx(-0.177873).margin(1e-6));
  CHECK(q->a_T == Approx(stribeck_thresholds(test::stribeck, spike, test::paper).aL).epsilon(1e-15));
  // optimize_waveform records the check at its result
  OptimizerOptions o;
  o.objective = ObjectiveKind::stribeck_area;
  o.harmonics = 1;
  const OptimizationResult r = optimize_waveform(o, c);
  REQUIRE(r.condition_32.has_value());
  CHECK(r.condition_32->min_D == Approx(0.837657).margin(1e-6));  // the sine (tests/averaging/stribeck_band_test.cpp)
}
