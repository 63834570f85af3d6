#include "quench/simulate/smoothed_friction.hpp"

#include <algorithm>
#include <cmath>

#include "quench/core/error.hpp"
#include "forcing.hpp"
#include "run_time.hpp"
#include "quench/simulate/runge_kutta.hpp"
#include "step_control.hpp"

namespace quench {

void FrictionSmoothing::validate() const {
  require(std::isfinite(epsilon) && epsilon > 0.0, "epsilon", "must be finite and > 0");
  require(std::isfinite(creep_velocity) && creep_velocity >= 0.0, "creep_velocity", "must be finite and >= 0");
}

namespace {

template <bool Tangential, bool Normal>
struct SmoothRhs {
  using Vec = std::array<double, 2>;
  const SimulationModel& m;
  double two_zeta, F, v0, inv_eps;
  detail::Forcing<Tangential, Normal> forcing;  // the same forcing scheme as simulate.cpp
  SmoothRhs(const SimulationModel& model, double epsilon)
      : m(model), two_zeta(2.0 * model.zeta), F(model.F), v0(model.v0), inv_eps(1.0 / epsilon), forcing(model) {}
  void operator()(double tau, const Vec& s, Vec& ds) const {
    const double x = s[0], y = s[1], w = v0 - y;
    double load = F;
    if constexpr (Normal) load *= 1.0 + forcing.load_modulation(tau);
    double acc = -x - two_zeta * y + load * m.law->mu_plus(std::abs(w)) * std::tanh(w * inv_eps);
    if constexpr (Tangential) acc += forcing.dither(tau);
    ds[0] = y;
    ds[1] = acc;
  }
};

Phase slip_phase_of(double v0, double y) { return v0 - y >= 0.0 ? Phase::slip_positive : Phase::slip_negative; }

// The accepted step from t to t + hh as one segment of the dense output.
template <class Stepper, class Rhs>
void observe_step(Stepper& stepper, const Rhs& f, double t, double hh, Phase phase, SimObserver& obs) {
  const auto dense = stepper.dense(f);
  SimSegment seg{t, t + hh, phase, [dense, t, hh](double tt, double& x, double& y) {
                   const auto v = dense.at(hh > 0 ? (tt - t) / hh : 0.0);
                   x = v[0];
                   y = v[1];
                 }};
  obs.on_segment(seg);
}

// The plain adaptive loop: the exact integrator's step control and forcing (step_control.hpp,
// forcing.hpp) without events or stick phases, since the smoothed model has neither.
template <class Rhs, class Stepper>
SmoothedSummary run(const SimulationModel& m, const FrictionSmoothing& sm, const SimState& start, double t_end,
                    const IntegratorOptions& o, SimObserver* obs) {
  Rhs f(m, sm.epsilon);
  Stepper stepper;
  detail::StepControl<Stepper> control(detail::largest_step(m, o));
  const double creep = sm.creep_velocity > 0.0 ? sm.creep_velocity : 10.0 * sm.epsilon;
  SmoothedSummary sum;
  std::array<double, 2> s{start.x, start.y}, out{};
  detail::RunTime clock;  // the forcing follows this clock exactly (PiecewiseWave::move_to)
  clock.set(start.t);
  double t = start.t;
  f.forcing.start(t);
  while (t < t_end) {
    if (sum.steps + sum.rejected >= o.max_steps) {
      sum.termination = SimTermination::max_steps;
      sum.message = "max_steps (" + std::to_string(o.max_steps) + ") reached at t = " + format_number(t, 10) +
                    " with epsilon = " + format_number(sm.epsilon, 3) + " (explicit steps are bounded by ~epsilon)";
      break;
    }
    const double remaining = clock.remaining(t_end);
    const auto trial = control.next(remaining, f.forcing.to_break());
    const double hh = trial.h;
    const double err = stepper.step(f, 0.0, s, hh, o.rel_tol, o.abs_tol, control.first_stage(), out);  // in the offset from t
    if (!(err <= 1.0)) {
      ++sum.rejected;
      control.rejected(err, hh);
      if (!(control.proposal() > 1e-15 * std::max(1.0, std::abs(t)))) {
        sum.termination = SimTermination::failed;
        sum.message = "step size underflow at t = " + format_number(t, 10);
        break;
      }
      continue;
    }
    if (!std::isfinite(out[0]) || !std::isfinite(out[1])) {
      sum.termination = SimTermination::failed;
      sum.message = "non-finite state at t = " + format_number(t + hh, 10);
      break;
    }
    if (obs) observe_step(stepper, f, t, hh, slip_phase_of(m.v0, s[1]), *obs);
    const int ends_in_creep = (std::abs(m.v0 - s[1]) <= creep ? 1 : 0) + (std::abs(m.v0 - out[1]) <= creep ? 1 : 0);
    sum.creep_time += 0.5 * hh * ends_in_creep;
    s = out;
    control.accepted(err, hh, trial.on_break);
    if (hh == remaining) clock.set(t_end);
    else clock.advance(hh);
    f.forcing.move_to(clock.t, clock.lo, hh, trial.on_break);
    t = clock.t;
    ++sum.steps;
  }
  sum.final_state = {t, s[0], s[1], slip_phase_of(m.v0, s[1])};
  return sum;
}

template <bool T, bool N>
SmoothedSummary run_with(const SimulationModel& m, const FrictionSmoothing& sm, const SimState& s, double t_end,
                         const IntegratorOptions& o, SimObserver* obs) {
  using F = SmoothRhs<T, N>;
  if (o.method == IntegrationMethod::dopri5) return run<F, rk::Dopri5<2>>(m, sm, s, t_end, o, obs);
  return run<F, rk::Dop853<2>>(m, sm, s, t_end, o, obs);
}

}  // namespace

SmoothedSummary simulate_smoothed(const SimulationModel& model, const FrictionSmoothing& smoothing,
                                  const SimState& initial, double t_end, const IntegratorOptions& options,
                                  SimObserver* observer) {
  model.validate();
  smoothing.validate();
  options.validate();
  require(!options.energy_balance, "energy_balance", "is not available for the smoothed-friction model");
  require_finite(initial.x, "x0");
  require_finite(initial.y, "y0");
  require_finite(initial.t, "t0");
  require_finite(t_end, "t_end");  // NaN would read as "before the initial time"
  require(t_end >= initial.t, "t_end", "must not be before the initial time");
  const bool t = model.tangential.has_value() && model.tangential->amplitude > 0.0,
             n = model.normal.has_value() && model.normal->amplitude > 0.0;
  SimulationModel m = model;
  if (!t) m.tangential.reset();
  if (!n) m.normal.reset();
  if (t && n) return run_with<true, true>(m, smoothing, initial, t_end, options, observer);
  if (t) return run_with<true, false>(m, smoothing, initial, t_end, options, observer);
  if (n) return run_with<false, true>(m, smoothing, initial, t_end, options, observer);
  return run_with<false, false>(m, smoothing, initial, t_end, options, observer);
}

}  // namespace quench
