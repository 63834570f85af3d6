#include "quench/core/quadrature.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_min.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "quench/core/error.hpp"

namespace quench {

namespace {

struct WorkspaceDeleter {
  void operator()(gsl_integration_workspace* w) const { gsl_integration_workspace_free(w); }
};

// One workspace per thread, grown on demand: QAG is called in hot loops. A per-thread scratch
// cache, not shared state: no two threads touch one workspace, every call overwrites what it
// uses, and no result depends on what an earlier call left there.
gsl_integration_workspace* workspace(std::size_t n) {
  thread_local std::unique_ptr<gsl_integration_workspace, WorkspaceDeleter> ws;
  thread_local std::size_t size = 0;
  if (size < n) {
    ws.reset(gsl_integration_workspace_alloc(n));
    size = n;
  }
  return ws.get();
}

double quadrature_trampoline(double x, void* params) {
  const auto* f = static_cast<const std::function<double(double)>*>(params);
  return (*f)(x);
}

}  // namespace

void QuadratureOptions::validate() const {
  require(std::isfinite(abs_tol) && abs_tol >= 0.0, "abs_tol", "must be a finite number >= 0, got " + format_number(abs_tol));
  require(std::isfinite(rel_tol) && rel_tol >= 0.0 && rel_tol < 1.0, "rel_tol",
          "must be in [0, 1), got " + format_number(rel_tol));
  require(max_subintervals >= 1, "max_subintervals", "must be >= 1, got " + std::to_string(max_subintervals));
}

QuadratureResult integrate(const std::function<double(double)>& f, double a, double b,
                           const QuadratureOptions& options) {
  require(a <= b, "quadrature", "interval must have a <= b");
  require(options.max_subintervals >= 1, "max_subintervals", "must be >= 1");
  QuadratureResult result;
  if (a == b) return result;
  int calls = 0;
  std::function<double(double)> counted = [&](double x) {
    ++calls;
    return f(x);
  };
  gsl_function F{&quadrature_trampoline, &counted};
  const auto n = static_cast<std::size_t>(options.max_subintervals);
  const int status = gsl_integration_qag(&F, a, b, options.abs_tol, options.rel_tol, n, GSL_INTEG_GAUSS21,
                                         workspace(n), &result.value, &result.abs_error);
  result.evaluations = calls;
  if (status != GSL_SUCCESS) {
    result.termination = QuadratureTermination::tolerance_not_reached;
    result.message = "GSL QAG stopped (" + std::string(gsl_strerror(status)) + ") with error estimate " +
                     format_number(result.abs_error, 3) + " against the tolerance max(abs_tol " +
                     format_number(options.abs_tol, 3) + ", rel_tol " + format_number(options.rel_tol, 3) +
                     " x |value|) = " +
                     format_number(std::max(options.abs_tol, options.rel_tol * std::abs(result.value)), 3) +
                     ", max_subintervals " + std::to_string(options.max_subintervals);
  }
  return result;
}

QuadratureResult integrate_pieces(const std::function<double(double)>& f, std::span<const double> points,
                                  const QuadratureOptions& options) {
  QuadratureResult total;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    if (!(points[i + 1] > points[i])) continue;
    const QuadratureResult piece = integrate(f, points[i], points[i + 1], options);
    total.value += piece.value;
    total.abs_error += piece.abs_error;
    total.evaluations += piece.evaluations;
    if (piece.termination != QuadratureTermination::converged) {
      total.termination = piece.termination;
      total.message = "on [" + format_number(points[i], 12) + ", " + format_number(points[i + 1], 12) +
                      "]: " + piece.message;
    }
  }
  return total;
}

std::string QuadratureResult::brief_report() const {
  return brief_line("quadrature", termination,
                    message.empty() ? "error estimate " + format_number(abs_error, 3) + " after " +
                                          std::to_string(evaluations) + " evaluations"
                                    : message);
}

GaussLegendreRule gauss_legendre(int n) {
  require(n >= 1 && n <= 1024, "gauss_legendre", "node count must be in 1..1024");
  gsl_integration_glfixed_table* table = gsl_integration_glfixed_table_alloc(static_cast<std::size_t>(n));
  GaussLegendreRule rule;
  rule.nodes.resize(static_cast<std::size_t>(n));
  rule.weights.resize(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i)
    gsl_integration_glfixed_point(-1.0, 1.0, i, &rule.nodes[i], &rule.weights[i], table);
  gsl_integration_glfixed_table_free(table);
  return rule;
}

Extremum find_extremum(const std::function<double(double)>& f, double a, double b, bool maximize,
                       int scan_points) {
  require(b > a && scan_points >= 3, "find_extremum", "needs b > a and >= 3 scan points");
  const double sign = maximize ? -1.0 : 1.0;  // minimise sign·f
  const double h = (b - a) / (scan_points - 1);
  int best = 0;
  double best_value = sign * f(a);
  for (int i = 1; i < scan_points; ++i) {
    const double v = sign * f(a + i * h);
    if (v < best_value) {
      best_value = v;
      best = i;
    }
  }
  Extremum out{a + best * h, sign * best_value};
  if (best == 0 || best == scan_points - 1) return out;  // at an end of the interval
  // Golden-section/Brent refinement in the bracket around the best node.
  std::function<double(double)> objective = [&](double t) { return sign * f(t); };
  gsl_function F{&quadrature_trampoline, &objective};
  gsl_min_fminimizer* m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
  const double lo = a + (best - 1) * h, hi = a + (best + 1) * h;
  if (gsl_min_fminimizer_set_with_values(m, &F, out.t, best_value, lo, sign * f(lo), hi, sign * f(hi)) == GSL_SUCCESS) {
    for (int it = 0; it < 100; ++it) {
      if (gsl_min_fminimizer_iterate(m) != GSL_SUCCESS) break;
      const double x_lo = gsl_min_fminimizer_x_lower(m), x_hi = gsl_min_fminimizer_x_upper(m);
      if (gsl_min_test_interval(x_lo, x_hi, 1e-15, 1e-13) == GSL_SUCCESS) break;
    }
    const double fx = gsl_min_fminimizer_f_minimum(m);
    if (fx <= best_value) out = {gsl_min_fminimizer_x_minimum(m), sign * fx};
  }
  gsl_min_fminimizer_free(m);
  return out;
}

}  // namespace quench
