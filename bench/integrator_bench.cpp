// One Fig. 11 run (decreasing law, v0 = 1, R_T = 10, triangle, D_T = 8,
// t from 0 to 2000) by quench's event-driven integrator, against a reference built from GSL's
// odeiv2 rk8pd with the paper's switching method (integrate, and when the slip velocity changes
// sign, back up and re-integrate with bisected steps until the switching time converges), in
// the same process. Accuracy of each is the final-state error against quench (DOP853) at rel_tol
// 1e-13 (good to ~2e-11 since the run's time is a compensated sum); quench's times are the best
// of 10 runs. The last line is the cheapest quench run within 2e-10.
//   build/bench/integrator_bench
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <cstdio>

#include "quench/core/gsl_errors.hpp"
#include "quench/core/roots.hpp"
#include "quench/simulate/simulate.hpp"

using namespace quench;
using Clock = std::chrono::steady_clock;

namespace {

struct Params {
  const DecreasingLaw* law;
  double zeta, v0, D, R;
  double sign;  // slip direction
};

int rhs(double t, const double y[], double dydt[], void* p) {
  const auto* q = static_cast<const Params*>(p);
  const double vr = q->sign * (q->v0 - y[1]);
  const double f = q->sign * q->law->mu_plus(std::max(vr, 0.0));
  dydt[0] = y[1];
  dydt[1] = -2 * q->zeta * y[1] - y[0] + f + q->D * Waveform::triangle().g(q->R * t);
  return GSL_SUCCESS;
}

// The reference: rk8pd with error control; switches located by backing up and bisecting the step.
std::pair<double, double> reference_run(double tol, long& steps) {
  const DecreasingLaw law(0.4, 0.29, 0.2);
  Params p{&law, 0.005, 1.0, 8.0, 10.0, 1.0};
  gsl_odeiv2_system sys{rhs, nullptr, 2, &p};
  gsl_odeiv2_step* step = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 2);
  gsl_odeiv2_control* control = gsl_odeiv2_control_y_new(tol * 1e-2, tol);
  gsl_odeiv2_evolve* evolve = gsl_odeiv2_evolve_alloc(2);
  double t = 0.0, h = 1e-3, y[2] = {0.0, 0.0};
  bool stick = false;  // from rest: x' = 0 < v0, positive slip (p.sign = +1)
  const double mu_s = 0.4, t_end = 2000.0;
  auto f_req = [&](double tt, double x) { return 2 * p.zeta * p.v0 + x - p.D * Waveform::triangle().g(p.R * tt); };
  while (t < t_end) {
    if (stick) {  // exact stick motion; its end by a scan and Brent, as quench does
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
    // back up and bisect the step until the switching time converges to 1e-12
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
        ys[0] = yy[0];  // the state at the bracket's crossing end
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

/// The best (fastest) quench run of a set: time, error and where it was found.
struct QuenchRun {
  double ms = HUGE_VAL, error = 0.0, tol = 0.0;
  IntegrationMethod method = IntegrationMethod::dop853;
};
/// The best reference run that reached an accuracy.
struct ReferenceRun {
  double ms = HUGE_VAL, error = 0.0;
};

/// quench's pairs over the tolerances: its default run at 1e-10, and the cheapest run within
/// `target_err` of the truth.
std::pair<QuenchRun, QuenchRun> quench_runs(const SimulationModel& m, const std::function<double(double, double)>& error,
                                            double target_err) {
  QuenchRun at_default, target;
  for (IntegrationMethod method : {IntegrationMethod::dopri5, IntegrationMethod::dop853}) {
    for (double tol : {1e-8, 1e-9, 3e-10, 1e-10, 3e-11, 1e-11}) {
      IntegratorOptions o;
      o.method = method;
      o.rel_tol = tol;
      o.abs_tol = tol * 1e-2;
      const int repeats = 10;
      SimulationSummary s;
      double best = HUGE_VAL;  // the fastest of the repeats: the least disturbed by the machine
      for (int r = 0; r < repeats; ++r) {
        const auto t0 = Clock::now();
        s = simulate(m, {}, 2000.0, o);
        best = std::min(best, 1e3 * std::chrono::duration<double>(Clock::now() - t0).count());
      }
      const double e = error(s.final_state.x, s.final_state.y);
      char label[64];
      std::snprintf(label, sizeof label, "quench %s (%ld steps)", std::string(to_string(method)).c_str(), s.steps + s.rejected);
      std::printf("%-34s %10.0e %10.2f %12.2e\n", label, tol, best, e);
      if (tol == 1e-10 && method == IntegratorOptions{}.method) at_default = {best, e, tol, method};
      if (e <= target_err && best < target.ms) target = {best, e, tol, method};
    }
  }
  return {at_default, target};
}

/// The reference at several tolerances; "equal accuracy" is its cheapest run at least as accurate
/// as quench's (fair to the reference: a looser tolerance that still reaches the accuracy counts).
std::pair<ReferenceRun, ReferenceRun> reference_runs(const std::function<double(double, double)>& error, double default_err,
                                                     double target_err) {
  ReferenceRun at_default, target;
  for (double tol : {1e-9, 3e-10, 1e-10, 3e-11, 1e-11, 1e-12, 1e-13}) {
    long steps = 0;
    const auto t0 = Clock::now();
    const auto [x, y] = reference_run(tol, steps);
    const double ms = 1e3 * std::chrono::duration<double>(Clock::now() - t0).count();
    const double e = error(x, y);
    std::printf("%-34s %10.0e %10.2f %12.2e  (%ld steps)\n", "GSL rk8pd + back-up switching", tol, ms, e, steps);
    if (e <= default_err && ms < at_default.ms) at_default = {ms, e};
    if (e <= target_err && ms < target.ms) target = {ms, e};
  }
  return {at_default, target};
}

void print_verdicts(const QuenchRun& q, const QuenchRun& target, const ReferenceRun& ref, const ReferenceRun& ref_target,
                    double target_err) {
  const std::string method = std::string(to_string(IntegratorOptions{}.method));
  if (std::isfinite(ref.ms))
    std::printf("default (%s) at 1e-10: %.1f ms, error %.1e; reference at equal accuracy: %.1f ms, error %.1e: %.1fx faster\n",
                method.c_str(), q.ms, q.error, ref.ms, ref.error, ref.ms / q.ms);
  else
    std::printf("default (%s) at 1e-10: %.1f ms, error %.1e; the reference did not reach that accuracy at any tolerance tried\n",
                method.c_str(), q.ms, q.error);
  const std::string target_method = std::string(to_string(target.method));
  if (!std::isfinite(target.ms))
    std::printf("target (error <= %.0e): no quench run tried reached it\n", target_err);
  else if (std::isfinite(ref_target.ms))
    std::printf("target (error <= %.0e): cheapest quench run %s at %.0e: %.1f ms, error %.1e; reference at equal accuracy: "
                "%.1f ms, error %.1e: %.1fx faster\n",
                target_err, target_method.c_str(), target.tol, target.ms, target.error, ref_target.ms, ref_target.error,
                ref_target.ms / target.ms);
  else
    std::printf("target (error <= %.0e): cheapest quench run %s at %.0e: %.1f ms, error %.1e; the reference did not reach it\n",
                target_err, target_method.c_str(), target.tol, target.ms, target.error);
}

}  // namespace

int main() {
  quench::use_gsl_status_codes();
  const DecreasingLaw law(0.4, 0.29, 0.2);
  SimulationModel m;
  m.law = &law;
  m.v0 = 1.0;
  m.tangential = TangentialDither{Waveform::triangle(), 8.0, 10.0};
  IntegratorOptions exact;
  exact.method = IntegrationMethod::dop853;
  exact.rel_tol = 1e-13;
  exact.abs_tol = 1e-15;
  const SimState truth = simulate(m, {}, 2000.0, exact).final_state;
  const std::function<double(double, double)> error = [&](double x, double y) { return std::hypot(x - truth.x, y - truth.y); };

  std::printf("Fig. 11 run, triangle, D_T = 8, t in [0, 2000]; errors of the final state vs quench at 1e-13\n");
  std::printf("%-34s %10s %10s %12s\n", "method", "tolerance", "time [ms]", "error");
  // the target: the cheapest method and tolerance whose final state is within 2e-10
  const double target_err = 2e-10;
  const auto [at_default, target] = quench_runs(m, error, target_err);
  const auto [ref, ref_target] = reference_runs(error, at_default.error, target.error);
  print_verdicts(at_default, target, ref, ref_target, target_err);
  return 0;
}
