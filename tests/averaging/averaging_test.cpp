#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "brute_force.hpp"
#include "quench/averaging/averaging.hpp"
#include "quench/core/error.hpp"
#include "paper_params.hpp"
#include "tolerances.hpp"

using namespace quench;
using std::numbers::pi;

namespace {

using test::stribeck;
using test::decreasing;
const FrictionLaw* const laws[] = {&stribeck, &decreasing};

// Scale of the terms summed in μ̄' (the jump term and the smooth part): the slope crosses zero on
// stability boundaries, so its relative error is measured against what it is made of.
double slope_scale(const FrictionLaw& law, const EffectiveFrictionPoint& p) {
  return std::abs(p.slope) + std::abs(p.jump_term) + std::abs(law.dmu_plus(0.0));
}
double value_scale(const FrictionLaw& law, const EffectiveFrictionPoint& p) {
  return std::abs(p.value) + law.static_level();
}

std::vector<Waveform> named_waveforms() {
  std::vector<Waveform> out;
  for (Normalisation n : {Normalisation::unit_peak, Normalisation::unit_rms})
    for (const Waveform& w : {Waveform::sine(), Waveform::triangle(), Waveform::square()}) out.push_back(w.normalised(n));
  return out;
}

Waveform random_fourier(int K, unsigned seed) {
  // Positive decaying coefficients b_k = (1 + U(0,1)) / k² keep g > 0 on (0, π) for these K.
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<double> b(static_cast<std::size_t>(K));
  b[0] = 1.0;
  for (int j = 1; j < K; ++j) b[static_cast<std::size_t>(j)] = 0.3 * U(rng) / ((2.0 * j + 1) * (2.0 * j + 1));
  return Waveform::fourier(b).normalised(Normalisation::unit_peak);
}

// v as multiples of a_T G_max: below, near and above the sign-change edge, and negative.
const double v_fracs[] = {0.0, 0.2, 0.6, 0.95, 0.9999, 1.0, 1.0001, 1.3, 3.0, -0.5, -1.7};
const double strengths[] = {0.01, 0.1, 0.5, 2.0};

}  // namespace

TEST_CASE("closed forms and structured kernels agree with the general quadrature to 1e-10", "[averaging][closed_form]") {
  AveragingOptions general;
  general.method = AveragingMethod::quadrature;
  std::vector<Waveform> ws = named_waveforms();
  ws.push_back(random_fourier(8, 1));
  ws.push_back(random_fourier(32, 2));
  ws.push_back(Waveform::sampled({0.0, 0.4, 0.8, 1.0, 0.8, 0.4, 0.0}));
  for (const FrictionLaw* law : laws)
    for (const Waveform& w : ws)
      for (double a : strengths) {
        const EffectiveFriction fast(*law, w, a), slow(*law, w, a, general);
        for (double f : v_fracs) {
          const double v = f * a * w.G_max();
          const auto p = fast.evaluate(v), q = slow.evaluate(v);
          INFO(law->name() << " " << to_string(w.kind()) << " scale " << w.scale() << " a_T " << a << " v " << v
                           << " kernel " << fast.kernel_name());
          REQUIRE(q.termination == QuadratureTermination::converged);
          CHECK(std::abs(p.value - q.value) <= test::closed_form_rel * value_scale(*law, q));
          CHECK(std::abs(p.slope - q.slope) <= test::closed_form_rel * slope_scale(*law, q));
          CHECK(std::abs(p.jump_term - q.jump_term) <= test::closed_form_rel * slope_scale(*law, q));
        }
      }
}

TEST_CASE("the general quadrature agrees with a brute-force full-period average", "[averaging]") {
  AveragingOptions general;
  general.method = AveragingMethod::quadrature;
  for (const FrictionLaw* law : laws)
    for (const Waveform& w : {Waveform::sine(), Waveform::triangle(), Waveform::square(), random_fourier(8, 3)})
      for (double a : {0.1, 1.0})
        for (double f : {0.0, 0.3, 0.9, 1.5, -0.4, -2.0}) {
          const double v = f * a * w.G_max() + (f == 0.0 ? 0.0 : 0.0);
          const EffectiveFriction ef(*law, w, a, general);
          const auto p = ef.evaluate(v);
          const auto ref = test::brute_average(*law, w, a, v);
          INFO(law->name() << " " << to_string(w.kind()) << " a " << a << " v " << v);
          CHECK(std::abs(p.value - ref.value) <= 1e-10 * value_scale(*law, p));
          CHECK(std::abs(p.slope - ref.slope) <= 1e-9 * slope_scale(*law, p));
        }
}

TEST_CASE("regression: a 32-harmonic waveform's oscillations do not fool the general quadrature", "[averaging][hard]") {
  // Found by bench/map_bench's full reference: one Gauss–Kronrod rule over [1.87, π] (13 periods
  // of harmonic 63) reported 8e-16 error and was 8e-5 wrong on that piece.
  const Waveform w = Waveform::square_series(32).normalised(Normalisation::unit_peak);
  const double a = 1.015, v = 2.14125;
  AveragingOptions general;
  general.method = AveragingMethod::quadrature;
  const auto p = EffectiveFriction(decreasing, w, a, general).evaluate(v);
  const auto q = EffectiveFriction(decreasing, w, a).evaluate(v);
  const auto ref = test::brute_average(decreasing, w, a, v);
  CHECK(std::abs(p.slope - ref.slope) <= 1e-12 * slope_scale(decreasing, p));
  CHECK(std::abs(q.slope - ref.slope) <= 1e-12 * slope_scale(decreasing, p));
}

TEST_CASE("effective friction is odd in v and its slope even", "[averaging]") {
  for (const FrictionLaw* law : laws)
    for (const Waveform& w : named_waveforms()) {
      const EffectiveFriction ef(*law, w, 0.3);
      for (double v : {0.01, 0.2, 0.5, 1.4}) {
        CHECK(ef.value(-v) == -ef.value(v));
        CHECK(ef.slope(-v) == ef.slope(v));
      }
      CHECK(ef.value(0.0) == 0.0);  // oddness, exactly
    }
}

TEST_CASE("slope agrees with a central finite difference of the value", "[averaging]") {
  for (const FrictionLaw* law : laws)
    for (const Waveform& w : named_waveforms())
      for (double a : {0.05, 0.4})
        for (double f : {0.1, 0.5, 0.9, 1.2, 2.0}) {
          const double v = f * a * w.G_max();
          const double h = 1e-5 * a * w.G_max();
          const EffectiveFriction ef(*law, w, a);
          const double fd = (ef.value(v + h) - ef.value(v - h)) / (2 * h);
          const auto p = ef.evaluate(v);
          INFO(law->name() << " " << to_string(w.kind()) << " a " << a << " v " << v);
          // truncation h² μ̄'''/6 grows near the edge; these v stay ≥ 10% away from it
          CHECK(std::abs(fd - p.slope) <= 1e-6 * slope_scale(*law, p));
        }
}

TEST_CASE("effective friction tends to the law as a_T -> 0 away from zero slip (O(a_T^2))", "[averaging]") {
  // Expansion: μ̄(v) − μ(v) = ½ μ''(v) a_T² ⟨G²⟩ + O(a_T⁴) for v > a_T G_max (⟨G⟩ = ⟨G³⟩ = 0).
  const double v = 0.3;
  for (const FrictionLaw* law : laws)
    for (const Waveform& w : named_waveforms())
      for (double a : {1e-2, 1e-3}) {
        const EffectiveFriction ef(*law, w, a);
        const double h = 1e-4;
        const double mu2 = (law->mu(v + h) - 2 * law->mu(v) + law->mu(v - h)) / (h * h);
        const double expected = 0.5 * mu2 * a * a * w.mean_G2();
        CHECK(std::abs(ef.value(v) - law->mu(v) - expected) <= 1e-3 * std::abs(expected) + 1e-15);
      }
}

TEST_CASE("hard case: v -> a_T G_max from both sides (sine): exact jump term below, finite one-sign branch at and above",
          "[averaging][hard]") {
  // Sine: τ1 = arccos(v/a_T), g(τ1) = √(1 − (v/a_T)²), so jump = 2μ_s/(π a_T √(1 − (v/a_T)²)).
  const double a = 0.1;
  for (const FrictionLaw* law : laws) {
    const EffectiveFriction ef(*law, Waveform::sine(), a);
    for (double gap : {1e-2, 1e-6, 1e-10, 1e-14}) {
      const double v = a * (1.0 - gap);
      const double r = v / a;
      const double expected = 2 * 0.4 / (pi * a * std::sqrt((1 - r) * (1 + r)));
      const auto p = ef.evaluate(v);
      REQUIRE(std::isfinite(p.slope));
      CHECK(p.jump_term == Approx(expected).epsilon(1e-8));
    }
    // Exactly at the edge: the one-sign branch, finite, and the limit from above.
    const auto at = ef.evaluate(a), above = ef.evaluate(a * (1 + 1e-12));
    REQUIRE(std::isfinite(at.slope));
    CHECK(at.jump_term == 0.0);
    CHECK(at.slope == Approx(above.slope).epsilon(1e-9));
  }
}

TEST_CASE("hard case: a_T = 0 returns the law, and zero slip without dither is an error", "[averaging][hard]") {
  const EffectiveFriction ef(stribeck, Waveform::sine(), 0.0);
  CHECK(ef.value(0.1) == stribeck.mu(0.1));
  CHECK(ef.slope(-0.1) == stribeck.dmu(0.1));
  CHECK_THROWS_AS(ef.value(0.0), InputError);
  CHECK_THROWS_AS(EffectiveFriction(stribeck, Waveform::sine(), -0.1), InputError);
  CHECK_THROWS_AS(EffectiveFriction(stribeck, Waveform::sine(), std::nan("")), InputError);
}

TEST_CASE("hard case: a_T/v_m up to 5000 (scaled e^-x I0(x), Dawson) is finite and matches the general quadrature",
          "[averaging][hard]") {
  // κ = a_T/v_m up to 5000: I = ∫ e^{−κG} overflows double for κ G_max > 709; scaled forms must not.
  AveragingOptions general;
  general.method = AveragingMethod::quadrature;
  for (const Waveform& w : named_waveforms())
    for (double a : {50.0, 1000.0}) {
      const EffectiveFriction fast(decreasing, w, a), slow(decreasing, w, a, general);
      for (double f : {0.1, 0.99, 1.0, 1.01, 2.0}) {
        const double v = f * a * w.G_max();
        const auto p = fast.evaluate(v), q = slow.evaluate(v);
        INFO(to_string(w.kind()) << " a " << a << " v " << v);
        REQUIRE(std::isfinite(p.value));
        REQUIRE(std::isfinite(p.slope));
        CHECK(std::abs(p.slope - q.slope) <= test::closed_form_rel * slope_scale(decreasing, q));
        CHECK(std::abs(p.value - q.value) <= test::closed_form_rel * value_scale(decreasing, q));
      }
    }
}

TEST_CASE("has_structured_kernel: the paper's two families have one, any other law uses quadrature", "[averaging]") {
  CHECK(has_structured_kernel(stribeck));
  CHECK(has_structured_kernel(decreasing));
  // a law of neither family: only general quadrature averages it
  struct Plateau final : FrictionLaw {
    std::string name() const override { return "plateau"; }
    double mu_plus(double w) const override { return 0.3 + 0.1 / (1.0 + w * w); }
    double dmu_plus(double w) const override { return -0.2 * w / ((1.0 + w * w) * (1.0 + w * w)); }
    double velocity_scale() const override { return 1.0; }
    std::vector<LawParameter> parameters() const override { return {}; }
  } plateau;
  CHECK_FALSE(has_structured_kernel(plateau));
  CHECK(std::string(EffectiveFriction(plateau, Waveform::sine(), 0.5).kernel_name()) == "quadrature");
}
