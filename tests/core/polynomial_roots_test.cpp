// first_down_crossing against exact answers: polynomials built from their roots, where the sign
// pattern between sorted roots gives the first down-crossing independently.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <vector>

#include "quench/core/polynomial_roots.hpp"

using namespace quench;

namespace {
// Power-basis coefficients of c·Π(θ − r_i).
std::vector<double> from_roots(const std::vector<double>& roots, double c) {
  std::vector<double> p{c};
  for (double r : roots) {
    std::vector<double> q(p.size() + 1, 0.0);
    for (std::size_t k = 0; k < p.size(); ++k) {
      q[k + 1] += p[k];
      q[k] -= r * p[k];
    }
    p = q;
  }
  return p;
}

// The exact first down-crossing in (0, 1] from the roots: walk the sorted roots in (0, 1], the
// sign just right of each known from the multiplicity pattern.
std::optional<double> exact_first_down(std::vector<double> roots, double c) {
  std::sort(roots.begin(), roots.end());
  auto sign_at = [&](double x) {
    double s = c;
    for (double r : roots) s *= (x - r);
    return s;
  };
  bool positive = sign_at(1e-300) > 0.0;  // just right of 0
  for (double r : roots) {
    if (r <= 0.0) continue;
    if (r > 1.0) break;
    if (positive) return r;  // p reaches 0 at r coming from above
    positive = sign_at(r + 1e-12) > 0.0;
  }
  return std::nullopt;
}
}  // namespace

TEST_CASE("first down-crossings of simple polynomials", "[polynomial]") {
  const double tol = 1e-13;
  CHECK(*first_down_crossing(std::vector<double>{0.5, -1.0}, tol) == Approx(0.5).margin(tol));
  CHECK(*first_down_crossing(std::vector<double>{1.0, -1.0}, tol) == Approx(1.0).margin(tol));  // at the end
  CHECK_FALSE(first_down_crossing(std::vector<double>{1.0, 0.0, 1.0}, tol));                     // 1 + θ² > 0
  // a start at p = 0 is not a crossing: θ(0.3 − θ) crosses at 0.3
  CHECK(*first_down_crossing(from_roots({0.0, 0.3}, -1.0), tol) == Approx(0.3).margin(tol));
  // negative first, then up at 0.2 and down at 0.7
  CHECK(*first_down_crossing(from_roots({0.2, 0.7}, -1.0), tol) == Approx(0.7).margin(tol));
}

TEST_CASE("nearly double roots and near-grazes are not missed", "[polynomial][hard]") {
  const double tol = 1e-13;
  // two roots 1e-7 apart: p < 0 only on (0.4, 0.4 + 1e-7)
  CHECK(*first_down_crossing(from_roots({0.4, 0.4 + 1e-7}, 1.0), tol) == Approx(0.4).margin(1e-12));
  // (θ − 0.5)² + 1e-9 never reaches zero; (θ − 0.5)² − 1e-9 does, at 0.5 − √1e-9
  CHECK_FALSE(first_down_crossing(std::vector<double>{0.25 + 1e-9, -1.0, 1.0}, tol));
  CHECK(*first_down_crossing(std::vector<double>{0.25 - 1e-9, -1.0, 1.0}, tol) ==
        Approx(0.5 - std::sqrt(1e-9)).margin(1e-12));
}

TEST_CASE("first down-crossing of random degree-7 polynomials matches the exact root pattern", "[polynomial]") {
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> root(-0.5, 1.5), lead(-2.0, 2.0);
  int checked = 0, with_crossing = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<double> roots(7);
    for (double& r : roots) r = root(rng);
    double c = lead(rng);
    if (std::abs(c) < 0.1) c = 0.1;
    const auto p = from_roots(roots, c);
    const auto expected = exact_first_down(roots, c);
    const auto found = first_down_crossing(p, 1e-13);
    INFO("trial " << trial);
    REQUIRE(found.has_value() == expected.has_value());
    if (expected) {
      CHECK(*found == Approx(*expected).margin(1e-9));
      ++with_crossing;
    }
    ++checked;
  }
  CHECK(with_crossing > 500);  // the sample exercises both outcomes
  CHECK(checked - with_crossing > 50);
}

TEST_CASE("the Bernstein lower bound is below every value on [0, 1]", "[polynomial]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coef(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> p(8);
    for (double& x : p) x = coef(rng);
    const double lo = lower_bound_on_unit_interval(p);
    for (int i = 0; i <= 100; ++i) CHECK(lo <= polynomial_value(p, i / 100.0) + 1e-15);
  }
}
