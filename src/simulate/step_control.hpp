#pragma once
// Step-size control of the adaptive loops (simulate.cpp, smoothed_friction.cpp), kept apart from
// the stepper (runge_kutta.hpp) and from what a run observes, as Boost.Odeint keeps stepper,
// controller and observer apart: the size of the next trial step (on one smooth piece of the
// forcing, ending at t_end at the latest), the new size after an accepted or rejected step
// (the standard err^(−1/(q+1)) rule with safety 0.9, growth ≤ 5, shrink ≥ 0.2), and where the
// next step's first stage comes from.
#include <algorithm>
#include <cmath>

#include "quench/simulate/runge_kutta.hpp"

namespace quench::detail {

template <class Stepper>
class StepControl {
 public:
  explicit StepControl(double h_max) : h_max_(h_max), h_(std::min(h_max, 1e-3)) {}

  struct Trial {
    double h;       ///< the trial step
    bool on_break;  ///< it ends on a break of the forcing, where the forcing may jump
  };
  /// The next trial: the proposed size, cut to h_max, to the time left and to the forcing's break.
  Trial next(double remaining, double to_break) const {
    const double hh = std::min({h_, h_max_, remaining, to_break});
    return {hh, hh == to_break};
  }
  /// After a rejected trial of size hh: a smaller proposal; the next trial starts where this one did.
  void rejected(double err, double hh) {
    h_ = hh * std::max(0.2, 0.9 * inverse_root(err));
    if (!std::isfinite(err)) h_ = 0.1 * hh;
    first_ = rk::FirstStage::keep;  // same start: f(t, s) is still valid
  }
  /// After an accepted step of size hh: the next proposal. The next step reuses f at this end
  /// unless the step ended on a break of the forcing.
  void accepted(double err, double hh, bool on_break) {
    h_ = hh * std::min(5.0, 0.9 * inverse_root(err));
    first_ = on_break ? rk::FirstStage::evaluate : rk::FirstStage::from_last;
  }
  /// The state changed other than by a step (an event, a stick phase): f must be evaluated anew.
  void restart() { first_ = rk::FirstStage::evaluate; }
  rk::FirstStage first_stage() const { return first_; }
  double proposal() const { return h_; }

 private:
  static constexpr double kExponent = 1.0 / (Stepper::error_order + 1);
  // err^(−1/(q+1)), the step-size factor's core, once per step: for DOP853 (q + 1 = 6) a square
  // and a cube root, several times cheaper than pow
  static double inverse_root(double err) {
    err = std::max(err, 1e-300);
    if constexpr (Stepper::error_order == 5) return 1.0 / std::cbrt(std::sqrt(err));
    else return std::pow(err, -kExponent);
  }

  double h_max_, h_;
  rk::FirstStage first_ = rk::FirstStage::evaluate;
};

}  // namespace quench::detail
