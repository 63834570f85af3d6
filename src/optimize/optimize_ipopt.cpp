// Ipopt backend: the exchange round's finite problem as a TNLP with exact first derivatives
// (dense cut Jacobian, the rms equality) and a limited-memory Hessian.
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>

#include <algorithm>
#include <cmath>

#include "optimize_backend.hpp"

namespace quench::detail {

namespace {

using Ipopt::Index;
using Ipopt::Number;

class WaveformTNLP final : public Ipopt::TNLP {
 public:
  WaveformTNLP(const LocalProblem& p, std::vector<double> x0, const IpoptWarmStart* warm)
      : p_(p), x0_(std::move(x0)), warm_(warm && warm->valid() ? warm : nullptr) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = p_.K;
    m = static_cast<Index>(p_.cuts()) + (rms() ? 1 : 0);
    nnz_jac_g = m * n;
    // a linear objective: the Lagrangian's Hessian is the rms equality's λ·I (or zero), exactly;
    // otherwise a limited-memory approximation (no entries)
    nnz_h_lag = exact_hessian() && rms() ? n : 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    const double c = p_.constraints->coefficient_bound.value_or(1e19);
    for (Index j = 0; j < n; ++j) {
      x_l[j] = -c;
      x_u[j] = c;
    }
    for (std::size_t i = 0; i < p_.cuts(); ++i) {
      g_l[i] = -1e19;
      g_u[i] = p_.rhs[i];
    }
    if (rms()) g_l[m - 1] = g_u[m - 1] = 1.0;
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                          bool init_lambda, Number* lambda) override {
    if (init_x)
      for (Index j = 0; j < n; ++j) x[j] = warm_ ? warm_->x[static_cast<std::size_t>(j)] : x0_[static_cast<std::size_t>(j)];
    if (init_z && warm_)
      for (Index j = 0; j < n; ++j) {
        z_L[j] = warm_->z_lower[static_cast<std::size_t>(j)];
        z_U[j] = warm_->z_upper[static_cast<std::size_t>(j)];
      }
    if (init_lambda && warm_) {
      // the old cuts keep their multipliers, the new ones start inactive
      const std::vector<double>& old = warm_->cut_multipliers;
      for (std::size_t i = 0; i < p_.cuts(); ++i) lambda[i] = p_.cut_index[i] < old.size() ? old[p_.cut_index[i]] : 0.0;
      if (rms()) lambda[m - 1] = warm_->rms_multiplier.value_or(0.0);
    }
    return true;
  }
  bool eval_h(Index n, const Number*, bool, Number, Index m, const Number* lambda, bool, Index, Index* iRow, Index* jCol,
              Number* values) override {
    if (!(exact_hessian() && rms())) return true;  // zero Hessian: no entries
    for (Index j = 0; j < n; ++j) {
      if (values == nullptr) {
        iRow[j] = j;
        jCol[j] = j;
      } else {
        values[j] = lambda[m - 1];  // ∇²(½Σb² − 1) = I, times its multiplier; the objective adds 0
      }
    }
    return true;
  }
  bool exact_hessian() const { return p_.objective->linear(); }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    return p_.guarded_objective(x, nullptr, f) && std::isfinite(f);
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    double f = 0.0;
    return p_.guarded_objective(x, grad, f) && std::isfinite(f);
  }
  // Ipopt's way to stop from outside: false ends the solve with User_Requested_Stop.
  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number, Number, Number, Number,
                             Index, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    return !p_.abandoned();
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    for (std::size_t i = 0; i < p_.cuts(); ++i) {
      double s = 0.0;
      for (Index j = 0; j < n; ++j) s += p_.rows[i * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)] * x[j];
      g[i] = s;
    }
    if (rms()) {
      double s = 0.0;
      for (Index j = 0; j < n; ++j) s += 0.5 * x[j] * x[j];
      g[m - 1] = s;
    }
    return true;
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* iRow, Index* jCol, Number* values) override {
    if (values == nullptr) {
      Index e = 0;
      for (Index i = 0; i < m; ++i)
        for (Index j = 0; j < n; ++j) {
          iRow[e] = i;
          jCol[e] = j;
          ++e;
        }
      return true;
    }
    const std::size_t cuts = p_.cuts();
    for (std::size_t i = 0; i < cuts * static_cast<std::size_t>(n); ++i) values[i] = p_.rows[i];
    if (rms())
      for (Index j = 0; j < n; ++j) values[cuts * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)] = x[j];
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L, const Number* z_U, Index m,
                         const Number*, const Number* lambda, Number f, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution_.assign(x, x + n);
    value_ = f;
    end_.x = solution_;
    end_.z_lower.assign(z_L, z_L + n);
    end_.z_upper.assign(z_U, z_U + n);
    end_.cut_multipliers.assign(p_.all_cuts, 0.0);
    for (std::size_t i = 0; i < p_.cuts(); ++i) end_.cut_multipliers[p_.cut_index[i]] = lambda[i];
    end_.rms_multiplier.reset();
    if (rms()) end_.rms_multiplier = lambda[m - 1];
  }

  std::vector<double> solution_;
  double value_ = 0.0;
  IpoptWarmStart end_;  ///< the primal-dual end point, for the next round's warm start

 private:
  bool rms() const { return p_.constraints->normalisation == Normalisation::unit_rms; }
  const LocalProblem& p_;
  std::vector<double> x0_;
  const IpoptWarmStart* warm_;
};

std::pair<Termination, std::string> describe(Ipopt::ApplicationReturnStatus s) {
  using namespace Ipopt;
  switch (s) {
    case Solve_Succeeded: return {Termination::converged, "Ipopt Solve_Succeeded: optimal to the requested tolerance"};
    case Solved_To_Acceptable_Level:
      return {Termination::converged, "Ipopt Solved_To_Acceptable_Level: optimal to the acceptable tolerance"};
    case Infeasible_Problem_Detected: return {Termination::infeasible, "Ipopt Infeasible_Problem_Detected: constraints cannot all hold"};
    case Search_Direction_Becomes_Too_Small:
      return {Termination::failed, "Ipopt Search_Direction_Becomes_Too_Small: no further progress"};
    case Diverging_Iterates: return {Termination::failed, "Ipopt Diverging_Iterates: iterates diverge"};
    case User_Requested_Stop: return {Termination::failed, "Ipopt User_Requested_Stop"};
    case Feasible_Point_Found: return {Termination::converged, "Ipopt Feasible_Point_Found"};
    case Maximum_Iterations_Exceeded: return {Termination::max_iterations, "Ipopt Maximum_Iterations_Exceeded"};
    case Restoration_Failed: return {Termination::infeasible, "Ipopt Restoration_Failed: could not return to feasibility"};
    case Error_In_Step_Computation: return {Termination::failed, "Ipopt Error_In_Step_Computation"};
    case Maximum_CpuTime_Exceeded: return {Termination::time_limit, "Ipopt Maximum_CpuTime_Exceeded: time limit (max_seconds) hit"};
    case Not_Enough_Degrees_Of_Freedom: return {Termination::failed, "Ipopt Not_Enough_Degrees_Of_Freedom"};
    case Invalid_Problem_Definition: return {Termination::failed, "Ipopt Invalid_Problem_Definition"};
    case Invalid_Option: return {Termination::failed, "Ipopt Invalid_Option"};
    case Invalid_Number_Detected: return {Termination::failed, "Ipopt Invalid_Number_Detected: NaN or Inf in an evaluation"};
    default: return {Termination::failed, "Ipopt status " + std::to_string(static_cast<int>(s))};
  }
}

}  // namespace

LocalResult solve_ipopt(const LocalProblem& p, std::vector<double> x0, const OptimizerOptions& o, IpoptWarmStart* warm) {
  Ipopt::SmartPtr<WaveformTNLP> nlp = new WaveformTNLP(p, x0, warm);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  if (nlp->exact_hessian()) {
    // every constraint is linear (cuts) or the rms sphere, the objective linear: the exact
    // Hessian is known, and Newton steps on it converge in a few iterations where L-BFGS took many
    app->Options()->SetStringValue("hessian_approximation", "exact");
    if (p.constraints->normalisation != Normalisation::unit_rms) {
      app->Options()->SetStringValue("hessian_constant", "yes");
      app->Options()->SetStringValue("jac_c_constant", "yes");
    }
    app->Options()->SetStringValue("jac_d_constant", "yes");
  } else {
    app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  }
  app->Options()->SetNumericValue("tol", std::max(o.f_tol_rel, 1e-14) * 1e3);
  app->Options()->SetNumericValue("constr_viol_tol", o.feasibility_tol);
  app->Options()->SetIntegerValue("max_iter", o.max_evaluations);
  // Ipopt 3.11 (Debian 12) has no max_wall_time; the solve is single-threaded, so CPU time is it
  app->Options()->SetNumericValue("max_cpu_time", std::max(p.seconds_left, 1e-3));
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  // Ipopt relaxes every bound by 1e-8 by default; the exchange loop needs the cuts as stated.
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);
  if (warm && warm->valid()) {
    // The previous round's primal-dual point is nearly optimal for this one (a few cuts more):
    // start there with a small barrier instead of re-centring from scratch.
    app->Options()->SetStringValue("warm_start_init_point", "yes");
    app->Options()->SetNumericValue("warm_start_bound_push", 1e-9);
    app->Options()->SetNumericValue("warm_start_slack_bound_push", 1e-9);
    app->Options()->SetNumericValue("warm_start_mult_bound_push", 1e-9);
    app->Options()->SetNumericValue("mu_init", 1e-6);
  }
  LocalResult r;
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    r.message = "Ipopt could not be initialised";
    r.b = x0;
    return r;
  }
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  p.rethrow_if_abandoned();
  auto [termination, message] = describe(status);
  r.termination = termination;
  r.message = message;
  r.b = nlp->solution_.empty() ? x0 : nlp->solution_;
  r.value = nlp->value_;
  if (warm) *warm = termination == Termination::converged ? nlp->end_ : IpoptWarmStart{};
  return r;
}

}  // namespace quench::detail
