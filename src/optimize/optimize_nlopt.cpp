// NLopt backend (C API: return codes instead of exceptions).
#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "optimize_backend.hpp"

namespace quench::detail {

namespace {

// The objective's callback data: the problem, and the solver to stop when the evaluation says so.
struct ObjectiveCall {
  const LocalProblem* problem = nullptr;
  nlopt_opt opt = nullptr;
};

double objective_cb(unsigned, const double* x, double* grad, void* data) {
  const auto* call = static_cast<const ObjectiveCall*>(data);
  double f = 0.0;
  if (!call->problem->guarded_objective(x, grad, f)) nlopt_force_stop(call->opt);
  return f;
}

void cuts_cb(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  const auto* p = static_cast<const LocalProblem*>(data);
  for (unsigned i = 0; i < m; ++i) {
    double s = 0.0;
    for (unsigned j = 0; j < n; ++j) s += p->rows[i * n + j] * x[j];
    result[i] = s - p->rhs[i];
  }
  if (grad != nullptr)
    for (unsigned i = 0; i < m * n; ++i) grad[i] = p->rows[i];
}

double rms_cb(unsigned n, const double* x, double* grad, void*) {
  double s = 0.0;
  for (unsigned j = 0; j < n; ++j) {
    s += 0.5 * x[j] * x[j];
    if (grad != nullptr) grad[j] = x[j];
  }
  return s - 1.0;
}

// NLopt's result codes in words (after pagmo's table).
std::pair<Termination, std::string> describe(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS: return {Termination::converged, "NLOPT_SUCCESS: generic success"};
    case NLOPT_STOPVAL_REACHED: return {Termination::converged, "NLOPT_STOPVAL_REACHED: stopval reached"};
    case NLOPT_FTOL_REACHED: return {Termination::converged, "NLOPT_FTOL_REACHED: objective tolerance reached"};
    case NLOPT_XTOL_REACHED: return {Termination::converged, "NLOPT_XTOL_REACHED: coefficient tolerance reached"};
    case NLOPT_MAXEVAL_REACHED: return {Termination::max_iterations, "NLOPT_MAXEVAL_REACHED: evaluation limit hit"};
    case NLOPT_MAXTIME_REACHED: return {Termination::time_limit, "NLOPT_MAXTIME_REACHED: time limit (max_seconds) hit"};
    case NLOPT_ROUNDOFF_LIMITED:
      return {Termination::roundoff_limited, "NLOPT_ROUNDOFF_LIMITED: progress limited by rounding (the point is "
                                             "kept and checked on the continuum, but optimality is unproven)"};
    case NLOPT_FAILURE: return {Termination::failed, "NLOPT_FAILURE: generic failure"};
    case NLOPT_INVALID_ARGS: return {Termination::failed, "NLOPT_INVALID_ARGS: invalid arguments"};
    case NLOPT_OUT_OF_MEMORY: return {Termination::failed, "NLOPT_OUT_OF_MEMORY: out of memory"};
    case NLOPT_FORCED_STOP: return {Termination::failed, "NLOPT_FORCED_STOP: forced stop"};
    default: return {Termination::failed, "unknown NLopt result " + std::to_string(static_cast<int>(r))};
  }
}

nlopt_algorithm algorithm_of(NloptAlgorithm a) {
  switch (a) {
    case NloptAlgorithm::mma: return NLOPT_LD_MMA;
    case NloptAlgorithm::cobyla: return NLOPT_LN_COBYLA;
    default: return NLOPT_LD_SLSQP;
  }
}

}  // namespace

LocalResult solve_nlopt(const LocalProblem& p, NloptAlgorithm algorithm, std::vector<double> x0, const OptimizerOptions& o) {
  const unsigned n = static_cast<unsigned>(p.K);
  nlopt_opt opt = nlopt_create(algorithm_of(algorithm), n);
  ObjectiveCall call{&p, opt};
  nlopt_set_min_objective(opt, &objective_cb, &call);
  const unsigned m = static_cast<unsigned>(p.cuts());
  // NLopt returns the best point it deems feasible; with a zero tolerance the rounding of an
  // active cut (~1e-16) disqualifies every improved point and the start comes back. The
  // exchange loop measures true feasibility on the continuum anyway.
  std::vector<double> tol(m, std::max(0.1 * o.feasibility_tol, 1e-13));
  if (m > 0) nlopt_add_inequality_mconstraint(opt, m, &cuts_cb, const_cast<LocalProblem*>(&p), tol.data());
  if (p.constraints->normalisation == Normalisation::unit_rms) {
    // MMA takes no equality constraints: ½Σb² ≤ 1 is equivalent when the objective improves with
    // scale (every moment objective); the result is renormalised exactly afterwards.
    if (algorithm == NloptAlgorithm::mma) nlopt_add_inequality_constraint(opt, &rms_cb, nullptr, std::max(0.1 * o.feasibility_tol, 1e-13));
    else nlopt_add_equality_constraint(opt, &rms_cb, nullptr, std::max(0.1 * o.feasibility_tol, 1e-13));
  }
  if (p.constraints->coefficient_bound) {
    const double c = *p.constraints->coefficient_bound;
    std::vector<double> lo(n, -c), hi(n, c);
    nlopt_set_lower_bounds(opt, lo.data());
    nlopt_set_upper_bounds(opt, hi.data());
    for (double& x : x0) x = std::clamp(x, -c, c);
  }
  nlopt_set_xtol_rel(opt, o.x_tol_rel);
  nlopt_set_ftol_rel(opt, o.f_tol_rel);
  nlopt_set_maxeval(opt, o.max_evaluations);
  nlopt_set_maxtime(opt, std::max(p.seconds_left, 1e-3));
  if (algorithm == NloptAlgorithm::cobyla) {
    std::vector<double> step(n, 0.05);
    nlopt_set_initial_step(opt, step.data());
  }
  LocalResult r;
  double f = 0.0;
  const nlopt_result code = nlopt_optimize(opt, x0.data(), &f);
  nlopt_destroy(opt);
  p.rethrow_if_abandoned();
  auto [termination, message] = describe(code);
  r.termination = termination;
  r.message = message;
  r.b = x0;
  r.value = f;
  return r;
}

}  // namespace quench::detail
