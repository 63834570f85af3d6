#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "quench/averaging/stribeck_band.hpp"
#include "quench/averaging/thresholds.hpp"
#include "paper_system.hpp"
#include "spiky_waveform.hpp"

using namespace quench;
using std::numbers::pi;

namespace {
using test::paper;
using test::stribeck;
constexpr double inf = std::numeric_limits<double>::infinity();

struct GridMin {
  double D = HUGE_VAL, a_T = 0.0, v = 0.0;
};

/// Least D over {a_lo ≤ a_T ≤ a_hi, 0 ≤ v0 < a_T G_max} by a zoomed grid on the general evaluator
/// (StabilityProblem::damping with the general adaptive quadrature of μ̄', which does not use (32)):
/// a 41 × 41 grid in (a_T, s = v0/(a_T G_max)), then eight 21 × 21 grids of ±2 cells around the
/// best node.
GridMin brute_band_min(const Waveform& w, double a_lo, double a_hi) {
  StabilityOptions general;
  general.averaging.method = AveragingMethod::quadrature;
  const StabilityProblem problem(stribeck, w, paper, general);
  const double s_hi = 1.0 - 1e-9;  // the band is v0 < a_T G_max
  double alo = a_lo, ahi = a_hi, slo = 0.0, shi = s_hi;
  GridMin best;
  for (int round = 0, n = 40; round < 9; ++round, n = 20) {
    double best_s = 0.0;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const double a = alo + (ahi - alo) * i / n, s = slo + (shi - slo) * j / n;
        const double D = problem.damping(a, s * a * w.G_max());
        if (D < best.D) best = {D, a, s * a * w.G_max()}, best_s = s;
      }
    const double da = 2.0 * (ahi - alo) / n, ds = 2.0 * (shi - slo) / n;
    alo = std::max(a_lo, best.a_T - da), ahi = std::min(a_hi, best.a_T + da);
    slo = std::max(0.0, best_s - ds), shi = std::min(s_hi, best_s + ds);
  }
  return best;
}

Waveform sine_power(int p) {
  return Waveform::fourier(test::sine_power_coefficients(p)).normalised(Normalisation::unit_rms);
}

}  // namespace

TEST_CASE("(32) holds for sine, triangle and square with the paper's parameters", "[stribeck_band]") {
  // By hand: for these shapes the least D sits at τ1 = π/2 (v0 = 0, g = 1, G = 0), where
  // D = 2ζ + F[2μ_s/(π a) + a1 + 3a3⟨G²⟩a²] is least at a³ = μ_s/(3π a3 ⟨G²⟩): sine 0.837657,
  // triangle 0.622426, square 1.135887 (a* = 0.2311, 0.2657, 0.1958). The zoomed grid on the
  // general evaluator is the independent reference; the range [0.02, 1] holds every a*.
  struct Case {
    Waveform w;
    double by_hand;
  };
  for (const Case& c : {Case{Waveform::sine(), 0.837657}, Case{Waveform::triangle(), 0.622426}, Case{Waveform::square(), 1.135887}}) {
    INFO(to_string(c.w.kind()));
    const StribeckBandCheck check = stribeck_condition_32(stribeck, c.w, paper, 0.02, 1.0);
    const GridMin brute = brute_band_min(c.w, 0.02, 1.0);
    CHECK(check.holds());
    CHECK(check.min_D == Approx(c.by_hand).margin(1e-6));  // by hand to 6 decimals
    // The check's minimum is a lower bound of the grid's and the zoomed grid converges to it.
    CHECK(check.min_D <= brute.D + 1e-12);
    CHECK(brute.D - check.min_D < 1e-8);
    CHECK(check.a_T == Approx(brute.a_T).margin(1e-3));
    // Unbounded a_T: the same interior minimum.
    CHECK(stribeck_condition_32(stribeck, c.w, paper, 0.0, inf).min_D == Approx(check.min_D).epsilon(1e-12));
    CHECK(stribeck_thresholds(stribeck, c.w, paper).condition_32.holds());
  }
}

TEST_CASE("(32) fails for a spiky unit-rms waveform at a_T = 0.1, and the band (35) is then wrong", "[stribeck_band]") {
  // sin^81 t at unit rms (41 harmonics, assumptions 1–5 hold exactly): g(π/2) = 3.997, G_max =
  // 0.5549. At a_T = 0.1, v0 = 0: D = 0.01 + 0.8/(π·0.1·3.997) − 0.825 + 20.625·0.01·⟨G²⟩ = −0.1194
  // (⟨G²⟩ = 0.2835, by an independent numpy scan of the series).
  const Waveform spike = sine_power(81);
  REQUIRE(spike.g(0.5 * pi) == Approx(3.99709).epsilon(1e-5));
  const double a = 0.1;
  const StribeckBandCheck check = stribeck_condition_32(stribeck, spike, paper, a, a);
  CHECK_FALSE(check.holds());
  CHECK(check.min_D == Approx(-0.119448).margin(1e-6));
  CHECK(check.a_T == a);
  CHECK(check.v < a * spike.G_max());

  // The general evaluator agrees that D < 0 below a_T G_max: steady sliding is unstable there.
  const GridMin brute = brute_band_min(spike, a, a);
  CHECK(brute.D < 0.0);
  CHECK(brute.v < a * spike.G_max());
  CHECK(check.min_D <= brute.D + 1e-12);
  CHECK(brute.D - check.min_D < 1e-8);

  // So the unstable set at a_T = 0.1 reaches below the band (35), which starts at a_T G_max.
  const StabilityProblem problem(stribeck, spike, paper);
  const auto unstable = problem.unstable_v0(a, 0.0, 0.4);
  REQUIRE_FALSE(unstable.empty());
  CHECK(unstable.front().lo < a * spike.G_max());

  // Over every a_T the check fails too, and the closed-form thresholds say so.
  const StribeckBandCheck everywhere = stribeck_condition_32(stribeck, spike, paper, 0.0, inf);
  CHECK(everywhere.min_D < check.min_D);
  CHECK_FALSE(stribeck_thresholds(stribeck, spike, paper).condition_32.holds());
}

TEST_CASE("stribeck_condition_32: ranges and edge cases", "[stribeck_band]") {
  CHECK_THROWS_AS(stribeck_condition_32(stribeck, Waveform::sine(), paper, -1.0, 1.0), InputError);
  CHECK_THROWS_AS(stribeck_condition_32(stribeck, Waveform::sine(), paper, 0.2, 0.1), InputError);
  CHECK_THROWS_AS(stribeck_condition_32(stribeck, Waveform::sine(), paper, 0.0, 0.0), InputError);
  CHECK_THROWS_AS(stribeck_condition_32(stribeck, Waveform::sine(), paper, 0.0, std::nan("")), InputError);
  // A sampled waveform: finite, no NaN, minimum at a sample node or between them.
  std::vector<double> y(65);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = std::sin(pi * static_cast<double>(i) / 64.0);
  const StribeckBandCheck s = stribeck_condition_32(stribeck, Waveform::sampled(y), paper, 0.0, inf);
  CHECK(std::isfinite(s.min_D));
  CHECK(s.min_D == Approx(0.837657).margin(1e-3));  // the sampled sine is the sine to O(h²)
}
