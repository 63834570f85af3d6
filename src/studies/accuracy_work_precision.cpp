// The integrator's work-precision diagram (integrator_work_precision): for each method and
// rel_tol on the three runs of work_precision.hpp, the final state's error against the
// independent reference (reference.hpp, long double, checked against its __float128 run) and the
// time of one run; GSL's rk8pd with back-up switching as the baseline on the Fig. 11 run. The
// verdict says, at equal accuracy, how much each method costs, which is what the default method
// and tolerance are chosen from (docs/guide/verifying-by-simulation.md).
#include "accuracy_work_precision.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "accuracy_systems.hpp"
#include "quench/simulate/reference.hpp"
#include "quench/studies/accuracy_common.hpp"
#include "quench/studies/work_precision.hpp"

namespace quench::studies {

namespace {

using namespace accuracy;

constexpr const char* kBaseline = "gsl_rk8pd";

std::string series_name(const std::string& run, const std::string& method) { return run + "_" + method; }

double state_error(const SimState& a, const SimState& b) { return std::hypot(a.x - b.x, a.y - b.y); }

struct CaseReference {
  WorkPrecisionCase run;
  SimState truth;
  std::string text;  // how it agrees with its own __float128 run
};

CaseReference case_reference(WorkPrecisionCase c) {
  const ReferenceAgreement a = reference_self_agreement(c.model, {}, c.t_end);
  CaseReference r{std::move(c), a.extended.final_state, ""};
  r.text = r.run.name + ": long double and __float128 agree to " + short_number(a.final_x, 2) + " in x, " +
           short_number(a.final_y, 2) + " in x'";
  return r;
}

AccuracyPoint method_point(const CaseReference& ref, IntegrationMethod method, double tol) {
  const IntegratorOptions o = at_rel_tol(method, tol);
  SimulationSummary s;
  const Timing t = time_best([&] { s = simulate(ref.run.model, {}, ref.run.t_end, o); }, 3);
  AccuracyPoint p;
  p.setting = tol;
  p.series = series_name(ref.run.name, std::string(to_string(method)));
  p.seconds = t.seconds;
  p.value = s.final_state.y;
  p.error = state_error(s.final_state, ref.truth);
  p.note = std::to_string(s.steps) + " steps, " + std::to_string(s.rejected) + " rejected; " + std::string(to_string(s.termination)) +
           (s.method_note.empty() ? "" : "; " + s.method_note);
  if (s.termination != SimTermination::completed) p.error = HUGE_VAL;  // no verdict, no answer
  return p;
}

AccuracyPoint baseline_point(const CaseReference& ref, double tol) {
  BaselineRun b;
  const Timing t = time_best([&] { b = gsl_rk8pd_fig11(tol, ref.run.t_end); }, 1);
  AccuracyPoint p;
  p.setting = tol;
  p.series = series_name(ref.run.name, kBaseline);
  p.seconds = t.seconds;
  p.value = b.final_state.y;
  p.error = b.completed ? state_error(b.final_state, ref.truth) : HUGE_VAL;
  p.note = std::to_string(b.steps) + " steps" + (b.completed ? "" : "; " + b.message);
  return p;
}

/// The cheapest point of `series` with error ≤ `error` (nullptr: none).
const AccuracyPoint* cheapest(const AccuracyStudy& s, const std::string& series, double error) {
  const AccuracyPoint* best = nullptr;
  for (const AccuracyPoint& p : s.points)
    if (p.series == series && p.error <= error && (!best || p.seconds < best->seconds)) best = &p;
  return best;
}

std::string ms(double seconds) { return short_number(seconds * 1e3, 3) + " ms"; }

/// "fig11 within 1e-11: taylor 4.2 ms (rel_tol 1e-11); dop853 2.9x that, …"
std::string equal_accuracy_sentence(const AccuracyStudy& s, const std::string& run, double target, bool baseline) {
  const AccuracyPoint* q = cheapest(s, series_name(run, "taylor"), target);
  if (!q) return run + ": no Taylor run within " + short_number(target, 2) + ".";
  std::string text = run + " within " + short_number(target, 2) + ": Taylor " + ms(q->seconds) + " (rel_tol " +
                     short_number(q->setting, 2) + ", error " + short_number(q->error, 2) + ")";
  std::vector<std::string> others{"dop853", "dopri5"};
  if (baseline) others.emplace_back(kBaseline);
  for (const std::string& m : others) {
    const AccuracyPoint* o = cheapest(s, series_name(run, m), q->error);
    text += o ? "; " + m + " " + short_number(o->seconds / q->seconds, 3) + "x that (" + ms(o->seconds) + ")"
              : "; " + m + " never as accurate";
  }
  return text + ".";
}

}  // namespace

void work_precision_study(bool quick, const RunContext& ctx, std::vector<AccuracyStudy>& out) {
  const IntegratorOptions defaults;
  std::vector<WorkPrecisionCase> cases = work_precision_cases();
  if (quick) {  // the shortest span of each run: the tests check the plumbing, not the figures
    for (WorkPrecisionCase& c : cases) c.t_end /= 20.0;
  }
  const std::vector<double> tols = quick ? std::vector<double>{1e-6, 1e-10}
                                         : std::vector<double>{1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13, 1e-14};
  const std::vector<double> baseline_tols = quick ? std::vector<double>{1e-8} : std::vector<double>{1e-9, 1e-10, 1e-11, 1e-12, 1e-13};
  const std::vector<IntegrationMethod> methods{IntegrationMethod::taylor, IntegrationMethod::dop853, IntegrationMethod::dopri5};
  std::vector<CaseReference> refs;
  std::string reference_text;
  for (const WorkPrecisionCase& c : cases) {
    refs.push_back(case_reference(c));
    reference_text += (reference_text.empty() ? "" : "; ") + refs.back().text;
  }
  AccuracyStudy s{
      .name = "integrator_work_precision",
      .title = "Integrator work-precision: final-state error against time, three runs",
      .knob = "rel_tol (abs_tol = rel_tol x " + short_number(defaults.abs_tol / defaults.rel_tol, 2) + "), per method",
      .quantity = "|(x, x') - reference| at t_end",
      .reference = "The independent reference (Taylor series in long double, time as forcing piece and offset; no code shared "
                   "with the integrator): " + reference_text + ". Runs: " + cases[0].description + "; " + cases[1].description +
                   "; " + cases[2].description + (quick ? " (quick: each t_end / 20)" : "") + ". Time: one run, best of repeats; the baseline is GSL's rk8pd with back-up "
                   "switching (Fig. 11 run only).",
      .default_setting = defaults.rel_tol,
      .tighter = -1};
  // one item per (run, method) curve, and one for the baseline
  const std::size_t curves = refs.size() * methods.size();
  const auto items = study_items(curves + 1, [&](std::size_t i) {
    StudyItem item;
    if (i < curves) {
      for (double tol : tols) item.points.push_back(method_point(refs[i / methods.size()], methods[i % methods.size()], tol));
    } else {
      for (double tol : baseline_tols) item.points.push_back(baseline_point(refs[0], tol));
    }
    return item;
  }, ctx, s.name);
  collect_items(items, s);
  std::vector<std::string> extra;
  for (const CaseReference& r : refs) {
    extra.push_back(equal_accuracy_sentence(s, r.run.name, 1e-11, r.run.name == "fig11"));
    if (r.run.name == "fig11") extra.push_back(equal_accuracy_sentence(s, r.run.name, 1e-12, true));
  }
  if (const AccuracyPoint* d = cheapest(s, series_name("fig11", std::string(to_string(defaults.method))), HUGE_VAL)) {
    for (const AccuracyPoint& p : s.points)
      if (p.series == d->series && p.setting == defaults.rel_tol)
        extra.push_back("The default (" + std::string(to_string(defaults.method)) + " at rel_tol " + short_number(p.setting, 2) +
                        ") on the Fig. 11 run: error " + short_number(p.error, 2) + " in " + ms(p.seconds) + ".");
  }
  finish_study(s, extra);
  out.push_back(std::move(s));
}

}  // namespace quench::studies
