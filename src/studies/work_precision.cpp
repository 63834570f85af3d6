// The work-precision cases and the GSL baseline (work_precision.hpp).
#include "quench/studies/work_precision.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "accuracy_systems.hpp"
#include "quench/core/roots.hpp"
#include "quench/model/friction.hpp"
#include "quench/model/waveform.hpp"

namespace quench::studies {

std::vector<WorkPrecisionCase> work_precision_cases() {
  SimulationModel fig11 = accuracy::fig11_model();
  SimulationModel stribeck;
  stribeck.law = &accuracy::stribeck_law();
  stribeck.zeta = accuracy::kSystem.zeta;
  stribeck.F = accuracy::kSystem.F;
  stribeck.v0 = 0.05;
  SimulationModel square = stribeck;
  square.tangential = TangentialDither{Waveform::square(), 0.4, 10.0};
  return {{"fig11", "Fig. 11 run: decreasing law, v0 = 1, triangle D_T = 8, R_T = 10, t <= 2000", fig11, 2000.0},
          {"stribeck", "undithered Stribeck cycle: v0 = 0.05, t <= 400 (long sticks)", stribeck, 400.0},
          {"square", "Stribeck, v0 = 0.05, square wave D_T = 0.4, R_T = 10, t <= 200 (jumps)", square, 200.0}};
}

namespace {

// GSL's system: the slip equation with the slip direction held in `sign`
struct Params {
  const DecreasingLaw* law;
  const Waveform* wave;
  double zeta, v0, D, R;
  double sign;  // slip direction
};

int gsl_rhs(double t, const double y[], double dydt[], void* p) {
  const auto* q = static_cast<const Params*>(p);
  const double vr = q->sign * (q->v0 - y[1]);
  const double f = q->sign * q->law->mu_plus(std::max(vr, 0.0));
  dydt[0] = y[1];
  dydt[1] = -2 * q->zeta * y[1] - y[0] + f + q->D * q->wave->g(q->R * t);
  return GSL_SUCCESS;
}

}  // namespace

BaselineRun gsl_rk8pd_fig11(double tol, double t_end) {
  BaselineRun out;
  long& steps = out.steps;
  const Waveform triangle = Waveform::triangle();
  Params p{&accuracy::decreasing_law(), &triangle, accuracy::kSystem.zeta, 1.0, accuracy::kFig11DT, accuracy::kFig11RT, 1.0};
  gsl_odeiv2_system sys{gsl_rhs, nullptr, 2, &p};
  gsl_odeiv2_step* step = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 2);
  gsl_odeiv2_control* control = gsl_odeiv2_control_y_new(tol * 1e-2, tol);
  gsl_odeiv2_evolve* evolve = gsl_odeiv2_evolve_alloc(2);
  double t = 0.0, h = 1e-3, y[2] = {0.0, 0.0};
  bool stick = false;  // from rest: x' = 0 < v0, positive slip
  const double mu_s = p.law->static_level();
  auto f_req = [&](double tt, double x) { return 2 * p.zeta * p.v0 + x - p.D * p.wave->g(p.R * tt); };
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
    if (const int status = gsl_odeiv2_evolve_apply(evolve, control, step, &sys, &t, t_end, &h, y); status != GSL_SUCCESS) {
      out.completed = false;
      out.message = std::string("gsl_odeiv2_evolve_apply: ") + gsl_strerror(status) + " at t = " + std::to_string(t);
      break;
    }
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
  out.final_state = {t, y[0], y[1]};
  return out;
}


}  // namespace quench::studies
