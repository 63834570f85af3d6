// Hard cases: where the mathematics gets nasty, each test asserts a finite,
// accurate answer against an independent reference (closed form, brute-force quadrature, an
// exact limit) or a clear InputError — never a silent NaN/Inf, never a hang. Every test here is
// tagged [hard]; the hard cases covered in other files carry "hard case:" in their names too:
//   averaging_test   hard case: v -> a_T G_max from both sides (sine) ...
//                    hard case: a_T = 0 returns the law ...
//                    hard case: a_T/v_m up to 5000 ... matches the general quadrature
//   thresholds_test  hard case: ln I at a_T/v_m up to 5000 without overflow ...
//   stability_test   hard case: zeta = 0, v0 = 0 and negative v0 in the stability problem
//   optimize_test    hard case: an optimizer start that breaks the constraints ...
//   simulate_test    hard case: a start exactly at zero slip inside the static band sticks ...
//                    (and the [simulate][hard] event, jump-side and energy tests)
// `ctest -R "hard case"` or `quench_tests "[hard]"` runs them all. The last three are regressions
// of former integrator bugs (a missed short unstick, steps growing with t, events merged at a
// loose event tolerance).
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "brute_force.hpp"
#include "paper_system.hpp"
#include "sim_cases.hpp"
#include "test_laws.hpp"
#include "quench/averaging/averaging.hpp"
#include "quench/core/error.hpp"
#include "quench/simulate/growth_rate.hpp"
#include "quench/optimize/optimize.hpp"
#include "quench/simulate/simulate.hpp"
#include "quench/averaging/thresholds.hpp"
#include "tolerances.hpp"

using namespace quench;
using quench::test::LinearLaw;
using std::numbers::pi;

namespace {

using quench::test::decreasing;
using quench::test::paper;
using quench::test::stribeck;
const FrictionLaw* const both_laws[] = {&stribeck, &decreasing};
constexpr double mu_s = 0.4, mu_m = 0.29;

// As in averaging_test: μ̄' crosses zero on boundaries, so its error is measured against the
// size of the terms it is the sum of.
double slope_scale(const FrictionLaw& law, const EffectiveFrictionPoint& p) {
  return std::abs(p.slope) + std::abs(p.jump_term) + std::abs(law.dmu_plus(0.0));
}
double value_scale(const FrictionLaw& law, const EffectiveFrictionPoint& p) {
  return std::abs(p.value) + law.static_level();
}

struct Events : SimObserver {
  std::vector<SimEvent> events;
  void on_event(const SimEvent& e) override { events.push_back(e); }
};

// Independent dense scan of an optimised series: max g and min g/sin t on (0, π).
std::pair<double, double> dense_scan(const std::vector<double>& b, int n = 200000) {
  const Waveform w = Waveform::fourier(b);
  double gmax = -HUGE_VAL, qmin = HUGE_VAL;
  for (int i = 1; i < n; ++i) {
    const double t = pi * i / n;
    gmax = std::max(gmax, w.g_half(t));
    qmin = std::min(qmin, w.g_half(t) / std::sin(t));
  }
  return {gmax, qmin};
}

double sum_inverse_odd_squares(int K) {
  double s = 0.0;
  for (int j = 0; j < K; ++j) s += 1.0 / ((2.0 * j + 1) * (2.0 * j + 1));
  return s;
}

OptimizerOptions optimizer(ObjectiveKind objective, Normalisation n, int K) {
  OptimizerOptions o;
  o.objective = objective;
  o.constraints.normalisation = n;
  o.harmonics = K;
  return o;
}

}  // namespace

// ------------------------------------------------------------------------------------------------
// Evaluator
// ------------------------------------------------------------------------------------------------

TEST_CASE("hard case: square wave jump term is exact at the sign change", "[hard][averaging]") {
  // Reference (closed form): g ≡ 1 on (0, π), so for |v| < a_T G_max the sign change is
  // τ1 = π/2 − v/a_T and the jump term 2μ_s/(π a_T g(τ1)) = 2μ_s/(π a_T) exactly, right up to the
  // edge where τ1 → 0 sits on the jump of g. At the edge the slope drops by exactly that term
  // (the smooth part is continuous); value and slope inside against the brute-force average.
  const Waveform square = Waveform::square(), sampled = Waveform::sampled({1.0, 1.0, 1.0, 1.0, 1.0});
  for (const FrictionLaw* law : both_laws)
    for (const Waveform* w : {&square, &sampled})
      for (double a : {1e-3, 0.1, 10.0}) {
        const EffectiveFriction ef(*law, *w, a);
        const double edge = a * w->G_max(), jump = 2 * mu_s / (pi * a);
        INFO(law->name() << " " << to_string(w->kind()) << " kernel " << ef.kernel_name() << " a_T " << a);
        for (double f : {0.0, 0.3, 0.9, 1 - 1e-9, 1 - 1e-15}) {
          const auto p = ef.evaluate(f * edge);
          INFO("v/(a_T G_max) = " << f);
          REQUIRE(std::isfinite(p.slope));
          CHECK(p.sign_change);
          CHECK(p.jump_term == Approx(jump).epsilon(quench::test::exact_rel));
          CHECK(p.tau1 == Approx(pi / 2 - f * edge / a).margin(4e-15));
        }
        for (double f : {0.3, 0.9}) {
          const auto p = ef.evaluate(f * edge);
          const auto ref = quench::test::brute_average(*law, *w, a, f * edge);
          CHECK(std::abs(p.value - ref.value) <= 1e-10 * value_scale(*law, p));
          CHECK(std::abs(p.slope - ref.slope) <= 1e-9 * slope_scale(*law, p));
        }
        // At the edge: the one-sign branch (no jump term), finite; the slope jumps by `jump`.
        const auto at = ef.evaluate(edge), below = ef.evaluate(edge * (1 - 1e-13)), above = ef.evaluate(edge * (1 + 1e-13));
        REQUIRE(std::isfinite(at.slope));
        CHECK(at.jump_term == 0.0);
        CHECK(std::abs(below.slope - above.slope - jump) <= 1e-10 * (jump + slope_scale(*law, at)));
      }
}

TEST_CASE("hard case: v -> a_T G_max from both sides (triangle): the slope -> +inf below like the exact jump term, "
          "finite and continuous above",
          "[hard][averaging]") {
  // Reference (closed form): for the triangle H(τ) = τ²/π on [0, π/2], so τ1 = √(π d/a_T) with
  // d = a_T G_max − v, g(τ1) = 2τ1/π and the jump term is μ_s/(a_T τ1) ∝ d^(−1/2) → +∞. The gap d is
  // formed in double as the kernels form it (its rounding is the input's, not the algorithm's).
  // Above the edge the slope is the one-sign branch: finite, no jump term, continuous at the edge
  // from above, and the smooth part of the slope is continuous across the edge.
  const Waveform tri = Waveform::triangle();
  const double a = 0.1, edge = a * tri.G_max();
  for (const FrictionLaw* law : both_laws) {
    const EffectiveFriction ef(*law, tri, a);
    INFO(law->name());
    double previous = 0.0;
    for (double gap : {1e-2, 1e-6, 1e-10, 1e-14}) {
      const double v = edge * (1 - gap), d = a * tri.G_max() - v;
      const double expected = mu_s / (a * std::sqrt(pi * d / a));
      const auto p = ef.evaluate(v);
      INFO("gap " << gap);
      REQUIRE(std::isfinite(p.slope));
      CHECK(p.jump_term == Approx(expected).epsilon(1e-12));
      CHECK(p.slope > previous);  // growing without bound
      previous = p.slope;
    }
    CHECK(previous > 1e7);
    const auto at = ef.evaluate(edge);
    REQUIRE(std::isfinite(at.slope));
    CHECK(at.jump_term == 0.0);
    for (double gap : {1e-14, 1e-8, 1e-3}) {
      const auto p = ef.evaluate(edge * (1 + gap));
      REQUIRE(std::isfinite(p.slope));
      CHECK_FALSE(p.sign_change);
      CHECK(p.jump_term == 0.0);
    }
    CHECK(std::abs(ef.evaluate(edge * (1 + 1e-14)).slope - at.slope) <= 1e-12 * slope_scale(*law, at));
    const auto below = ef.evaluate(edge * (1 - 1e-12));
    CHECK(std::abs((below.slope - below.jump_term) - at.slope) <= 1e-8 * slope_scale(*law, at));
    const auto ref = quench::test::brute_average(*law, tri, a, edge * (1 + 1e-3));
    CHECK(std::abs(ef.evaluate(edge * (1 + 1e-3)).slope - ref.slope) <= 1e-9 * slope_scale(*law, at));
  }
}

TEST_CASE("hard case: a_T -> 0 is continuous to the undithered law (jump term 1/a_T), a subnormal a_T is a clear error",
          "[hard][averaging]") {
  // References (limits): outside the band |v| < a_T G_max, μ̄ − μ = ½μ''a_T²⟨G²⟩ + O(a_T⁴) (so the
  // law itself to rounding for a_T ≤ 1e-8); inside it, at v = f a_T G_max, μ̄ and a_T·μ̄' are
  // scale-invariant as a_T → 0: for the sine μ̄ → μ_s(1 − 2τ1/π) with τ1 = arccos f, and
  // a_T·jump = 2μ_s/(π√(1 − f²)) exactly. A subnormal a_T makes the jump term overflow: InputError.
  AveragingOptions general;
  general.method = AveragingMethod::quadrature;
  const Waveform sine = Waveform::sine();
  const double f = 0.6, tau1 = std::acos(f);
  for (const FrictionLaw* law : both_laws)
    for (const AveragingOptions& o : {AveragingOptions{}, general})
      for (double a : {1e-8, 1e-12, 1e-100, 1e-300}) {
        const EffectiveFriction ef(*law, sine, a, o);
        INFO(law->name() << " kernel " << ef.kernel_name() << " a_T " << a);
        for (double v : {0.1, -0.3}) {
          CHECK(ef.value(v) == Approx(law->mu(v)).epsilon(1e-14));
          CHECK(ef.slope(v) == Approx(law->dmu(v)).epsilon(1e-13));
        }
        const auto p = ef.evaluate(f * a);
        REQUIRE(std::isfinite(p.slope));
        CHECK(p.value == Approx(mu_s * (1 - 2 * tau1 / pi)).epsilon(1e-7));
        CHECK(a * p.jump_term == Approx(2 * mu_s / (pi * std::sqrt(1 - f * f))).epsilon(1e-13));
      }
  for (const FrictionLaw* law : both_laws)
    for (const Waveform& w : {Waveform::sine(), Waveform::triangle(), Waveform::square(), Waveform::square_series(8)}) {
      const double a = 1e-310;  // subnormal
      const EffectiveFriction ef(*law, w, a);
      INFO(law->name() << " " << to_string(w.kind()));
      CHECK(ef.value(0.1) == Approx(law->mu(0.1)).epsilon(1e-14));  // outside the band: the law
      CHECK(std::isfinite(ef.slope(0.1)));
      CHECK_THROWS_WITH(ef.evaluate(0.3 * a * w.G_max()), Catch::Matchers::Contains("a_T") &&
                                                               Catch::Matchers::Contains("overflows"));
    }
  // D → the undithered D: the unstable belt speeds at a_T = 1e-12 are the undithered ones.
  const StabilityProblem problem(stribeck, sine, paper);
  const auto at0 = problem.unstable_v0(0.0, 0.0, 0.4), tiny = problem.unstable_v0(1e-12, 0.0, 0.4);
  REQUIRE(at0.size() == 1);
  REQUIRE(tiny.size() == 1);
  CHECK(tiny[0].lo == Approx(1e-12).margin(1e-15));
  CHECK(tiny[0].hi == Approx(at0[0].hi).epsilon(quench::test::boundary_rel));
}

TEST_CASE("hard case: a_T/v_m = 5000 with the decreasing law, against brute-force quadrature and exact ln I",
          "[hard][averaging]") {
  // κ = a_T/v_m = 5000: ∫ e^{−κG} = e^{κ G_max}·… overflows double (κ G_max up to 7854), the
  // kernels use e^{−x}I0(x), Dawson's function and log-domain sums. References: the brute-force
  // full-period average (μ itself never overflows), and ln I exactly — sine by the asymptotic
  // series of I0 (Abramowitz & Stegun 9.7.1, 5 terms: error < 1e-17 at κ = 5000), triangle
  // κπ/4 + ln(π/(2√κ)) (the rest is e^{−κπ/4}), square κπ/2 − ln κ + ln(1 − e^{−κπ}).
  const double a = 1000.0, kappa = a / 0.2;
  for (const Waveform& w : {Waveform::sine(), Waveform::triangle(), Waveform::square(),
                            Waveform::square_series(8).normalised(Normalisation::unit_peak)}) {
    const EffectiveFriction ef(decreasing, w, a);
    INFO(to_string(w.kind()) << " kernel " << ef.kernel_name());
    for (double f : {0.1, 0.5, 0.99, 1.0, 1.001, 1.01, 2.0}) {
      const double v = f * a * w.G_max();
      const auto p = ef.evaluate(v);
      const auto ref = quench::test::brute_average(decreasing, w, a, v);
      INFO("v/(a_T G_max) = " << f);
      REQUIRE(std::isfinite(p.value));
      REQUIRE(std::isfinite(p.slope));
      CHECK(std::abs(p.value - ref.value) <= 1e-12 * value_scale(decreasing, p));
      CHECK(std::abs(p.slope - ref.slope) <= 1e-12 * slope_scale(decreasing, p));
    }
  }
  const double t = 1 / (8 * kappa);
  const double sine_ref = std::log(pi) + kappa - 0.5 * std::log(2 * pi * kappa) +
                          std::log1p(t + 4.5 * t * t + 37.5 * t * t * t + 459.375 * t * t * t * t);
  CHECK(decreasing_log_integral(Waveform::sine(), kappa) == Approx(sine_ref).epsilon(1e-15));
  CHECK(decreasing_log_integral(Waveform::triangle(), kappa) ==
        Approx(kappa * pi / 4 + std::log(pi / (2 * std::sqrt(kappa)))).epsilon(1e-15));
  CHECK(decreasing_log_integral(Waveform::square(), kappa) == Approx(kappa * pi / 2 - std::log(kappa)).epsilon(1e-15));
}

TEST_CASE("hard case: tiny v_m (a nearly discontinuous decreasing law) tends to the Coulomb limit, with no hang",
          "[hard][averaging]") {
  // Reference (limit v_m → 0): μ₊ → μ_m for w > 0 with the static level μ_s kept, so inside the
  // band μ̄ → μ_m(1 − 2τ1/π) and μ̄' → 2μ_m/(π a_T g(τ1)) (the μ_s − μ_m of the jump term is taken
  // back by the layer of width v_m/(a_T g) around τ1); above it μ̄ → μ_m, μ̄' → 0. The distance to
  // the limit is O(v_m/a_T) (first order at the triangle's kink, second order elsewhere); measured
  // below 1e-3·v_m/a_T + 3e-17·a_T/v_m (the last term: the layer nears double resolution of τ).
  // Before the panel budget the 16-harmonic column set-up at v_m = 1e-9 took ~400 s and ~20 GB.
  const auto start = std::chrono::steady_clock::now();
  const double a = 0.1;
  for (double kappa : {1e2, 1e4, 1e6, 1e8, 1e10}) {
    const DecreasingLaw law(mu_s, mu_m, a / kappa);
    for (const Waveform& w : {Waveform::sine(), Waveform::triangle(), Waveform::square(),
                              Waveform::square_series(16).normalised(Normalisation::unit_peak)}) {
      const EffectiveFriction ef(law, w, a);
      INFO("a_T/v_m " << kappa << " " << to_string(w.kind()) << " kernel " << ef.kernel_name());
      const double tol = 1.0 / kappa + 1e-16 * kappa;
      for (double f : {1e-6, 0.3, 0.7, 0.99}) {
        // the limit is not uniform at the edge: the end of the band, d = a_T G_max − v, must hold
        // many layer widths (e^{−d/v_m} is the end layer's share)
        if (kappa * (1 - f) * w.G_max() < 30) continue;
        const auto p = ef.evaluate(f * a * w.G_max());
        const double coulomb = 2 * mu_m / (pi * a * w.g_half(p.tau1));
        INFO("v/(a_T G_max) = " << f);
        REQUIRE(std::isfinite(p.slope));
        CHECK(p.slope == Approx(coulomb).epsilon(tol));
        CHECK(p.value == Approx(mu_m * (1 - 2 * p.tau1 / pi)).margin(0.1 * tol));
      }
      // above: μ̄ − μ_m = (Δ/π) e^{−v/v_m} I with I ≤ π e^{κ G_max}, here ≤ Δ e^{−κ G_max/2}
      const auto above = ef.evaluate(1.5 * a * w.G_max());
      const double bound = (mu_s - mu_m) * std::exp(-0.5 * kappa * w.G_max());
      CHECK(above.value - mu_m <= bound + 1e-16);
      CHECK(std::abs(above.slope) <= bound / law.v_m() + 1e-300);
    }
  }
  // The unstable belt speeds at v_m = 1e-9: from a_T G_max up to (41), a band 1.3e-8 wide.
  const DecreasingLaw law(mu_s, mu_m, 1e-9);
  for (const Waveform& w : {Waveform::sine(), Waveform::square_series(16).normalised(Normalisation::unit_peak)}) {
    const auto iv = StabilityProblem(law, w, paper).unstable_v0(a, 0.0, 1.0);
    const auto up = decreasing_upper_boundary(law, w, paper, a);
    REQUIRE(up.has_value());
    REQUIRE(iv.size() == 1);
    CHECK(iv[0].lo == Approx(a * w.G_max()).epsilon(1e-15));
    CHECK(iv[0].hi == Approx(*up).epsilon(1e-14));
    CHECK(*up - a * w.G_max() > 1e-8);
  }
  // ln I past the panel budget (adaptive rule with layer splits) against the closed forms.
  AveragingOptions no_closed_form;
  no_closed_form.method = AveragingMethod::quadrature;
  for (const Waveform& w : {Waveform::sine(), Waveform::triangle(), Waveform::square()})
    for (double kappa : {1e5, 1e8, 1e12}) {
      INFO(to_string(w.kind()) << " kappa " << kappa);
      CHECK(decreasing_log_integral(w, kappa, no_closed_form) == Approx(decreasing_log_integral(w, kappa)).epsilon(1e-14));
    }
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 20.0);
  // Beyond a_T/v_m = 1e12 the layers are below double resolution of τ: a clear error.
  CHECK_NOTHROW(EffectiveFriction(DecreasingLaw(mu_s, mu_m, a / 0.99e12), Waveform::sine(), a));
  CHECK_THROWS_WITH(EffectiveFriction(DecreasingLaw(mu_s, mu_m, a / 1e13), Waveform::sine(), a),
                    Catch::Matchers::Contains("exceeds 1e12"));
}

TEST_CASE("hard case: D at v0 = 0 is finite and exact, even in v0, and zeta = 0 keeps the undithered band",
          "[hard][stability]") {
  // Reference (closed form, (24) at v = 0 for the sine): τ1 = π/2, g(τ1) = 1, ⟨G²⟩ = ½, so
  // D(a_T, 0) = 2ζ + F(2μ_s/(π a_T) + a1 + 3a3 a_T²/2). D is even in v0 (μ̄' is even).
  for (const SystemParams s : {paper, SystemParams{0.0, 1.0}})
    for (double a : {1e-3, 0.05, 0.3}) {
      const StabilityProblem p(stribeck, Waveform::sine(), s);
      const double expected = 2 * s.zeta + s.F * (2 * mu_s / (pi * a) + stribeck.a1() + 1.5 * stribeck.a3() * a * a);
      INFO("zeta " << s.zeta << " a_T " << a);
      CHECK(p.damping(a, 0.0) == Approx(expected).epsilon(quench::test::exact_rel));
      for (double v0 : {1e-9, 0.03, 0.2, 1.0}) CHECK(p.damping(a, -v0) == p.damping(a, v0));
      const auto both = p.unstable_v0(a, -0.4, 0.4), pos = p.unstable_v0(a, 0.0, 0.4);
      REQUIRE(both.size() == 2 * pos.size());
      for (std::size_t i = 0; i < pos.size(); ++i) {
        CHECK(both[pos.size() + i].lo == Approx(pos[i].lo).margin(1e-13));
        CHECK(both[pos.size() - 1 - i].hi == Approx(-pos[i].lo).margin(1e-13));
      }
    }
  // Undithered v0 = 0 is not sliding: D is set-valued there, a clear error.
  CHECK_THROWS_AS(StabilityProblem(stribeck, Waveform::sine(), paper).damping(0.0, 0.0), InputError);
}

// ------------------------------------------------------------------------------------------------
// Optimizer
// ------------------------------------------------------------------------------------------------

TEST_CASE("hard case: K = 128 harmonics, unit-peak gmax: feasible without Gibbs overshoot, between the Fejer bound "
          "and pi/2",
          "[hard][optimize]") {
  // References: the square wave's π/2 bounds every unit-peak waveform (Table 1); the Fejér mean
  // of the square series, b_k = (4/πk)(1 − k/2K), is positive and ≤ 1 (a convolution of the square
  // wave with a positive kernel of mass 1), hence feasible: its G_max is a lower bound. A K = 64
  // waveform is a K = 128 one: the optimum cannot fall. The optimum hugs the square wave with
  // Gibbs-like ripples that the exchange loop must pin at or below 1 on the continuum (checked by
  // an independent dense scan of 400 000 points, ~800 per period of harmonic 255).
  const auto r64 = optimize_waveform(optimizer(ObjectiveKind::gmax, Normalisation::unit_peak, 64));
  const auto r = optimize_waveform(optimizer(ObjectiveKind::gmax, Normalisation::unit_peak, 128));
  INFO(r.summary.brief_report());
  REQUIRE(r.optimal());
  REQUIRE(r.b.size() == 128);
  double fejer = 0.0, gmax = 0.0;
  for (int j = 0; j < 128; ++j) {
    const double k = 2.0 * j + 1;
    REQUIRE(std::isfinite(r.b[static_cast<std::size_t>(j)]));
    fejer += 4 / (pi * k) * (1 - k / 256.0) / k;
    gmax += r.b[static_cast<std::size_t>(j)] / k;
  }
  CHECK(r.objective == Approx(gmax).epsilon(1e-13));
  CHECK(r.moments.G_max == Approx(gmax).epsilon(1e-13));
  CHECK(r.objective > fejer);             // 1.5514
  CHECK(r.objective < pi / 2);            // 1.5708; the optimum: 1.5640
  CHECK(r.objective >= r64.objective - 1e-12);  // K = 64: 1.5573
  CHECK(r.summary.worst_violation <= 1e-11);
  const auto [peak, qmin] = dense_scan(r.b, 400000);
  CHECK(peak <= 1.0 + 1e-9);
  CHECK(qmin >= -1e-9);
  // Unit rms at K = 128 has closed forms (Table 1): gmax b_k ∝ 1/k, G_max = √(2Σ1/k²); g2 √2 sin t.
  const auto c = optimize_waveform(optimizer(ObjectiveKind::gmax, Normalisation::unit_rms, 128));
  const double s = sum_inverse_odd_squares(128);
  REQUIRE(c.optimal());
  CHECK(c.objective == Approx(std::sqrt(2 * s)).epsilon(1e-13));
  for (int j = 0; j < 128; ++j) CHECK(c.b[static_cast<std::size_t>(j)] == Approx(std::sqrt(2 / s) / (2 * j + 1)).epsilon(1e-10));
  const auto b = optimize_waveform(optimizer(ObjectiveKind::g2, Normalisation::unit_rms, 128));
  REQUIRE(b.optimal());
  CHECK(b.objective == Approx(1.0).epsilon(1e-12));
  CHECK(b.b[0] == Approx(std::sqrt(2.0)).epsilon(1e-10));
}

TEST_CASE("hard case: an optimizer started far from feasibility reaches the optimum or reports infeasible",
          "[hard][optimize]") {
  // A start with coefficients of size 10³ and mixed signs (negative lobes, peak ~10⁴).
  // References: unit peak — the optimum from the default start (NLopt; Ipopt from the far start
  // agrees); unit rms — the closed form b_k ∝ 1/k, G_max = √(2Σ1/k²). From −10⁶ sin t under unit
  // rms SLSQP stalls at −√2 sin t (a KKT point of the sphere, far outside positivity): it must say
  // `infeasible`, not `roundoff_limited` (which promises a feasible point; it did before this test).
  const std::vector<double> far{-300, 1000, -2000, 500, 4000, -100, 700, -5000};
  OptimizerOptions peak = optimizer(ObjectiveKind::gmax, Normalisation::unit_peak, 8);
  const double reference = optimize_waveform(peak).objective;
  peak.start_coefficients = far;
  const auto r = optimize_waveform(peak);
  INFO(r.summary.brief_report());
  REQUIRE(r.optimal());
  CHECK(r.objective == Approx(reference).epsilon(1e-10));
  const auto [gmax, qmin] = dense_scan(r.b);
  CHECK(gmax <= 1.0 + 1e-9);
  CHECK(qmin >= -1e-9);
  peak.solver = SolverKind::ipopt;
  const auto ri = optimize_waveform(peak);
  INFO(ri.summary.brief_report());
  REQUIRE(ri.optimal());
  CHECK(ri.objective == Approx(reference).epsilon(1e-8));

  OptimizerOptions rms = optimizer(ObjectiveKind::gmax, Normalisation::unit_rms, 8);
  rms.start_coefficients = far;
  const auto q = optimize_waveform(rms);
  INFO(q.summary.brief_report());
  REQUIRE(q.optimal());
  CHECK(q.objective == Approx(std::sqrt(2 * sum_inverse_odd_squares(8))).epsilon(1e-10));

  rms.start_coefficients = {-1e6, 0, 0, 0, 0, 0, 0, 0};
  const auto bad = optimize_waveform(rms);
  INFO(bad.summary.brief_report());
  CHECK_FALSE(bad.optimal());
  CHECK(bad.summary.termination == Termination::infeasible);
  CHECK(bad.summary.worst_violation > 1e-6);
  CHECK_THAT(bad.summary.message, Catch::Matchers::Contains("not feasible"));
}

TEST_CASE("hard case: a degenerate objective (flat in every direction, or in all but one) ends feasible with its true "
          "value and an honest status",
          "[hard][optimize]") {
  // Flat: belt speeds above v_2^S = 0.1988 are stable for every a_T and waveform, so
  // required_strength ≡ 0 (and window_area ≡ 0 in a stable window): the gradient vanishes
  // everywhere, every feasible point is optimal. The result must be feasible on the continuum and
  // report 0 (reference: the exact value). Flat in K − 1 directions: for the decreasing law at
  // v0 = 1.2 > v_2^D each speed is stabilised once a_T G_max reaches it, so the objective is
  // 1.2/G_max, a function of G_max alone; reference 1.2/√(2Σ1/k²) under unit rms (Table 1).
  for (Normalisation n : {Normalisation::unit_peak, Normalisation::unit_rms}) {
    ObjectiveContext c;
    c.law = &stribeck;
    c.system = paper;
    c.belt_speeds = {0.25, 0.3};
    c.a_T_max = 1.0;
    c.window = {0.5, 1.0, 0.3, 0.5};
    c.window_nodes = 8;
    for (ObjectiveKind k : {ObjectiveKind::required_strength, ObjectiveKind::window_area}) {
      const auto r = optimize_waveform(optimizer(k, n, 4), c);
      INFO(to_string(n) << " " << to_string(k) << ": " << r.summary.brief_report());
      REQUIRE(r.optimal());
      REQUIRE(r.b.size() == 4);
      CHECK(r.objective == 0.0);
      CHECK(r.summary.worst_violation <= 1e-11);
      const auto [gmax, qmin] = dense_scan(r.b);
      CHECK(qmin >= -1e-9);
      if (n == Normalisation::unit_peak) CHECK(gmax <= 1.0 + 1e-9);
      if (n == Normalisation::unit_rms) CHECK(r.moments.rms == Approx(1.0).epsilon(1e-12));
    }
  }
  ObjectiveContext d;
  d.law = &decreasing;
  d.system = paper;
  d.belt_speeds = {1.2};
  d.a_T_max = 3.0;
  const auto r = optimize_waveform(optimizer(ObjectiveKind::required_strength, Normalisation::unit_rms, 4), d);
  INFO(r.summary.brief_report());
  REQUIRE(r.optimal());
  CHECK(r.objective == Approx(1.2 / std::sqrt(2 * sum_inverse_odd_squares(4))).epsilon(1e-9));
}

// ------------------------------------------------------------------------------------------------
// Integrator
// ------------------------------------------------------------------------------------------------

TEST_CASE("hard case: R_T = 1000, a linear-law slip phase matches the closed-form forced response", "[hard][simulate]") {
  // Reference (closed form): positive slip throughout (v0 = 5 ≫ the fast velocity a_T = 0.5), so
  // x'' + γx' + x = F(μ0 + c v0) + D sin(R t), γ = 2ζ + Fc: particular solution A sin + B cos with
  // A = D(1 − R²)/Δ, B = −DγR/Δ, Δ = (1 − R²)² + γ²R², plus the matrix-exponential homogeneous
  // part. 1 600 dither periods; the step is bounded by a quarter period.
  const quench::test::LinearSlipCase slip;
  SimulationModel m = slip.model();
  const double R = 1000.0, D = 500.0, t1 = 10.0, gamma = 2 * m.zeta + m.F * slip.c;
  m.tangential = TangentialDither{Waveform::sine(), D, R};
  const double den = (1 - R * R) * (1 - R * R) + gamma * gamma * R * R;
  const double A = D * (1 - R * R) / den, B = -D * gamma * R / den;
  auto particular = [&](double t) {
    return Eigen::Vector2d(A * std::sin(R * t) + B * std::cos(R * t), R * (A * std::cos(R * t) - B * std::sin(R * t)));
  };
  Eigen::Matrix2d M;
  M << 0, 1, -1, -gamma;
  const Eigen::Vector2d z_star(m.F * (slip.mu0 + slip.c * m.v0), 0.0), z0 = slip.z0;
  const Eigen::Vector2d z = z_star + particular(t1) + (M * t1).exp() * (z0 - z_star - particular(0.0));
  const auto s = simulate(m, {0.0, z0(0), z0(1), Phase::slip_positive}, t1);
  REQUIRE(s.termination == SimTermination::completed);
  CHECK(s.stick_events + s.reversal_events == 0);
  CHECK(std::abs(s.final_state.x - z(0)) <= 1e-9);
  CHECK(std::abs(s.final_state.y - z(1)) <= 1e-9);
}

TEST_CASE("hard case: R_T = 1000, the simulated growth rate and slow equilibrium agree with averaging", "[hard][simulate]") {
  // Reference (the limit R_T → ∞ of averaging): decreasing law, v0 = 1, triangle; a small
  // perturbation of steady sliding grows like exp(−D t/2) and the Poincaré fixed point is
  // Z̄ = F μ̄(v0) (15). At R_T = 1000 (22 000 section points over t = 150): rate within 1e-3 of −D/2
  // (measured 2e-5 and 1.6e-4), fixed point within 1e-6 of Z̄ (measured 8e-9 and 7e-8).
  for (double a : {0.3, 0.8}) {
    const EffectiveFriction ef(decreasing, Waveform::triangle(), a);
    const double D = 2 * paper.zeta + paper.F * ef.slope(1.0), Z = ef.value(1.0);
    SimulationModel m;
    m.law = &decreasing;
    m.v0 = 1.0;
    m.tangential = TangentialDither{Waveform::triangle(), a * 1000.0, 1000.0};
    GrowthRateOptions o;
    o.duration = 150.0;
    const GrowthRate g = estimate_growth_rate(m, Z, o);
    INFO("a_T " << a << ": " << g.message);
    REQUIRE(g.fitted());
    CHECK((g.rate > 0) == (D < 0));
    CHECK(g.rate == Approx(-D / 2).epsilon(1e-3));
    CHECK(g.uncertainty <= 1e-3 * std::abs(D / 2));
    CHECK(g.fixed_point_x == Approx(Z).margin(1e-6));
  }
}

TEST_CASE("hard case: stick-slip chattering (about 1000 short stick phases) obeys the stick condition and converges",
          "[hard][simulate]") {
  // Stribeck, v0 = 0.05, sine dither R_T = 100, D_T = 3 (a_T = 0.03): over t = 200 the mass sticks
  // ~985 times, the shortest stick 3e-7 long, with ~2 300 reversals in between. References (exact
  // conditions of the model): on every stick segment the required force 2ζv0 + x − D_T g stays
  // within μ_s F (checked at 201 points per segment), every unstick is at the static level, and
  // the trajectory and event counts converge with the tolerance (rel_tol 1e-8 vs 1e-12). The
  // Zeno guard at its tightest (2 events per instant) must not fire: the events are distinct.
  SimulationModel m;
  m.law = &stribeck;
  m.v0 = 0.05;
  const double DT = 3.0, R = 100.0;
  m.tangential = TangentialDither{Waveform::sine(), DT, R};
  auto required = [&](double t, double x) { return 2 * m.zeta * m.v0 + x - DT * std::sin(R * t); };
  struct Check : SimObserver {
    std::function<double(double, double)> f;
    double worst_excess = -HUGE_VAL, shortest = HUGE_VAL, worst_unstick = 0.0;
    void on_segment(const SimSegment& s) override {
      if (s.phase != Phase::stick) return;
      shortest = std::min(shortest, s.t1 - s.t0);
      for (int i = 0; i <= 200; ++i) {
        const double t = s.t0 + (s.t1 - s.t0) * i / 200.0;
        double x, y;
        s.at(t, x, y);
        worst_excess = std::max(worst_excess, std::abs(f(t, x)) - mu_s);
      }
    }
    void on_event(const SimEvent& e) override {
      if (e.kind == SimEventKind::unstick) worst_unstick = std::max(worst_unstick, std::abs(std::abs(f(e.t, e.x)) - mu_s));
    }
  } check;
  check.f = required;
  IntegratorOptions o;
  o.max_events_at_instant = 2;
  const auto s = simulate(m, {}, 200.0, o, &check);
  INFO(s.message);
  REQUIRE(s.termination == SimTermination::completed);
  CHECK(s.stick_events > 900);
  CHECK(s.reversal_events > 2000);
  CHECK(check.shortest < 1e-5);
  // event times to event_tol·t = 2e-12, times the force's rate D_T R = 300: ~1e-9
  CHECK(check.worst_excess <= 1e-8);
  CHECK(check.worst_unstick <= 1e-8);
  const IntegratorOptions loose = quench::test::at_tolerances(1e-8, 1e-10), tight = quench::test::at_tolerances(1e-12, 1e-14);
  const auto a = simulate(m, {}, 200.0, loose), b = simulate(m, {}, 200.0, tight);
  CHECK(a.stick_events == b.stick_events);
  CHECK(a.reversal_events == b.reversal_events);
  CHECK(b.stick_events == s.stick_events);
  CHECK(std::hypot(a.final_state.x - b.final_state.x, a.final_state.y - b.final_state.y) <= 1e-7);
}

TEST_CASE("hard case: a Zeno-prone sequence (steep rate-strengthening friction) stops with the zeno status, not a hang",
          "[hard][simulate]") {
  // μ₊(w) = 0.4 + 10⁶ w: after the stick ends the mass creeps with a slip velocity ~10⁻⁶ of the
  // force excess — at rounding level — and each step sees the slip "return" to zero: a reversal in
  // the same direction at the same instant, again and again. Reference (closed form): undithered,
  // from rest the mass slips back to zero slip at once and sticks, the stick ends at
  // t_u = (μ0 F − 2ζ v0)/v0 = 7.99; the run must stop there with more than max_events_at_instant
  // events at one instant, a zeno status and a message (the bound would otherwise be max_steps:
  // minutes). The milder slope 10⁴ creeps at a resolvable slip and completes.
  const LinearLaw steep(0.4, 1e6), milder(0.4, 1e4);
  SimulationModel m;
  m.law = &steep;
  m.v0 = 0.05;
  IntegratorOptions o;
  o.max_events_at_instant = 4;
  Events ev;
  const auto s = simulate(m, {}, 20.0, o, &ev);
  const double t_u = (0.4 - 2 * m.zeta * m.v0) / m.v0;
  CHECK(s.termination == SimTermination::zeno);
  CHECK_THAT(s.message, Catch::Matchers::Contains("Zeno"));
  CHECK(s.final_state.t == Approx(t_u).epsilon(1e-5));  // the creep at rounding level from t_u on
  REQUIRE(ev.events.size() >= 5);
  CHECK(ev.events.back().t - ev.events[ev.events.size() - 5].t <= 5e-12 * t_u);
  CHECK(s.steps < 1000);
  m.law = &milder;
  const auto c = simulate(m, {}, 20.0, o);
  CHECK(c.termination == SimTermination::completed);
  CHECK(std::isfinite(c.final_state.x));
  CHECK(c.final_state.y == Approx(m.v0).epsilon(1e-2));  // creeping with the belt
}

TEST_CASE("hard case: a start exactly at zero slip outside the static band slips the right way, on the closed form",
          "[hard][simulate]") {
  // x'(0) = v0 exactly. References: (1) linear law, |f_req(0)| > μ0 F: the slip starts in the
  // direction of f_req with w rising from 0 (not mistaken for an event) and follows the matrix
  // exponential of its linear ODE (positive slip: b = F(μ0 + c v0); negative: b = F(c v0 − μ0));
  // (2) Stribeck undithered, started on the limit cycle's unstick point x = μ_s F − 2ζv0: it unsticks
  // at t = 0 and repeats the from-rest cycle, shifted in time (unstick intervals to 1e-9);
  // (3) a square-wave jump at t = 0 with zero slip: the start takes g(0+), so the run equals the
  // one started 1e-9 later to rounding.
  const LinearLaw law(0.3, 0.05);
  for (double x0 : {1.0, -1.0}) {
    SimulationModel m;
    m.law = &law;
    m.zeta = 0.02;
    m.v0 = 0.5;
    const double t1 = 1.5, gamma = 2 * m.zeta + m.F * 0.05;
    Eigen::Matrix2d M;
    M << 0, 1, -1, -gamma;
    const Eigen::Vector2d z_star(x0 > 0 ? m.F * (0.3 + 0.05 * m.v0) : m.F * (0.05 * m.v0 - 0.3), 0.0);
    const Eigen::Vector2d z = z_star + (M * t1).exp() * (Eigen::Vector2d(x0, m.v0) - z_star);
    Events ev;
    const auto s = simulate(m, {0.0, x0, m.v0, Phase::stick}, t1, {}, &ev);
    INFO("x0 " << x0);
    REQUIRE(s.termination == SimTermination::completed);
    CHECK(ev.events.empty());
    CHECK(s.final_state.phase == (x0 > 0 ? Phase::slip_positive : Phase::slip_negative));
    CHECK(std::abs(s.final_state.x - z(0)) <= 1e-9);
    CHECK(std::abs(s.final_state.y - z(1)) <= 1e-9);
  }
  {
    SimulationModel m;
    m.law = &stribeck;
    m.v0 = 0.05;
    Events rest, on_cycle;
    simulate(m, {}, 300.0, {}, &rest);
    simulate(m, {0.0, mu_s - 2 * m.zeta * m.v0, m.v0, Phase::stick}, 300.0, {}, &on_cycle);
    std::vector<double> a, b;
    for (const auto& e : rest.events)
      if (e.kind == SimEventKind::unstick) a.push_back(e.t);
    for (const auto& e : on_cycle.events)
      if (e.kind == SimEventKind::unstick) b.push_back(e.t);
    REQUIRE(!on_cycle.events.empty());
    CHECK(on_cycle.events.front().kind == SimEventKind::unstick);
    CHECK(on_cycle.events.front().t == 0.0);
    REQUIRE(a.size() > 10);
    REQUIRE(b.size() > 10);
    for (std::size_t i = 1; i < 10; ++i) CHECK(b[i] - b[0] == Approx(a[i] - a[0]).margin(1e-9));
  }
  {
    SimulationModel m;
    m.law = &stribeck;
    m.v0 = 0.05;
    m.tangential = TangentialDither{Waveform::square(), 0.5, 10.0};
    const auto at = simulate(m, {0.0, 0.0, m.v0, Phase::stick}, 50.0), after = simulate(m, {1e-9, 0.0, m.v0, Phase::stick}, 50.0);
    REQUIRE(at.termination == SimTermination::completed);
    CHECK(at.final_state.x == Approx(after.final_state.x).margin(1e-12));
    CHECK(at.final_state.y == Approx(after.final_state.y).margin(1e-12));
    CHECK(at.stick_events == after.stick_events);
    CHECK(at.reversal_events == after.reversal_events);
  }
}

TEST_CASE("hard case: belt at rest (v0 = 0) and zeta = 0, the Coulomb-damped oscillator stops at t = 3 pi, x = -0.1",
          "[hard][simulate]") {
  // Reference (closed form, Den Hartog): Coulomb friction μ0 F = 0.3, no damping, no belt motion,
  // released at rest from x = 1.9: each half period π the amplitude about ±μ0 F falls by 2μ0 F:
  // x = −1.3 at π, 0.7 at 2π, −0.1 at 3π, where |x| ≤ μ0 F and it sticks for good. The energy lost
  // is exactly the friction work (no damping work: ζ = 0 takes the damping term out of the RHS).
  const LinearLaw coulomb(0.3, 0.0);
  SimulationModel m;
  m.law = &coulomb;
  m.zeta = 0.0;
  m.v0 = 0.0;
  IntegratorOptions o;
  o.energy_balance = true;
  Events ev;
  const auto s = simulate(m, {0.0, 1.9, 0.0, Phase::stick}, 20.0, o, &ev);
  REQUIRE(s.termination == SimTermination::completed);
  REQUIRE(ev.events.size() == 3);
  const double x_at[] = {-1.3, 0.7, -0.1};
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(ev.events[i].kind == (i < 2 ? SimEventKind::reversal : SimEventKind::stick));
    CHECK(ev.events[i].t == Approx(pi * static_cast<double>(i + 1)).epsilon(1e-10));
    CHECK(ev.events[i].x == Approx(x_at[i]).margin(1e-10));
  }
  CHECK(s.final_state.phase == Phase::stick);
  CHECK(s.final_state.x == Approx(-0.1).margin(1e-10));
  CHECK(s.stick_time == Approx(20.0 - 3 * pi).epsilon(1e-10));
  REQUIRE(s.energy);
  CHECK(s.energy->damping == 0.0);
  CHECK(s.energy->friction == Approx(0.5 * (0.1 * 0.1 - 1.9 * 1.9)).epsilon(1e-10));
  CHECK(std::abs(s.energy->residual()) <= 1e-10 * s.energy->scale());
}

TEST_CASE("hard case: negative v0 mirrors positive v0 (x -> -x, the dither shifted by half a period)", "[hard][simulate]") {
  // Reference (symmetry of (1)): μ is odd and g(t + π) = −g(t), so z(t) = −x(t − π/R) solves the
  // problem with −v0 from (π/R, −x0, −y0). Undithered the mirror is exact to the bit.
  SimulationModel p;
  p.law = &stribeck;
  p.v0 = 0.05;
  SimulationModel n = p;
  n.v0 = -0.05;
  const auto a = simulate(p, {}, 300.0), b = simulate(n, {}, 300.0);
  CHECK(b.final_state.x == -a.final_state.x);
  CHECK(b.final_state.y == -a.final_state.y);
  CHECK(a.stick_events == b.stick_events);
  const double R = 10.0;
  for (const Waveform& w : {Waveform::sine(), Waveform::triangle()}) {
    p.tangential = TangentialDither{w, 0.4, R};
    n.tangential = p.tangential;
    const auto c = simulate(p, {0.0, 0.0, 0.0, Phase::stick}, 300.0);
    const auto d = simulate(n, {pi / R, 0.0, 0.0, Phase::stick}, 300.0 + pi / R);
    INFO(to_string(w.kind()));
    REQUIRE(c.termination == SimTermination::completed);
    REQUIRE(d.termination == SimTermination::completed);
    CHECK(c.stick_events == d.stick_events);
    CHECK(c.reversal_events == d.reversal_events);
    CHECK(std::abs(c.final_state.x + d.final_state.x) <= 1e-9);
    CHECK(std::abs(c.final_state.y + d.final_state.y) <= 1e-9);
  }
}

TEST_CASE("hard case: t = 1e5 without drift, the energy balance closes to 1e-7 of the work at the default tolerance",
          "[hard][simulate]") {
  // Decreasing law, v0 = 1, sine dither a_T = 0.3 at R_T = 10 (stable steady sliding, pure slip),
  // from the averaged equilibrium; 2.1 million DOP853 steps at the default rel_tol 1e-10, ~1.6 s.
  // Measured: E(t) − E(0) closes against the work of damping, friction and dither (each ~20–46)
  // to 3.4e-8 of their sum (1.7e-10 at rel_tol 1e-12, 3.9 s): the residual grows like steps ×
  // tolerance, linearly, with no drift. Reference for "no drift": the Poincaré-map fixed point,
  // reached by t = 6000 (the transient decays like e^{−Dt/2}, D/2 = 0.0024) — the state at t ≈ 1e5
  // on the same section must be that point (measured: equal to 3e-9).
  SimulationModel m;
  m.law = &decreasing;
  m.v0 = 1.0;
  m.tangential = TangentialDither{Waveform::sine(), 3.0, 10.0};
  const double Z = EffectiveFriction(decreasing, Waveform::sine(), 0.3).value(1.0);
  const SimState start{0.0, Z, 0.3 * Waveform::sine().G(0.0), Phase::slip_positive};
  IntegratorOptions o;
  o.energy_balance = true;
  const double period = 2 * pi / 10.0;
  const auto s = simulate(m, start, period * 159154, o);  // t = 99 999.4
  const auto early = simulate(m, start, period * 9549, o);  // t = 5 999.8
  INFO(s.message);
  REQUIRE(s.termination == SimTermination::completed);
  CHECK(s.stick_events + s.reversal_events == 0);
  REQUIRE(s.energy);
  CHECK(std::abs(s.energy->residual()) <= 1e-7 * s.energy->scale());
  CHECK(std::abs(early.energy->residual()) <= 1e-7 * early.energy->scale());
  CHECK(s.final_state.x == Approx(early.final_state.x).margin(1e-8));
  CHECK(s.final_state.y == Approx(early.final_state.y).margin(1e-8));
}

// ------------------------------------------------------------------------------------------------
// Regressions of three former integrator bugs (each test failed before its fix)
// ------------------------------------------------------------------------------------------------

TEST_CASE("hard case: an unstick far shorter than the old 1/64-period scan of the required force is found",
          "[hard][simulate]") {
  // Belt at rest, stuck at x = 0, sine dither D_T = (1 + δ) μ_s F at R_T = 10: the required force
  // |−D_T sin(R t)| exceeds μ_s F only for 2 acos(1/(1+δ))/R around each peak of |sin|, so the
  // stick must end at t* = asin(1/(1+δ))/R (closed form). The old stick-end search tested the
  // excess only at nodes 2π/(64R) apart: started half a node off, it found no unstick at all for
  // δ = 1e-3 (a window of 9e-3 < 9.8e-3). With the curvature-bound search a window 1000 times
  // shorter (δ = 1e-9: 4.5e-6 wide) is found, from any start phase.
  for (double delta : {1e-3, 1e-6, 1e-9}) {
    SimulationModel m;
    m.law = &stribeck;
    m.v0 = 0.0;
    const double R = 10.0, DT = mu_s * (1.0 + delta);
    m.tangential = TangentialDither{Waveform::sine(), DT, R};
    for (double t0 : {0.0, pi / (64 * R), 0.3 / R}) {
      Events ev;
      const auto s = simulate(m, {t0, 0.0, 0.0, Phase::stick}, 10.0, {}, &ev);
      INFO("delta = " << delta << ", t0 = " << t0);
      REQUIRE(s.termination == SimTermination::completed);
      REQUIRE(!ev.events.empty());
      CHECK(ev.events.front().kind == SimEventKind::unstick);
      CHECK(ev.events.front().t == Approx(std::asin(1 / (1.0 + delta)) / R).epsilon(1e-12));
    }
  }
}

TEST_CASE("hard case: steps per unit time stay flat over a run to t = 1e5 for a kinked dither at rel_tol 1e-12",
          "[hard][simulate]") {
  // Pure slip, triangle dither (decreasing law, v0 = 1, a_T = 0.3, R_T = 10), rel_tol 1e-12. The
  // steps a stretch of 100 time units needs are a property of the solution, which is the same
  // (up to its phase) at t = 0 and t = 1e5. Before the fix they grew with t — 2 400 at t = 0,
  // 7 800 at 1e4, 152 000 at 1e5 — first from a side offset at the kinks relative to |t|, then
  // from the rounding of absolute stage times (ulp(1e5) = 1.5e-11) which made g(R t) noisy at
  // 1e-10 from stage to stage. The forcing now carries its own phase and is evaluated at offsets
  // from the step's start (waveform_breaks.hpp).
  SimulationModel m;
  m.law = &decreasing;
  m.v0 = 1.0;
  IntegratorOptions o;
  o.rel_tol = 1e-12;
  o.abs_tol = 1e-14;
  for (const Waveform& w : {Waveform::triangle(), Waveform::square(), Waveform::sine()}) {
    m.tangential = TangentialDither{w, 3.0, 10.0};
    const double Z = EffectiveFriction(decreasing, w, 0.3).value(1.0);
    auto steps_from = [&](double t0) {
      const auto s = simulate(m, {t0, Z, 0.3 * w.G(10.0 * t0), Phase::slip_positive}, t0 + 100.0, o);
      REQUIRE(s.termination == SimTermination::completed);
      return static_cast<double>(s.steps + s.rejected);
    };
    const double at_0 = steps_from(0.0);
    INFO(to_string(w.kind()));
    CHECK(steps_from(1e4) <= 1.05 * at_0);
    CHECK(steps_from(1e5) <= 1.05 * at_0);  // measured: triangle 3 343 and 3 345
  }
  // And one triangle run from t = 0 to 10⁵ itself: accepted steps per window of 10⁴ time units
  // stay within 2 % of each other (a pure-slip run: every segment is one accepted step).
  struct StepsPerWindow : SimObserver {
    std::vector<long> count = std::vector<long>(10, 0);
    void on_segment(const SimSegment& seg) override {
      const auto k = static_cast<std::size_t>(std::min(9.0, std::floor(seg.t0 / 1e4)));
      ++count[k];
    }
  } windows;
  const Waveform tri = Waveform::triangle();
  m.tangential = TangentialDither{tri, 3.0, 10.0};
  const double Z = EffectiveFriction(decreasing, tri, 0.3).value(1.0);
  const auto run = simulate(m, {0.0, Z, 0.3 * tri.G(0.0), Phase::slip_positive}, 1e5, o, &windows);
  REQUIRE(run.termination == SimTermination::completed);
  REQUIRE(run.stick_events + run.reversal_events == 0);
  const auto [lo, hi] = std::minmax_element(windows.count.begin(), windows.count.end());
  INFO("steps per 1e4: " << *lo << " … " << *hi);
  CHECK(static_cast<double>(*hi) <= 1.02 * static_cast<double>(*lo));
}

TEST_CASE("hard case: a loose event tolerance neither merges a stick with the reversal before it nor stalls",
          "[hard][simulate]") {
  // Fig. 11 run (decreasing law, v0 = 1, triangle, R_T = 10, D_T = 8, from rest). With
  // event_tol >= 1e-5 the dense-output search used to stop halving at intervals of event_tol·t,
  // wider than the 1.7e-4 between a reversal and the stick that follows it near t = 76.3: the
  // stick was missed and the steps shrank geometrically (max_steps). Isolation now goes down to
  // the rounding of t whatever event_tol is, and event times are refined to rounding, so every
  // event tolerance in the documented range gives the default run's events.
  SimulationModel m;
  m.law = &decreasing;
  m.zeta = 0.005;
  m.v0 = 1.0;
  m.tangential = TangentialDither{Waveform::triangle(), 8.0, 10.0};
  IntegratorOptions o;
  o.max_steps = 2000000;
  Events reference;
  const auto ref = simulate(m, {}, 150.0, o, &reference);
  REQUIRE(ref.termination == SimTermination::completed);
  for (double et : {1e-4, 1e-5, 1e-8}) {
    o.event_tol = et;
    Events ev;
    const auto s = simulate(m, {}, 150.0, o, &ev);
    INFO("event_tol = " << et << ": " << s.message);
    REQUIRE(s.termination == SimTermination::completed);
    REQUIRE(ev.events.size() == reference.events.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < ev.events.size(); ++i) {
      REQUIRE(ev.events[i].kind == reference.events[i].kind);
      worst = std::max(worst, std::abs(ev.events[i].t - reference.events[i].t));
    }
    CHECK(worst <= 1e-7);  // the default rel_tol's own accuracy on switching times (~1e-8)
  }
}
