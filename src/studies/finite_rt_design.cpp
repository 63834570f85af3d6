// Design at one finite R_T (finite_rt_design.hpp): multistart of the finite-R_T objective, then
// every candidate scored at R_T and by averaging, and checked just above its required amplitude.
#include "quench/studies/finite_rt_design.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "quench/averaging/averaging.hpp"

#include "quench/core/error.hpp"

namespace quench::studies {

void FiniteRtDesignOptions::validate() const {
  require(objective == ObjectiveKind::required_strength || objective == ObjectiveKind::unstable_width, "objective",
          "a finite-R_T design minimises required_strength or unstable_width");
  require(a_T_max > 0.0 && std::isfinite(a_T_max), "a_T_max", "must be finite and > 0");
  require(random_starts >= 0 && random_starts <= 64, "random_starts", "must be in 0 … 64");
  require(verify_t_end >= 0.0 && std::isfinite(verify_t_end), "verify_t_end", "must be finite and >= 0 (0 = no runs)");
  require(verify_margin > 0.0 && verify_margin < 1.0, "verify_margin", "must be in (0, 1)");
}

bool FiniteRtCandidate::verified() const {
  // A run from rest just above the edge settles slowly (max|λ| near 1): still decaying at its end
  // is what a stable orbit predicts; a sustained oscillation or no verdict is not.
  if (!floquet_above || !verdict_above || !floquet_above->converged() || !floquet_above->stable) return false;
  const LongRunState s = verdict_above->state;
  return slow_steady(s) || s == LongRunState::decaying;
}

namespace {

using Clock = std::chrono::steady_clock;

FiniteRtContext context_at(const FiniteRtDesignOptions& o, double R_T, const RunContext& ctx) {
  FiniteRtContext c = o.evaluator;
  c.R_T = R_T;
  c.D_T_max = o.a_T_max * R_T;
  c.floquet.integrator = ctx.checked(c.floquet.integrator);
  c.parallel.threads = ctx.parallel.threads;  // the pictures' threads; the distributor is for sweeps
  return c;
}

std::unique_ptr<Objective> averaging_objective(const FiniteRtDesignOptions& o) {
  ObjectiveContext c;
  c.law = o.evaluator.law;
  c.system = o.evaluator.system;
  c.belt_speeds = o.evaluator.belt_speeds;
  c.a_T_max = o.a_T_max;
  return make_objective(o.objective, c);
}

/// Averaging's optimum of the same objective and K (empty when it produced no point).
std::vector<double> averaging_optimum(const OptimizerOptions& base, const Objective& averaging) {
  OptimizerOptions avg = base;
  avg.start = StartKind::sine;
  return optimize_waveform(avg, averaging).b;
}

/// The starts: averaging's optimum, the sine, the square series, then seeded random points.
std::vector<std::vector<double>> starts(const OptimizerOptions& base, const std::vector<double>& from_averaging, int random) {
  const Normalisation n = base.constraints.normalisation;
  std::vector<std::vector<double>> out;
  if (!from_averaging.empty()) out.push_back(from_averaging);
  out.push_back(start_coefficients(StartKind::sine, base.harmonics, n, base.seed));
  out.push_back(start_coefficients(StartKind::square_series, base.harmonics, n, base.seed));
  for (int i = 0; i < random; ++i)
    out.push_back(start_coefficients(StartKind::random, base.harmonics, n, base.seed + static_cast<unsigned>(i)));
  return out;
}

/// The candidate's pictures at every belt speed; the deciding one (the largest required D_T, or
/// the one speed of unstable_width) and the checks above it.
FiniteRtCandidate score(const std::string& name, const Waveform& w, std::vector<double> b, const FiniteRtContext& c,
                        const FiniteRtDesignOptions& o, const Objective& averaging) {
  FiniteRtCandidate k;
  k.name = name;
  k.b = std::move(b);
  k.averaging_objective = averaging.reported_for(w);
  std::optional<FiniteRtPicture> deciding;
  for (double v0 : c.belt_speeds) {
    FiniteRtPicture p = finite_rt_picture(w, v0, c);
    if (!deciding || p.required_D_T() > deciding->required_D_T()) deciding = std::move(p);
  }
  // The objective from these pictures (the objective's own reported_for would compute them again).
  k.objective = (o.objective == ObjectiveKind::unstable_width ? deciding->unstable_width() : deciding->required_D_T()) / c.R_T;
  k.v0 = deciding->v0;
  k.stable_at_top = deciding->stable_at_top;
  k.orbits_unfound = deciding->unfound;
  k.orbit_solves = deciding->orbit_solves;
  const double D = (1.0 + o.verify_margin) * deciding->required_D_T();
  if (o.verify_t_end <= 0.0 || !(D > 0.0) || D > c.D_T_max || !k.stable_at_top) return k;
  SimulationModel m;
  m.law = c.law;
  m.zeta = c.system.zeta;
  m.F = c.system.F;
  m.v0 = k.v0;
  m.tangential = TangentialDither{w, D, c.R_T};
  k.floquet_above = floquet_stability(m, c.system.F * EffectiveFriction(*c.law, w, D / c.R_T).value(k.v0), c.floquet);
  k.verdict_above = classify_long_run(m, {0.0, 0.0, 0.0, Phase::slip_positive}, o.verify_t_end, {}, c.floquet.integrator);
  return k;
}

/// The best local solve: the least objective among those that produced a point, converged ones first.
std::size_t best_of(const std::vector<OptimizationResult>& runs) {
  std::size_t best = runs.size();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].b.empty()) continue;
    if (best == runs.size()) {
      best = i;
      continue;
    }
    const bool better_kind = runs[i].optimal() && !runs[best].optimal();
    const bool same_kind = runs[i].optimal() == runs[best].optimal();
    if (better_kind || (same_kind && runs[i].objective < runs[best].objective)) best = i;
  }
  return best;
}

/// The optimum is still unstable at D_T_max: no stable design was found. Says whether the orbit
/// itself was missing (Newton failed: no periodic orbit found) or found and unstable.
void mark_infeasible(OptimizerSummary& summary, const FiniteRtCandidate& optimum, double D_T_max) {
  summary.termination = Termination::infeasible;
  summary.message = "no design found that is stable at D_T_max = " + format_number(D_T_max) + " (a_T_max·R_T) at belt speed " +
                    format_number(optimum.v0);
  if (optimum.orbits_unfound > 0)
    summary.message += ": no periodic orbit found in " + std::to_string(optimum.orbits_unfound) + " of its " +
                       std::to_string(optimum.orbit_solves) +
                       " orbit searches (Newton did not converge; counted unstable): check the orbit search's "
                       "tolerances, or leave that belt speed out";
  else
    summary.message += ": raise a_T_max, or the requirement is not met by this K";
}

}  // namespace

FiniteRtDesign design_at_finite_rt(const FiniteRtDesignOptions& options, double R_T, int K, const RunContext& ctx) {
  options.validate();
  const auto started = Clock::now();
  FiniteRtDesign d;
  d.R_T = R_T;
  d.harmonics = K;
  const FiniteRtContext c = context_at(options, R_T, ctx);
  d.accuracy = {c.edge_tol / R_T, c.D_T_max / c.scan_points / R_T, c.floquet.integrator.rel_tol};
  OptimizerOptions base = ctx.checked(options.optimizer);
  base.harmonics = K;
  base.objective = options.objective;
  base.validate();
  const auto averaging = averaging_objective(options);
  const auto at_rt = make_finite_rt_objective(options.objective, c);
  const std::vector<double> avg_b = averaging_optimum(base, *averaging);
  std::vector<OptimizationResult> runs;
  for (const std::vector<double>& start : starts(base, avg_b, options.random_starts)) {
    OptimizerOptions o = base;
    o.start_coefficients = start;
    runs.push_back(optimize_waveform(o, *at_rt));
    d.optimizer_seconds += runs.back().summary.seconds;
    d.objective_seconds += runs.back().summary.objective_seconds;
    if (runs.back().optimal()) {
      ++d.starts_converged;
      const double v = runs.back().objective;
      d.best_start = d.best_start ? std::min(*d.best_start, v) : v;
      d.worst_start = d.worst_start ? std::max(*d.worst_start, v) : v;
    }
  }
  d.starts = static_cast<int>(runs.size());
  d.work = at_rt->work();
  const std::size_t best = best_of(runs);
  if (best < runs.size()) d.optimum = runs[best];
  const auto verify_started = Clock::now();
  if (!d.optimum.b.empty())
    d.candidates.push_back(score("optimum", Waveform::fourier(d.optimum.b), d.optimum.b, c, options, *averaging));
  if (!avg_b.empty())
    d.candidates.push_back(score("averaging_optimum", Waveform::fourier(avg_b), avg_b, c, options, *averaging));
  const Normalisation n = base.constraints.normalisation;
  for (const auto& [name, shape] : {std::pair{"square", Waveform::square()}, std::pair{"sine", Waveform::sine()},
                                    std::pair{"triangle", Waveform::triangle()}})
    d.candidates.push_back(score(name, shape.normalised(n), {}, c, options, *averaging));
  if (!d.candidates.empty() && d.candidates.front().name == "optimum" && !d.candidates.front().stable_at_top)
    mark_infeasible(d.optimum.summary, d.candidates.front(), c.D_T_max);
  d.verify_seconds = std::chrono::duration<double>(Clock::now() - verify_started).count();
  d.seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return d;
}

}  // namespace quench::studies
