#pragma once
// Robust waveform design: the friction law of a real brake is not known exactly, so minimise the
// worst case of an objective over a set of scenarios (law family, its parameters, the damping).
//
// The worst case max_i f_i(b) is not differentiable where two scenarios tie, which is where a
// minimax optimum usually sits. It is replaced by the smooth maximum
//   F_τ(b) = τ log Σ_i exp(f_i(b)/τ),   max_i f_i ≤ F_τ ≤ max_i f_i + τ log N,
// whose gradient is the softmax-weighted Σ w_i ∇f_i; τ is lowered in stages (each solve starts
// from the last), to τ_final = smoothing × the worst case at the start. If the final solve finds
// the global minimum of F_τ, the worst case at its point exceeds the minimax optimum by at most
// τ_final log N (`smoothing_bound`): the worst case reported is the true max_i f_i, not F_τ.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "quench/model/friction.hpp"
#include "quench/optimize/optimize.hpp"

namespace quench {

/// One friction law and damping the brake may have.
struct Scenario {
  std::string law = "stribeck";               ///< registered law name (friction.hpp)
  std::map<std::string, double> parameters;   ///< its parameters (missing ones take the defaults)
  double zeta = 0.005;                        ///< damping ratio ζ ≥ 0 (F stays the nominal one)
};

struct RobustOptions {
  std::vector<Scenario> scenarios;  ///< 1…10000
  double smoothing = 1e-6;          ///< final τ relative to the starting worst case, (0, 0.1]
  int stages = 3;                   ///< τ = smoothing^(j/stages) × scale, j = 1…stages; 1…10
  void validate() const;            ///< throws InputError
};

/// The scenarios' laws and objectives, built once (the objective contexts point into it).
class ScenarioSet {
 public:
  /// `nominal` supplies everything but the law and ζ (speeds, window, stability options, F).
  /// Throws InputError for an unknown law or parameter, or an objective a law does not allow.
  ScenarioSet(ObjectiveKind kind, const ObjectiveContext& nominal, const std::vector<Scenario>& scenarios);
  std::size_t size() const { return objectives_.size(); }
  const Objective& objective(std::size_t i) const { return *objectives_[i]; }
  const FrictionLaw& law(std::size_t i) const { return *laws_[i]; }
  const SystemParams& system(std::size_t i) const { return contexts_[i].system; }
  /// The reported values of every scenario's objective at b.
  std::vector<double> values(const std::vector<double>& b) const;

 private:
  std::vector<std::unique_ptr<FrictionLaw>> laws_;
  std::vector<ObjectiveContext> contexts_;
  std::vector<std::unique_ptr<Objective>> objectives_;
};

struct RobustResult {
  OptimizationResult result;          ///< the last stage's solve; objective = the true worst case
  std::vector<double> scenario_values;  ///< each scenario's objective at result.b
  std::size_t worst = 0;              ///< the scenario of the worst case
  double smoothing_bound = 0.0;       ///< τ_final log N (see above)
  int stages_run = 0;
};

/// Minimises the worst case over `set` of the objective `options.objective` (one of
/// required_strength, window_area, full_quench, stribeck_area: minimised objectives).
RobustResult optimize_robust(const OptimizerOptions& options, const ScenarioSet& set, const RobustOptions& robust);

}  // namespace quench
