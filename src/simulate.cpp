#include "quench/simulate.hpp"

#include <gsl/gsl_poly.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "quench/error.hpp"
#include "quench/roots.hpp"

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

// Waveform breakpoints in phase [0, 2π): where g jumps or has a kink.
std::vector<double> phase_breaks(const Waveform& w) {
  std::vector<double> out;
  const bool jumps = w.g_half(0.0) != 0.0;
  const auto inner = w.shape().breakpoints();
  if (!jumps && inner.empty()) return out;
  out.push_back(0.0);
  for (double b : inner) out.push_back(b);
  out.push_back(pi);
  for (double b : inner) out.push_back(pi + b);
  std::sort(out.begin(), out.end());
  return out;
}

// Next time at which R t hits a phase break, at least a rounding gap after t (a step that has
// just landed on a break must not see it again). HUGE_VAL when there is none.
double next_break(const std::vector<double>& breaks, double R, double t) {
  if (breaks.empty()) return HUGE_VAL;
  const double gap = 1e-11 * std::max(1.0, std::abs(t));
  const double phase = R * (t + gap);
  const double cycles = std::floor(phase / (2 * pi));
  const double local = phase - 2 * pi * cycles;
  for (double b : breaks)
    if (b > local) return (2 * pi * cycles + b) / R;
  return (2 * pi * (cycles + 1) + breaks.front()) / R;
}

constexpr int kN = 5;  // x, y, W_damping, W_friction, W_dither
using Vec = std::array<double, kN>;

// The right-hand side, assembled at compile time from the requested effects.
template <bool Damping, bool Tangential, bool Normal>
struct Rhs {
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
    const double f = sign * normal_force(t) * m.law->mu_plus(std::max(sign * (v0 - y), 0.0));
    double acc = -x + f;
    ds[2] = 0.0;
    ds[4] = 0.0;
    if constexpr (Damping) {
      acc -= 2.0 * zeta * y;
      ds[2] = -2.0 * zeta * y * y;
    }
    if constexpr (Tangential) {
      const double g = dither(t);
      acc += g;
      ds[4] = g * y;
    }
    ds[0] = y;
    ds[1] = acc;
    ds[3] = f * y;
  }
};

// Dormand–Prince 5(4) tableau and Hairer's dense-output coefficients (dopri5, contd5).
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176, a65 = -5103.0 / 18656;
constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784, a76 = 11.0 / 84;
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200, e6 = 22.0 / 525,
                 e7 = -1.0 / 40;
constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                 d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                 d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;

struct Dense {
  Vec r1, r2, r3, r4, r5;
  double component(int i, double theta) const {
    const double t1 = 1.0 - theta;
    return r1[i] + theta * (r2[i] + t1 * (r3[i] + theta * (r4[i] + t1 * r5[i])));
  }
  Vec at(double theta) const {
    Vec out;
    const double t1 = 1.0 - theta;
    for (int i = 0; i < kN; ++i) out[i] = r1[i] + theta * (r2[i] + t1 * (r3[i] + theta * (r4[i] + t1 * r5[i])));
    return out;
  }
};

template <class F>
class Stepper {
 public:
  explicit Stepper(const F& f) : f_(f) {}
  // One step; returns the scaled error norm over x, y (≤ 1 accepted). Stage times are nudged
  // 1e-13 h inside [t, t+h] so a step ending or starting on a waveform jump sees the right side.
  double step(double t, const Vec& s, double h, double sign, double rtol, double atol, Vec& out, Dense& dense) const {
    constexpr double nudge = 1e-13;
    Vec z;
    f_(t + nudge * h, s, sign, k1_);
    for (int i = 0; i < kN; ++i) z[i] = s[i] + h * a21 * k1_[i];
    f_(t + c2 * h, z, sign, k2_);
    for (int i = 0; i < kN; ++i) z[i] = s[i] + h * (a31 * k1_[i] + a32 * k2_[i]);
    f_(t + c3 * h, z, sign, k3_);
    for (int i = 0; i < kN; ++i) z[i] = s[i] + h * (a41 * k1_[i] + a42 * k2_[i] + a43 * k3_[i]);
    f_(t + c4 * h, z, sign, k4_);
    for (int i = 0; i < kN; ++i) z[i] = s[i] + h * (a51 * k1_[i] + a52 * k2_[i] + a53 * k3_[i] + a54 * k4_[i]);
    f_(t + c5 * h, z, sign, k5_);
    for (int i = 0; i < kN; ++i)
      z[i] = s[i] + h * (a61 * k1_[i] + a62 * k2_[i] + a63 * k3_[i] + a64 * k4_[i] + a65 * k5_[i]);
    f_(t + (1.0 - nudge) * h, z, sign, k6_);
    for (int i = 0; i < kN; ++i)
      out[i] = s[i] + h * (a71 * k1_[i] + a73 * k3_[i] + a74 * k4_[i] + a75 * k5_[i] + a76 * k6_[i]);
    f_(t + (1.0 - nudge) * h, out, sign, k7_);
    double err = 0.0;
    for (int i = 0; i < 2; ++i) {
      const double e = h * (e1 * k1_[i] + e3 * k3_[i] + e4 * k4_[i] + e5 * k5_[i] + e6 * k6_[i] + e7 * k7_[i]);
      const double sc = atol + rtol * std::max(std::abs(s[i]), std::abs(out[i]));
      err = std::max(err, std::abs(e) / sc);
    }
    for (int i = 0; i < kN; ++i) {
      const double diff = out[i] - s[i];
      const double bspl = h * k1_[i] - diff;
      dense.r1[i] = s[i];
      dense.r2[i] = diff;
      dense.r3[i] = bspl;
      dense.r4[i] = diff - h * k7_[i] - bspl;
      dense.r5[i] = h * (d1 * k1_[i] + d3 * k3_[i] + d4 * k4_[i] + d5 * k5_[i] + d6 * k6_[i] + d7 * k7_[i]);
    }
    return err;
  }

 private:
  const F& f_;
  mutable Vec k1_{}, k2_{}, k3_{}, k4_{}, k5_{}, k6_{}, k7_{};
};

// Break points of [0, 1] between which the dense slip velocity sign·(v0 − y(θ)) is monotone:
// 0, the real roots in (0, 1) of the derivative of the quartic y(θ), 1. With the dense form
// y = r1 + θ(r2 + (1−θ)(r3 + θ(r4 + (1−θ) r5))), y = r1 + q1θ + q2θ² + q3θ³ + q4θ⁴ with
// q1 = r2 + r3, q2 = r4 + r5 − r3, q3 = −r4 − 2 r5, q4 = r5.
std::vector<double> monotone_pieces(const Dense& d) {
  const double q1 = d.r2[1] + d.r3[1], q2 = d.r4[1] + d.r5[1] - d.r3[1], q3 = -d.r4[1] - 2.0 * d.r5[1], q4 = d.r5[1];
  // y' = q1 + 2 q2 θ + 3 q3 θ² + 4 q4 θ³
  double roots[3];
  int n = 0;
  const double scale = std::abs(q1) + std::abs(q2) + std::abs(q3) + std::abs(q4);
  if (std::abs(4.0 * q4) > 1e-14 * scale) {
    n = gsl_poly_solve_cubic(3.0 * q3 / (4.0 * q4), 2.0 * q2 / (4.0 * q4), q1 / (4.0 * q4), &roots[0], &roots[1], &roots[2]);
  } else {
    n = gsl_poly_solve_quadratic(3.0 * q3, 2.0 * q2, q1, &roots[0], &roots[1]);
  }
  std::vector<double> out{0.0};
  for (int i = 0; i < n; ++i)
    if (roots[i] > 0.0 && roots[i] < 1.0) out.push_back(roots[i]);
  out.push_back(1.0);
  std::sort(out.begin(), out.end());
  return out;
}

template <class F>
class Integrator {
 public:
  Integrator(const SimulationModel& m, const IntegratorOptions& o, SimObserver* obs)
      : m_(m), o_(o), obs_(obs), f_(m), stepper_(f_) {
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
    Vec s{start.x, start.y, 0.0, 0.0, 0.0};
    double t = start.t;
    sum.energy.E0 = 0.5 * (start.x * start.x + start.y * start.y);
    Phase phase = initial_phase(t, s);
    double h = std::min(h_max_, 1e-3);
    bool fresh_slip = true;  // w = 0 at the start of this slip phase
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
        fresh_slip = true;
        continue;
      }
      const double sign = phase == Phase::slip_positive ? 1.0 : -1.0;
      const double limit = std::min({t_end, next_break(breaks_t_, R_t_, t), next_break(breaks_n_, R_n_, t)});
      const double hh = std::min({h, h_max_, limit - t});
      Vec out;
      Dense dense;
      const double err = stepper_.step(t, s, hh, sign, o_.rel_tol, o_.abs_tol, out, dense);
      if (!(err <= 1.0)) {
        ++sum.rejected;
        h = hh * std::max(0.2, 0.9 * std::pow(std::max(err, 1e-300), -0.2));
        if (!std::isfinite(err)) h = 0.1 * hh;
        continue;
      }
      // Event: the slip velocity w = sign·(v0 − y) reaching 0 inside the step.
      auto w_at = [&](double theta) { return sign * (m_.v0 - dense.component(1, theta)); };
      double theta_event = -1.0;
      {
        // w(θ) is a quartic on the step (the dense output); between the real roots of its cubic
        // derivative it is monotone, so every sign change is bracketed exactly: no event of the
        // dense solution is missed, however short. A fresh slip starts at w = 0; it must first
        // rise above rounding before a return to zero counts.
        const double eps = fresh_slip ? 1e-14 * std::max(1.0, std::abs(m_.v0)) : 0.0;
        const auto pieces = monotone_pieces(dense);
        for (std::size_t k = 0; k + 1 < pieces.size(); ++k) {
          const double a = pieces[k], b = pieces[k + 1];
          if (w_at(a) > eps && w_at(b) <= 0.0) {
            RootOptions ro;
            ro.x_abs_tol = o_.event_tol * std::max(1.0, std::abs(t)) / std::max(hh, 1e-300);
            ro.x_rel_tol = 0.0;
            theta_event = find_root(w_at, a, b, ro).root;
            break;
          }
        }
      }
      if (theta_event < 0.0) {
        segment(t, t + hh, phase, dense);
        s = out;
        t += hh;
        ++sum.steps;
        fresh_slip = false;
        h = hh * std::min(5.0, 0.9 * std::pow(std::max(err, 1e-300), -0.2));
        continue;
      }
      // Reach the event by a real step, refined by Newton on real steps (w' = −sign·x''), so
      // the slip velocity there is zero to rounding before it is projected.
      double he = theta_event * hh;
      Vec at_event;
      Dense dense_e;
      for (int it = 0; it < 4; ++it) {
        stepper_.step(t, s, he, sign, o_.rel_tol, o_.abs_tol, at_event, dense_e);
        const double w = sign * (m_.v0 - at_event[1]);
        Vec d;
        f_(t + he, at_event, sign, d);
        const double dw = -sign * d[1];
        if (!(std::abs(dw) > 0.0) || std::abs(w) <= 1e-15 * std::max(1.0, std::abs(m_.v0))) break;
        const double next = std::clamp(he - w / dw, 0.0, hh);
        if (next == he) break;
        he = next;
      }
      segment(t, t + he, phase, dense_e);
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
        fresh_slip = true;
      }
    }
    sum.final_state = {t, s[0], s[1], phase};
    sum.energy.damping = s[2];
    sum.energy.friction = s[3];
    sum.energy.dither = s[4];
    sum.energy.E1 = 0.5 * (s[0] * s[0] + s[1] * s[1]);
    return sum;
  }

 private:
  double t_plus(double t) const { return t + 1e-13 * std::max(1.0, std::abs(t)); }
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
    s[2] += -2.0 * m_.zeta * v0 * v0 * dt;
    s[4] += dither_work;
    s[3] += v0 * (2.0 * m_.zeta * v0 * dt + x_integral) - dither_work;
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

  void segment(double t0, double t1, Phase phase, const Dense& d) {
    if (!obs_) return;
    const double h = t1 - t0;
    SimSegment seg{t0, t1, phase, [d, t0, h](double t, double& x, double& y) {
                     const Vec v = d.at(h > 0 ? (t - t0) / h : 0.0);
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
  Stepper<F> stepper_;
  std::vector<double> breaks_t_, breaks_n_;
  double R_t_ = 1.0, R_n_ = 1.0, h_max_ = 0.5;
  double last_event_t_ = -HUGE_VAL;
  int events_here_ = 0;
};

template <bool D, bool T, bool N>
SimulationSummary run_with(const SimulationModel& m, const SimState& s, double t_end, const IntegratorOptions& o,
                           SimObserver* obs) {
  Integrator<Rhs<D, T, N>> integrator(m, o, obs);
  return integrator.run(s, t_end);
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
