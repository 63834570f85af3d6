#pragma once
// The event-driven run of simulate(): slip phases by a stepper (an embedded Runge–Kutta pair
// under step-size control, or the Taylor stepper), events located on each step's polynomial,
// exact stick phases, observers. One object per run.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <utility>

#include "forcing.hpp"
#include "run_time.hpp"
#include "slip_rhs.hpp"
#include "step_control.hpp"
#include "taylor_stepper.hpp"
#include "quench/core/error.hpp"
#include "quench/core/polynomial_roots.hpp"
#include "quench/core/roots.hpp"
#include "quench/simulate/runge_kutta.hpp"
#include "quench/simulate/simulate.hpp"

namespace quench::detail {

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

// The event-driven run: slip steps of an embedded pair under step-size control (step_control.hpp),
// each accepted step searched for the slip velocity reaching zero on its dense output (the
// event), and stick phases integrated exactly (the mass moves with the belt) until the required
// force leaves the static band. One object per run: the run's state is its members.
template <class T>
struct IsTaylor : std::false_type {};
template <class R>
struct IsTaylor<detail::TaylorStepper<R>> : std::true_type {};

// The members a stepper family needs and the other does not.
struct NoControl {};

template <class F, class Stepper>
class Integrator {
  using Vec = typename F::Vec;
  static constexpr bool kWork = F::Work, kVar = F::Var;
  static constexpr bool kTaylor = IsTaylor<Stepper>::value;

 public:
  Integrator(const SimulationModel& m, const IntegratorOptions& o, SimObserver* obs)
      : m_(m), o_(o), obs_(obs), f_(m), stepper_(make_stepper(o)), control_(make_control(m, o)) {}

  SimulationSummary run(SimState start, double t_end) {
    begin(start, t_end);
    unsigned long iterations = 0;
    while (now_.t < t_end) {
      if (o_.checkpoint && (++iterations & 1023u) == 0) o_.checkpoint();
      if (sum_.steps + sum_.rejected >= o_.max_steps) {
        stop(SimTermination::max_steps, "max_steps reached at t = " + format_number(now_.t, 10));
        break;
      }
      bool go_on;
      if (phase_ == Phase::stick) go_on = stick_phase();
      else if constexpr (kTaylor) go_on = taylor_step();
      else go_on = slip_step();
      if (!go_on) break;
    }
    return finish(start);
  }

 private:
  static Stepper make_stepper(const IntegratorOptions& o) {
    if constexpr (kTaylor) return Stepper(o.rel_tol, o.abs_tol);
    else return Stepper();
  }
  static auto make_control(const SimulationModel& m, const IntegratorOptions& o) {
    if constexpr (kTaylor) return NoControl{};
    else return detail::StepControl<Stepper>(detail::largest_step(m, o));
  }
  void restart_control() {
    if constexpr (!kTaylor) control_.restart();
  }
  void begin(const SimState& start, double t_end) {
    s_[0] = start.x;
    s_[1] = start.y;
    if constexpr (kVar) {
      s_[2] = 1.0;  // Φ(t0) = I
      s_[5] = 1.0;
    }
    t_end_ = t_end;
    now_.set(start.t);
    f_.forcing.start(now_.t);
    phase_ = initial_phase(s_);
  }

  SimulationSummary finish(const SimState& start) {
    sum_.final_state = {now_.t, s_[0], s_[1], phase_};
    if constexpr (kVar) sum_.variational = VariationalSummary{{s_[2], s_[3], s_[4], s_[5]}, s_[6]};
    if constexpr (kWork) {
      EnergyBalance e;
      e.E0 = 0.5 * (start.x * start.x + start.y * start.y);
      e.E1 = 0.5 * (s_[0] * s_[0] + s_[1] * s_[1]);
      e.damping = s_[2];
      e.friction = s_[3];
      e.dither = s_[4];
      sum_.energy = e;
    }
    return sum_;
  }

  void stop(SimTermination termination, std::string message) {
    sum_.termination = termination;
    sum_.message = std::move(message);
  }

  // A stick phase, exact: the mass moves with the belt until the required force leaves the static
  // band, then slips the way it pushes. False: the run ends (t_end reached, or a failure).
  bool stick_phase() {
    const double t = now_.t;
    const double dither_phase0 = f_.forcing.tangential.phase();
    const StickEnd end = stick_end(s_[0]);  // moves the clock and the forcing on to the end
    if (end.exhausted) {
      stop(SimTermination::failed, "the stick-end search hit its evaluation bound at t = " + format_number(t, 12));
      return false;
    }
    stick_segment(t, end.duration, dither_phase0);
    if (end.at_t_end) return false;
    phase_ = end.direction > 0 ? Phase::slip_positive : Phase::slip_negative;
    ++sum_.unstick_events;
    restart_control();
    return event(now_.t, SimEventKind::unstick);
  }

  // One trial step of the slip phase, accepted or rejected; an accepted step that holds an event
  // ends on it. False: the run ends.
  // Inlined into the run loop: a call per step cost the default run (DOP853, 1e-10) several
  // per cent of its wall time, for steps of ~500 ns.
  [[gnu::always_inline]] bool slip_step() {
    const double sign = phase_ == Phase::slip_positive ? 1.0 : -1.0;
    // the stepper works in the offset τ from t (see Rhs)
    auto rhs = [this, &friction = f_.friction(sign)](double tau, const Vec& z, Vec& dz) { f_(tau, z, friction, dz); };
    const double remaining = now_.remaining(t_end_);
    const auto trial = control_.next(remaining, f_.forcing.to_break());
    const double hh = trial.h;
    Vec out;
    const double err = stepper_.step(rhs, 0.0, s_, hh, o_.rel_tol, o_.abs_tol, control_.first_stage(), out);
    if (!(err <= 1.0)) {
      ++sum_.rejected;
      control_.rejected(err, hh);
      return true;
    }
    const std::optional<double> theta = locate_event(rhs, sign, hh);
    if (!theta) {
      s_ = out;
      control_.accepted(err, hh, trial.on_break);
      move_on(hh, remaining, trial.on_break);
      ++sum_.steps;
      return true;
    }
    reach_event(rhs, sign, *theta * hh, hh);
    return land_on_belt_speed(sign);
  }

  // Event location: the slip velocity w = sign·(v0 − y) reaching 0 inside the accepted step of
  // size hh, as θ ∈ (0, 1]. On the dense output w is a polynomial in θ; its first down-crossing is
  // isolated by Bernstein bounds (polynomial_roots.hpp), so no event of the dense solution is
  // missed, however short. A slip that starts at w = 0 must first rise before a return to zero
  // counts. A step without an event goes to the observer whole.
  template <class StepRhs>
  [[gnu::always_inline]] std::optional<double> locate_event(const StepRhs& rhs, double sign, double hh) {
    if (!obs_ && screen_.excludes_event(stepper_, sign, m_.v0, hh)) return std::nullopt;
    const auto dense = stepper_.dense(rhs);
    screen_.learn(dense, hh);
    const auto w = slip_velocity_polynomial(dense, sign, m_.v0);
    const double t = now_.t;
    const double scale = std::max(1.0, std::abs(t)) / std::max(hh, 1e-300);
    const double theta_tol = std::min(0.5, o_.event_tol * scale);
    // crossings are told apart down to the rounding of t, whatever event_tol asks for
    const double isolation = std::max(1e-14, 16.0 * std::numeric_limits<double>::epsilon() * scale);
    const std::optional<double> theta = first_down_crossing(w, theta_tol, isolation);
    if (!theta) segment(t, t + hh, phase_, dense);
    return theta;
  }

  // Reaches the event at he (≤ hh) by a real step, refined by Newton on real steps
  // (w' = −sign·x''), so the slip velocity there is zero to rounding before it is projected.
  template <class StepRhs>
  void reach_event(const StepRhs& rhs, double sign, double he, double hh) {
    Vec at_event;
    for (int it = 0; it < 4; ++it) {
      stepper_.step(rhs, 0.0, s_, he, o_.rel_tol, o_.abs_tol, rk::FirstStage::keep, at_event);
      const double w_e = sign * (m_.v0 - at_event[1]);
      Vec d;
      f_(he, at_event, sign, d);
      const double dw = -sign * d[1];
      if (!(std::abs(dw) > 0.0) || std::abs(w_e) <= 1e-15 * std::max(1.0, std::abs(m_.v0))) break;
      const double next = std::clamp(he - w_e / dw, 0.0, hh);
      if (next == he) break;
      he = next;
    }
    restart_control();
    if (obs_) segment(now_.t, now_.t + he, phase_, stepper_.dense(rhs));
    ++sum_.steps;
    s_ = at_event;
    move_on(he, HUGE_VAL, false);
    s_[1] = m_.v0;
  }

  // The run's clock and the forcing on by dt (to t_end when dt is all that remained); on_break:
  // dt is the forcing's time to its next break.
  void move_on(double dt, double remaining, bool on_break) {
    if (dt == remaining) now_.set(t_end_);
    else now_.advance(dt);
    f_.forcing.move_to(now_.t, now_.lo, dt, on_break);
  }

  // One Taylor step of the slip phase (taylor_stepper.hpp): the series at the current state, cut
  // at the forcing's next break and at t_end; an event inside it ends the step on the event.
  // Never rejected. False: the run ends.
  bool taylor_step() {
    const double sign = phase_ == Phase::slip_positive ? 1.0 : -1.0;
    // the series holds up to the next kink: breaks where the forcing stays one line are passed
    const double remaining = now_.remaining(t_end_), to_kink = f_.forcing.to_kink();
    const auto step = stepper_.step(f_, s_, f_.friction(sign), std::min({h_cap_, remaining, to_kink}));
    if (!(step.allowed > 0.0)) {
      stop(SimTermination::failed, "the Taylor series is not finite at t = " + format_number(now_.t, 12));
      return false;
    }
    const double hh = step.h;
    const bool on_break = hh == f_.forcing.to_break();
    if (const std::optional<double> tau = taylor_event(sign, hh, step.y_tail)) {
      if (obs_) taylor_segment(*tau);
      s_ = stepper_.at(*tau);
      ++sum_.steps;
      move_on(*tau, HUGE_VAL, false);
      s_[1] = m_.v0;
      return land_on_belt_speed(sign);
    }
    if (obs_) taylor_segment(hh);
    s_ = step.end;
    move_on(hh, remaining, on_break);
    ++sum_.steps;
    return true;
  }

  // The first zero of the slip velocity w = sign·(v0 − y) in (0, hh] on the Taylor polynomial,
  // refined by Newton on it to rounding. Most steps are cleared by w(0) > Σ_{k≥1} |w_k| hh^k.
  // y_tail = Σ_{k≥1} |y_k| hh^k.
  std::optional<double> taylor_event(double sign, double hh, double y_tail) const {
    const std::size_t p = stepper_.order();
    const auto& y = stepper_.series(1);
    const double w0 = sign * (m_.v0 - y[0]);
    if (w0 > y_tail) return std::nullopt;
    std::array<double, detail::kMaxTaylorOrder + 1> w;  // w(θ hh) = Σ w_k θ^k
    w[0] = w0;
    double power = 1.0;
    for (std::size_t k = 1; k <= p; ++k) {
      power *= hh;
      w[k] = -sign * y[k] * power;
    }
    const double scale = std::max(1.0, std::abs(now_.t)) / std::max(hh, 1e-300);
    const double theta_tol = std::min(0.5, o_.event_tol * scale);
    const double isolation = std::max(1e-14, 16.0 * std::numeric_limits<double>::epsilon() * scale);
    const std::optional<double> theta = first_down_crossing(std::span<const double>(w.data(), p + 1), theta_tol, isolation);
    if (!theta) return std::nullopt;
    double tau = *theta * hh;
    for (int it = 0; it < 4; ++it) {
      const double w_e = sign * (m_.v0 - stepper_.value(1, tau)), dw = -sign * stepper_.derivative(1, tau);
      if (!(std::abs(dw) > 0.0) || std::abs(w_e) <= 1e-15 * std::max(1.0, std::abs(m_.v0))) break;
      const double next = std::clamp(tau - w_e / dw, 0.0, hh);
      if (next == tau) break;
      tau = next;
    }
    return tau;
  }

  // The Taylor polynomial of x and x' over [now, now + tau] to the observer.
  void taylor_segment(double tau) {
    const std::size_t p = stepper_.order();
    const auto cx = stepper_.series(0), cy = stepper_.series(1);
    const double t0 = now_.t;
    SimSegment seg{t0, t0 + tau, phase_, [cx, cy, p, t0](double t, double& x, double& y) {
                     const double dt = t - t0;
                     x = cx[p];
                     y = cy[p];
                     for (std::size_t k = p; k-- > 0;) {
                       x = x * dt + cx[k];
                       y = y * dt + cy[k];
                     }
                   }};
    obs_->on_segment(seg);
  }

  // At x' = v0 after an event: a stick if the required force is inside the static band, else a
  // reversal of the slip. False: the run ends (a Zeno pile-up or a grazing reversal).
  bool land_on_belt_speed(double sign) {
    const double t = now_.t;
    const double req = required_force(0.0, s_[0]);
    if (std::abs(req) <= m_.law->static_level() * f_.normal_force(0.0)) {
      phase_ = Phase::stick;
      ++sum_.stick_events;
      // saltation slip → stick: S = [[1, 0], [0, 0]] (the stick absorbs a velocity perturbation)
      if constexpr (kVar) s_[4] = s_[5] = 0.0;
      return event(t, SimEventKind::stick);
    }
    const Phase next = req > 0.0 ? Phase::slip_positive : Phase::slip_negative;
    if constexpr (kVar) {
      if (!reversal_saltation(sign, next == Phase::slip_positive ? 1.0 : -1.0)) return false;
    }
    phase_ = next;
    ++sum_.reversal_events;
    return event(t, SimEventKind::reversal);
  }

  // The saltation at a reversal: S = I + (f₊ − f₋) nᵀ / (n·f₋) with n = ∇(x' − v0) = (0, 1), i.e.
  // the velocity row scales by a₊/a₋, the accelerations after and before.
  bool reversal_saltation(double sign_before, double sign_after) {
    Vec before, after;
    f_(0.0, s_, sign_before, before);
    f_(0.0, s_, sign_after, after);
    if (!(std::abs(before[1]) > 0.0)) {
      stop(SimTermination::failed, "grazing reversal at t = " + format_number(now_.t, 12) +
                                  " (zero acceleration on arrival): the saltation matrix is unbounded");
      return false;
    }
    const double ratio = after[1] / before[1];
    s_[4] *= ratio;
    s_[5] *= ratio;
    return true;
  }

  // f_req at offset τ from now, with the mass at x
  double required_force(double tau, double x) const { return 2.0 * m_.zeta * m_.v0 + x - f_.forcing.dither(tau); }

  // The phase at a state with x' = v0 exactly: stick where the required force is inside the static
  // band just after now, else slip in the direction it pushes.
  Phase initial_phase(const Vec& s) const {
    if (s[1] != m_.v0) return m_.v0 - s[1] > 0.0 ? Phase::slip_positive : Phase::slip_negative;
    const double req = required_force(0.0, s[0]);
    if (std::abs(req) <= m_.law->static_level() * f_.normal_force(0.0)) return Phase::stick;
    return req > 0.0 ? Phase::slip_positive : Phase::slip_negative;
  }

  struct StickEnd {
    double duration = 0.0;  // of the stick, as a sum of offsets (not a difference of times)
    int direction = 0;  // +1: slip with v_r > 0 follows (f_req passed +μ_s F(t)), −1: v_r < 0
    bool exhausted = false;
    bool at_t_end = false;  // the stick lasts to t_end
  };
  // The first time after now at which |f_req| exceeds the static bound on the exact stick motion
  // x = x0 + v0 (t − t0), found with a guarantee on every smooth piece of the forcing (and at
  // most one forcing period at a time): the two excesses ±f_req − μ_s F(t) have second
  // derivatives bounded by the waveforms' curvature bounds, so first_positive (roots.hpp) proves
  // that no crossing is skipped, however short the unstick (an excursion narrower than the event
  // tolerance aside). Moves the run's clock and the forcing on to that time, in offsets: an
  // absolute time a + σ would round at ulp(t) every stick, and the clock and the forcing's
  // phase would drift apart (1.6e-11 over the 615 sticks of a Fig. 11 run).
  StickEnd stick_end(double x0) {
    const double mu_s = m_.law->static_level();
    const double curvature = f_.forcing.dither_curvature() + mu_s * f_.forcing.normal_curvature(f_.F);
    const double chunk = f_.forcing.period();
    double elapsed = 0.0;  // from the stick's start to now; offsets σ are from now
    const auto plus = [&](double sigma) {
      return required_force(sigma, x0 + m_.v0 * (elapsed + sigma)) - mu_s * f_.normal_force(sigma);
    };
    const auto minus = [&](double sigma) {
      return -required_force(sigma, x0 + m_.v0 * (elapsed + sigma)) - mu_s * f_.normal_force(sigma);
    };
    for (;;) {
      const double remaining = now_.remaining(t_end_);
      if (!(remaining > 0.0)) return {elapsed, 0, false, true};
      const double to_break = f_.forcing.to_break();
      const double span = std::min({remaining, to_break, chunk});
      // grazes narrower than event_tol are not resolved; a crossing is refined to rounding of t
      const double scale = std::max(1.0, std::abs(now_.t));
      const double tol = o_.event_tol * scale, root_tol = 4.0 * std::numeric_limits<double>::epsilon() * scale;
      const FirstCrossing up = first_positive(plus, 0.0, span, curvature, tol, root_tol);
      const FirstCrossing down = first_positive(minus, 0.0, up.t.value_or(span), curvature, tol, root_tol);
      if (up.termination == CrossingTermination::max_evaluations ||
          down.termination == CrossingTermination::max_evaluations)
        return {elapsed, 0, true, false};
      if (down.t || up.t) {
        const double sigma = down.t ? *down.t : *up.t;
        move_on(sigma, remaining, false);
        return {elapsed + sigma, down.t ? -1 : +1, false, sigma == remaining};
      }
      move_on(span, remaining, span == to_break);
      elapsed += span;
      if (span == remaining) return {elapsed, 0, false, true};
    }
  }

  // The stick from t0 for dt in closed form, with its exact work integrals. dither_phase0: the
  // tangential dither's phase at t0 (the clock and the forcing are already at its end).
  void stick_segment(double t0, double dt, double dither_phase0) {
    const double v0 = m_.v0, t1 = now_.t, x0 = s_[0];
    // exact works: damping −2ζ v0² Δt, dither D v0 ∫ g = (D v0 / R)(G(R t1) − G(R t0)),
    // friction v0 ∫ f_req dt with f_req = 2ζ v0 + x − D g.
    double dither_work = 0.0;
    if (m_.tangential) {
      const auto& d = *m_.tangential;
      dither_work =
          d.amplitude * v0 / d.frequency * (d.waveform.G(f_.forcing.tangential.phase()) - d.waveform.G(dither_phase0));
    }
    const double x_integral = x0 * dt + 0.5 * v0 * dt * dt;
    if constexpr (kWork) {
      s_[2] += -2.0 * m_.zeta * v0 * v0 * dt;
      s_[4] += dither_work;
      s_[3] += v0 * (2.0 * m_.zeta * v0 * dt + x_integral) - dither_work;
    }
    s_[0] = x0 + v0 * dt;
    s_[1] = v0;
    sum_.stick_time += dt;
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
  bool event(double t, SimEventKind kind) {
    if (std::abs(t - last_event_t_) <= 1e-12 * std::max(1.0, std::abs(t))) ++events_here_;
    else events_here_ = 1;
    last_event_t_ = t;
    if (obs_) obs_->on_event({t, kind, s_[0], s_[1]});
    if (events_here_ > o_.max_events_at_instant) {
      stop(SimTermination::zeno, std::to_string(events_here_) + " events within 1e-12 of t = " + format_number(t, 12) +
                                " (a Zeno sequence): stopped");
      return false;
    }
    return true;
  }

  const SimulationModel& m_;
  const IntegratorOptions& o_;
  SimObserver* obs_;
  F f_;
  Stepper stepper_;
  std::conditional_t<kTaylor, NoControl, detail::StepControl<Stepper>> control_;
  std::conditional_t<kTaylor, NoControl, EventScreen<Stepper>> screen_;
  // the Taylor steps' bound: IntegratorOptions::h_max, or none (the series sets the step)
  double h_cap_ = o_.h_max > 0.0 ? o_.h_max : HUGE_VAL;
  // the run's state
  Vec s_{};
  RunTime now_;
  double t_end_ = 0.0;
  Phase phase_ = Phase::slip_positive;
  SimulationSummary sum_;
  double last_event_t_ = -HUGE_VAL;
  int events_here_ = 0;
};

}  // namespace quench::detail
