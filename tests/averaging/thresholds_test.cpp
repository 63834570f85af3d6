#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "quench/averaging/thresholds.hpp"
#include "paper_system.hpp"
#include "tolerances.hpp"

using namespace quench;
using std::numbers::pi;

namespace {
using test::paper;
using test::stribeck;
using test::decreasing;
}  // namespace

TEST_CASE("v_2^S, a_T^L and v_1^S: closed forms (36), (37) against the numerical search", "[thresholds]") {
  // (36) by hand: v_m √(1 − 4ζ v_m / (3(μ_s − μ_m)F)) = 0.2 √(1 − 0.004/0.33).
  const double v2 = 0.2 * std::sqrt(1.0 - 4 * 0.005 * 0.2 / (3 * 0.11));
  for (const Waveform& w : {Waveform::sine(), Waveform::triangle(), Waveform::square()}) {
    const StribeckThresholds t = stribeck_thresholds(stribeck, w, paper);
    CHECK(t.v2 == Approx(v2).epsilon(1e-15));
    CHECK(t.aL == Approx(v2 / std::sqrt(w.G_max() * w.G_max() + w.mean_G2())).epsilon(1e-15));
    const StabilityProblem problem(stribeck, w, paper);
    const NumericalThresholds n = numerical_thresholds(problem, 0.0, 0.4, 0.4);
    INFO(to_string(w.kind()));
    REQUIRE(n.v_upper_undithered.has_value());
    REQUIRE(n.a_full_quench.has_value());
    REQUIRE(n.v_nose.has_value());
    CHECK(*n.v_upper_undithered == Approx(t.v2).epsilon(test::boundary_rel));
    CHECK(*n.a_full_quench == Approx(t.aL).epsilon(test::boundary_rel));
    CHECK(*n.v_nose == Approx(t.v1).epsilon(1e-6));  // the interval shrinks like √(aL − a)
  }
}

TEST_CASE("v_2^D (45) against the numerical search at a_T = 0", "[thresholds]") {
  const auto v2 = decreasing_v2(decreasing, paper);
  REQUIRE(v2.has_value());
  CHECK(*v2 == Approx(0.2 * std::log(0.11 / (2 * 0.005 * 0.2))).epsilon(1e-15));
  const StabilityProblem problem(decreasing, Waveform::sine(), paper);
  const NumericalThresholds n = numerical_thresholds(problem, 0.0, 3.0, 2.0);
  REQUIRE(n.v_upper_undithered.has_value());
  CHECK(*n.v_upper_undithered == Approx(*v2).epsilon(test::boundary_rel));
  // No finite v_2^D without damping, or with damping that beats the friction slope.
  CHECK_FALSE(decreasing_v2(decreasing, SystemParams{0.0, 1.0}).has_value());
  CHECK_FALSE(decreasing_v2(decreasing, SystemParams{0.5, 1.0}).has_value());
}

TEST_CASE("decreasing upper boundary at a_T = 0 is v_2^D and rises with dither", "[thresholds]") {
  for (const Waveform& w : {Waveform::sine(), Waveform::triangle(), Waveform::square()}) {
    CHECK(*decreasing_upper_boundary(decreasing, w, paper, 0.0) == Approx(*decreasing_v2(decreasing, paper)).epsilon(1e-14));
    CHECK(*decreasing_upper_boundary(decreasing, w, paper, 0.5) > *decreasing_upper_boundary(decreasing, w, paper, 0.2));
  }
}

TEST_CASE("hard case: ln I at a_T/v_m up to 5000 without overflow, closed forms vs panels", "[thresholds][hard]") {
  AveragingOptions panels;
  panels.method = AveragingMethod::quadrature;  // forces the panel rule for ln I
  for (const Waveform& w : {Waveform::sine(), Waveform::triangle(), Waveform::square()})
    for (double kappa : {1e-6, 0.5, 5.0, 50.0, 5000.0}) {
      const double c = decreasing_log_integral(w, kappa), p = decreasing_log_integral(w, kappa, panels);
      INFO(to_string(w.kind()) << " kappa " << kappa);
      REQUIRE(std::isfinite(c));
      CHECK(std::abs(c - p) <= 1e-12 * std::max(1.0, std::abs(c)));
    }
  // sine: I = π I0(κ) (Abramowitz & Stegun 9.6.19); I0(1) = 1.2660658777520082
  CHECK(std::exp(decreasing_log_integral(Waveform::sine(), 1.0)) == Approx(pi * 1.2660658777520082).epsilon(1e-14));
}

TEST_CASE("a region that leaves the v0 range is not reported as quenched", "[thresholds]") {
  // Decreasing law, square wave: the upper boundary rises past v0 = 3 while the lower line
  // a_T G_max = v0 crosses v0 = 3 at a_T = 6/π: the empty set beyond is the range, not a quench.
  const StabilityProblem problem(decreasing, Waveform::square(), paper);
  const NumericalThresholds n = numerical_thresholds(problem, 0.0, 3.0, 2.0);
  CHECK_FALSE(n.a_full_quench.has_value());
  CHECK_THAT(n.note, Catch::Matchers::Contains("leaves the v0 range"));
}
