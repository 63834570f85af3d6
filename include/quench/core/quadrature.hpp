#pragma once
// Thin wrappers around GSL's adaptive Gauss–Kronrod quadrature (QAG) and its fixed
// Gauss–Legendre tables, returning the tolerance asked, the error estimate achieved and a status
// instead of calling GSL's abort-on-error handler.
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "quench/core/summary.hpp"
#include "quench/core/vocabulary.hpp"

namespace quench {

/// How QAG ended (QuadratureResult::termination).
enum class QuadratureTermination {
  converged,              ///< error estimate within the tolerance
  /// GSL stopped before the tolerance (round-off detected, subdivision limit, a non-integrable
  /// singularity); the value is its best and the message says which
  tolerance_not_reached,
};
template <>
struct EnumNames<QuadratureTermination> {
  static constexpr std::array<std::pair<QuadratureTermination, std::string_view>, 2> table{
      {{QuadratureTermination::converged, "converged"},
       {QuadratureTermination::tolerance_not_reached, "tolerance_not_reached"}}};
};

struct QuadratureOptions {
  double abs_tol = 1e-15;      ///< absolute tolerance on the integral, ≥ 0
  double rel_tol = 1e-13;      ///< relative tolerance, ≥ 0 (GSL needs ≥ 50 eps unless abs_tol > 0)
  int max_subintervals = 400;  ///< bound on GSL's bisections (iteration bound), ≥ 1
  /// InputError naming the field for a tolerance that is negative, not finite or (rel_tol) ≥ 1,
  /// or max_subintervals < 1.
  void validate() const;
};

/// A quadrature's answer and how it ended (the Summary contract of summary.hpp).
struct QuadratureResult {
  double value = 0.0;
  double abs_error = 0.0;  ///< GSL's error estimate
  int evaluations = 0;     ///< integrand calls
  QuadratureTermination termination = QuadratureTermination::converged;
  /// Empty when converged (integrate runs in hot loops); otherwise GSL's reason, the error
  /// estimate against the tolerance asked, and for integrate_pieces the piece it happened on.
  std::string message;
  /// "quadrature: <termination> — <message, or the error estimate and evaluations>".
  std::string brief_report() const;
};

/// ∫_a^b f with GSL QAG (21-point Gauss–Kronrod). a ≤ b; a == b gives 0.
QuadratureResult integrate(const std::function<double(double)>& f, double a, double b,
                           const QuadratureOptions& options = {});

/// Σ_i ∫_{p_i}^{p_{i+1}} f over consecutive points (sorted ascending): split at kinks and jumps.
QuadratureResult integrate_pieces(const std::function<double(double)>& f, std::span<const double> points,
                                  const QuadratureOptions& options = {});

/// n-point Gauss–Legendre rule on [-1, 1] (GSL's tables), for fixed-cost hot loops.
struct GaussLegendreRule {
  std::vector<double> nodes;    ///< ascending, in (-1, 1)
  std::vector<double> weights;  ///< sum to 2
};
GaussLegendreRule gauss_legendre(int n);

/// Largest |f| on [a, b] to within ~1e-12 relative: uniform scan of `scan_points`, then golden-section
/// refinement around the best node (GSL's gsl_min Brent). Returns {t, f(t)} at the extremum of f
/// (maximum when `maximize`, minimum otherwise).
struct Extremum {
  double t;
  double value;
};
Extremum find_extremum(const std::function<double(double)>& f, double a, double b, bool maximize,
                       int scan_points = 2049);

}  // namespace quench
