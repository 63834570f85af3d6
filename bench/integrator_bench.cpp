// Work against precision of quench's integrators on three runs, every error measured against the
// independent reference (reference.hpp: Taylor series in long double with time kept as forcing
// piece and offset, sharing no code with simulate()), and checked there against __float128:
//   fig11    — decreasing law, v0 = 1, triangle D_T = 8, R_T = 10, t ∈ [0, 2000] (Fig. 11);
//   stribeck — the undithered Stribeck stick-slip cycle, v0 = 0.05, t ∈ [0, 400] (Fig. 10);
//   square   — Stribeck, v0 = 0.05, square D_T = 0.4, R_T = 10, t ∈ [0, 200].
// Each method (taylor, dop853, dopri5) runs at rel_tol 1e-6 … 1e-14 (abs_tol = rel_tol/100),
// timed as the best of 10 runs (the least disturbed by the machine); Fig. 11 also runs GSL's
// rk8pd with the paper's back-up switching, the baseline. The runs and the baseline are the
// studies layer's (work_precision.hpp), which `quench accuracy --only integrator` plots. The verdicts compare at equal accuracy:
// the cheapest run of each method whose error is at most the candidate's.
//   build/bench/integrator_bench
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "quench/core/gsl_errors.hpp"
#include "quench/simulate/reference.hpp"
#include "quench/simulate/simulate.hpp"
#include "quench/studies/work_precision.hpp"

using namespace quench;
using Clock = std::chrono::steady_clock;

namespace {

using studies::WorkPrecisionCase;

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

// ---- the sweep ----
const std::vector<double> kTolerances{1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 3e-11, 1e-11, 3e-12, 1e-12, 1e-13, 1e-14};

std::vector<Point> sweep(const WorkPrecisionCase& c, const SimState& truth) {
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
      studies::BaselineRun b;
      Point p{"gsl_rk8pd", tol};
      p.ms = best_of(1, [&] { b = studies::gsl_rk8pd_fig11(tol); });
      p.error = b.completed ? std::hypot(b.final_state.x - truth.x, b.final_state.y - truth.y) : HUGE_VAL;
      p.steps = b.steps;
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
  for (const WorkPrecisionCase& c : studies::work_precision_cases()) {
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
