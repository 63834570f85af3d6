#include "quench/simulate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "quench/error.hpp"
#include "quench/waveform_breaks.hpp"
#include "quench/polynomial_roots.hpp"
#include "quench/roots.hpp"
#include "quench/runge_kutta.hpp"

namespace quench {

using std::numbers::pi;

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
  require(rel_tol > 0.0 && rel_tol <= 1e-2, "rel_tol", "must be in (0, 1e-2]");
  require_positive(abs_tol, "abs_tol");
  require(event_tol > 0.0 && event_tol < 1e-3, "event_tol", "must be in (0, 1e-3)");
  require(h_max >= 0.0, "h_max", "must be >= 0");
  require(max_steps >= 1, "max_steps", "must be >= 1");
  require(max_events_at_instant >= 2, "max_events_at_instant", "must be >= 2");
}

double EnergyBalance::scale() const {
  return std::abs(E0) + std::abs(E1) + std::abs(damping) + std::abs(friction) + std::abs(dither);
}

namespace {

// The right-hand side, assembled at compile time from the requested effects and outputs: the
// state is (x, y) or, when the energy balance is asked for, (x, y, W_damping, W_friction, W_dither).
template <bool Damping, bool Tangential, bool Normal, bool Work>
struct Rhs {
  static constexpr std::size_t N = Work ? 5 : 2;
  using Vec = std::array<double, N>;
  const SimulationModel& m;
  double zeta, F, v0, D = 0.0, R = 1.0, aN = 0.0, RN = 1.0;
  explicit Rhs(const SimulationModel& model) : m(model), zeta(model.zeta), F(model.F), v0(model.v0) {
    if constexpr (Tangential) {
      D = model.tangential->amplitude;
      R = model.tangential->frequency;
    }
    if constexpr (Normal) {
      aN = model.normal->amplitude;
      RN = model.normal->frequency;
    }
  }
  // g(phase) by the half-period shape, with the phase reduced by a multiply instead of fmod
  // (this is the inner loop: fmod alone cost a third of a step).
  static double wave(const Waveform& w, double phase) {
    constexpr double two_pi = 2 * pi, inv = 1.0 / (2 * pi);
    double r = phase - two_pi * std::floor(phase * inv);
    if (r >= two_pi) r -= two_pi;
    if (r == 0.0 || r == pi) return 0.0;
    return r < pi ? w.g_half(r) : -w.g_half(r - pi);
  }
  double normal_force(double t) const {
    if constexpr (Normal) return F * (1.0 + aN * wave(m.normal->waveform, RN * t));
    else return F;
  }
  double dither(double t) const {
    if constexpr (Tangential) return D * wave(m.tangential->waveform, R * t);
    else return 0.0;
  }
  void operator()(double t, const Vec& s, double sign, Vec& ds) const {
    const double x = s[0], y = s[1];
    // continued past w = 0: a step that holds an event sees a smooth right-hand side; the
    // event is then located on its dense output and only the part before it is kept
    const double f = sign * normal_force(t) * m.law->mu_plus_continued(sign * (v0 - y));
    double acc = -x + f;
    if constexpr (Damping) acc -= 2.0 * zeta * y;
    double g = 0.0;
    if constexpr (Tangential) {
      g = dither(t);
      acc += g;
    }
    ds[0] = y;
    ds[1] = acc;
    if constexpr (Work) {
      ds[2] = Damping ? -2.0 * zeta * y * y : 0.0;
      ds[3] = f * y;
      ds[4] = g * y;
    }
  }
};

// The event function on one step: w(θ) = sign·(v0 − y(θ)) in the power basis of θ.
template <class Dense>
std::array<double, Dense::degree + 1> slip_velocity_polynomial(const Dense& d, double sign, double v0) {
  auto w = d.power_coefficients(1);
  for (double& c : w) c *= -sign;
  w[0] += sign * v0;
  return w;
}

// Skips the dense output of a step that cannot hold an event, where the dense output costs
// evaluations (DOP853: 3 of 15). The dense polynomial is the step's cubic Hermite interpolant
// plus θ²(1−θ)²·C(θ), and C ∝ h⁴ y⁽⁴⁾ varies slowly along the solution; the screen keeps the
// largest recent |C|/h⁴ and excludes an event only when the cubic's slip velocity stays above
// 16 times the correction that implies (Bernstein lower bound of the cubic). It is refreshed
// by a full dense output at least every 8th step, and every step it cannot clear gets the
// exact search.
template <class Stepper>
struct EventScreen {
  static constexpr double kSafety = 16.0;
  static constexpr int kRefresh = 8;
  double scale = HUGE_VAL;  // max recent |C|/h⁴ for the slip velocity; ∞ until measured
  int since = 0;            // steps since the last full dense output

  bool excludes_event(const Stepper& st, double sign, double v0, double h) {
    if constexpr (!Stepper::dense_needs_evaluations) {
      return false;
    } else {
      if (++since >= kRefresh || !std::isfinite(scale)) return false;
      const auto w = slip_velocity_polynomial(st.hermite(), sign, v0);
      const double h2 = h * h;
      return lower_bound_on_unit_interval(w) > kSafety * scale * h2 * h2 / 16.0;
    }
  }
  template <class Dense>
  void learn(const Dense& d, double h) {
    if constexpr (Stepper::dense_needs_evaluations) {
      double c = 0.0;
      for (std::size_t k = 4; k <= Dense::degree; ++k) c += std::abs(d.r[k][1]);
      const double h2 = h * h, measured = h2 > 0.0 ? c / (h2 * h2) : 0.0;
      scale = std::isfinite(scale) ? std::max(measured, 0.5 * scale) : measured;
      since = 0;
    }
  }
};

template <class F, class Stepper>
class Integrator {
  using Vec = typename F::Vec;
  static constexpr bool kWork = F::N == 5;
  static constexpr double kExponent = 1.0 / (Stepper::error_order + 1);

 public:
  Integrator(const SimulationModel& m, const IntegratorOptions& o, SimObserver* obs)
      : m_(m), o_(o), obs_(obs), f_(m) {
    if (m.tangential) {
      breaks_t_ = phase_breaks(m.tangential->waveform);
      R_t_ = m.tangential->frequency;
    }
    if (m.normal) {
      breaks_n_ = phase_breaks(m.normal->waveform);
      R_n_ = m.normal->frequency;
    }
    double fastest = 0.0;
    if (m.tangential) fastest = std::max(fastest, m.tangential->frequency);
    if (m.normal) fastest = std::max(fastest, m.normal->frequency);
    h_max_ = o.h_max > 0.0 ? o.h_max : (fastest > 0.0 ? 0.25 * 2 * pi / fastest : 0.5);
  }

  SimulationSummary run(SimState start, double t_end) {
    SimulationSummary sum;
    Vec s{};
    s[0] = start.x;
    s[1] = start.y;
    double t = start.t;
    Phase phase = initial_phase(t, s);
    double h = std::min(h_max_, 1e-3);
    auto k1 = rk::FirstStage::evaluate;  // how the next step gets f at its start
    while (t < t_end) {
      if (sum.steps + sum.rejected >= o_.max_steps) {
        sum.status = SimStatus::max_steps;
        sum.message = "max_steps reached at t = " + format_number(t, 10);
        break;
      }
      if (phase == Phase::stick) {
        const double t1 = stick_end(t, s[0], t_end);
        stick_segment(t, t1, s, sum);
        t = t1;
        if (t >= t_end) break;
        const double req = required_force(t_plus(t), s[0]);
        phase = req > 0.0 ? Phase::slip_positive : Phase::slip_negative;
        ++sum.unstick_events;
        if (!event(t, SimEventKind::unstick, s, sum)) break;
        k1 = rk::FirstStage::evaluate;
        continue;
      }
      const double sign = phase == Phase::slip_positive ? 1.0 : -1.0;
      auto rhs = [this, sign](double tt, const Vec& z, Vec& dz) { f_(tt, z, sign, dz); };
      const double limit = std::min({t_end, next_break(breaks_t_, R_t_, t), next_break(breaks_n_, R_n_, t)});
      const double hh = std::min({h, h_max_, limit - t});
      const bool to_limit = hh == limit - t;  // the step ends on a break (or t_end): land exactly
      // At a break the forcing may jump: the end stages are sampled a little inside the step,
      // far enough that the rounding of R·t cannot put them on the other side.
      const double inside = std::min(0.25 * hh, side_offset(t));
      const rk::StageTimes at{k1 == rk::FirstStage::evaluate ? inside : 0.0, to_limit ? inside : 0.0};
      Vec out;
      const double err = stepper_.step(rhs, t, s, hh, o_.rel_tol, o_.abs_tol, k1, out, at);
      if (!(err <= 1.0)) {
        ++sum.rejected;
        h = hh * std::max(0.2, 0.9 * std::pow(std::max(err, 1e-300), -kExponent));
        if (!std::isfinite(err)) h = 0.1 * hh;
        k1 = rk::FirstStage::keep;  // same start: f(t, s) is still valid
        continue;
      }
      // Event: the slip velocity w = sign·(v0 − y) reaching 0 inside the step. On the dense
      // output w is a polynomial in θ; its first down-crossing is isolated by Bernstein bounds
      // (polynomial_roots.hpp), so no event of the dense solution is missed, however short. A
      // slip that starts at w = 0 must first rise before a return to zero counts.
      std::optional<double> theta_event;
      if (obs_ || !screen_.excludes_event(stepper_, sign, m_.v0, hh)) {
        const auto dense = stepper_.dense(rhs);
        screen_.learn(dense, hh);
        const auto w = slip_velocity_polynomial(dense, sign, m_.v0);
        const double theta_tol = std::min(0.5, o_.event_tol * std::max(1.0, std::abs(t)) / std::max(hh, 1e-300));
        theta_event = first_down_crossing(w, theta_tol);
        if (!theta_event) segment(t, t + hh, phase, dense);
      }
      if (!theta_event) {
        s = out;
        // the next step reuses f at this end unless the step ended on a waveform break, where
        // the forcing may jump (t + hh can differ from limit by rounding: land on it exactly)
        k1 = to_limit ? rk::FirstStage::evaluate : rk::FirstStage::from_last;
        t = to_limit ? limit : t + hh;
        ++sum.steps;
        h = hh * std::min(5.0, 0.9 * std::pow(std::max(err, 1e-300), -kExponent));
        continue;
      }
      // Reach the event by a real step, refined by Newton on real steps (w' = −sign·x''), so
      // the slip velocity there is zero to rounding before it is projected.
      double he = *theta_event * hh;
      Vec at_event;
      for (int it = 0; it < 4; ++it) {
        stepper_.step(rhs, t, s, he, o_.rel_tol, o_.abs_tol, rk::FirstStage::keep, at_event, {at.start, 0.0});
        const double w_e = sign * (m_.v0 - at_event[1]);
        Vec d;
        f_(t + he, at_event, sign, d);
        const double dw = -sign * d[1];
        if (!(std::abs(dw) > 0.0) || std::abs(w_e) <= 1e-15 * std::max(1.0, std::abs(m_.v0))) break;
        const double next = std::clamp(he - w_e / dw, 0.0, hh);
        if (next == he) break;
        he = next;
      }
      k1 = rk::FirstStage::evaluate;
      if (obs_) segment(t, t + he, phase, stepper_.dense(rhs));
      ++sum.steps;
      s = at_event;
      t += he;
      s[1] = m_.v0;
      const double req = required_force(t, s[0]);
      if (std::abs(req) <= m_.law->static_level() * f_.normal_force(t)) {
        phase = Phase::stick;
        ++sum.stick_events;
        if (!event(t, SimEventKind::stick, s, sum)) break;
      } else {
        phase = req > 0.0 ? Phase::slip_positive : Phase::slip_negative;
        ++sum.reversal_events;
        if (!event(t, SimEventKind::reversal, s, sum)) break;
      }
    }
    sum.final_state = {t, s[0], s[1], phase};
    if constexpr (kWork) {
      EnergyBalance e;
      e.E0 = 0.5 * (start.x * start.x + start.y * start.y);
      e.E1 = 0.5 * (s[0] * s[0] + s[1] * s[1]);
      e.damping = s[2];
      e.friction = s[3];
      e.dither = s[4];
      sum.energy = e;
    }
    return sum;
  }

 private:
  // A time offset past which the side of a waveform break at t is unambiguous: the phase R·t
  // carries a rounding error of about 1e-16·R|t|, the offset moves it by 1e-13·R·max(1, |t|).
  static double side_offset(double t) { return 1e-13 * std::max(1.0, std::abs(t)); }
  double t_plus(double t) const { return t + side_offset(t); }
  double required_force(double t, double x) const { return 2.0 * m_.zeta * m_.v0 + x - f_.dither(t); }

  Phase initial_phase(double t, const Vec& s) const {
    if (s[1] == m_.v0 && std::abs(required_force(t_plus(t), s[0])) <= m_.law->static_level() * f_.normal_force(t_plus(t)))
      return Phase::stick;
    if (s[1] == m_.v0) return required_force(t_plus(t), s[0]) > 0.0 ? Phase::slip_positive : Phase::slip_negative;
    return m_.v0 - s[1] > 0.0 ? Phase::slip_positive : Phase::slip_negative;
  }

  // First time after t0 at which |f_req| exceeds the static bound, on the exact stick motion.
  double stick_end(double t0, double x0, double t_end) const {
    auto excess = [&](double t) {
      const double x = x0 + m_.v0 * (t - t0);
      return std::abs(required_force(t, x)) - m_.law->static_level() * f_.normal_force(t);
    };
    double fastest = 0.0;
    if (m_.tangential) fastest = std::max(fastest, m_.tangential->frequency);
    if (m_.normal) fastest = std::max(fastest, m_.normal->frequency);
    const double dt = fastest > 0.0 ? 2 * pi / fastest / 64.0 : 0.05;
    double a = t0;
    while (a < t_end) {
      double b = std::min({a + dt, t_end, next_break(breaks_t_, R_t_, a), next_break(breaks_n_, R_n_, a)});
      // one-sided values inside [a, b]: the forcing is smooth there
      const double lo = a + 1e-13 * std::max(1.0, std::abs(a)) , hi = b - 1e-13 * std::max(1.0, std::abs(b));
      if (hi > lo && excess(lo) > 0.0) return a;  // a jump at a ended the stick
      if (hi > lo && excess(hi) > 0.0) {
        RootOptions ro;
        ro.x_abs_tol = o_.event_tol * std::max(1.0, std::abs(a));
        ro.x_rel_tol = 0.0;
        return find_root(excess, lo, hi, ro).root;
      }
      a = b;
    }
    return t_end;
  }

  void stick_segment(double t0, double t1, Vec& s, SimulationSummary& sum) {
    const double v0 = m_.v0, dt = t1 - t0, x0 = s[0];
    // exact works: damping −2ζ v0² Δt, dither D v0 ∫ g = (D v0 / R)(G(R t1) − G(R t0)),
    // friction v0 ∫ f_req dt with f_req = 2ζ v0 + x − D g.
    double dither_work = 0.0;
    if (m_.tangential) {
      const auto& d = *m_.tangential;
      dither_work = d.amplitude * v0 / d.frequency * (d.waveform.G(d.frequency * t1) - d.waveform.G(d.frequency * t0));
    }
    const double x_integral = x0 * dt + 0.5 * v0 * dt * dt;
    if constexpr (kWork) {
      s[2] += -2.0 * m_.zeta * v0 * v0 * dt;
      s[4] += dither_work;
      s[3] += v0 * (2.0 * m_.zeta * v0 * dt + x_integral) - dither_work;
    }
    s[0] = x0 + v0 * dt;
    s[1] = v0;
    sum.stick_time += dt;
    if (obs_) {
      SimSegment seg{t0, t1, Phase::stick, [x0, t0, v0](double t, double& x, double& y) {
                       x = x0 + v0 * (t - t0);
                       y = v0;
                     }};
      obs_->on_segment(seg);
    }
  }

  template <class Dense>
  void segment(double t0, double t1, Phase phase, const Dense& d) {
    if (!obs_) return;
    const double h = t1 - t0;
    SimSegment seg{t0, t1, phase, [d, t0, h](double t, double& x, double& y) {
                     const auto v = d.at(h > 0 ? (t - t0) / h : 0.0);
                     x = v[0];
                     y = v[1];
                   }};
    obs_->on_segment(seg);
  }

  // Records an event; false (and a zeno status) when too many pile up at one instant.
  bool event(double t, SimEventKind kind, const Vec& s, SimulationSummary& sum) {
    if (std::abs(t - last_event_t_) <= 1e-12 * std::max(1.0, std::abs(t))) ++events_here_;
    else events_here_ = 1;
    last_event_t_ = t;
    if (obs_) obs_->on_event({t, kind, s[0], s[1]});
    if (events_here_ > o_.max_events_at_instant) {
      sum.status = SimStatus::zeno;
      sum.message = std::to_string(events_here_) + " events within 1e-12 of t = " + format_number(t, 12) +
                    " (a Zeno sequence): stopped";
      return false;
    }
    return true;
  }

  const SimulationModel& m_;
  const IntegratorOptions& o_;
  SimObserver* obs_;
  F f_;
  Stepper stepper_;
  EventScreen<Stepper> screen_;
  std::vector<double> breaks_t_, breaks_n_;
  double R_t_ = 1.0, R_n_ = 1.0, h_max_ = 0.5;
  double last_event_t_ = -HUGE_VAL;
  int events_here_ = 0;
};

template <bool D, bool T, bool N, bool W>
SimulationSummary run_method(const SimulationModel& m, const SimState& s, double t_end, const IntegratorOptions& o,
                             SimObserver* obs) {
  // error control on x and x' only: the work integrals (components 2–4) follow from them
  using F = Rhs<D, T, N, W>;
  if (o.method == RkMethod::dopri5) {
    Integrator<F, rk::Dopri5<F::N, 2>> integrator(m, o, obs);
    return integrator.run(s, t_end);
  }
  Integrator<F, rk::Dop853<F::N, 2>> integrator(m, o, obs);
  return integrator.run(s, t_end);
}

template <bool D, bool T, bool N>
SimulationSummary run_with(const SimulationModel& m, const SimState& s, double t_end, const IntegratorOptions& o,
                           SimObserver* obs) {
  if (o.energy_balance) return run_method<D, T, N, true>(m, s, t_end, o, obs);
  return run_method<D, T, N, false>(m, s, t_end, o, obs);
}

}  // namespace

SimulationSummary simulate(const SimulationModel& model, const SimState& initial, double t_end,
                           const IntegratorOptions& options, SimObserver* observer) {
  model.validate();
  options.validate();
  require_finite(initial.x, "x0");
  require_finite(initial.y, "y0");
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
