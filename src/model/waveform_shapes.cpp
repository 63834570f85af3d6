#include "quench/model/waveform_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "quench/core/error.hpp"

namespace quench {

using std::numbers::pi;

// ---- sine ------------------------------------------------------------------------------------
double SineShape::g_half(double t) const { return std::sin(t); }
double SineShape::H(double tau) const {
  const double s = std::sin(0.5 * tau);
  return 2.0 * s * s;
}
double SineShape::solve_H(double h) const { return 2.0 * std::asin(std::sqrt(std::clamp(0.5 * h, 0.0, 1.0))); }
WaveformMoments SineShape::moments() const { return {1.0, 0.5, 1.0, std::sqrt(0.5)}; }

// ---- triangle --------------------------------------------------------------------------------
double TriangleShape::g_half(double t) const { return t <= 0.5 * pi ? 2.0 * t / pi : 2.0 * (pi - t) / pi; }
double TriangleShape::H(double tau) const {
  if (tau <= 0.5 * pi) return tau * tau / pi;
  const double r = pi - tau;  // measured from π so H stays exact near π too
  return 0.5 * pi - r * r / pi;
}
std::vector<double> TriangleShape::breakpoints() const { return {0.5 * pi}; }
double TriangleShape::solve_H(double h) const {
  if (h <= 0.25 * pi) return std::sqrt(pi * std::max(h, 0.0));
  return pi - std::sqrt(pi * std::max(0.5 * pi - h, 0.0));
}
WaveformMoments TriangleShape::moments() const { return {0.25 * pi, pi * pi / 30.0, 1.0, 1.0 / std::sqrt(3.0)}; }

// ---- square ----------------------------------------------------------------------------------
WaveformMoments SquareShape::moments() const { return {0.5 * pi, pi * pi / 12.0, 1.0, 1.0}; }

// ---- Fourier series --------------------------------------------------------------------------
namespace {
constexpr std::size_t kTableIntervals = 128;
}

FourierShape::FourierShape(std::vector<double> b) : b_(std::move(b)) {
  require(!b_.empty(), "b", "a Fourier waveform needs at least one coefficient");
  for (std::size_t j = 0; j < b_.size(); ++j) require_finite(b_[j], "b[" + std::to_string(j) + "]");
  table_H_.resize(kTableIntervals + 1);
  table_g_.resize(kTableIntervals + 1);
  for (std::size_t i = 0; i <= kTableIntervals; ++i) {
    const double t = 0.5 * pi * static_cast<double>(i) / static_cast<double>(kTableIntervals);
    table_H_[i] = H(t);
    table_g_[i] = g_half(t);
  }
}

std::pair<double, double> FourierShape::H_and_g(double tau) const {
  // x = τ/2: H = Σ (2b_k/k) sin²(kx), g = Σ b_k sin(2kx) = Σ 2 b_k sin(kx) cos(kx), with
  // sin(kx) and cos(kx) by the same three-term recurrence.
  const double x = 0.5 * tau;
  const double s1 = std::sin(x), c1 = std::cos(x);
  const double c2 = 2.0 * (c1 * c1 - s1 * s1);  // 2 cos 2x
  double sp = -s1, s = s1, cp = c1, c = c1, H = 0.0, g = 0.0;
  for (std::size_t j = 0; j < b_.size(); ++j) {
    H += 2.0 * b_[j] / static_cast<double>(2 * j + 1) * s * s;
    g += 2.0 * b_[j] * s * c;
    const double sn = c2 * s - sp, cn = c2 * c - cp;
    sp = s;
    s = sn;
    cp = c;
    c = cn;
  }
  return {H, g};
}

double FourierShape::solve_H(double h) const {
  if (h <= 0.0) return 0.0;
  if (h >= table_H_.back()) return 0.5 * pi;
  const double step = 0.5 * pi / static_cast<double>(kTableIntervals);
  // The table is increasing wherever assumption 5 holds; upper_bound finds the bracket.
  const auto it = std::upper_bound(table_H_.begin(), table_H_.end(), h);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - table_H_.begin() - 1, 0)),
                                              kTableIntervals - 1);
  double lo = step * static_cast<double>(i), hi = lo + step;
  const double H0 = table_H_[i], H1 = table_H_[i + 1];
  // Initial guess: inverse cubic Hermite (τ as a function of H, slopes 1/g) where g > 0 at both
  // ends, else the local quadratic H ≈ cτ² (g(0) = 0 for a series). Error ~1e-8, so one or two
  // Newton steps reach rounding.
  double tau;
  const double g0 = table_g_[i], g1 = table_g_[i + 1], dH = H1 - H0;
  if (g0 > 0.0 && g1 > 0.0 && dH > 0.0) {
    const double s = (h - H0) / dH, s2 = s * s, s3 = s2 * s;
    tau = (2 * s3 - 3 * s2 + 1) * lo + (s3 - 2 * s2 + s) * dH / g0 + (-2 * s3 + 3 * s2) * hi + (s3 - s2) * dH / g1;
  } else {
    tau = i == 0 ? hi * std::sqrt(h / H1) : lo + step * (h - H0) / dH;
  }
  tau = std::clamp(tau, lo, hi);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const auto [Hv, g] = H_and_g(tau);
    const double r = Hv - h;
    if (r > 0.0) hi = tau; else lo = tau;
    double next = g > 0.0 ? tau - r / g : 0.5 * (lo + hi);
    if (!(next >= lo && next <= hi)) next = 0.5 * (lo + hi);  // safeguard: bisect
    // Quadratic convergence: once a Newton step is below 1e-9 τ, the step just taken leaves an
    // error ~ (step/τ)² τ below rounding, so return it without another evaluation.
    if (std::abs(next - tau) <= 1e-9 * tau || hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * hi)
      return next;
    tau = next;
  }
  return tau;
}

namespace {
// Σ_j c_j sin((2j+1)x) by the recurrence s_{k+2} = 2cos(2x) s_k − s_{k−2}, s_{−1} = −sin x.
// Written by hand: it is the hot inner loop of every structured kernel, and no library offers it.
template <class Term>
double odd_sine_sum(double x, std::size_t n, Term term) {
  const double s1 = std::sin(x);
  const double c = 2.0 * std::cos(2.0 * x);
  double prev = -s1, cur = s1, sum = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    sum += term(j, cur);
    const double next = c * cur - prev;
    prev = cur;
    cur = next;
  }
  return sum;
}
}  // namespace

double FourierShape::g_half(double t) const {
  return odd_sine_sum(t, b_.size(), [&](std::size_t j, double s) { return b_[j] * s; });
}
double FourierShape::H(double tau) const {
  return odd_sine_sum(0.5 * tau, b_.size(),
                      [&](std::size_t j, double s) { return 2.0 * b_[j] / static_cast<double>(2 * j + 1) * s * s; });
}
double FourierShape::dg(double t) const {
  double sum = 0.0;
  for (std::size_t j = 0; j < b_.size(); ++j) {
    const double k = static_cast<double>(2 * j + 1);
    sum += k * b_[j] * std::cos(k * t);
  }
  return sum;
}
double FourierShape::curvature_bound() const {
  double sum = 0.0;
  for (std::size_t j = 0; j < b_.size(); ++j) {
    const double k = static_cast<double>(2 * j + 1);
    sum += k * k * std::abs(b_[j]);
  }
  return sum;
}
WaveformMoments FourierShape::moments() const {
  WaveformMoments m;
  double sum_b2 = 0.0;
  for (std::size_t j = 0; j < b_.size(); ++j) {
    const double k = static_cast<double>(2 * j + 1);
    m.G_max += b_[j] / k;                        // (38)
    m.mean_G2 += 0.5 * (b_[j] / k) * (b_[j] / k);  // (39)
    sum_b2 += b_[j] * b_[j];
  }
  m.rms = std::sqrt(0.5 * sum_b2);  // (40)
  m.peak = numerical_peak();
  return m;
}

// ---- sampled ---------------------------------------------------------------------------------
SampledShape::SampledShape(std::vector<double> y) : y_(std::move(y)) {
  require(y_.size() >= 2, "samples", "a sampled waveform needs at least 2 samples over [0, pi]");
  for (std::size_t i = 0; i < y_.size(); ++i) require_finite(y_[i], "samples[" + std::to_string(i) + "]");
  step_ = pi / static_cast<double>(y_.size() - 1);
  prefix_.assign(y_.size(), 0.0);
  for (std::size_t i = 0; i + 1 < y_.size(); ++i) prefix_[i + 1] = prefix_[i] + 0.5 * step_ * (y_[i] + y_[i + 1]);
}
std::size_t SampledShape::segment(double t) const {
  const double s = std::clamp(t / step_, 0.0, static_cast<double>(y_.size() - 1));
  return std::min(static_cast<std::size_t>(s), y_.size() - 2);
}
double SampledShape::g_half(double t) const {
  const std::size_t i = segment(t);
  const double s = t - static_cast<double>(i) * step_;
  return y_[i] + (y_[i + 1] - y_[i]) * s / step_;
}
double SampledShape::H(double tau) const {
  const std::size_t i = segment(tau);
  const double s = tau - static_cast<double>(i) * step_;
  return prefix_[i] + y_[i] * s + 0.5 * (y_[i + 1] - y_[i]) * s * s / step_;
}
std::vector<double> SampledShape::breakpoints() const {
  std::vector<double> out;
  for (std::size_t i = 1; i + 1 < y_.size(); ++i) out.push_back(static_cast<double>(i) * step_);
  return out;
}
double SampledShape::solve_H(double h) const {
  // Segment by binary search on the (increasing) prefix sums, then the segment's quadratic in
  // its stable form s = 2r / (y_i + sqrt(y_i² + 2 d r / step)).
  const auto it = std::upper_bound(prefix_.begin(), prefix_.end(), h);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - prefix_.begin() - 1, 0)),
                                              y_.size() - 2);
  const double r = h - prefix_[i];
  const double d = y_[i + 1] - y_[i];
  const double disc = std::max(y_[i] * y_[i] + 2.0 * d * r / step_, 0.0);
  const double denom = y_[i] + std::sqrt(disc);
  const double s = denom > 0.0 ? 2.0 * r / denom : 0.0;
  return static_cast<double>(i) * step_ + std::clamp(s, 0.0, step_);
}
WaveformMoments SampledShape::moments() const {
  // Exact for the interpolant: g² is quadratic per segment; (H − G_max)² is quartic, so the
  // 3-point Gauss–Legendre rule per segment is exact.
  WaveformMoments m;
  m.G_max = 0.5 * prefix_.back();
  double int_g2 = 0.0, int_G2 = 0.0;
  const double x3 = std::sqrt(0.6);
  const double nodes[3] = {-x3, 0.0, x3};
  const double weights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  for (std::size_t i = 0; i + 1 < y_.size(); ++i) {
    int_g2 += step_ * (y_[i] * y_[i] + y_[i] * y_[i + 1] + y_[i + 1] * y_[i + 1]) / 3.0;
    for (int q = 0; q < 3; ++q) {
      const double t = (static_cast<double>(i) + 0.5 * (1.0 + nodes[q])) * step_;
      const double G = H(t) - m.G_max;
      int_G2 += 0.5 * step_ * weights[q] * G * G;
    }
    m.peak = std::max({m.peak, std::abs(y_[i]), std::abs(y_[i + 1])});
  }
  m.mean_G2 = int_G2 / pi;
  m.rms = std::sqrt(int_g2 / pi);
  return m;
}

}  // namespace quench
