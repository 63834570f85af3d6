#include "quench/averaging/stability.hpp"

#include <algorithm>
#include <cmath>

#include "quench/core/error.hpp"
#include "quench/core/summary.hpp"

namespace quench {

void StabilityOptions::validate() const {
  require(scan_points >= 8, "scan_points", "must be >= 8, got " + std::to_string(scan_points));
  require(area_rel_tol > 0.0 && area_rel_tol < 1.0, "area_rel_tol", "must be in (0, 1), got " + format_number(area_rel_tol));
  roots.validate();
  averaging.validate();
}

void SystemParams::validate() const {
  require_nonnegative(zeta, "zeta");
  require_positive(F, "F");
}

void Window::validate() const {
  require_nonnegative(a_lo, "a_T_range[0]");
  require_finite(a_hi, "a_T_range[1]");
  require_finite(v_lo, "v0_range[0]");
  require_finite(v_hi, "v0_range[1]");
  require(a_hi > a_lo, "a_T_range", "needs lo < hi");
  require(v_hi > v_lo, "v0_range", "needs lo < hi");
}

double StabilityMap::cell_area() const {
  if (a_T.size() < 2 || v0.size() < 2) return 0.0;
  return (a_T[1] - a_T[0]) * (v0[1] - v0[0]);
}

std::vector<double> cell_centres(double lo, double hi, int n) {
  require(n >= 1, "cells", "must be >= 1");
  std::vector<double> c(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) c[static_cast<std::size_t>(i)] = lo + (hi - lo) * (i + 0.5) / n;
  return c;
}

StabilityProblem::StabilityProblem(const FrictionLaw& law, const Waveform& waveform, const SystemParams& system,
                                   const StabilityOptions& options)
    : law_(&law), waveform_(waveform), system_(system), options_(options) {
  system_.validate();
  require(options_.scan_points >= 8 && options_.scan_points <= 1000000, "scan_points", "must be in 8..1000000");
  require(options_.area_rel_tol > 0.0 && options_.area_rel_tol < 1.0, "area_rel_tol", "must be in (0, 1)");
}

double StabilityProblem::damping(double a_T, double v0) const {
  const EffectiveFriction ef(*law_, waveform_, a_T, options_.averaging);
  return 2.0 * system_.zeta + system_.F * ef.slope(v0);
}

std::vector<Interval> StabilityProblem::negative_intervals(const std::function<double(double)>& D,
                                                           std::vector<double> cuts,
                                                           std::optional<double> separate_at) const {
  // cuts: sorted piece ends; the first and last are the range ends, the inner ones are points
  // where D may jump (evaluated just inside each piece so each side's limit is used).
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  std::vector<Interval> out;
  auto add = [&](double lo, double hi) {
    if (!out.empty() && out.back().hi == lo && lo != separate_at) out.back().hi = hi;  // continues across a cut
    else out.push_back({lo, hi});
  };
  const int n = options_.scan_points;
  for (std::size_t piece = 0; piece + 1 < cuts.size(); ++piece) {
    const double c0 = cuts[piece], c1 = cuts[piece + 1];
    const double nudge = 1e-12 * std::max({std::abs(c0), std::abs(c1), c1 - c0});
    const double lo = piece == 0 && c0 != separate_at ? c0 : c0 + nudge;
    const double hi = piece + 2 == cuts.size() && c1 != separate_at ? c1 : c1 - nudge;
    if (!(hi > lo)) continue;
    double x_prev = lo, d_prev = D(lo);
    double start = d_prev < 0.0 ? c0 : 0.0;
    bool inside = d_prev < 0.0;
    for (int i = 1; i < n; ++i) {
      const double x = i + 1 == n ? hi : lo + (hi - lo) * i / (n - 1);
      const double d = D(x);
      if ((d < 0.0) != inside) {
        const double root = find_root(D, x_prev, x, options_.roots).root;
        if (inside) add(start, root);
        else start = root;
        inside = !inside;
      }
      x_prev = x;
      d_prev = d;
    }
    if (inside) add(start, c1);
  }
  return out;
}

std::vector<Interval> StabilityProblem::unstable_v0(double a_T, double v_lo, double v_hi) const {
  require_nonnegative(a_T, "a_T");
  require_finite(v_lo, "v0_range[0]");
  require_finite(v_hi, "v0_range[1]");
  require(v_hi > v_lo, "v0_range", "needs lo < hi");
  const EffectiveFriction ef(*law_, waveform_, a_T, options_.averaging);
  auto D = [&](double v) { return 2.0 * system_.zeta + system_.F * ef.slope(v); };
  std::vector<double> cuts{v_lo, v_hi};
  const double edge = a_T * waveform_.G_max();
  for (double c : {0.0, edge, -edge})
    if (c > v_lo && c < v_hi) cuts.push_back(c);
  // v0 = 0 without dither is not sliding: evaluated only beside it, never merged across it.
  return negative_intervals(D, cuts, a_T == 0.0 ? std::optional<double>(0.0) : std::nullopt);
}

std::vector<Interval> StabilityProblem::unstable_a_T(double v0, double a_lo, double a_hi) const {
  require_finite(v0, "v0");
  require_nonnegative(a_lo, "a_T_range[0]");
  require_finite(a_hi, "a_T_range[1]");  // an infinite search range has no finite cut points
  require(a_hi > a_lo, "a_T_range", "needs lo < hi");
  auto D = [&](double a) { return damping(a, v0); };
  std::vector<double> cuts{a_lo, a_hi};
  const double edge = std::abs(v0) / waveform_.G_max();
  if (edge > a_lo && edge < a_hi) cuts.push_back(edge);
  return negative_intervals(D, cuts, v0 == 0.0 ? std::optional<double>(0.0) : std::nullopt);
}

AreaResult StabilityProblem::unstable_area(const Window& window) const {
  window.validate();
  AreaResult r;
  auto length = [&](double a) {
    ++r.evaluations;
    double total = 0.0;
    for (const Interval& i : unstable_v0(a, window.v_lo, window.v_hi)) total += i.length();
    return total;
  };
  QuadratureOptions q;
  q.rel_tol = options_.area_rel_tol;
  q.abs_tol = 1e-14 * (window.a_hi - window.a_lo) * (window.v_hi - window.v_lo);
  q.max_subintervals = 200;
  const QuadratureResult res = integrate(length, window.a_lo, window.a_hi, q);
  r.area = res.value;
  r.abs_error = res.abs_error;
  r.termination = res.termination;
  r.message = res.message;
  return r;
}

std::string AreaResult::brief_report() const {
  return brief_line("unstable area", termination,
                    message.empty() ? "area " + format_number(area, 10) + ", error estimate " + format_number(abs_error, 3)
                                    : message);
}

StabilityMap StabilityProblem::map(const Window& window, int n_a, int n_v, const ProgressCallback& progress) const {
  window.validate();
  require(n_a >= 1 && n_v >= 1, "cells", "must be >= 1");
  StabilityMap m;
  m.a_T = cell_centres(window.a_lo, window.a_hi, n_a);
  m.v0 = cell_centres(window.v_lo, window.v_hi, n_v);
  m.D.resize(m.a_T.size() * m.v0.size());
  std::size_t unstable = 0;
  for (std::size_t i = 0; i < m.a_T.size(); ++i) {
    const EffectiveFriction ef(*law_, waveform_, m.a_T[i], options_.averaging);  // one column set-up
    for (std::size_t j = 0; j < m.v0.size(); ++j) {
      const double D = 2.0 * system_.zeta + system_.F * ef.slope(m.v0[j]);
      m.D[i * m.v0.size() + j] = D;
      unstable += D < 0.0 ? 1 : 0;
    }
    if (progress) progress(i + 1, m.a_T.size());
  }
  m.unstable_fraction = static_cast<double>(unstable) / static_cast<double>(m.D.size());
  return m;
}

}  // namespace quench
