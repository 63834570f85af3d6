// The built-in shapes on their own (waveform_shapes.hpp): H is the integral of g, solve_H its
// inverse, the curvature bound a true bound on |g''|, and the closed-form moments agree with
// brute force. References are GSL's adaptive quadrature called directly and central differences,
// independent of the shapes' own formulas.
#include <catch2/catch.hpp>

#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "quench/model/waveform.hpp"
#include "quench/model/waveform_shapes.hpp"
#include "compare.hpp"

using namespace quench;
using std::numbers::pi;

namespace {
// ∫_a^b f by GSL's QAG (21-point rule) on each piece between `cuts`, to 1e-13 relative.
double gsl_integral(const std::function<double(double)>& f, double a, double b, const std::vector<double>& cuts) {
  std::vector<double> pts{a};
  for (double c : cuts)
    if (c > a && c < b) pts.push_back(c);
  pts.push_back(b);
  gsl_integration_workspace* ws = gsl_integration_workspace_alloc(1000);
  gsl_function F{[](double x, void* p) { return (*static_cast<const std::function<double(double)>*>(p))(x); },
                 const_cast<std::function<double(double)>*>(&f)};
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    double value = 0.0, error = 0.0;
    gsl_integration_qag(&F, pts[i], pts[i + 1], 1e-15, 1e-13, 1000, GSL_INTEG_GAUSS21, ws, &value, &error);
    total += value;
  }
  gsl_integration_workspace_free(ws);
  return total;
}

std::vector<Waveform> all_shapes() {
  return {Waveform::sine(), Waveform::triangle(), Waveform::square(), Waveform::fourier({1.0, 0.3, -0.1, 0.02}),
          Waveform::square_series(16), Waveform::sampled({0.0, 0.6, 1.0, 1.0, 0.6, 0.0})};
}
}  // namespace

TEST_CASE("H is the integral of g on [0, tau] for every shape", "[waveform_shapes]") {
  for (const Waveform& w : all_shapes()) {
    const WaveformShape& s = w.shape();
    for (double tau : {0.3, 1.0, 0.5 * pi, 2.5, pi}) {
      const double ref = gsl_integral([&](double t) { return s.g_half(t); }, 0.0, tau, s.breakpoints());
      INFO(to_string(s.kind()) << " at tau = " << tau);
      CHECK(std::abs(s.H(tau) - ref) <= 1e-12 * std::max(1.0, std::abs(ref)));
    }
  }
}

TEST_CASE("the closed-form moments agree with brute force", "[waveform_shapes]") {
  for (const Waveform& w : all_shapes()) {
    const WaveformShape& s = w.shape();
    const WaveformMoments m = s.moments();
    // on [0, π] G = H − G_max (G(0) = −G_max, G(π) = G_max), so G_max = H(π)/2,
    // ⟨G²⟩ = (1/π)∫(H − G_max)² and rms² = (1/π)∫g² (the other half period mirrors this one)
    const double G_max = 0.5 * s.H(pi);
    const auto cuts = s.breakpoints();
    const double mean_G2 = gsl_integral([&](double t) { return std::pow(s.H(t) - G_max, 2); }, 0.0, pi, cuts) / pi;
    const double rms = std::sqrt(gsl_integral([&](double t) { return s.g_half(t) * s.g_half(t); }, 0.0, pi, cuts) / pi);
    double peak = 0.0;
    for (int i = 0; i <= 20000; ++i) peak = std::max(peak, std::abs(s.g_half(pi * i / 20000)));
    INFO(to_string(s.kind()));
    CHECK(test::close_rel(m.G_max, G_max, 1e-13));
    CHECK(test::close_rel(m.mean_G2, mean_G2, 1e-11));
    CHECK(test::close_rel(m.rms, rms, 1e-11));
    CHECK(m.peak >= peak * (1 - 1e-15));   // a scan can only miss the top
    CHECK(test::close_rel(m.peak, peak, 1e-6));  // 20001 nodes: within the scan's resolution
  }
}

TEST_CASE("curvature_bound bounds |g''| on every smooth piece", "[waveform_shapes]") {
  for (const Waveform& w : all_shapes()) {
    const WaveformShape& s = w.shape();
    std::vector<double> ends{0.0};
    for (double b : s.breakpoints()) ends.push_back(b);
    ends.push_back(pi);
    double largest = 0.0;
    const double h = 1e-4;
    for (std::size_t p = 0; p + 1 < ends.size(); ++p)
      for (int i = 1; i < 400; ++i) {
        const double t = ends[p] + (ends[p + 1] - ends[p]) * i / 400.0;
        if (t - h <= ends[p] || t + h >= ends[p + 1]) continue;
        largest = std::max(largest, std::abs(s.g_half(t + h) - 2 * s.g_half(t) + s.g_half(t - h)) / (h * h));
      }
    INFO(to_string(s.kind()) << ": |g''| reaches " << largest << ", bound " << s.curvature_bound());
    // central differences err by O(h^2 |g''''|) plus rounding O(eps/h^2) ~ 2e-8: far below 1e-6
    CHECK(largest <= s.curvature_bound() + 1e-6);
  }
}

TEST_CASE("Fourier H is accurate near tau = 0 (no cancellation)", "[waveform_shapes]") {
  const std::vector<double> b{1.0, 0.3, 0.1, 0.02};
  const Waveform w = Waveform::fourier(b);
  double sum_kb = 0.0;
  for (std::size_t j = 0; j < b.size(); ++j) sum_kb += (2.0 * static_cast<double>(j) + 1) * b[j];
  const double tau = 1e-7;  // H ≈ τ²/2 Σ k b_k with relative error O(τ²)
  CHECK(test::close_rel(w.H(tau), 0.5 * tau * tau * sum_kb, 1e-10));
}

TEST_CASE("recurrence-evaluated series matches direct sums at K = 128", "[waveform_shapes]") {
  std::vector<double> b(128);
  for (std::size_t j = 0; j < b.size(); ++j) b[j] = 1.0 / (2.0 * static_cast<double>(j) + 1);
  const Waveform w = Waveform::fourier(b);
  for (double t : {0.01, 0.5, 1.5, 3.0}) {
    double g = 0.0, H = 0.0;
    for (std::size_t j = 0; j < b.size(); ++j) {
      const double k = 2.0 * static_cast<double>(j) + 1;
      g += b[j] * std::sin(k * t);
      H += b[j] / k * (1.0 - std::cos(k * t));
    }
    CHECK(std::abs(w.g_half(t) - g) <= 1e-11);
    CHECK(std::abs(w.H(t) - H) <= 1e-11);
  }
}

TEST_CASE("solve_H inverts H for every shape", "[waveform_shapes]") {
  const Waveform ws[] = {Waveform::sine(), Waveform::triangle(), Waveform::square(), Waveform::fourier({1.0, 0.2}),
                         Waveform::square_series(16), Waveform::sampled({1.0, 0.8, 0.9, 0.8, 1.0})};
  for (const Waveform& w : ws) {
    const double top = w.shape().H(0.5 * pi);
    for (double f : {1e-12, 1e-6, 0.01, 0.3, 0.77, 1.0}) {
      const double h = f * top;
      const double tau = w.shape().solve_H(h);
      CHECK(tau >= 0.0);
      CHECK(tau <= 0.5 * pi + 1e-15);
      CHECK(std::abs(w.shape().H(tau) - h) <= 1e-13 * top + 1e-15 * h);
    }
  }
}

