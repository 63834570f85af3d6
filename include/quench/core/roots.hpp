#pragma once
// Bracketed scalar root finding on top of GSL's Brent solver, with an iteration bound and a status.
#include <functional>
#include <optional>
#include <string>

#include "quench/core/summary.hpp"
#include "quench/core/vocabulary.hpp"

namespace quench {

/// How Brent's iteration ended (RootResult::termination).
enum class RootTermination {
  converged,       ///< the bracket is narrower than x_abs_tol + x_rel_tol·|x| (or f is 0 at an end)
  max_iterations,  ///< RootOptions::max_iterations ran out; root is the last estimate
  failed,          ///< a Brent step failed (f not finite inside the bracket); root is the last estimate
};
template <>
struct EnumNames<RootTermination> {
  static constexpr std::array<std::pair<RootTermination, std::string_view>, 3> table{
      {{RootTermination::converged, "converged"},
       {RootTermination::max_iterations, "max_iterations"},
       {RootTermination::failed, "failed"}}};
};

/// How first_positive ended (FirstCrossing::termination).
enum class CrossingTermination {
  found,            ///< t is the first crossing
  no_crossing,      ///< proven: f ≤ 0 on all of [a, b] (up to an excursion narrower than x_tol)
  max_evaluations,  ///< the evaluation bound was hit: t is empty and nothing is proven
};
template <>
struct EnumNames<CrossingTermination> {
  static constexpr std::array<std::pair<CrossingTermination, std::string_view>, 3> table{
      {{CrossingTermination::found, "found"},
       {CrossingTermination::no_crossing, "no_crossing"},
       {CrossingTermination::max_evaluations, "max_evaluations"}}};
};

struct RootOptions {
  double x_abs_tol = 1e-14;  ///< stop when the bracket is narrower than abs + rel·|x|
  double x_rel_tol = 1e-13;
  int max_iterations = 200;  ///< iteration bound; Brent needs ~50 for 1e-13 from a unit bracket
  /// InputError naming the field for a negative or non-finite tolerance, both tolerances 0
  /// (the bracket could never be narrow enough) or max_iterations < 1.
  void validate() const;
};

/// A root and how the search ended (the Summary contract of summary.hpp).
struct RootResult {
  double root = 0.0;
  int iterations = 0;
  RootTermination termination = RootTermination::converged;
  /// Empty when converged (the event finder calls this at every event); otherwise which bound
  /// ran out or which step failed, and the bracket left.
  std::string message;
  bool converged() const { return termination == RootTermination::converged; }
  /// "brent: <termination> — <message, or the root and iterations>".
  std::string brief_report() const;
};

/// Root of f in [lo, hi]; requires f(lo)·f(hi) ≤ 0 (throws InputError otherwise).
RootResult find_root(const std::function<double(double)>& f, double lo, double hi, const RootOptions& options = {});

/// The first crossing and how the search ended (the Summary contract of summary.hpp).
struct FirstCrossing {
  std::optional<double> t;  ///< the first t in [a, b] with f(t) > 0 (to x_tol); empty if f ≤ 0 on [a, b]
  int evaluations = 0;
  CrossingTermination termination = CrossingTermination::no_crossing;
  /// Empty unless the evaluation bound was hit (the stick-end search calls this at every stick);
  /// then where the search stood.
  std::string message;
  /// "first crossing: <termination> — <message, or t and evaluations>".
  std::string brief_report() const;
};

/// The first point of [a, b] where a smooth f becomes positive, with a guarantee: `curvature` must
/// bound |f''| on [a, b] (0 for a linear f). Written by hand because no library finds the *first*
/// root: an interval [p, q] is cleared when max(f(p), f(q)) + curvature·(q − p)²/8 ≤ 0 (f lies
/// below its chord plus that bulge), a bracket f(p) ≤ 0 < f(q) holds exactly one root when the
/// chord rises faster than the curvature can bend it ((f(q) − f(p)) > curvature·(q − p)²), and is
/// then solved by Brent to root_tol (0: x_tol); anything else is halved. No crossing is skipped
/// except an excursion above zero narrower than x_tol (at most curvature·x_tol²/8 high), so the
/// answer is within x_tol of the first crossing and, for a transversal one, within root_tol.
/// If f(a) > 0 the answer is a.
FirstCrossing first_positive(const std::function<double(double)>& f, double a, double b, double curvature,
                             double x_tol, double root_tol = 0.0, int max_evaluations = 20000);

}  // namespace quench
