#include "quench/roots.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cmath>

#include "gsl_guard.hpp"
#include "quench/error.hpp"

namespace quench {

namespace {
double trampoline(double x, void* params) { return (*static_cast<const std::function<double(double)>*>(params))(x); }
}  // namespace

RootResult find_root(const std::function<double(double)>& f, double lo, double hi, const RootOptions& options) {
  detail::disable_gsl_abort();
  require(lo <= hi, "find_root", "needs lo <= hi");
  const double f_lo = f(lo), f_hi = f(hi);
  require(std::isfinite(f_lo) && std::isfinite(f_hi), "find_root", "function is not finite at the bracket ends");
  RootResult result;
  if (f_lo == 0.0 || f_hi == 0.0) {
    result.root = f_lo == 0.0 ? lo : hi;
    result.converged = true;
    return result;
  }
  require(std::signbit(f_lo) != std::signbit(f_hi), "find_root", "bracket does not contain a sign change");
  gsl_function F{&trampoline, const_cast<std::function<double(double)>*>(&f)};
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(s, &F, lo, hi);
  result.root = 0.5 * (lo + hi);
  for (result.iterations = 1; result.iterations <= options.max_iterations; ++result.iterations) {
    if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS) break;
    result.root = gsl_root_fsolver_root(s);
    const double a = gsl_root_fsolver_x_lower(s), b = gsl_root_fsolver_x_upper(s);
    if (gsl_root_test_interval(a, b, options.x_abs_tol, options.x_rel_tol) == GSL_SUCCESS) {
      result.converged = true;
      break;
    }
  }
  gsl_root_fsolver_free(s);
  return result;
}

}  // namespace quench
