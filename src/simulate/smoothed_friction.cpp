#include "quench/simulate/smoothed_friction.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quench/core/error.hpp"
#include "quench/model/waveform_breaks.hpp"
#include "quench/simulate/runge_kutta.hpp"

namespace quench {

using std::numbers::pi;

void FrictionSmoothing::validate() const {
  require(std::isfinite(epsilon) && epsilon > 0.0, "epsilon", "must be finite and > 0");
  require(std::isfinite(creep_velocity) && creep_velocity >= 0.0, "creep_velocity", "must be finite and >= 0");
}

namespace {

template <bool Tangential, bool Normal>
struct SmoothRhs {
  using Vec = std::array<double, 2>;
  const SimulationModel& m;
  double two_zeta, F, v0, inv_eps, D = 0.0, aN = 0.0;
  // the forcing's phases, evaluated at offsets τ from now on the step's smooth piece
  // (waveform_breaks.hpp; the same scheme as simulate.cpp)
  PiecewiseWave tangential, normal;
  SmoothRhs(const SimulationModel& model, double epsilon)
      : m(model), two_zeta(2.0 * model.zeta), F(model.F), v0(model.v0), inv_eps(1.0 / epsilon) {
    if constexpr (Tangential) {
      D = model.tangential->amplitude;
      tangential = PiecewiseWave(model.tangential->waveform, model.tangential->frequency);
    }
    if constexpr (Normal) {
      aN = model.normal->amplitude;
      normal = PiecewiseWave(model.normal->waveform, model.normal->frequency);
    }
  }
  void start(double t) {
    tangential.start(t);
    normal.start(t);
  }
  double to_break() const { return std::min(tangential.to_piece_end(), normal.to_piece_end()); }
  void advance(double dt, bool limited) {
    tangential.advance(dt, limited && dt == tangential.to_piece_end());
    normal.advance(dt, limited && dt == normal.to_piece_end());
  }
  void operator()(double tau, const Vec& s, Vec& ds) const {
    const double x = s[0], y = s[1], w = v0 - y;
    double load = F;
    if constexpr (Normal) load *= 1.0 + aN * normal.value(tau);
    double acc = -x - two_zeta * y + load * m.law->mu_plus(std::abs(w)) * std::tanh(w * inv_eps);
    if constexpr (Tangential) acc += D * tangential.value(tau);
    ds[0] = y;
    ds[1] = acc;
  }
};

template <class Rhs, class Stepper>
SmoothedSummary run(const SimulationModel& m, const FrictionSmoothing& sm, const SimState& start, double t_end,
                    const IntegratorOptions& o, SimObserver* obs) {
  constexpr double exponent = 1.0 / (Stepper::error_order + 1);
  Rhs f(m, sm.epsilon);
  Stepper stepper;
  double fastest = 0.0;
  if (m.tangential) fastest = std::max(fastest, m.tangential->frequency);
  if (m.normal) fastest = std::max(fastest, m.normal->frequency);
  const double h_max = o.h_max > 0.0 ? o.h_max : (fastest > 0.0 ? 0.25 * 2 * pi / fastest : 0.5);
  const double creep = sm.creep_velocity > 0.0 ? sm.creep_velocity : 10.0 * sm.epsilon;
  auto phase_of = [&](double y) { return m.v0 - y >= 0.0 ? Phase::slip_positive : Phase::slip_negative; };

  SmoothedSummary sum;
  std::array<double, 2> s{start.x, start.y}, out{};
  double t = start.t, h = std::min(h_max, 1e-3);
  f.start(t);
  auto k1 = rk::FirstStage::evaluate;
  while (t < t_end) {
    if (sum.steps + sum.rejected >= o.max_steps) {
      sum.termination = SimTermination::max_steps;
      sum.message = "max_steps (" + std::to_string(o.max_steps) + ") reached at t = " + format_number(t, 10) +
                    " with epsilon = " + format_number(sm.epsilon, 3) + " (explicit steps are bounded by ~epsilon)";
      break;
    }
    const double to_break = f.to_break();  // the step stays on one smooth piece of the forcing
    const double hh = std::min({h, h_max, t_end - t, to_break});
    const bool on_break = hh == to_break;
    const double err = stepper.step(f, 0.0, s, hh, o.rel_tol, o.abs_tol, k1, out);  // in the offset from t
    if (!(err <= 1.0)) {
      ++sum.rejected;
      h = std::isfinite(err) ? hh * std::max(0.2, 0.9 * std::pow(std::max(err, 1e-300), -exponent)) : 0.1 * hh;
      k1 = rk::FirstStage::keep;
      if (!(h > 1e-15 * std::max(1.0, std::abs(t)))) {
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
    if (obs) {
      const auto dense = stepper.dense(f);
      const double t0 = t;
      SimSegment seg{t0, t + hh, phase_of(s[1]), [dense, t0, hh](double tt, double& x, double& y) {
                       const auto v = dense.at(hh > 0 ? (tt - t0) / hh : 0.0);
                       x = v[0];
                       y = v[1];
                     }};
      obs->on_segment(seg);
    }
    const int ends_in_creep = (std::abs(m.v0 - s[1]) <= creep ? 1 : 0) + (std::abs(m.v0 - out[1]) <= creep ? 1 : 0);
    sum.creep_time += 0.5 * hh * ends_in_creep;
    s = out;
    k1 = on_break ? rk::FirstStage::evaluate : rk::FirstStage::from_last;
    f.advance(hh, on_break);
    t = hh == t_end - t ? t_end : t + hh;
    ++sum.steps;
    h = hh * std::min(5.0, 0.9 * std::pow(std::max(err, 1e-300), -exponent));
  }
  sum.final_state = {t, s[0], s[1], phase_of(s[1])};
  return sum;
}

template <bool T, bool N>
SmoothedSummary run_with(const SimulationModel& m, const FrictionSmoothing& sm, const SimState& s, double t_end,
                         const IntegratorOptions& o, SimObserver* obs) {
  using F = SmoothRhs<T, N>;
  if (o.method == RkMethod::dopri5) return run<F, rk::Dopri5<2>>(m, sm, s, t_end, o, obs);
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
