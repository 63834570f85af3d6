#include "quench/simulate/simulate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <utility>

#include "forcing.hpp"
#include "law_kernel.hpp"
#include "step_control.hpp"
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

// The right-hand side, assembled at compile time from the requested effects and outputs: the
// state is (x, y); with the energy balance (Extra::work) also (W_damping, W_friction, W_dither);
// with the variational equations (Extra::variational) also Φ = ∂(x, y)/∂(x0, y0) row by row
// (Φ00, Φ01, Φ10, Φ11) and ∫ tr J dt, the Liouville exponent.
// Time is an offset τ from the current time of the run: the waveforms carry their own phases and
// are evaluated at φ + R·τ on the smooth piece the step lies on (waveform_breaks.hpp), so neither
// the rounding of large absolute times nor the side of a jump can disturb a stage.
enum class Extra { none, work, variational };

template <bool Damping, bool Tangential, bool Normal, Extra X>
struct Rhs {
  static constexpr bool Work = X == Extra::work, Var = X == Extra::variational;
  static constexpr std::size_t N = Work ? 5 : (Var ? 7 : 2);
  using Vec = std::array<double, N>;
  SlipFriction positive, negative;  // the friction force in each slip direction (law_kernel.hpp)
  double zeta, F, v0;
  detail::Forcing<Tangential, Normal> forcing;
  explicit Rhs(const SimulationModel& model)
      : positive(*model.law, 1.0, model.v0, model.F),
        negative(*model.law, -1.0, model.v0, model.F),
        zeta(model.zeta),
        F(model.F),
        v0(model.v0),
        forcing(model) {}
  double normal_force(double tau) const {
    if constexpr (Normal) return F * (1.0 + forcing.load_modulation(tau));
    else return F;
  }
  // Continued past w = 0: a step that holds an event sees a smooth right-hand side; the event is
  // then located on its dense output and only the part before it is kept. Written so that the
  // chain y → friction → x'' is as short as it can be (the forcing and the rest of x'' do not
  // depend on the friction and overlap with it).
  /// The friction force of slip direction `sign` (+1 or −1).
  const SlipFriction& friction(double sign) const { return sign > 0.0 ? positive : negative; }
  void operator()(double tau, const Vec& s, double sign, Vec& ds) const { (*this)(tau, s, friction(sign), ds); }
  /// The right-hand side with the slip direction's friction already chosen (a step's stages all
  /// share it).
  [[gnu::always_inline]] void operator()(double tau, const Vec& s, const SlipFriction& friction, Vec& ds) const {
    const double x = s[0], y = s[1];
    double g = 0.0;
    if constexpr (Tangential) g = forcing.dither(tau);
    double rest = g - x;  // x'' without friction
    if constexpr (Damping) rest -= 2.0 * zeta * y;
    double load = 1.0;  // F(t)/F
    if constexpr (Normal) load = 1.0 + forcing.load_modulation(tau);
    double f = 0.0, slope = 0.0;
    if constexpr (Var) friction.force_and_slope(y, f, slope);
    else f = friction.force(y);
    if constexpr (Normal) f *= load;
    ds[0] = y;
    ds[1] = rest + f;
    if constexpr (Work) {
      ds[2] = Damping ? -2.0 * zeta * y * y : 0.0;
      ds[3] = f * y;
      ds[4] = g * y;
    }
    if constexpr (Var) {
      // J = [[0, 1], [−1, c]], c = ∂x''/∂x' = −2ζ − F(t) μ₊'(w); Φ' = J Φ
      double c = load * slope;
      if constexpr (Damping) c -= 2.0 * zeta;
      ds[2] = s[4];
      ds[3] = s[5];
      ds[4] = -s[2] + c * s[4];
      ds[5] = -s[3] + c * s[5];
      ds[6] = c;  // tr J
    }
  }
};

// The run's time as a compensated sum of its steps (Kahan/Møller two-sum): t advanced by
// t += h rounds at ulp(t) every step (2.3e-13 at t = 2000), and over 10⁵ steps that random walk
// moved the end of a Fig. 11 run by ~3e-11 in time, 3e-10 in x', whatever the tolerance. The
// forcing never saw it (it carries its own phase), only the end of the run did.
struct RunTime {
  double t = 0.0, lo = 0.0;  // the time is t + lo, |lo| ≤ ulp(t)/2
  double remaining(double t_end) const { return (t_end - t) - lo; }
  void advance(double dt) {
    const double sum = t + dt, b = sum - t;
    lo += (t - (sum - b)) + (dt - b);
    t = sum + lo;  // fold the compensation back in
    lo -= t - sum;
  }
  void set(double value) {
    t = value;
    lo = 0.0;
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

// The event-driven run: slip steps of an embedded pair under step-size control (step_control.hpp),
// each accepted step searched for the slip velocity reaching zero on its dense output (the
// event), and stick phases integrated exactly (the mass moves with the belt) until the required
// force leaves the static band. One object per run: the run's state is its members.
template <class F, class Stepper>
class Integrator {
  using Vec = typename F::Vec;
  static constexpr bool kWork = F::Work, kVar = F::Var;

 public:
  Integrator(const SimulationModel& m, const IntegratorOptions& o, SimObserver* obs)
      : m_(m), o_(o), obs_(obs), f_(m), control_(detail::largest_step(m, o)) {}

  SimulationSummary run(SimState start, double t_end) {
    begin(start, t_end);
    unsigned long iterations = 0;
    while (now_.t < t_end) {
      if (o_.checkpoint && (++iterations & 1023u) == 0) o_.checkpoint();
      if (sum_.steps + sum_.rejected >= o_.max_steps) {
        stop(SimTermination::max_steps, "max_steps reached at t = " + format_number(now_.t, 10));
        break;
      }
      const bool go_on = phase_ == Phase::stick ? stick_phase() : slip_step();
      if (!go_on) break;
    }
    return finish(start);
  }

 private:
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
    const StickEnd end = stick_end(t, s_[0], t_end_);  // moves the forcing on to end.t
    if (end.exhausted) {
      stop(SimTermination::failed, "the stick-end search hit its evaluation bound at t = " + format_number(t, 12));
      return false;
    }
    stick_segment(t, end.t, dither_phase0);
    now_.set(end.t);
    if (now_.t >= t_end_) return false;
    phase_ = end.direction > 0 ? Phase::slip_positive : Phase::slip_negative;
    ++sum_.unstick_events;
    control_.restart();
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
      f_.forcing.advance(hh, trial.on_break);
      if (hh == remaining) now_.set(t_end_);
      else now_.advance(hh);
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
    control_.restart();
    if (obs_) segment(now_.t, now_.t + he, phase_, stepper_.dense(rhs));
    ++sum_.steps;
    s_ = at_event;
    now_.advance(he);
    f_.forcing.advance(he, false);
    s_[1] = m_.v0;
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
    double t = 0.0;
    int direction = 0;  // +1: slip with v_r > 0 follows (f_req passed +μ_s F(t)), −1: v_r < 0
    bool exhausted = false;
  };
  // The first time after t0 at which |f_req| exceeds the static bound on the exact stick motion
  // x = x0 + v0 (t − t0), found with a guarantee on every smooth piece of the forcing (and at
  // most one forcing period at a time): the two excesses ±f_req − μ_s F(t) have second
  // derivatives bounded by the waveforms' curvature bounds, so first_positive (roots.hpp) proves
  // that no crossing is skipped, however short the unstick (an excursion narrower than the event
  // tolerance aside). Moves the forcing on to the returned time.
  StickEnd stick_end(double t0, double x0, double t_end) {
    const double mu_s = m_.law->static_level();
    const double curvature = f_.forcing.dither_curvature() + mu_s * f_.forcing.normal_curvature(f_.F);
    const double chunk = f_.forcing.period();
    double a = t0;  // the forcing is at a; offsets σ are from a
    const auto plus = [&](double sigma) {
      return required_force(sigma, x0 + m_.v0 * (a - t0 + sigma)) - mu_s * f_.normal_force(sigma);
    };
    const auto minus = [&](double sigma) {
      return -required_force(sigma, x0 + m_.v0 * (a - t0 + sigma)) - mu_s * f_.normal_force(sigma);
    };
    while (a < t_end) {
      const double to_break = f_.forcing.to_break();
      const double span = std::min({t_end - a, to_break, chunk});
      // grazes narrower than event_tol are not resolved; a crossing is refined to rounding of t
      const double scale = std::max(1.0, std::abs(a));
      const double tol = o_.event_tol * scale, root_tol = 4.0 * std::numeric_limits<double>::epsilon() * scale;
      const FirstCrossing up = first_positive(plus, 0.0, span, curvature, tol, root_tol);
      const FirstCrossing down = first_positive(minus, 0.0, up.t.value_or(span), curvature, tol, root_tol);
      if (up.termination == CrossingTermination::max_evaluations ||
          down.termination == CrossingTermination::max_evaluations)
        return {a, 0, true};
      if (down.t || up.t) {
        const double sigma = down.t ? *down.t : *up.t;
        f_.forcing.advance(sigma, false);
        return {a + sigma, down.t ? -1 : +1, false};
      }
      f_.forcing.advance(span, span == to_break);
      a = span == t_end - a ? t_end : a + span;
    }
    return {t_end, 0, false};
  }

  // The stick from t0 to t1 in closed form, with its exact work integrals. dither_phase0: the
  // tangential dither's phase at t0 (the forcing is already at t1).
  void stick_segment(double t0, double t1, double dither_phase0) {
    const double v0 = m_.v0, dt = t1 - t0, x0 = s_[0];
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
  detail::StepControl<Stepper> control_;
  EventScreen<Stepper> screen_;
  // the run's state
  Vec s_{};
  RunTime now_;
  double t_end_ = 0.0;
  Phase phase_ = Phase::slip_positive;
  SimulationSummary sum_;
  double last_event_t_ = -HUGE_VAL;
  int events_here_ = 0;
};

template <bool D, bool T, bool N, Extra X>
SimulationSummary run_method(const SimulationModel& m, const SimState& s, double t_end, const IntegratorOptions& o,
                             SimObserver* obs) {
  // error control on x and x' only with the work integrals (components 2–4 follow from them);
  // on everything with the variational equations (Φ is an output, its accuracy is the point)
  using F = Rhs<D, T, N, X>;
  constexpr std::size_t controlled = X == Extra::variational ? F::N : 2;
  if (o.method == RkMethod::dopri5) {
    Integrator<F, rk::Dopri5<F::N, controlled>> integrator(m, o, obs);
    return integrator.run(s, t_end);
  }
  Integrator<F, rk::Dop853<F::N, controlled>> integrator(m, o, obs);
  return integrator.run(s, t_end);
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
