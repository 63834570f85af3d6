#include "quench/optimize/pareto.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "quench/core/error.hpp"
#include "quench/model/waveform_constraints.hpp"

namespace quench {

namespace {

using Clock = std::chrono::steady_clock;

ParetoMethod method_for(const WaveformConstraints& c) {
  return c.normalisation == Normalisation::unit_rms && !c.slew_rate && !c.coefficient_bound ? ParetoMethod::family
                                                                                            : ParetoMethod::epsilon_constraint;
}

ParetoPoint measured(double parameter, std::vector<double> b, const WaveformConstraints& c) {
  ParetoPoint p;
  p.parameter = parameter;
  for (std::size_t j = b.size(); j-- > 0;) {
    const double r = b[j] / (2.0 * static_cast<double>(j) + 1.0);
    p.moments.G_max += r;
    p.moments.mean_G2 += 0.5 * r * r;
  }
  if (!b.empty()) p.worst_violation = std::max(check_continuum(b, c).worst, finite_constraint_violation(b, c));
  p.b = std::move(b);
  return p;
}

ParetoPoint from_result(double parameter, const OptimizationResult& r, const WaveformConstraints& c) {
  ParetoPoint p = measured(parameter, r.b, c);
  p.termination = r.summary.termination;
  p.message = r.summary.brief_report();
  return p;
}

void family_front(int K, const ParetoOptions& options, ParetoFront& front,
                  const std::function<void(std::size_t, std::size_t)>& progress) {
  const std::size_t n = static_cast<std::size_t>(options.points);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = 1.0 - static_cast<double>(i) / static_cast<double>(n - 1);  // the sine first: G_max ascends
    ParetoPoint p = measured(s, rms_front_coefficients(K, s), options.optimizer.constraints);
    p.message = "front family member (moment_front.hpp), s = " + format_number(s, 6);
    front.points.push_back(std::move(p));
    if (progress) progress(i + 1, n);
  }
}

void epsilon_front(int K, const ParetoOptions& options, ParetoFront& front,
                   const std::function<void(std::size_t, std::size_t)>& progress) {
  const std::size_t n = static_cast<std::size_t>(options.points);
  OptimizerOptions base = options.optimizer;
  base.harmonics = K;
  base.solver = SolverKind::nlopt;
  base.min_G_max.reset();
  base.start_coefficients.clear();
  // The ends: the G_max optimum (a linear objective: one SLSQP run from the sine) and the ⟨G²⟩
  // optimum (a convex function maximised: multistart with four times the points' starts).
  OptimizerOptions top = base;
  top.objective = ObjectiveKind::gmax;
  top.algorithm = NloptAlgorithm::slsqp;
  const OptimizationResult r_top = optimize_waveform(top);
  OptimizerOptions left = base;
  left.objective = ObjectiveKind::g2;
  left.algorithm = NloptAlgorithm::multistart;
  left.starts = 4 * options.starts;
  const OptimizationResult r_left = optimize_waveform(left);
  if (progress) progress(2, n);
  const double lo = r_left.moments.G_max, hi = r_top.moments.G_max;
  front.points.push_back(from_result(lo, r_left, base.constraints));
  if (!(hi > lo * (1.0 + 1e-12))) {  // one point (K = 1: the sine is both optima)
    if (progress) progress(n, n);
    return;
  }
  std::vector<double> previous = r_left.b;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    // floors crowd towards the G_max end, where <G^2> falls steeply (the gmax optimum's flat top
    // costs <G^2> fast): spacing ∝ 1 − t there, t = i/(n − 1)
    const double t = static_cast<double>(i) / static_cast<double>(n - 1);
    const double eps = lo + (hi - lo) * (1.0 - (1.0 - t) * (1.0 - t));
    OptimizerOptions q = base;
    q.objective = ObjectiveKind::g2;
    q.algorithm = NloptAlgorithm::multistart;
    q.starts = options.starts;
    q.min_G_max = eps;
    // from just inside the previous optimum (an SQP started on its active set can stall)
    if (!previous.empty()) {
      q.start_coefficients = previous;
      if (q.constraints.normalisation == Normalisation::unit_peak)
        for (double& v : q.start_coefficients) v *= 0.99;
    }
    const OptimizationResult r = optimize_waveform(q);
    ParetoPoint p = from_result(eps, r, base.constraints);
    p.floor_active = p.moments.G_max <= eps * (1.0 + 1e-9);
    // a G_max below the floor (by the final peak projection's ~1e-11) is a violation too
    p.worst_violation = std::max(p.worst_violation, eps - p.moments.G_max);
    if (!r.b.empty()) previous = r.b;
    front.points.push_back(std::move(p));
    if (progress) progress(i + 2, n);
  }
  front.points.push_back(from_result(hi, r_top, base.constraints));
}

// Stretches where ⟨G²⟩ against G_max bends upwards (the slope rises), merged.
std::vector<std::pair<double, double>> non_concave_stretches(const std::vector<ParetoPoint>& pts) {
  std::vector<std::pair<double, double>> out;
  double scale = 0.0;
  for (const auto& p : pts) scale = std::max(scale, std::abs(p.moments.mean_G2));
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    const MomentPair &a = pts[i - 1].moments, &b = pts[i].moments, &c = pts[i + 1].moments;
    const double du1 = b.G_max - a.G_max, du2 = c.G_max - b.G_max;
    if (!(du1 > 0.0 && du2 > 0.0)) continue;  // coincident points (a gap's repeats) carry no slope
    const double rise = (c.mean_G2 - b.mean_G2) / du2 - (b.mean_G2 - a.mean_G2) / du1;
    if (rise * std::min(du1, du2) <= 1e-9 * scale) continue;
    if (!out.empty() && out.back().second >= a.G_max) out.back().second = c.G_max;
    else out.emplace_back(a.G_max, c.G_max);
  }
  return out;
}

}  // namespace

void ParetoOptions::validate() const {
  require(points >= 3 && points <= 2001, "points", "must be in 3..2001");
  require(starts >= 1 && starts <= 1000, "starts", "must be in 1..1000");
  OptimizerOptions o = optimizer;
  o.solver = SolverKind::nlopt;
  o.validate();
}

ParetoFront pareto_front(int K, const ParetoOptions& options, const std::function<void(std::size_t, std::size_t)>& progress) {
  options.validate();
  require(K >= 1 && K <= 256, "harmonics", "must be in 1..256");
  const auto t0 = Clock::now();
  ParetoFront front;
  front.harmonics = K;
  front.method = method_for(options.optimizer.constraints);
  if (front.method == ParetoMethod::family) family_front(K, options, front, progress);
  else epsilon_front(K, options, front, progress);
  for (const auto& p : front.points) {
    if (p.termination != Termination::converged) ++front.not_converged;
    if (!p.floor_active) ++front.gaps;
  }
  front.non_concave = non_concave_stretches(front.points);
  front.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return front;
}

}  // namespace quench
