#include "quench/core/roots.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <string>

#include "quench/core/error.hpp"

namespace quench {

void RootOptions::validate() const {
  require(std::isfinite(x_abs_tol) && x_abs_tol >= 0.0, "x_abs_tol", "must be a finite number >= 0, got " + format_number(x_abs_tol));
  require(std::isfinite(x_rel_tol) && x_rel_tol >= 0.0, "x_rel_tol", "must be a finite number >= 0, got " + format_number(x_rel_tol));
  require(x_abs_tol > 0.0 || x_rel_tol > 0.0, "x_abs_tol", "x_abs_tol and x_rel_tol cannot both be 0");
  require(max_iterations >= 1, "max_iterations", "must be >= 1, got " + std::to_string(max_iterations));
}

namespace {
double root_trampoline(double x, void* params) { return (*static_cast<const std::function<double(double)>*>(params))(x); }
}  // namespace

RootResult find_root(const std::function<double(double)>& f, double lo, double hi, const RootOptions& options) {
  require(lo <= hi, "find_root", "needs lo <= hi");
  const double f_lo = f(lo), f_hi = f(hi);
  require(std::isfinite(f_lo) && std::isfinite(f_hi), "find_root", "function is not finite at the bracket ends");
  RootResult result;
  if (f_lo == 0.0 || f_hi == 0.0) {
    result.root = f_lo == 0.0 ? lo : hi;
    return result;
  }
  require(std::signbit(f_lo) != std::signbit(f_hi), "find_root", "bracket does not contain a sign change");
  gsl_function F{&root_trampoline, const_cast<std::function<double(double)>*>(&f)};
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(s, &F, lo, hi);
  result.root = 0.5 * (lo + hi);
  result.termination = RootTermination::max_iterations;
  for (result.iterations = 1; result.iterations <= options.max_iterations; ++result.iterations) {
    if (const int code = gsl_root_fsolver_iterate(s); code != GSL_SUCCESS) {
      result.termination = RootTermination::failed;
      result.message = "Brent step " + std::to_string(result.iterations) + " failed (" + gsl_strerror(code) +
                       ") in the bracket [" + format_number(gsl_root_fsolver_x_lower(s), 17) + ", " +
                       format_number(gsl_root_fsolver_x_upper(s), 17) + "]";
      break;
    }
    result.root = gsl_root_fsolver_root(s);
    const double a = gsl_root_fsolver_x_lower(s), b = gsl_root_fsolver_x_upper(s);
    if (gsl_root_test_interval(a, b, options.x_abs_tol, options.x_rel_tol) == GSL_SUCCESS) {
      result.termination = RootTermination::converged;
      break;
    }
  }
  if (result.termination == RootTermination::max_iterations) {
    result.iterations = options.max_iterations;
    result.message = "max_iterations (" + std::to_string(options.max_iterations) + ") reached with the bracket [" +
                     format_number(gsl_root_fsolver_x_lower(s), 17) + ", " +
                     format_number(gsl_root_fsolver_x_upper(s), 17) + "] still wider than the tolerance";
  }
  gsl_root_fsolver_free(s);
  return result;
}

std::string RootResult::brief_report() const {
  return brief_line("brent", termination,
                    message.empty() ? "root " + format_number(root, 17) + " after " + std::to_string(iterations) +
                                          " iterations"
                                    : message);
}

std::string FirstCrossing::brief_report() const {
  std::string what = message;
  if (what.empty())
    what = (t ? "t = " + format_number(*t, 17) : std::string("f <= 0 throughout")) + " after " +
           std::to_string(evaluations) + " evaluations";
  return brief_line("first crossing", termination, what);
}

FirstCrossing first_positive(const std::function<double(double)>& f, double a, double b, double curvature,
                             double x_tol, double root_tol, int max_evaluations) {
  require(a <= b, "first_positive", "needs a <= b");
  require(curvature >= 0.0 && std::isfinite(curvature), "curvature", "must be finite and >= 0");
  require(x_tol > 0.0, "x_tol", "must be > 0");
  FirstCrossing out;
  auto eval = [&](double t) {
    ++out.evaluations;
    const double v = f(t);
    // the message is formatted only on failure: this runs at every evaluation of the stick search
    if (!std::isfinite(v)) require(false, "first_positive", "function is not finite at t = " + format_number(t, 17));
    return v;
  };
  double fa = eval(a);
  if (fa > 0.0) {
    out.t = a;
    out.termination = CrossingTermination::found;
    return out;
  }
  // the largest step the bulge bound can clear from a (f falling), at least x_tol
  const auto reach = [&](double fp) {
    return curvature > 0.0 ? std::max(x_tol, std::sqrt(8.0 * -fp / curvature)) : HUGE_VAL;
  };
  double h = std::min(b - a, reach(fa));
  while (a < b) {
    if (out.evaluations >= max_evaluations) {
      out.termination = CrossingTermination::max_evaluations;
      out.message = "max_evaluations (" + std::to_string(max_evaluations) + ") reached with [" +
                    format_number(a, 17) + ", " + format_number(b, 17) + "] still to clear";
      return out;
    }
    const double c = h >= b - a ? b : a + h;
    const double w = c - a;
    const double fc = eval(c);
    if (fc > 0.0) {
      // one root in (a, c] when f rises throughout; a bracket narrower than x_tol is within
      // x_tol of the first root whatever it holds
      if (fc - fa > curvature * w * w || w <= x_tol) {
        RootOptions ro;
        ro.x_abs_tol = root_tol > 0.0 ? root_tol : x_tol;
        ro.x_rel_tol = 0.0;
        out.t = find_root(f, a, c, ro).root;
        out.termination = CrossingTermination::found;
        return out;
      }
      h = 0.5 * w;
      continue;
    }
    if (std::max(fa, fc) + 0.125 * curvature * w * w <= 0.0 || w <= x_tol) {  // cleared
      a = c;
      fa = fc;
      h = std::min(2.0 * w, reach(fa));
      continue;
    }
    h = 0.5 * w;
  }
  return out;
}

}  // namespace quench
