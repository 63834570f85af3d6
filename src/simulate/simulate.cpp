#include "quench/simulate/simulate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <utility>

#include "integrator.hpp"
#include "quench/core/error.hpp"
#include "quench/core/polynomial_roots.hpp"
#include "quench/core/roots.hpp"
#include "quench/simulate/runge_kutta.hpp"

namespace quench {


void SimulationModel::validate() const {
  require(law != nullptr, "friction.law", "the simulation needs a friction law");
  require_nonnegative(zeta, "zeta");
  require_positive(F, "F");
  require_finite(v0, "v0");
  if (tangential) {
    require_nonnegative(tangential->amplitude, "D_T");
    require_positive(tangential->frequency, "R_T");
  }
  if (normal) {
    require_nonnegative(normal->amplitude, "a_N");
    require_positive(normal->frequency, "R_N");
    require(normal->amplitude * normal->waveform.peak() < 1.0, "a_N", "must keep F(t) > 0: a_N max|g_N| < 1");
  }
}

void IntegratorOptions::validate() const {
  require(rel_tol > 0.0 && rel_tol <= 1e-2, "rel_tol", "must be in (0, 1e-2], got " + format_number(rel_tol));
  require_positive(abs_tol, "abs_tol");
  require(event_tol > 0.0 && event_tol < 1e-3, "event_tol", "must be in (0, 1e-3), got " + format_number(event_tol));
  require(h_max >= 0.0, "h_max", "must be >= 0, got " + format_number(h_max));
  require(max_steps >= 1, "max_steps", "must be >= 1, got " + std::to_string(max_steps));
  require(max_events_at_instant >= 2, "max_events_at_instant", "must be >= 2, got " + std::to_string(max_events_at_instant));
  require(!(energy_balance && variational), "variational", "cannot be combined with energy_balance in one run");
}

double EnergyBalance::scale() const {
  return std::abs(E0) + std::abs(E1) + std::abs(damping) + std::abs(friction) + std::abs(dither);
}

namespace {

using namespace detail;

// Why the Taylor method cannot run this model (empty: it can): a friction law or a waveform
// without a Taylor kernel.
std::string missing_taylor_kernel(const SimulationModel& m) {
  if (!SlipFriction(*m.law, 1.0, m.v0, m.F).has_jet())
    return "taylor has no kernel for the friction law '" + m.law->name() + "'; dop853 integrated the slip phases";
  const auto check = [](const auto& dither, const char* which) -> std::string {
    if (dither && !PiecewiseWave(dither->waveform, dither->frequency).has_taylor())
      return std::string("taylor has no kernel for the ") + which + " waveform; dop853 integrated the slip phases";
    return {};
  };
  if (std::string n = check(m.tangential, "tangential"); !n.empty()) return n;
  return check(m.normal, "normal");
}

template <bool D, bool T, bool N, Extra X>
SimulationSummary run_method(const SimulationModel& m, const SimState& s, double t_end, const IntegratorOptions& o,
                             SimObserver* obs) {
  // error control on x and x' only with the work integrals (components 2–4 follow from them);
  // on everything with the variational equations (Φ is an output, its accuracy is the point)
  using F = Rhs<D, T, N, X>;
  constexpr std::size_t controlled = X == Extra::variational ? F::N : 2;
  if (o.method == IntegrationMethod::dopri5) {
    Integrator<F, rk::Dopri5<F::N, controlled>> integrator(m, o, obs);
    return integrator.run(s, t_end);
  }
  std::string note;
  if (o.method == IntegrationMethod::taylor) {
    note = missing_taylor_kernel(m);
    if (note.empty()) {
      Integrator<F, detail::TaylorStepper<F>> integrator(m, o, obs);
      SimulationSummary out = integrator.run(s, t_end);
      out.method = IntegrationMethod::taylor;
      return out;
    }
  }
  Integrator<F, rk::Dop853<F::N, controlled>> integrator(m, o, obs);
  SimulationSummary out = integrator.run(s, t_end);
  out.method = IntegrationMethod::dop853;
  out.method_note = std::move(note);
  return out;
}

template <bool D, bool T, bool N>
SimulationSummary run_with(const SimulationModel& m, const SimState& s, double t_end, const IntegratorOptions& o,
                           SimObserver* obs) {
  if (o.variational) return run_method<D, T, N, Extra::variational>(m, s, t_end, o, obs);
  if (o.energy_balance) return run_method<D, T, N, Extra::work>(m, s, t_end, o, obs);
  return run_method<D, T, N, Extra::none>(m, s, t_end, o, obs);
}

}  // namespace

SimulationSummary simulate(const SimulationModel& model, const SimState& initial, double t_end,
                           const IntegratorOptions& options, SimObserver* observer) {
  model.validate();
  options.validate();
  require_finite(initial.x, "x0");
  require_finite(initial.y, "y0");
  require_finite(initial.t, "t0");
  require_finite(t_end, "t_end");  // NaN would read as "before the initial time"
  require(t_end >= initial.t, "t_end", "must not be before the initial time");
  // The RHS is chosen once from the requested effects.
  const bool d = model.zeta > 0.0, t = model.tangential.has_value() && model.tangential->amplitude > 0.0,
             n = model.normal.has_value() && model.normal->amplitude > 0.0;
  SimulationModel m = model;
  if (!t) m.tangential.reset();
  if (!n) m.normal.reset();
  if (d && t && n) return run_with<true, true, true>(m, initial, t_end, options, observer);
  if (d && t) return run_with<true, true, false>(m, initial, t_end, options, observer);
  if (d && n) return run_with<true, false, true>(m, initial, t_end, options, observer);
  if (d) return run_with<true, false, false>(m, initial, t_end, options, observer);
  if (t && n) return run_with<false, true, true>(m, initial, t_end, options, observer);
  if (t) return run_with<false, true, false>(m, initial, t_end, options, observer);
  if (n) return run_with<false, false, true>(m, initial, t_end, options, observer);
  return run_with<false, false, false>(m, initial, t_end, options, observer);
}

}  // namespace quench
