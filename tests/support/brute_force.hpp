#pragma once
// Brute-force references for the averaging tests, independent of the kernels: the full-period
// average (13) over [0, 2π] of μ(v + a_T G(τ)) built from Waveform::G only, with the sign changes
// of u located by a dense scan and bisection (not by H or solve_H).
#include <cmath>
#include <numbers>
#include <vector>

#include "quench/model/friction.hpp"
#include "quench/core/quadrature.hpp"
#include "quench/model/waveform.hpp"

namespace quench::test {

struct BruteAverage {
  double value = 0.0;
  double slope = 0.0;
};

inline BruteAverage brute_average(const FrictionLaw& law, const Waveform& w, double a, double v) {
  using std::numbers::pi;
  auto u = [&](double t) { return v + a * w.G(t); };
  std::vector<double> pts{0.0};
  for (double b : w.shape().breakpoints()) {
    pts.push_back(b);
    pts.push_back(2 * pi - b);
  }
  pts.push_back(pi);
  // 256 uniform pieces: no single Gauss–Kronrod rule spans more than a fraction of a period of
  // any harmonic up to 127 (a rule spanning many periods can agree with its own error estimate
  // and still be wrong).
  for (int i = 1; i < 256; ++i) pts.push_back(2 * pi * i / 256);
  std::vector<double> crossings;
  const int n = 8192;
  for (int i = 0; i < n; ++i) {
    double lo = 2 * pi * i / n, hi = 2 * pi * (i + 1) / n;
    if ((u(lo) < 0.0) == (u(hi) < 0.0)) continue;
    for (int it = 0; it < 200 && hi - lo > 1e-16; ++it) {
      const double mid = 0.5 * (lo + hi);
      ((u(mid) < 0.0) == (u(lo) < 0.0) ? lo : hi) = mid;
    }
    crossings.push_back(0.5 * (lo + hi));
  }
  for (double c : crossings) pts.push_back(c);
  pts.push_back(2 * pi);
  std::sort(pts.begin(), pts.end());
  QuadratureOptions q;
  q.rel_tol = 1e-13;
  q.abs_tol = 1e-16;
  BruteAverage r;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double a0 = pts[i], b0 = pts[i + 1];
    if (!(b0 > a0)) continue;
    const double sgn = u(0.5 * (a0 + b0)) < 0.0 ? -1.0 : 1.0;  // one sign per piece
    r.value += integrate([&](double t) { return sgn * law.mu_plus(std::abs(u(t))); }, a0, b0, q).value;
    r.slope += integrate([&](double t) { return law.dmu_plus(std::abs(u(t))); }, a0, b0, q).value;
  }
  r.value /= 2 * pi;
  r.slope /= 2 * pi;
  for (double c : crossings) r.slope += 2.0 * law.static_level() / (a * std::abs(w.g(c))) / (2 * pi);
  return r;
}

}  // namespace quench::test
