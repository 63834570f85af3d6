#include "quench/core/polynomial_roots.hpp"

#include <algorithm>
#include <array>

#include "quench/core/error.hpp"
#include "quench/core/roots.hpp"

namespace quench {

namespace {

constexpr std::size_t kMaxCoeffs = 32;
using Coeffs = std::array<double, kMaxCoeffs>;

// Bernstein coefficients on [0, 1] of a power-basis polynomial of degree n:
// b_i = Σ_{k ≤ i} C(i, k) / C(n, k) a_k, with the ratios tabulated once per degree (this runs
// once per integration step).
using RatioTable = std::array<std::array<double, kMaxCoeffs>, kMaxCoeffs>;
const RatioTable& ratios(std::size_t n) {
  static const auto tables = [] {
    std::array<RatioTable, kMaxCoeffs> all{};
    for (std::size_t deg = 1; deg < kMaxCoeffs; ++deg)
      for (std::size_t i = 0; i <= deg; ++i) {
        double ratio = 1.0;  // C(i, k) / C(deg, k), k = 0
        for (std::size_t k = 0; k <= i; ++k) {
          all[deg][i][k] = ratio;
          if (k < i) ratio *= static_cast<double>(i - k) / static_cast<double>(deg - k);
        }
      }
    return all;
  }();
  return tables[n];
}

Coeffs to_bernstein(std::span<const double> a, std::size_t n) {
  const RatioTable& r = ratios(n);
  Coeffs b{};
  for (std::size_t i = 0; i <= n; ++i) {
    double sum = 0.0;
    for (std::size_t k = 0; k <= i; ++k) sum += r[i][k] * a[k];
    b[i] = sum;
  }
  return b;
}

// de Casteljau at 1/2: the Bernstein coefficients of the left and right halves.
void split(const Coeffs& b, std::size_t n, Coeffs& left, Coeffs& right) {
  Coeffs w = b;
  left[0] = w[0];
  right[n] = w[n];
  for (std::size_t r = 1; r <= n; ++r) {
    for (std::size_t i = 0; i + r <= n; ++i) w[i] = 0.5 * (w[i] + w[i + 1]);
    left[r] = w[0];
    right[n - r] = w[n - r];
  }
}

struct Search {
  std::span<const double> a;
  std::size_t n;
  double tol;  // refinement of the root (Brent)
  double iso;  // isolation: intervals are halved down to this width
  bool positive_before = false;  // p > 0 just left of the interval being visited

  std::optional<double> refine(double lo, double hi) const {
    const double f_lo = polynomial_value(a, lo), f_hi = polynomial_value(a, hi);
    if (f_lo <= 0.0) return lo;
    if (f_hi > 0.0) return hi;  // the root is at hi to rounding
    RootOptions ro;
    ro.x_abs_tol = tol;
    ro.x_rel_tol = 0.0;
    return find_root([this](double x) { return polynomial_value(a, x); }, lo, hi, ro).root;
  }

  std::optional<double> visit(const Coeffs& b, double lo, double hi) {
    int variations = 0;
    for (std::size_t i = 1; i <= n; ++i)
      if ((b[i] > 0.0) != (b[i - 1] > 0.0)) ++variations;
    const bool starts_positive = b[0] > 0.0, ends_positive = b[n] > 0.0;
    if (variations == 0) {
      if (!starts_positive && positive_before) return lo;
      positive_before = starts_positive;
      return std::nullopt;
    }
    if (variations == 1) {  // exactly one root inside
      if (starts_positive) return refine(lo, hi);
      if (positive_before) return lo;
      positive_before = true;
      return std::nullopt;
    }
    if (hi - lo <= iso) {
      if (starts_positive) {
        if (!ends_positive) return refine(lo, hi);
        positive_before = true;  // a graze narrower than tol
        return std::nullopt;
      }
      if (positive_before) return lo;
      positive_before = ends_positive;
      return std::nullopt;
    }
    Coeffs left{}, right{};
    split(b, n, left, right);
    const double mid = 0.5 * (lo + hi);
    if (auto r = visit(left, lo, mid)) return r;
    return visit(right, mid, hi);
  }
};

}  // namespace

double polynomial_value(std::span<const double> coeffs, double theta) {
  double v = 0.0;
  for (std::size_t k = coeffs.size(); k-- > 0;) v = v * theta + coeffs[k];
  return v;
}

double lower_bound_on_unit_interval(std::span<const double> coeffs) {
  require(!coeffs.empty() && coeffs.size() <= kMaxCoeffs, "coeffs", "needs 1 to 32 coefficients");
  const std::size_t n = coeffs.size() - 1;
  if (n == 0) return coeffs[0];
  const Coeffs b = to_bernstein(coeffs, n);
  double lo = b[0];
  for (std::size_t i = 1; i <= n; ++i) lo = std::min(lo, b[i]);
  return lo;
}

std::optional<double> first_down_crossing(std::span<const double> coeffs, double theta_tol, double isolation_tol) {
  require(!coeffs.empty() && coeffs.size() <= kMaxCoeffs, "coeffs", "needs 1 to 32 coefficients");
  require(theta_tol > 0.0 && theta_tol < 1.0, "theta_tol", "must be in (0, 1)");
  require(!(isolation_tol < 0.0), "isolation_tol", "must be >= 0");
  const std::size_t n = coeffs.size() - 1;
  if (n == 0) return std::nullopt;  // a constant never crosses
  Search s{coeffs, n, theta_tol, isolation_tol > 0.0 ? std::min(isolation_tol, theta_tol) : theta_tol};
  // p(0) itself is not a crossing: a step that starts at p = 0 must rise first.
  s.positive_before = false;
  return s.visit(to_bernstein(coeffs, n), 0.0, 1.0);
}

}  // namespace quench
