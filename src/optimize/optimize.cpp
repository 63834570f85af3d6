// The exchange loop around the local solvers, starting points, multistart and the Summary.
#include "quench/optimize/optimize.hpp"

#include <algorithm>
#include <numeric>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "optimize_backend.hpp"
#include "quench/core/error.hpp"
#include "quench/core/summary.hpp"

namespace quench {

using std::numbers::pi;
using Clock = std::chrono::steady_clock;

namespace detail {

double LocalProblem::violation(const std::vector<double>& b) const {
  double worst = 0.0;
  const std::size_t n = static_cast<std::size_t>(K);
  for (std::size_t i = 0; i < cuts(); ++i) {
    double s = 0.0;
    for (std::size_t j = 0; j < n; ++j) s += rows[i * n + j] * b[j];
    worst = std::max(worst, s - rhs[i]);
  }
  return std::max(worst, finite_constraint_violation(b, *constraints));
}

double LocalProblem::objective_value(const double* b, double* grad) const {
  const auto t0 = Clock::now();
  const std::span<const double> x(b, static_cast<std::size_t>(K));
  const double f = grad ? objective->evaluate(x, std::span<double>(grad, static_cast<std::size_t>(K)))
                        : objective->evaluate(x, {});
  if (evaluations) ++*evaluations;
  if (objective_seconds) *objective_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  return f;
}

bool LocalProblem::guarded_objective(const double* b, double* grad, double& f) const noexcept {
  f = 0.0;
  if (thrown_) return false;
  try {
    if (checkpoint && Clock::now() - last_check_ >= std::chrono::milliseconds(10)) {
      last_check_ = Clock::now();
      checkpoint();
    }
    f = objective_value(b, grad);
    return true;
  } catch (...) {
    thrown_ = std::current_exception();
    if (grad != nullptr)
      for (int j = 0; j < K; ++j) grad[j] = 0.0;
    return false;
  }
}

}  // namespace detail

void OptimizerOptions::validate() const {
  require(harmonics >= 1 && harmonics <= 256, "harmonics", "must be in 1..256");
  constraints.validate();
  require(starts >= 1 && starts <= 10000, "starts", "must be in 1..10000");
  require(x_tol_rel > 0.0 && x_tol_rel < 1.0, "x_tol_rel", "must be in (0, 1)");
  require(f_tol_rel >= 0.0 && f_tol_rel < 1.0, "f_tol_rel", "must be in [0, 1)");
  require(max_evaluations >= 10, "max_evaluations", "must be >= 10");
  require(feasibility_tol > 0.0 && feasibility_tol < 1.0, "feasibility_tol", "must be in (0, 1)");
  require(max_exchange_rounds >= 1 && max_exchange_rounds <= 1000, "max_exchange_rounds", "must be in 1..1000");
  require(initial_cuts >= 0 && initial_cuts <= 100000, "initial_cuts", "must be in 0..100000");
  require(max_seconds > 0.0 && max_seconds <= 1e6, "max_seconds", "must be in (0, 1e6]");
  // Measured (K = 8, gmax and g2 under unit peak): NLopt's MMA solves a dual with one variable
  // per constraint cut at every iteration (~100 cuts here, each dual up to 10⁵ evaluations) and
  // converges linearly towards the optimum's vertex of many active peak cuts: 20 s and 16 000
  // iterations did not reach it (1.46839 against 1.46842), without coefficient bounds it
  // diverged (peak 6e85), and with its dual bounded it stopped early at a wrong point. Under unit
  // rms (positivity cuts only) it converges in milliseconds.
  require(!(solver == SolverKind::nlopt && algorithm == NloptAlgorithm::mma &&
            constraints.normalisation == Normalisation::unit_peak),
          "algorithm",
          "mma cannot solve unit-peak problems (it converges linearly to their vertex of many active peak cuts, "
          "solving a dual over every cut each iteration); use slsqp, cobyla, multistart or solver = \"ipopt\"");
  if (min_G_max) {
    require(std::isfinite(*min_G_max), "min_G_max", "must be finite");
    require(solver == SolverKind::nlopt, "min_G_max", "the G_max floor (a Pareto front's ε-constraint) needs solver = \"nlopt\"");
  }
  if (!start_coefficients.empty()) {
    require(static_cast<int>(start_coefficients.size()) == harmonics, "start_coefficients",
            "needs exactly `harmonics` values");
    for (double x : start_coefficients) require_finite(x, "start_coefficients");
  }
}

std::string OptimizerSummary::brief_report() const {
  std::ostringstream s;
  s << brief_line(solver, termination, message) << "; " << exchange_rounds << " exchange round(s), "
    << cuts << " cuts, " << evaluations << " objective evaluations, worst continuum violation "
    << format_number(worst_violation, 3);
  if (peak_rescale != 1.0) s << ", peak projection x" << format_number(peak_rescale, 15);
  return s.str();
}

namespace {

double half_sum_squares(const std::vector<double>& b) {
  double s = 0.0;
  for (double x : b) s += 0.5 * x * x;
  return s;
}

std::vector<double> normalise(std::vector<double> b, Normalisation n) {
  const Waveform w = Waveform::fourier(b);
  const double f = n == Normalisation::unit_rms ? 1.0 / w.rms() : 1.0 / w.peak();
  for (double& x : b) x *= f;
  return b;
}

std::vector<ConstraintCut> initial_grid(const OptimizerOptions& o) {
  const int n = o.initial_cuts > 0 ? o.initial_cuts : 4 * o.harmonics + 16;
  std::vector<ConstraintCut> cuts;
  for (ConstraintFamily f : constraint_families(o.constraints))
    for (int i = 0; i < n; ++i) {
      if (f == ConstraintFamily::peak && i == 0) continue;  // g(0) = 0: an all-zero row
      cuts.push_back({f, 0.5 * pi * i / std::max(n - 1, 1)});
    }
  return cuts;
}

// The row of one cut, scaled to unit max-norm (positivity rows grow like k, and SQP subproblems
// stall on badly scaled constraint sets); returns its right-hand side, scaled alike.
double scaled_row(const ConstraintCut& cut, const WaveformConstraints& constraints, std::span<double> row) {
  double rhs = constraint_row(cut, constraints, row);
  double norm = 0.0;
  for (double a : row) norm = std::max(norm, std::abs(a));
  if (norm > 0.0) {
    for (double& a : row) a /= norm;
    rhs /= norm;
  }
  return rhs;
}

// The finite problem on the cuts `subset` (indices into `cuts`).
detail::LocalProblem local_problem(const OptimizerOptions& o, const Objective& objective,
                                   const std::vector<ConstraintCut>& cuts, const std::vector<std::size_t>& subset,
                                   int& evaluations, double& seconds) {
  detail::LocalProblem p;
  p.K = o.harmonics;
  p.objective = &objective;
  p.constraints = &o.constraints;
  p.evaluations = &evaluations;
  p.objective_seconds = &seconds;
  p.checkpoint = o.checkpoint;
  const std::size_t K = static_cast<std::size_t>(o.harmonics);
  p.rows.resize(subset.size() * K);
  for (std::size_t i = 0; i < subset.size(); ++i)
    p.rhs.push_back(scaled_row(cuts[subset[i]], o.constraints, std::span<double>(p.rows.data() + i * K, K)));
  p.cut_index = subset;
  p.all_cuts = cuts.size();
  if (o.min_G_max) {  // −Σ b_k/k ≤ −floor: already unit max-norm (c_1 = 1); no cut, so no cut index
    for (std::size_t j = 0; j < K; ++j) p.rows.push_back(-1.0 / static_cast<double>(2 * j + 1));
    p.rhs.push_back(-*o.min_G_max);
    p.cut_index.push_back(static_cast<std::size_t>(-1));
  }
  return p;
}

// Ipopt's working set for the next round: the cuts within kWorkingSlack of active at x (scaled
// rows), those with a multiplier above 1e-6 of the largest, and the ones just added (index ≥ first_new). An
// interior-point iteration factorises a dense block per cut, so hundreds of long-inactive grid
// cuts cost most of its time; a dropped cut that matters again is found violated on the
// continuum and comes back (the exchange loop's feasibility check sees every cut and more).
// Measured at K = 32 unit-peak gmax (13 rounds, ~440 cuts): slack 1e-2 keeps 284 cuts, 1e-3
// keeps 251 (the near-square optimum has a long flat top of nearly active peak cuts); 1e-3 was
// the fastest of 1e-2 … 0.
constexpr double kWorkingSlack = 1e-3, kWorkingMultiplier = 1e-6;
// Violation levels of the verdicts below, each raised to feasibility_tol when that is looser:
// a multistart candidate is usable when it meets the sampled constraints to kUsableViolation; a
// stalled exchange loop still counts as finished at kStalledViolation before the final projection;
// above kInfeasibleViolation after it, the point breaks the constraints by more than rounding and
// is no answer (Termination::infeasible), whatever the solver reported.
constexpr double kUsableViolation = 1e-8, kStalledViolation = 1e-8, kInfeasibleViolation = 1e-6;
std::vector<std::size_t> working_set(const std::vector<ConstraintCut>& cuts, const std::vector<double>& x,
                                     const WaveformConstraints& constraints, const detail::IpoptWarmStart& warm,
                                     std::size_t first_new) {
  std::vector<std::size_t> out;
  std::vector<double> row(x.size());
  // an interior point's multipliers are never exactly 0: "nonzero" is above 1e-6 of the largest
  double largest = 0.0;
  for (double m : warm.cut_multipliers) largest = std::max(largest, std::abs(m));
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    bool keep = i >= first_new || (i < warm.cut_multipliers.size() && std::abs(warm.cut_multipliers[i]) > kWorkingMultiplier * largest);
    if (!keep) {
      const double rhs = scaled_row(cuts[i], constraints, row);
      double lhs = 0.0;
      for (std::size_t j = 0; j < x.size(); ++j) lhs += row[j] * x[j];
      keep = rhs - lhs <= kWorkingSlack;
    }
    if (keep) out.push_back(i);
  }
  return out;
}

detail::LocalResult solve_local(const detail::LocalProblem& p, const OptimizerOptions& o, const std::vector<double>& x0,
                                bool first_round, detail::IpoptWarmStart& warm) {
  if (o.solver == SolverKind::ipopt) return detail::solve_ipopt(p, x0, o, &warm);
  if (o.algorithm != NloptAlgorithm::multistart) return detail::solve_nlopt(p, o.algorithm, x0, o);
  // Multistart: SLSQP from the given start and from `starts − 1` seeded random points (first
  // round only; later rounds refine the best from there). Best feasible value wins.
  const auto begin = Clock::now();
  detail::LocalResult best = detail::solve_nlopt(p, NloptAlgorithm::slsqp, x0, o);
  if (!first_round) return best;
  detail::LocalProblem q = p;  // the same problem with what is left of the budget
  for (int s = 1; s < o.starts; ++s) {
    if (o.checkpoint) o.checkpoint();
    q.seconds_left = p.seconds_left - std::chrono::duration<double>(Clock::now() - begin).count();
    if (q.seconds_left <= 0.0) {
      best.termination = Termination::time_limit;
      best.message = "time limit (max_seconds) hit after " + std::to_string(s) + " of " + std::to_string(o.starts) +
                     " multistart solves";
      break;
    }
    auto start = start_coefficients(StartKind::random, o.harmonics, o.constraints.normalisation,
                                    o.seed + static_cast<unsigned>(s));
    if (o.constraints.normalisation == Normalisation::unit_peak)
      for (double& v : start) v *= 0.95;
    detail::LocalResult r = detail::solve_nlopt(q, NloptAlgorithm::slsqp, start, o);
    auto usable = [&](const detail::LocalResult& x) {
      return (x.termination == Termination::converged || x.termination == Termination::roundoff_limited) &&
             p.violation(x.b) <= std::max(kUsableViolation, o.feasibility_tol);
    };
    const bool ok = usable(r), best_ok = usable(best);
    if (ok && (!best_ok || r.value < best.value)) best = r;
  }
  return best;
}

}  // namespace

std::vector<double> start_coefficients(StartKind kind, int K, Normalisation normalisation, unsigned seed) {
  require(K >= 1, "harmonics", "must be >= 1");
  std::vector<double> b(static_cast<std::size_t>(K), 0.0);
  switch (kind) {
    case StartKind::sine: b[0] = 1.0; break;
    case StartKind::square_series:
      for (int j = 0; j < K; ++j) b[static_cast<std::size_t>(j)] = 4.0 / (pi * (2 * j + 1));
      break;
    case StartKind::triangle_series:  // b_k = 8 (−1)^{(k−1)/2} / (π² k²)
      for (int j = 0; j < K; ++j)
        b[static_cast<std::size_t>(j)] = (j % 2 == 0 ? 8.0 : -8.0) / (pi * pi * (2 * j + 1) * (2 * j + 1));
      break;
    case StartKind::random: {
      std::mt19937 rng(seed);
      std::uniform_real_distribution<double> U(-1.0, 1.0);
      b[0] = 1.0;
      for (int j = 1; j < K; ++j) b[static_cast<std::size_t>(j)] = U(rng) / (2 * j + 1);
      break;
    }
  }
  return normalise(b, normalisation);
}

OptimizationResult optimize_waveform(const OptimizerOptions& o, const ObjectiveContext& context) {
  o.validate();
  const auto objective = make_objective(o.objective, context);
  return optimize_waveform(o, *objective);
}

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Where the exchange loop ended.
struct ExchangeOutcome {
  std::vector<double> x;     ///< the last solve's coefficients
  detail::LocalResult local;  ///< the last solve
  double worst = HUGE_VAL;   ///< its violation on the continuum and the coefficient bounds
  bool reached = false;      ///< worst <= feasibility_tol
  bool stalled = false;      ///< the violation sits on a cut already
  bool timed_out = false;
};

/// Adds every violated local maximum of `check` that is not already a cut; returns how many.
int add_violated_cuts(const ContinuumCheck& check, double feasibility_tol, std::vector<ConstraintCut>& cuts) {
  int added = 0;
  for (std::size_t i = 0; i < check.maxima.size(); ++i) {
    if (check.maxima_violation[i] <= feasibility_tol) break;
    const ConstraintCut& c = check.maxima[i];
    const bool known = std::any_of(cuts.begin(), cuts.end(), [&](const ConstraintCut& k) {
      return k.family == c.family && std::abs(k.t - c.t) <= 1e-15;
    });
    if (!known) {
      cuts.push_back(c);
      ++added;
    }
  }
  return added;
}

/// The cutting-plane exchange: solve on the cuts, check the continuum, add the violated maxima,
/// until feasible, stalled, out of rounds or out of time.
ExchangeOutcome run_exchange(const OptimizerOptions& o, const Objective& objective, std::vector<double> x, OptimizerSummary& s,
                             Clock::time_point t0) {
  ExchangeOutcome e;
  std::vector<ConstraintCut> cuts = initial_grid(o);
  detail::IpoptWarmStart warm;  // Ipopt: each round starts from the last one's primal-dual point
  std::vector<std::size_t> working(cuts.size());  // the cuts of the next solve: all, or Ipopt's working set
  std::iota(working.begin(), working.end(), std::size_t{0});
  // The rms residual is removed exactly by the renormalisation after the loop (for objectives
  // that improve with scale), so the loop judges the continuum and the coefficient bounds.
  WaveformConstraints loop_constraints = o.constraints;
  if (objective.monotone_in_scale()) loop_constraints.normalisation = Normalisation::unit_peak;
  for (s.exchange_rounds = 1; s.exchange_rounds <= o.max_exchange_rounds; ++s.exchange_rounds) {
    if (o.checkpoint) o.checkpoint();
    detail::LocalProblem p = local_problem(o, objective, cuts, working, s.evaluations, s.objective_seconds);
    p.seconds_left = o.max_seconds - seconds_since(t0);
    if (p.seconds_left <= 0.0) {
      e.timed_out = true;
      break;
    }
    e.local = solve_local(p, o, x, s.exchange_rounds == 1, warm);
    if (e.local.termination == Termination::time_limit) e.timed_out = true;
    x = e.local.b;
    const ContinuumCheck check = check_continuum(x, o.constraints);
    e.worst = std::max(check.worst, finite_constraint_violation(x, loop_constraints));
    s.cuts = static_cast<int>(cuts.size());
    e.reached = e.worst <= o.feasibility_tol;
    if (e.reached || e.timed_out || e.local.termination == Termination::failed) break;
    const std::size_t first_new = cuts.size();
    if (add_violated_cuts(check, o.feasibility_tol, cuts) == 0) {  // the solver's tolerance limits it
      e.stalled = true;
      break;
    }
    if (o.solver == SolverKind::ipopt && warm.valid()) {
      working = working_set(cuts, x, o.constraints, warm, first_new);
    } else {
      working.resize(cuts.size());
      std::iota(working.begin(), working.end(), std::size_t{0});
    }
  }
  s.exchange_rounds = std::min(s.exchange_rounds, o.max_exchange_rounds);
  e.x = std::move(x);
  return e;
}

/// Exact projection onto unit peak, or exact unit rms when the objective improves with scale.
void project_normalisation(const OptimizerOptions& o, const Objective& objective, std::vector<double>& x, OptimizerSummary& s) {
  if (o.constraints.normalisation == Normalisation::unit_peak) {
    const double peak = Waveform::fourier(x).peak();
    if (peak > 1.0) {
      s.peak_rescale = 1.0 / peak;
      for (double& v : x) v /= peak;
    }
  } else if (objective.monotone_in_scale()) {
    const double f = 1.0 / std::sqrt(half_sum_squares(x));
    if (std::isfinite(f) && f > 0.0)
      for (double& v : x) v *= f;
  }
}

/// The verdict on the final point: `worst` its violation after the projection.
void set_termination(const OptimizerOptions& o, const ExchangeOutcome& e, double worst, OptimizerSummary& s) {
  // Whether the exchange loop itself finished: the projection makes any point feasible, so
  // feasibility after it says nothing about optimality.
  const bool exchange_done = e.reached || (e.stalled && e.worst <= std::max(kStalledViolation, o.feasibility_tol));
  s.message = e.local.message;
  if (e.timed_out) {
    // Out of time: whatever the point is, it is the best so far and nothing more is claimed.
    s.termination = Termination::time_limit;
    if (s.message.empty() || e.local.termination != Termination::time_limit)
      s.message = "time limit max_seconds = " + format_number(o.max_seconds, 3) + " s hit";
    s.message += " in exchange round " + std::to_string(s.exchange_rounds) + "; continuum violation " +
                 format_number(worst, 3) + " after the final projection";
  } else if (e.local.termination != Termination::failed && worst > std::max(kInfeasibleViolation, o.feasibility_tol)) {
    // A point that breaks the constraints by more than rounding is no answer, whatever the solver
    // reported (roundoff_limited, an unfinished exchange loop, a converged subproblem): one verdict
    // for one cause at every K (e.g. a slew bound too tight for the normalisation at this K, or a
    // solver stuck far from feasibility after a start at −10⁶ sin t under unit rms).
    s.termination = Termination::infeasible;
    s.message += "; the point is not feasible: continuum violation " + format_number(worst, 3) +
                 " (no point meeting every constraint with the normalisation was found at K = " +
                 std::to_string(o.harmonics) + ")";
  } else if (e.local.termination != Termination::converged) {
    s.termination = e.local.termination;
  } else if (!exchange_done) {
    s.termination = Termination::max_iterations;
    s.message += "; the exchange loop ended (" + std::to_string(s.exchange_rounds) + " round(s)) with continuum violation " +
                 format_number(e.worst, 3) + " before the final projection, so optimality is not established";
  } else if (worst > o.feasibility_tol) {
    // The solver converged but the continuum constraints still fail by more than asked (≤ kInfeasibleViolation).
    s.termination = Termination::max_iterations;
    s.message += "; continuum violation " + format_number(worst, 3) + " exceeds feasibility_tol " + format_number(o.feasibility_tol, 3);
  } else {
    s.termination = Termination::converged;
  }
}

}  // namespace

OptimizationResult optimize_waveform(const OptimizerOptions& o, const Objective& objective) {
  o.validate();
  const auto t0 = Clock::now();
  OptimizationResult result;
  OptimizerSummary& s = result.summary;
  s.solver = o.solver == SolverKind::ipopt ? "ipopt" : "nlopt " + std::string(to_string(o.algorithm));
  s.gradient = objective.gradient_method();

  // Constraints that rule the normalisation out are caught before any solve: the same verdict and
  // reason at every K, not whatever a solver makes of an empty feasible set.
  if (std::string why = normalisation_contradiction(o.constraints, o.harmonics); !why.empty()) {
    s.termination = Termination::infeasible;
    s.message = std::move(why);
    s.seconds = seconds_since(t0);
    return result;
  }

  std::vector<double> start = o.start_coefficients.empty()
                                  ? start_coefficients(o.start, o.harmonics, o.constraints.normalisation, o.seed)
                                  : o.start_coefficients;
  if (o.start_coefficients.empty() && o.constraints.normalisation == Normalisation::unit_peak)
    for (double& v : start) v *= 0.95;  // strictly inside: see StartKind
  ExchangeOutcome e = run_exchange(o, objective, std::move(start), s, t0);
  std::vector<double>& x = e.x;
  project_normalisation(o, objective, x, s);
  const ContinuumCheck check = check_continuum(x, o.constraints);
  const double worst = std::max(check.worst, finite_constraint_violation(x, o.constraints));
  s.worst_violation = worst;
  result.b = x;
  result.objective = objective.reported(objective.evaluate(x, {}));
  result.moments = Waveform::fourier(x).moments();
  result.condition_32 = objective.closed_form_condition(Waveform::fourier(x));
  set_termination(o, e, worst, s);
  s.seconds = seconds_since(t0);
  return result;
}

}  // namespace quench
