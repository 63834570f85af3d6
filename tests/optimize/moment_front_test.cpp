// The unit-rms (G_max, <G^2>) front family (moment_front.hpp): its K -> infinity closed form
// against brute-force sums, its end points against the square and sine, its members'
// positivity (what makes the relaxation's optimum the constrained one), and that it is the
// Pareto front: no random unit-rms waveform lies beyond it.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "quench/optimize/moment_front.hpp"
#include "quench/model/waveform_constraints.hpp"
#include "tolerances.hpp"

using namespace quench;
using std::numbers::pi;

TEST_CASE("front family: its ends are the square series and the sine", "[moment_front]") {
  for (int K : {1, 4, 32}) {
    const auto sq = rms_front_coefficients(K, 0.0), sine = rms_front_coefficients(K, 1.0);
    double norm = 0.0;
    for (int j = 0; j < K; ++j) norm += 0.5 / ((2.0 * j + 1) * (2.0 * j + 1));
    for (int j = 0; j < K; ++j) {
      // s = 0: b_k = (1/k)/sqrt(norm) (the unit-rms truncated square series); s = 1: sqrt(2) e_1
      CHECK(sq[static_cast<std::size_t>(j)] == Approx(1.0 / ((2.0 * j + 1) * std::sqrt(norm))).epsilon(test::exact_rel));
      CHECK(sine[static_cast<std::size_t>(j)] == Approx(j == 0 ? std::sqrt(2.0) : 0.0).margin(1e-300));
    }
  }
  // K -> infinity: the exact square wave (pi/2, pi^2/12) and the sine (sqrt 2, 1) under unit rms
  CHECK(rms_front_limit(0.0).G_max == Approx(pi / 2).epsilon(test::exact_rel));
  CHECK(rms_front_limit(0.0).mean_G2 == Approx(pi * pi / 12).epsilon(test::exact_rel));
  CHECK(rms_front_limit(1.0).G_max == Approx(std::sqrt(2.0)).epsilon(test::exact_rel));
  CHECK(rms_front_limit(1.0).mean_G2 == Approx(1.0).epsilon(test::exact_rel));
}

TEST_CASE("front family: the K -> infinity closed form matches Richardson-extrapolated brute-force sums", "[moment_front]") {
  // The truncation error of the sums is a power series in 1/K (Euler-Maclaurin for a smooth
  // summand), so three Richardson levels on K = 25 000, 50 000, 100 000 leave O(K^-4) ~ 1e-16
  // times the coefficients: independent of T(s)'s closed form and of its Taylor series.
  const auto extrapolate = [](long double a, long double b, long double c) {  // values at K, 2K, 4K
    const long double ab = 2 * b - a, bc = 2 * c - b;                         // O(1/K^2)
    return static_cast<double>((4 * bc - ab) / 3);                            // O(1/K^3)
  };
  // The brute force, written out here: the sums over k >= 3 of eps k/(k^2 - s) (and its powers),
  // smallest terms first in long double, then the k = 1 term and the unit-rms scale.
  const auto brute = [](int K, double s) {
    const long double eps = 1.0L - s;
    long double u = 0, m = 0, n = 0;
    for (int j = K - 1; j >= 1; --j) {
      const long double k = 2.0L * j + 1, bk = eps * k / (k * k - s);
      u += bk / k;
      m += (bk / k) * (bk / k);
      n += bk * bk;
    }
    const long double alpha2 = 2 / (1 + n);
    return std::pair<long double, long double>{std::sqrt(alpha2) * (1 + u), 0.5L * alpha2 * (1 + m)};
  };
  for (double s : {0.0, 0.1, 0.3, 0.5, 0.5000001, 0.7, 0.9, 0.99, 0.999999}) {
    const auto a = brute(25000, s), b = brute(50000, s), c = brute(100000, s);
    const MomentPair limit = rms_front_limit(s);
    INFO("s = " << s);
    CHECK(limit.G_max == Approx(extrapolate(a.first, b.first, c.first)).epsilon(1e-13));
    CHECK(limit.mean_G2 == Approx(extrapolate(a.second, b.second, c.second)).epsilon(1e-13));
  }
  // the two branches of T(s) (series up to 1/2, closed form above) join smoothly
  const MomentPair below = rms_front_limit(0.5), above = rms_front_limit(std::nextafter(0.5, 1.0));
  CHECK(below.G_max == Approx(above.G_max).epsilon(test::exact_rel));
  CHECK(below.mean_G2 == Approx(above.mean_G2).epsilon(test::exact_rel));
}

TEST_CASE("front family: every member is positive on (0, pi) for K <= 128 (assumption 5 holds)", "[moment_front]") {
  WaveformConstraints c;
  c.normalisation = Normalisation::unit_rms;
  for (int K : {1, 2, 3, 4, 8, 16, 32, 64, 128})
    for (int i = 0; i <= 40; ++i) {
      const double s = i / 40.0;
      const auto b = rms_front_coefficients(K, s);
      INFO("K = " << K << ", s = " << s);
      CHECK(check_continuum(b, c).worst <= 0.0);
      CHECK(finite_constraint_violation(b, c) <= test::exact_rel);
    }
}

TEST_CASE("front family: G_max falls and <G^2> rises along s, and no random unit-rms waveform lies beyond it",
          "[moment_front]") {
  for (int K : {2, 4, 8}) {
    std::vector<MomentPair> front;
    for (int i = 0; i <= 2000; ++i) front.push_back(rms_front_moments(K, i / 2000.0));
    for (std::size_t i = 1; i < front.size(); ++i) {
      CHECK(front[i].G_max <= front[i - 1].G_max + 1e-15);
      CHECK(front[i].mean_G2 >= front[i - 1].mean_G2 - 1e-15);
    }
    // Random points of the sphere 1/2 sum b^2 = 1 (positivity not imposed: the front bounds the
    // relaxation): each must be dominated, i.e. on or below the front at its G_max, found by
    // bisection in s (G_max falls along the family); 60 halvings resolve s to 1e-18.
    std::mt19937 rng(7);
    std::normal_distribution<double> n01;
    int beyond = 0;
    for (int trial = 0; trial < 20000; ++trial) {
      std::vector<double> b(static_cast<std::size_t>(K));
      double ss = 0.0;
      for (double& x : b) {
        x = n01(rng);
        ss += 0.5 * x * x;
      }
      double u = 0.0, m = 0.0;
      for (std::size_t j = 0; j < b.size(); ++j) {
        const double r = b[j] / std::sqrt(ss) / (2.0 * static_cast<double>(j) + 1);
        u += r;
        m += 0.5 * r * r;
      }
      if (u > front.front().G_max * (1 + 1e-15)) ++beyond;  // beyond the square series' max (Cauchy-Schwarz)
      if (u <= front.back().G_max) {                         // left of the sine: m <= 1, the largest 1/k^2
        if (m > 1.0 + 1e-15) ++beyond;
        continue;
      }
      double lo = 0.0, hi = 1.0;  // G_max(lo) >= u > G_max(hi)
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (rms_front_moments(K, mid).G_max >= u ? lo : hi) = mid;
      }
      if (m > rms_front_moments(K, lo).mean_G2 + 1e-12) ++beyond;
    }
    INFO("K = " << K);
    CHECK(beyond == 0);
  }
}
