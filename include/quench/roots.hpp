#pragma once
// Bracketed scalar root finding on top of GSL's Brent solver, with an iteration bound and a status.
#include <functional>

namespace quench {

struct RootOptions {
  double x_abs_tol = 1e-14;  ///< stop when the bracket is narrower than abs + rel·|x|
  double x_rel_tol = 1e-13;
  int max_iterations = 200;  ///< iteration bound; Brent needs ~50 for 1e-13 from a unit bracket
};

struct RootResult {
  double root = 0.0;
  int iterations = 0;
  bool converged = false;  ///< false if the iteration bound was hit (root is then the bracket midpoint)
};

/// Root of f in [lo, hi]; requires f(lo)·f(hi) ≤ 0 (throws InputError otherwise).
RootResult find_root(const std::function<double(double)>& f, double lo, double hi, const RootOptions& options = {});

}  // namespace quench
