// Work against precision of quench's integrators on three runs, every error measured against the
// independent reference (reference.hpp: Taylor series in long double with time kept as forcing
// piece and offset, sharing no code with simulate()), and checked there against __float128:
//   fig11    — decreasing law, v0 = 1, triangle D_T = 8, R_T = 10, t ∈ [0, 2000] (Fig. 11);
//   stribeck — the undithered Stribeck stick-slip cycle, v0 = 0.05, t ∈ [0, 400] (Fig. 10);
//   square   — Stribeck, v0 = 0.05, square D_T = 0.4, R_T = 10, t ∈ [0, 200].
// Each method (taylor, dop853, dopri5) runs at rel_tol 1e-6 … 1e-14 (abs_tol = rel_tol/100),
// timed as the best of 10 runs (the least disturbed by the machine); Fig. 11 also runs GSL's
// rk8pd with the paper's back-up switching, the baseline. The verdicts compare at equal accuracy:
// the cheapest run of each method whose error is at most the candidate's.
//   build/bench/integrator_bench
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "quench/core/gsl_errors.hpp"
#include "quench/core/roots.hpp"
#include "quench/simulate/reference.hpp"
#include "quench/simulate/simulate.hpp"

using namespace quench;
using Clock = std::chrono::steady_clock;

namespace {

const DecreasingLaw kDecreasing(0.4, 0.29, 0.2);
const StribeckLaw kStribeck(0.4, 0.29, 0.2);

struct Case {
  std::string name;
  SimulationModel model;
  double t_end;
};

std::vector<Case> cases() {
  SimulationModel fig11;
  fig11.law = &kDecreasing;
  fig11.v0 = 1.0;
  fig11.tangential = TangentialDither{Waveform::triangle(), 8.0, 10.0};
  SimulationModel stribeck;
  stribeck.law = &kStribeck;
  stribeck.v0 = 0.05;
  SimulationModel square = stribeck;
  square.tangential = TangentialDither{Waveform::square(), 0.4, 10.0};
  return {{"fig11", fig11, 2000.0}, {"stribeck", stribeck, 400.0}, {"square", square, 200.0}};
}

struct Point {
  std::string method;
  double tol = 0.0, ms = HUGE_VAL, error = HUGE_VAL;
  long steps = 0;
};

double best_of(int repeats, const std::function<void()>& run) {
  double best = HUGE_VAL;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    run();
    best = std::min(best, 1e3 * std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return best;
}

// ---- the GSL baseline (Fig. 11 only): rk8pd with error control; switches located by backing
// up and bisecting the step (the paper's method), stick phases exact ----
struct Params {
  const DecreasingLaw* law;
  double zeta, v0, D, R;
  double sign;  // slip direction
};

int gsl_rhs(double t, const double y[], double dydt[], void* p) {
  const auto* q = static_cast<const Params*>(p);
  const double vr = q->sign * (q->v0 - y[1]);
  const double f = q->sign * q->law->mu_plus(std::max(vr, 0.0));
  dydt[0] = y[1];
  dydt[1] = -2 * q->zeta * y[1] - y[0] + f + q->D * Waveform::triangle().g(q->R * t);
  return GSL_SUCCESS;
}

std::pair<double, double> gsl_run(double tol, long& steps) {
  Params p{&kDecreasing, 0.005, 1.0, 8.0, 10.0, 1.0};
  gsl_odeiv2_system sys{gsl_rhs, nullptr, 2, &p};
  gsl_odeiv2_step* step = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 2);
  gsl_odeiv2_control* control = gsl_odeiv2_control_y_new(tol * 1e-2, tol);
  gsl_odeiv2_evolve* evolve = gsl_odeiv2_evolve_alloc(2);
  double t = 0.0, h = 1e-3, y[2] = {0.0, 0.0};
  bool stick = false;  // from rest: x' = 0 < v0, positive slip
  const double mu_s = 0.4, t_end = 2000.0;
  auto f_req = [&](double tt, double x) { return 2 * p.zeta * p.v0 + x - p.D * Waveform::triangle().g(p.R * tt); };
  while (t < t_end) {
    if (stick) {  // exact stick motion; its end by a scan and Brent
      const double t0 = t, x0 = y[0];
      auto excess = [&](double tt) { return std::abs(f_req(tt, x0 + p.v0 * (tt - t0))) - mu_s; };
      double a = t0, b = t0;
      while (b < t_end) {
        b = std::min(a + 0.01, t_end);
        if (excess(b) > 0) break;
        a = b;
      }
      const double t1 = b < t_end ? find_root(excess, a, b).root : t_end;
      y[0] = x0 + p.v0 * (t1 - t0);
      y[1] = p.v0;
      t = t1;
      p.sign = f_req(t + 1e-12, y[0]) > 0 ? 1.0 : -1.0;
      stick = false;
      gsl_odeiv2_evolve_reset(evolve);
      continue;
    }
    const double t_prev = t, y_prev[2] = {y[0], y[1]};
    gsl_odeiv2_evolve_apply(evolve, control, step, &sys, &t, t_end, &h, y);
    ++steps;
    const double w = p.sign * (p.v0 - y[1]);
    if (w > 0.0 || t - t_prev < 1e-14) continue;
    double lo = 0.0, hi = t - t_prev, ys[2] = {y[0], y[1]};
    for (int it = 0; it < 60 && hi - lo > 1e-12; ++it) {
      const double mid = 0.5 * (lo + hi);
      double yy[2] = {y_prev[0], y_prev[1]}, err[2];
      gsl_odeiv2_step_reset(step);
      gsl_odeiv2_step_apply(step, t_prev, mid, yy, err, nullptr, nullptr, &sys);
      ++steps;
      if (p.sign * (p.v0 - yy[1]) > 0.0) {
        lo = mid;
      } else {
        hi = mid;
        ys[0] = yy[0];
        ys[1] = yy[1];
      }
    }
    t = t_prev + hi;
    y[0] = ys[0];
    y[1] = p.v0;
    if (std::abs(f_req(t, y[0])) <= mu_s) stick = true;
    else p.sign = -p.sign;
    gsl_odeiv2_evolve_reset(evolve);
  }
  gsl_odeiv2_evolve_free(evolve);
  gsl_odeiv2_control_free(control);
  gsl_odeiv2_step_free(step);
  return {y[0], y[1]};
}

// ---- the sweep ----
const std::vector<double> kTolerances{1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 3e-11, 1e-11, 3e-12, 1e-12, 1e-13, 1e-14};

std::vector<Point> sweep(const Case& c, const SimState& truth) {
  std::vector<Point> out;
  for (IntegrationMethod method : {IntegrationMethod::taylor, IntegrationMethod::dop853, IntegrationMethod::dopri5}) {
    for (double tol : kTolerances) {
      IntegratorOptions o;
      o.method = method;
      o.rel_tol = tol;
      o.abs_tol = tol * 1e-2;
      SimulationSummary s;
      Point p{std::string(to_string(method)), tol};
      // slow runs (DOPRI5 at 1e-14 takes seconds) get fewer repeats
      const double first = best_of(1, [&] { s = simulate(c.model, {}, c.t_end, o); });
      p.ms = std::min(first, best_of(first > 200.0 ? 1 : 9, [&] { s = simulate(c.model, {}, c.t_end, o); }));
      p.error = std::hypot(s.final_state.x - truth.x, s.final_state.y - truth.y);
      p.steps = s.steps + s.rejected;
      std::printf("%-9s %-8s %8.0e %10.3f %12.2e %9ld\n", c.name.c_str(), p.method.c_str(), tol, p.ms, p.error, p.steps);
      out.push_back(p);
    }
  }
  if (c.name == "fig11") {
    for (double tol : {1e-9, 1e-10, 1e-11, 1e-12, 1e-13}) {
      long steps = 0;
      std::pair<double, double> xy;
      Point p{"gsl_rk8pd", tol};
      p.ms = best_of(1, [&] { xy = gsl_run(tol, steps); });
      p.error = std::hypot(xy.first - truth.x, xy.second - truth.y);
      p.steps = steps;
      std::printf("%-9s %-8s %8.0e %10.3f %12.2e %9ld\n", c.name.c_str(), "gsl", tol, p.ms, p.error, p.steps);
      out.push_back(p);
    }
  }
  return out;
}

/// The cheapest point of a method whose error is at most `error` (nullptr: none).
const Point* cheapest(const std::vector<Point>& points, const std::string& method, double error) {
  const Point* best = nullptr;
  for (const Point& p : points)
    if (p.method == method && p.error <= error && (!best || p.ms < best->ms)) best = &p;
  return best;
}

void versus(const std::vector<Point>& points, const Point& q, const std::string& other) {
  const Point* o = cheapest(points, other, q.error);
  if (o)
    std::printf("    %s at equal accuracy: %.2f ms (rel_tol %.0e, error %.1e): taylor %.1fx faster\n", other.c_str(), o->ms,
                o->tol, o->error, o->ms / q.ms);
  else
    std::printf("    %s: no run reached error %.1e\n", other.c_str(), q.error);
}

/// The cheapest Taylor run within `target` of the reference, against a time budget.
void verdict(const std::string& what, const std::vector<Point>& points, double target, double budget_ms, bool with_gsl) {
  const Point* q = cheapest(points, "taylor", target);
  if (!q) {
    std::printf("%s: no taylor run reached %.0e\n", what.c_str(), target);
    return;
  }
  char verdict_text[64] = "no time target";
  if (std::isfinite(budget_ms))
    std::snprintf(verdict_text, sizeof verdict_text, q->ms <= budget_ms ? "target %.0f ms met" : "target %.0f ms missed by %.1fx",
                  budget_ms, q->ms / budget_ms);
  std::printf("%s: taylor at rel_tol %.0e: %.2f ms, error %.1e (%s)\n", what.c_str(), q->tol, q->ms, q->error, verdict_text);
  versus(points, *q, "dop853");
  versus(points, *q, "dopri5");
  if (with_gsl) versus(points, *q, "gsl_rk8pd");
}

}  // namespace

int main() {
  quench::use_gsl_status_codes();
  std::printf("errors of the final state against the reference (long double Taylor; its agreement with __float128 below)\n");
  std::printf("%-9s %-8s %8s %10s %12s %9s\n", "run", "method", "rel_tol", "time [ms]", "error", "steps");
  for (const Case& c : cases()) {
    const ReferenceAgreement ref = reference_self_agreement(c.model, {}, c.t_end);
    const SimState truth = ref.extended.final_state;
    std::printf("%-9s reference: long double vs __float128 differ by %.1e in x, %.1e in x' (%ld events)\n", c.name.c_str(),
                ref.final_x, ref.final_y, ref.extended.stick_events + ref.extended.unstick_events + ref.extended.reversal_events);
    const std::vector<Point> points = sweep(c, truth);
    if (c.name == "fig11") {
      verdict("fig11 within 1e-11", points, 1e-11, 5.0, true);
      verdict("fig11 within 1e-12", points, 1e-12, 10.0, true);
    } else {
      verdict(c.name + " within 1e-11", points, 1e-11, HUGE_VAL, false);
    }
  }
  return 0;
}
