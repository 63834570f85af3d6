#pragma once
// Internal: one local solve on a finite set of constraint cuts, by NLopt or Ipopt.
#include <string>
#include <vector>

#include "quench/optimize.hpp"

namespace quench::detail {

/// The finite problem of one exchange round: minimise the objective subject to the cut rows,
/// the rms equality (unit_rms) and the coefficient bounds.
struct LocalProblem {
  int K = 0;
  const Objective* objective = nullptr;
  const WaveformConstraints* constraints = nullptr;
  std::vector<double> rows;  ///< cuts × K, row-major: rows·b ≤ rhs
  std::vector<double> rhs;
  int* evaluations = nullptr;          ///< incremented per objective evaluation
  double* objective_seconds = nullptr; ///< time spent in the objective
  double seconds_left = 1e6;           ///< the solve's wall-time budget (OptimizerOptions::max_seconds)
  std::size_t cuts() const { return rhs.size(); }
  /// Largest violation of the finite constraints at b.
  double violation(const std::vector<double>& b) const;
  /// Objective with the counters updated.
  double objective_value(const double* b, double* grad) const;
};

struct LocalResult {
  std::vector<double> b;
  double value = 0.0;  ///< minimised objective
  Termination termination = Termination::failed;
  std::string message;
};

LocalResult solve_nlopt(const LocalProblem& p, NloptAlgorithm algorithm, std::vector<double> x0, const OptimizerOptions& o);
LocalResult solve_ipopt(const LocalProblem& p, std::vector<double> x0, const OptimizerOptions& o);

}  // namespace quench::detail
