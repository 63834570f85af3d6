#include "quench/optimize/robust.hpp"

#include <algorithm>
#include <cmath>

#include "quench/core/error.hpp"

namespace quench {

namespace {

// F_τ = m + τ log Σ exp((f_i − m)/τ) with m = max f_i (no overflow); ∇F = Σ w_i ∇f_i.
class SmoothMaxObjective final : public Objective {
 public:
  SmoothMaxObjective(const ScenarioSet& set, double tau) : set_(set), tau_(tau) {}
  ObjectiveKind kind() const override { return set_.objective(0).kind(); }
  const char* gradient_method() const override { return set_.objective(0).gradient_method(); }
  bool monotone_in_scale() const override { return set_.objective(0).monotone_in_scale(); }
  double reported_for(const Waveform& w) const override {
    double worst = -HUGE_VAL;
    for (std::size_t i = 0; i < set_.size(); ++i) worst = std::max(worst, set_.objective(i).reported_for(w));
    return worst;
  }
  double evaluate(std::span<const double> b, std::span<double> grad) const override {
    const std::size_t n = set_.size(), K = b.size();
    std::vector<double> f(n), g(grad.empty() ? 0 : n * K);
    for (std::size_t i = 0; i < n; ++i) {
      if (grad.empty()) f[i] = set_.objective(i).evaluate(b, {});
      else f[i] = set_.objective(i).evaluate(b, std::span<double>(&g[i * K], K));
    }
    double m = -HUGE_VAL;  // the scenario set is never empty (RobustOptions::validate)
    for (double v : f) m = std::max(m, v);
    double sum = 0.0;
    std::vector<double> w(n);
    for (std::size_t i = 0; i < n; ++i) sum += (w[i] = std::exp((f[i] - m) / tau_));
    if (!grad.empty()) {
      std::fill(grad.begin(), grad.end(), 0.0);
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < K; ++j) grad[j] += w[i] / sum * g[i * K + j];
    }
    return m + tau_ * std::log(sum);
  }

 private:
  const ScenarioSet& set_;
  double tau_;
};

bool minimised(ObjectiveKind k) {
  return k == ObjectiveKind::required_strength || k == ObjectiveKind::window_area || k == ObjectiveKind::full_quench ||
         k == ObjectiveKind::stribeck_area || k == ObjectiveKind::unstable_width;
}

}  // namespace

void RobustOptions::validate() const {
  require(!scenarios.empty() && scenarios.size() <= 10000, "scenarios", "needs 1..10000 scenarios");
  require(smoothing > 0.0 && smoothing <= 0.1, "smoothing", "must be in (0, 0.1]");
  require(stages >= 1 && stages <= 10, "stages", "must be in 1..10");
  for (const Scenario& s : scenarios) require(s.zeta >= 0.0 && std::isfinite(s.zeta), "zeta", "must be >= 0");
}

ScenarioSet::ScenarioSet(ObjectiveKind kind, const ObjectiveContext& nominal, const std::vector<Scenario>& scenarios) {
  require(minimised(kind), "objective",
          "a robust worst case needs a minimised objective: required_strength, window_area, full_quench or stribeck_area");
  for (const Scenario& s : scenarios) {
    laws_.push_back(make_friction_law(s.law, s.parameters));
    ObjectiveContext c = nominal;
    c.system.zeta = s.zeta;
    c.system.validate();
    contexts_.push_back(c);
  }
  // after every push: the contexts point at laws whose addresses are now fixed
  for (std::size_t i = 0; i < laws_.size(); ++i) {
    contexts_[i].law = laws_[i].get();
    objectives_.push_back(make_objective(kind, contexts_[i]));
  }
}

std::vector<double> ScenarioSet::values(const std::vector<double>& b) const {
  std::vector<double> out;
  for (const auto& f : objectives_) out.push_back(f->reported(f->evaluate(b, {})));
  return out;
}

RobustResult optimize_robust(const OptimizerOptions& options, const ScenarioSet& set, const RobustOptions& robust) {
  robust.validate();
  options.validate();
  RobustResult out;
  OptimizerOptions o = options;
  std::vector<double> start = o.start_coefficients.empty()
                                  ? start_coefficients(o.start, o.harmonics, o.constraints.normalisation, o.seed)
                                  : o.start_coefficients;
  const std::vector<double> at_start = set.values(start);
  const double scale = std::max(1e-300, std::abs(*std::max_element(at_start.begin(), at_start.end())));
  for (int j = 1; j <= robust.stages; ++j) {
    const double tau = scale * std::pow(robust.smoothing, static_cast<double>(j) / robust.stages);
    const SmoothMaxObjective objective(set, tau);
    OptimizationResult r = optimize_waveform(o, objective);
    ++out.stages_run;
    out.smoothing_bound = tau * std::log(static_cast<double>(set.size()));
    const bool usable = !r.b.empty();
    if (usable) o.start_coefficients = r.b;
    out.result = std::move(r);
    if (!usable || out.result.summary.termination == Termination::failed ||
        out.result.summary.termination == Termination::infeasible)
      break;
  }
  if (!out.result.b.empty()) {
    out.scenario_values = set.values(out.result.b);
    out.worst = static_cast<std::size_t>(std::max_element(out.scenario_values.begin(), out.scenario_values.end()) -
                                         out.scenario_values.begin());
    out.result.objective = out.scenario_values[out.worst];  // the true worst case, not F_τ
  }
  return out;
}

}  // namespace quench
