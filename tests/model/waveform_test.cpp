#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "quench/core/error.hpp"
#include "quench/core/quadrature.hpp"
#include "quench/model/waveform.hpp"
#include "tolerances.hpp"
#include "compare.hpp"

using namespace quench;
using std::numbers::pi;
using Catch::Matchers::Contains;

namespace {
// ⟨G²⟩ and G_max by brute force from Waveform::G over a full period (independent of the shape's moments()).
double brute_mean_G2(const Waveform& w) {
  QuadratureOptions q;
  q.rel_tol = 1e-12;
  const std::vector<double> pts{0.0, 0.5 * pi, pi, 1.5 * pi, 2.0 * pi};
  return integrate_pieces([&](double t) { return w.G(t) * w.G(t); }, pts, q).value / (2.0 * pi);
}
}  // namespace

TEST_CASE("Table 2 of the paper from the exact shapes", "[waveform][table2]") {
  // Published values (paper's Table 2): unit amplitude sine (1, 1/2), triangle (π/4, π²/30),
  // square (π/2, π²/12); unit rms sine (√2, 1), triangle (π√3/4, π²/10), square (π/2, π²/12).
  struct Row { Waveform w; Normalisation n; double G_max, mean_G2; };
  const Row rows[] = {
      {Waveform::sine(), Normalisation::unit_peak, 1.0, 0.5},
      {Waveform::triangle(), Normalisation::unit_peak, pi / 4, pi * pi / 30},
      {Waveform::square(), Normalisation::unit_peak, pi / 2, pi * pi / 12},
      {Waveform::sine(), Normalisation::unit_rms, std::sqrt(2.0), 1.0},
      {Waveform::triangle(), Normalisation::unit_rms, pi * std::sqrt(3.0) / 4, pi * pi / 10},
      {Waveform::square(), Normalisation::unit_rms, pi / 2, pi * pi / 12},
  };
  for (const Row& r : rows) {
    const Waveform w = r.w.normalised(r.n);
    CHECK(test::close_rel(w.G_max(), r.G_max, test::exact_rel));
    CHECK(test::close_rel(w.mean_G2(), r.mean_G2, test::exact_rel));
    CHECK(test::close_rel(brute_mean_G2(w), r.mean_G2, 1e-11));  // from G itself
    CHECK(test::close_rel(w.G(pi), w.G_max(), test::exact_rel));
  }
}

TEST_CASE("waveform symmetries: g odd and antiperiodic, G even, zero mean", "[waveform]") {
  const Waveform ws[] = {Waveform::sine(), Waveform::triangle(), Waveform::square(),
                         Waveform::fourier({1.0, 0.2, 0.05}), Waveform::sampled({0.0, 0.5, 0.9, 1.0, 0.9, 0.5, 0.0})};
  for (const Waveform& w : ws) {
    for (double t : {0.1, 0.7, 1.3, 2.9, 4.0, 5.5}) {
      CHECK(std::abs(w.g(-t) + w.g(t)) <= 1e-15);
      CHECK(std::abs(w.g(t + pi) + w.g(t)) <= 1e-14);
      CHECK(std::abs(w.G(-t) - w.G(t)) <= 1e-15);
      CHECK(std::abs(w.G(t + pi) + w.G(t)) <= 1e-14);
    }
    QuadratureOptions q;
    const double mean_G = integrate([&](double t) { return w.G(t); }, 0.0, 2 * pi, q).value;
    CHECK(std::abs(mean_G) <= 1e-12);
    // G is the antiderivative of g: central difference.
    const double h = 1e-6, t = 1.1;
    CHECK(std::abs((w.G(t + h) - w.G(t - h)) / (2 * h) - w.g(t)) <= 1e-8);
  }
}

TEST_CASE("a one-term Fourier series is the exact sine", "[waveform]") {
  const Waveform f = Waveform::fourier({1.0}), s = Waveform::sine();
  for (double t : {1e-9, 0.3, 1.0, 2.0, 3.1}) {
    CHECK(test::close_rel(f.g_half(t), s.g_half(t), test::exact_rel));
    CHECK(test::close_rel(f.H(t), s.H(t), test::exact_rel));
  }
  CHECK(test::close_rel(f.peak(), 1.0, test::exact_rel));
  CHECK(test::close_rel(f.rms(), std::sqrt(0.5), test::exact_rel));
}

TEST_CASE("band-limited square series: G_max converges to pi/2 from below, peak overshoots (Gibbs)", "[waveform]") {
  double previous = 0.0;
  for (int K : {1, 2, 4, 8, 16, 32, 64}) {
    const Waveform w = Waveform::square_series(K);
    // Tail bound: Σ_{j≥K} 1/(2j+1)² ≤ 1/(4K), so 0 < π/2 − G_max ≤ 1/(πK).
    CHECK(w.G_max() < pi / 2);
    CHECK(pi / 2 - w.G_max() <= 1.0 / (pi * K));
    CHECK(w.G_max() > previous);
    previous = w.G_max();
  }
  // Wilbraham–Gibbs: peak → (2/π) Si(π) = 1.1789797444721673 as K → ∞ (error O(1/K)).
  CHECK(std::abs(Waveform::square_series(256).peak() - 1.1789797444721673) <= 2e-3);
}

TEST_CASE("sampled waveforms: exact for piecewise-linear shapes, O(h^2) for smooth ones", "[waveform]") {
  SECTION("triangle on a grid with its kink: exact") {
    const int n = 101;  // π/2 is sample 50
    std::vector<double> y(n);
    for (int i = 0; i < n; ++i) y[static_cast<std::size_t>(i)] = Waveform::triangle().g_half(pi * i / (n - 1));
    const Waveform w = Waveform::sampled(y);
    CHECK(test::close_rel(w.G_max(), pi / 4, test::exact_rel));
    CHECK(test::close_rel(w.mean_G2(), pi * pi / 30, test::exact_rel));
    CHECK(test::close_rel(w.rms(), 1.0 / std::sqrt(3.0), test::exact_rel));
  }
  SECTION("square wave samples (all ones): exact") {
    const Waveform w = Waveform::sampled(std::vector<double>(9, 1.0));
    CHECK(test::close_rel(w.G_max(), pi / 2, test::exact_rel));
    CHECK(test::close_rel(w.mean_G2(), pi * pi / 12, test::exact_rel));
  }
  SECTION("sine: second-order convergence to the Fourier representation") {
    auto error = [](int n) {
      std::vector<double> y(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) y[static_cast<std::size_t>(i)] = std::sin(pi * i / (n - 1));
      const Waveform s = Waveform::sampled(y), f = Waveform::fourier({1.0});
      return std::abs(s.G_max() - f.G_max()) + std::abs(s.mean_G2() - f.mean_G2());
    };
    const double e1 = error(65), e2 = error(129);
    const double h = pi / 64;
    CHECK(e1 <= h * h);  // stated accuracy: O(h²) with constant < 1
    CHECK(e1 / e2 == Approx(4.0).epsilon(0.05));
  }
}

TEST_CASE("full-period samples are checked against assumptions 1, 3, 4 or symmetrised", "[waveform]") {
  const int n = 64;
  std::vector<double> sine(n), cosine_mixed(n);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * pi * i / n;
    sine[static_cast<std::size_t>(i)] = std::sin(t);
    cosine_mixed[static_cast<std::size_t>(i)] = std::sin(t) + 0.1 * std::cos(t);
  }
  const Waveform w = Waveform::sampled_period(sine, false);
  CHECK(w.kind() == WaveformKind::sampled);
  CHECK(w.shape().samples().size() == static_cast<std::size_t>(n / 2 + 1));
  CHECK_THROWS_WITH(Waveform::sampled_period(cosine_mixed, false), Contains("assumption 4"));
  std::vector<double> offset = sine;
  for (double& v : offset) v += 0.05;
  CHECK_THROWS_WITH(Waveform::sampled_period(offset, false), Contains("assumption 1"));
  // Symmetrising removes the cosine part exactly: the result equals the pure sine samples.
  const Waveform s = Waveform::sampled_period(cosine_mixed, true);
  const auto ys = s.shape().samples(), yw = w.shape().samples();
  for (std::size_t i = 0; i < ys.size(); ++i) CHECK(std::abs(ys[i] - yw[i]) <= 1e-15);
}

TEST_CASE("assumption 5 violations are reported with where they happen", "[waveform]") {
  // sin t + 1.2 sin 3t is negative at t = π/2 (1 − 1.2 < 0).
  const auto v1 = Waveform::fourier({1.0, 1.2}).check_assumptions();
  REQUIRE(v1.size() == 1);
  CHECK(v1[0].assumption == 5);
  CHECK(v1[0].t == Approx(pi / 2).margin(0.3));
  // sin t − 0.5 sin 3t − … : g'(0) = 1 − 1.5 − 2.5 < 0, negative just after t = 0.
  const auto v2 = Waveform::fourier({1.0, -0.5, -0.5}).check_assumptions();
  REQUIRE(v2.size() == 1);
  CHECK_THAT(v2[0].message, Contains("g'(0)"));
  // a negative interior sample
  const auto v3 = Waveform::sampled({0.0, 0.5, -0.1, 0.5, 0.0}).check_assumptions();
  REQUIRE(v3.size() == 1);
  CHECK_THAT(v3[0].message, Contains("sample 2"));
  CHECK_THROWS_AS(Waveform::fourier({1.0, 1.2}).require_assumptions("waveform.b"), InputError);
  // valid ones
  CHECK(Waveform::square_series(32).check_assumptions().empty());
  CHECK(Waveform::fourier({1.0, 0.3}).check_assumptions().empty());
  CHECK(Waveform::triangle().check_assumptions().empty());
}

TEST_CASE("normalisation is exact", "[waveform]") {
  const Waveform w = Waveform::fourier({0.7, 0.2, 0.1});
  CHECK(test::close_rel(w.normalised(Normalisation::unit_rms).rms(), 1.0, test::exact_rel));
  const std::vector<double> b = w.normalised(Normalisation::unit_rms).sine_coefficients();
  double half_sum = 0.0;
  for (double x : b) half_sum += 0.5 * x * x;
  CHECK(test::close_rel(half_sum, 1.0, test::exact_rel));  // (40)
  const Waveform p = w.normalised(Normalisation::unit_peak);
  CHECK(test::close_rel(p.peak(), 1.0, 1e-12));
  // peak found by the scan+refinement vs a dense brute-force scan
  double brute = 0.0;
  for (int i = 0; i <= 200000; ++i) brute = std::max(brute, std::abs(p.g(pi * i / 200000)));
  CHECK(brute <= 1.0 + 1e-12);
  CHECK(brute >= 1.0 - 1e-9);
}

TEST_CASE("bad waveform input throws InputError naming the key", "[waveform]") {
  CHECK_THROWS_AS(Waveform::fourier({}), InputError);
  CHECK_THROWS_WITH(Waveform::fourier({1.0, std::nan("")}), Contains("b[1]"));
  CHECK_THROWS_AS(Waveform::sampled({1.0}), InputError);
  // odd + antiperiodic ⇒ g(π − t) = g(t): an asymmetric half period breaks assumptions 3–4
  CHECK_THROWS_WITH(Waveform::sampled({0.0, 0.5, 0.9, 0.7, 0.0}), Contains("assumptions 3-4") && Contains("sample 1"));
  const Waveform fixed = Waveform::sampled({0.0, 0.5, 0.9, 0.7, 0.0}, true);
  CHECK(fixed.shape().samples()[1] == Approx(0.6));
  CHECK_THROWS_AS(Waveform::square_series(0), InputError);
  CHECK_THROWS_AS(Waveform::sine().scaled(-1.0), InputError);
}

TEST_CASE("values too small or too large for the moments are refused with that reason", "[waveform]") {
  // Before: samples of 1e-310 were "identically zero" and samples of 1e308 had "moments not finite".
  std::vector<double> tiny(65), huge(65);
  for (std::size_t i = 0; i < tiny.size(); ++i) {
    const double s = std::sin(std::numbers::pi * static_cast<double>(i) / 64.0);
    tiny[i] = 1e-310 * s;
    huge[i] = 1e308 * s;
  }
  CHECK_THROWS_WITH(Waveform::sampled(tiny), Catch::Contains("samples: the largest |value| is 1e-310") &&
                                                 Catch::Contains("underflow to zero"));
  CHECK_THROWS_WITH(Waveform::sampled(huge), Catch::Contains("samples: the largest |value| is 1e+308") &&
                                                 Catch::Contains("overflow"));
  CHECK_THROWS_WITH(Waveform::fourier({1e200}), Catch::Contains("b: the largest |value| is 1e+200"));
  std::vector<double> period(64);
  for (std::size_t i = 0; i < period.size(); ++i) period[i] = 1e-200 * std::sin(2 * std::numbers::pi * static_cast<double>(i) / 64.0);
  CHECK_THROWS_WITH(Waveform::sampled_period(period, false), Catch::Contains("samples: the largest |value|"));
  // the edges of the range are usable, and give the same shape as unit values
  for (std::size_t i = 0; i < tiny.size(); ++i) tiny[i] = 1e-140 * std::sin(std::numbers::pi * static_cast<double>(i) / 64.0);
  // sine: G_max = 1 (paper Table 2), to the interpolant's 2e-4 at 65 samples
  CHECK(Waveform::sampled(tiny).normalised(Normalisation::unit_peak).G_max() == Approx(1.0).epsilon(1e-3));
}
