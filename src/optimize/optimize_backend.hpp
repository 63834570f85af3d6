#pragma once
// Internal: one local solve on a finite set of constraint cuts, by NLopt or Ipopt.
#include <chrono>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "quench/optimize/optimize.hpp"

namespace quench::detail {

/// The finite problem of one exchange round: minimise the objective subject to the cut rows,
/// the rms equality (unit_rms) and the coefficient bounds.
struct LocalProblem {
  int K = 0;
  const Objective* objective = nullptr;
  const WaveformConstraints* constraints = nullptr;
  std::vector<double> rows;  ///< cuts × K, row-major: rows·b ≤ rhs
  std::vector<double> rhs;
  /// Per row, its index in the exchange loop's list of all cuts (the rows may be a working set
  /// of them), and that list's length: warm starts carry multipliers by cut, not by row. The
  /// G_max floor (OptimizerOptions::min_G_max, NLopt only) is the last row, index SIZE_MAX.
  std::vector<std::size_t> cut_index;
  std::size_t all_cuts = 0;
  int* evaluations = nullptr;          ///< incremented per objective evaluation
  double* objective_seconds = nullptr; ///< time spent in the objective
  double seconds_left = 1e6;           ///< the solve's wall-time budget (OptimizerOptions::max_seconds)
  Checkpoint checkpoint{};             ///< OptimizerOptions::checkpoint, run from the solver's callbacks
  std::size_t cuts() const { return rhs.size(); }
  /// Largest violation of the finite constraints at b.
  double violation(const std::vector<double>& b) const;
  /// Objective with the counters updated.
  double objective_value(const double* b, double* grad) const;
  /// objective_value for a solver callback, which must not throw (NLopt is C; Ipopt swallows
  /// what its callbacks throw): runs the checkpoint (at most every 10 ms), then the objective, and
  /// returns false, keeping what was thrown, when the solve must stop. The backend then stops
  /// its solver (NLopt's force_stop, Ipopt's intermediate callback) and rethrow_if_abandoned()
  /// resumes the unwinding, so an interrupt ends a solve within one evaluation.
  bool guarded_objective(const double* b, double* grad, double& f) const noexcept;
  bool abandoned() const { return static_cast<bool>(thrown_); }
  void rethrow_if_abandoned() const {
    if (thrown_) std::rethrow_exception(thrown_);
  }

 private:
  mutable std::exception_ptr thrown_;
  mutable std::chrono::steady_clock::time_point last_check_{};
};

/// Ipopt's primal-dual point at the end of an exchange round, to start the next round from: the
/// multipliers of the cuts it had carry over, new cuts start at zero.
struct IpoptWarmStart {
  std::vector<double> x, z_lower, z_upper;
  std::vector<double> cut_multipliers;   ///< by index in the list of all cuts (0: not in the solve)
  std::optional<double> rms_multiplier;  ///< unit rms: the equality's
  bool valid() const { return !x.empty(); }
};

struct LocalResult {
  std::vector<double> b;
  double value = 0.0;  ///< minimised objective
  Termination termination = Termination::failed;
  std::string message;
};

LocalResult solve_nlopt(const LocalProblem& p, NloptAlgorithm algorithm, std::vector<double> x0, const OptimizerOptions& o);
/// `warm`: when valid, the solve starts from it (Ipopt's warm_start_init_point) and it is
/// replaced by this solve's end point; may be null.
LocalResult solve_ipopt(const LocalProblem& p, std::vector<double> x0, const OptimizerOptions& o,
                        IpoptWarmStart* warm = nullptr);

}  // namespace quench::detail
