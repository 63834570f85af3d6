#pragma once
// The smoothed-friction shortcut, for comparison with the exact stick-slip model of simulate.hpp:
// the set-valued sign(w) of the friction law is replaced by tanh(w/ε), so equation (1) becomes
// one smooth ODE with no events,
//   x'' + 2ζ x' + x = F(t) μ₊(|w|) tanh(w/ε) + D_T g(R_T t),   w = v0 − x',
// F(t) = F (1 + a_N g_N(R_N t)). It is what many codes integrate instead of tracking sticks. As
// ε → 0 its solutions approach the stick-slip ones (sticking becomes a creep at |w| ~ ε), but
// near w = 0 the friction's slope in x' is −F μ₊(0)/ε: the ODE is stiff, and an explicit
// pair's step is bounded by its stability region, h ≲ c ε. The cost of a run therefore grows
// like (creep time)/ε; max_steps bounds it and the termination says when the bound was hit.
//
// The same embedded pairs as the exact model (runge_kutta.hpp), a plain adaptive loop, steps
// landing exactly on the kinks and jumps of the waveforms (stage offsets as in simulate.cpp).
#include "quench/simulate/simulate.hpp"

namespace quench {

struct FrictionSmoothing {
  double epsilon = 1e-3;  ///< ε > 0 (velocity units): sign(w) → tanh(w/ε)
  /// |w| below which time counts as creep (the stick-fraction proxy SmoothedSummary::creep_time);
  /// 0 = 10 ε. In a creep, w = ε atanh(f_req / (μ₊(0) F)): below 10 ε unless |f_req| is within
  /// 4e-9 of the static bound.
  double creep_velocity = 0.0;
  void validate() const;  ///< throws InputError
};

/// The smoothed run's outcome (the Summary contract of quench/core/summary.hpp).
struct SmoothedSummary {
  SimTermination termination = SimTermination::completed;  ///< completed, max_steps or failed (never zeno: no events)
  std::string message;  ///< why a run stopped early, naming the bound it hit; empty when completed
  SimState final_state;                     ///< phase: the sign of w (never stick)
  long steps = 0, rejected = 0;
  double creep_time = 0.0;  ///< time with |w| ≤ creep_velocity (trapezoid rule on step ends)
  /// "smoothed simulation: <termination> — <message, or where it ended>; steps, rejected".
  std::string brief_report() const;
};

/// Integrates the smoothed model from `initial` to t_end. Uses the options' method, rel_tol,
/// abs_tol, h_max and max_steps (event_tol and max_events_at_instant do not apply: there are no
/// events; energy_balance is not available and throws InputError). The observer sees one
/// segment per accepted step (dense output) and no events.
SmoothedSummary simulate_smoothed(const SimulationModel& model, const FrictionSmoothing& smoothing,
                                  const SimState& initial, double t_end, const IntegratorOptions& options = {},
                                  SimObserver* observer = nullptr);

}  // namespace quench
