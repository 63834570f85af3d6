// Accuracy-vs-time studies of the time integrator: the step tolerance and the event
// tolerance against switching times, limit-cycle amplitude and a simulated stability threshold;
// the cost of resolving the dither as R_T grows at fixed a_T; and the smoothed-friction shortcut
// sign(w) → tanh(w/ε) against exact stick-slip. Every error is measured against a run at much
// higher accuracy (reference_options) or, for R_T, against the solution of the averaged equation
// (12) from the same start (μ̄ in closed form, integrated at the reference tolerances).
//
// The systems are the paper's (docs/model.md section 1): ζ = 0.005, F = 1, μ_s = 0.4, μ_m = 0.29,
// v_m = 0.2. Timed runs are single-threaded and sequential; the time is that of a plain run (no
// observer, so no dense output unless an event needs it), while the value comes from an otherwise
// identical observed run (the observer does not change the steps).
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "quench/studies/accuracy.hpp"
#include "quench/studies/accuracy_common.hpp"
#include "accuracy_systems.hpp"
#include "accuracy_work_precision.hpp"
#include "quench/studies/scene.hpp"
#include "quench/averaging/averaging.hpp"
#include "quench/model/friction.hpp"
#include "quench/simulate/growth_rate.hpp"
#include "quench/simulate/reference.hpp"
#include "quench/core/roots.hpp"
#include "quench/simulate/sim_observers.hpp"
#include "quench/simulate/simulate.hpp"
#include "quench/studies/simulated_map.hpp"
#include "quench/simulate/smoothed_friction.hpp"
#include "quench/averaging/stability.hpp"
#include "quench/model/waveform.hpp"

namespace quench::studies {

namespace {

using namespace accuracy;

// Fig. 10's undithered Stribeck system (v0 = 0.05): the stick-slip limit cycle at 0.666 ω0.
SimulationModel stribeck_model() {
  SimulationModel m;
  m.law = &stribeck_law();
  m.zeta = kSystem.zeta;
  m.F = kSystem.F;
  m.v0 = 0.05;
  return m;
}

/// A run's time in the notes, from µs up to days (accuracy_common.cpp's time_text stops at seconds).
std::string run_time_text(double s) {
  if (s >= 86400.0) return short_number(s / 86400.0, 3) + " days";
  if (s >= 3600.0) return short_number(s / 3600.0, 3) + " h";
  if (s >= 1.0) return short_number(s, 3) + " s";
  if (s >= 1e-3) return short_number(s * 1e3, 3) + " ms";
  return short_number(s * 1e6, 3) + " µs";
}
std::string tol_label(double x) { return short_number(x, 3); }

// Events, and the extremes of x from `late_from` on (from the dense output: x at every segment
// end inside the window and at every zero of x' = y, located by bisection on the segment).
class EventsAndExtrema final : public SimObserver {
 public:
  explicit EventsAndExtrema(double late_from) : late_from_(late_from) {}
  void on_event(const SimEvent& e) override { events.push_back(e); }
  void on_segment(const SimSegment& s) override {
    if (s.t1 < late_from_) return;
    const double a = std::max(s.t0, late_from_), b = s.t1;
    constexpr int n = 4;
    double tp = a, xp = 0.0, yp = 0.0;
    s.at(a, xp, yp);
    take(xp);
    for (int i = 1; i <= n; ++i) {
      const double t = i == n ? b : a + (b - a) * i / n;
      double x = 0.0, y = 0.0;
      s.at(t, x, y);
      take(x);
      if ((yp > 0.0) != (y > 0.0)) {  // an extremum of x in (tp, t)
        double lo = tp, hi = t;
        const bool lo_positive = yp > 0.0;
        for (int it = 0; it < 60 && hi - lo > 1e-15 * std::max(1.0, std::abs(hi)); ++it) {
          const double mid = 0.5 * (lo + hi);
          double xm = 0.0, ym = 0.0;
          s.at(mid, xm, ym);
          ((ym > 0.0) == lo_positive ? lo : hi) = mid;
        }
        double xe = 0.0, ye = 0.0;
        s.at(0.5 * (lo + hi), xe, ye);
        take(xe);
      }
      tp = t;
      yp = y;
    }
  }
  double amplitude() const { return x_max_ >= x_min_ ? x_max_ - x_min_ : 0.0; }
  std::vector<SimEvent> events;

 private:
  void take(double x) {
    x_min_ = std::min(x_min_, x);
    x_max_ = std::max(x_max_, x);
  }
  double late_from_;
  double x_min_ = HUGE_VAL, x_max_ = -HUGE_VAL;
};

// ---------------------------------------------------------------------------------------------
// The Fig. 11 run: switching times over [0, t_end] and the amplitude over [late_from, t_end].
struct RunWindow {
  double t_end = 500.0, late_from = 300.0;
};
struct Fig11Run {
  std::vector<SimEvent> events;
  double amplitude = 0.0;
  SimulationSummary summary;
};
Fig11Run observe_fig11(const IntegratorOptions& o, const RunWindow& w) {
  EventsAndExtrema obs(w.late_from);
  Fig11Run r;
  r.summary = simulate(fig11_model(), {}, w.t_end, o, &obs);
  r.events = std::move(obs.events);
  r.amplitude = obs.amplitude();
  return r;
}
double time_fig11(const IntegratorOptions& o, const RunWindow& w) {
  const SimulationModel m = fig11_model();
  return time_best([&] { (void)simulate(m, {}, w.t_end, o); }).seconds;
}

// Switching-time error: every reference event before t_end − 1 is matched to the run's event of
// the same kind nearest in time; the error is the largest |Δt| (a missing event counts as the
// distance to the nearest one of its kind, so it cannot hide).
struct SwitchingError {
  double max_dt = 0.0, median_dt = 0.0;
  double worst_t = 0.0;  ///< reference time of the worst-matched event
  SimEventKind worst_kind = SimEventKind::stick;
  std::size_t compared = 0, reference_count = 0, run_count = 0;
};
SwitchingError switching_error(const std::vector<SimEvent>& ref, const std::vector<SimEvent>& run, double t_end) {
  SwitchingError e;
  e.reference_count = ref.size();
  e.run_count = run.size();
  std::vector<double> by_kind[3], dts;
  for (const auto& ev : run) by_kind[static_cast<int>(ev.kind)].push_back(ev.t);
  for (const auto& ev : ref) {
    if (ev.t > t_end - 1.0) continue;
    const auto& ts = by_kind[static_cast<int>(ev.kind)];
    double best = t_end;  // no event of this kind at all: the whole window
    const auto it = std::lower_bound(ts.begin(), ts.end(), ev.t);
    if (it != ts.end()) best = std::min(best, std::abs(*it - ev.t));
    if (it != ts.begin()) best = std::min(best, std::abs(*(it - 1) - ev.t));
    if (best > e.max_dt || dts.empty()) {
      e.max_dt = best;
      e.worst_t = ev.t;
      e.worst_kind = ev.kind;
    }
    dts.push_back(best);
  }
  e.compared = dts.size();
  if (!dts.empty()) {
    std::nth_element(dts.begin(), dts.begin() + static_cast<std::ptrdiff_t>(dts.size() / 2), dts.end());
    e.median_dt = dts[dts.size() / 2];
  }
  return e;
}
std::string events_note(const SwitchingError& e, const SimulationSummary& s) {
  std::string n = std::to_string(e.compared) + " events compared (" + std::to_string(e.run_count) + " in the run, " +
                  std::to_string(e.reference_count) + " in the reference); median error " + sci(e.median_dt) +
                  ", worst at the " + std::string(to_string(e.worst_kind)) + " at t = " + short_number(e.worst_t, 6) + "; " +
                  std::to_string(s.steps) + " steps, " + std::to_string(s.rejected) + " rejected";
  if (s.termination != SimTermination::completed) n += "; stopped: " + s.message;
  return n;
}

// The lower end of the simulated unstable a_T interval at v0 = 1 for the sine at R_T = 10 (0.44263
// in docs/guide/verifying-by-simulation.md): the zero of the simulated growth rate
// (simulated_growth_rate, as every probe of simulated_unstable_a_T) in [0.40, 0.50], located by
// Brent to 1e-13, so the value is a continuous function of the integrator's error (bisection to
// a_tol would quantise it).
constexpr double kThresholdLo = 0.40, kThresholdHi = 0.50;
SimulatedMapOptions threshold_options(const IntegratorOptions& o) {
  SimulatedMapOptions so;
  so.R_T = 10.0;
  so.growth = ConvergenceSpec{}.growth;  // perturbation, duration and skip of the [verify] scenes
  so.growth.integrator = o;
  so.parallel.threads = 1;  // timed: one thread
  return so;
}
struct Threshold {
  double value = 0.0;
  bool found = false;
  int evaluations = 0;
  std::string message;
};
Threshold sine_threshold(const IntegratorOptions& o) {
  const SimulatedMapOptions so = threshold_options(o);
  const Waveform sine = Waveform::sine();
  Threshold t;
  bool valid = true;
  auto rate = [&](double a) {
    ++t.evaluations;
    const GrowthRate g = simulated_growth_rate(decreasing_law(), sine, kSystem, a, 1.0, so);
    if (!g.fitted()) valid = false;
    return g.fitted() ? g.rate : 0.0;
  };
  const double lo = rate(kThresholdLo), hi = rate(kThresholdHi);
  if (!valid || !(lo < 0.0 && hi > 0.0)) {
    t.message = "no sign change of the growth rate in [0.40, 0.50]";
    return t;
  }
  RootOptions ro;
  ro.x_abs_tol = 1e-13;
  ro.x_rel_tol = 0.0;
  const RootResult r = find_root(rate, kThresholdLo, kThresholdHi, ro);
  t.value = r.root;
  t.found = r.converged() && valid;
  if (!t.found) t.message = valid ? "Brent did not converge" : "a growth-rate fit failed";
  return t;
}

const AccuracyPoint* find_point(const AccuracyStudy& s, const std::string& series, double setting) {
  for (const auto& p : s.points)
    if (p.series == series && p.setting == setting) return &p;
  return nullptr;
}

// Every study run is bounded: a run that needs more steps than this (some 40x the default run's)
// stops with a max_steps status, which its note reports, instead of running for minutes.
constexpr long kMaxSteps = 500000;
IntegratorOptions bounded(IntegratorOptions o) {
  o.max_steps = kMaxSteps;
  return o;
}

// ---------------------------------------------------------------------------------------------
// A point of the switching-time studies: the worst event-time error at a tolerance setting.
AccuracyPoint switching_point(double setting, std::string series, double seconds, const SwitchingError& e) {
  AccuracyPoint p;
  p.setting = setting;
  p.label = tol_label(setting);
  p.series = std::move(series);
  p.seconds = seconds;
  p.error = e.max_dt;
  p.value = e.max_dt;
  return p;
}

// Study 1: rel_tol → switching times and amplitude (one set of Fig. 11 runs), and the threshold.

/// The reference of study 1 and, in full runs, its own accuracy: the other pair at the same
/// tolerances, and the threshold by bisection.
struct ToleranceReference {
  Fig11Run run;
  std::vector<SimEvent> events;  // the independent reference's (reference.hpp)
  Threshold threshold;
  std::string text, events_text, check_amplitude, check_threshold;
};
// The switching times come from the independent reference (long double Taylor, no code shared
// with the integrator), its event times rounded to double; the amplitude and the threshold need
// dense output and growth-rate fits, which only quench's runs give, so they are measured against
// DOP853 at tolerances 1000x below the default, cross-checked with DOPRI5.
std::vector<SimEvent> independent_events(const RunWindow& w) {
  const ReferenceRun ref = reference_simulate(fig11_model(), {}, w.t_end, ReferencePrecision::extended);
  std::vector<SimEvent> out;
  for (const ReferenceEvent& e : ref.events) out.push_back({e.t + e.t_lo, e.kind, e.x, e.y});
  return out;
}
ToleranceReference tolerance_reference(bool quick, const RunWindow& w) {
  ToleranceReference r;
  r.text = "DOP853 at rel_tol " + sci(kRefRelTol) + ", abs_tol " + sci(kRefAbsTol) + ", event_tol " + sci(kRefEventTol);
  r.run = observe_fig11(reference_options(), w);
  r.events = independent_events(w);
  const SwitchingError dop = switching_error(r.events, r.run.events, w.t_end);
  r.events_text = "the independent reference (long double Taylor series, time as forcing piece and offset, no code shared with "
                  "the integrator; reference.hpp), whose event times DOP853 at rel_tol " + sci(kRefRelTol) + " matches to " +
                  sci(dop.max_dt);
  r.threshold = sine_threshold(reference_options());
  if (quick) return r;
  const Fig11Run alt = observe_fig11(reference_options(IntegrationMethod::dopri5), w);
  r.check_amplitude = "; DOPRI5 at the same tolerances agrees to " + sci(std::abs(alt.amplitude - r.run.amplitude));
  const Threshold alt_t = sine_threshold(reference_options(IntegrationMethod::dopri5));
  r.check_threshold = "; DOPRI5 at the same tolerances agrees to " + sci(std::abs(alt_t.value - r.threshold.value));
  const auto iv = simulated_unstable_a_T(decreasing_law(), Waveform::sine(), kSystem, 1.0, kThresholdLo, kThresholdHi,
                                         threshold_options(reference_options()), 2, 1e-9);
  if (!iv.empty()) r.check_threshold += "; simulated_unstable_a_T (bisection to 1e-9) gives " + short_number(iv.front().lo, 10);
  return r;
}

/// Study 1's three studies, described (no points yet): switching times, amplitude, threshold.
std::array<AccuracyStudy, 3> tolerance_studies(const ToleranceReference& ref, const RunWindow& w, double avg_lo) {
  const IntegratorOptions defaults;
  const std::string fig11_text = "Fig. 11 run: decreasing law, v0 = 1, triangle, R_T = 10, D_T = 8, from rest, t = [0, " +
                                 short_number(w.t_end, 4) + "]";
  const AccuracyStudy sw{
      .name = "integrator_rel_tol_switching",
      .title = "Integrator step tolerance: switching times (Fig. 11 run, D_T = 8)",
      .knob = "rel_tol (abs_tol = rel_tol x " + sci(defaults.abs_tol / defaults.rel_tol) + ")",
      .quantity = "max |t - t_ref| over all switching events (time units)",
      .reference = fig11_text + "; its stick, unstick and reversal events matched event by event to the reference's. Reference: " +
                   ref.events_text + " (" + std::to_string(ref.events.size()) + " events). Time: one run.",
      .default_setting = defaults.rel_tol,
      .tighter = -1};
  const std::string amp_reference = fig11_text + "; A over t = [" + short_number(w.late_from, 4) + ", " + short_number(w.t_end, 4) +
                                    "] from the extrema of the dense output. Reference: " + ref.text + ": A_ref = " +
                                    short_number(ref.run.amplitude, 10) + ref.check_amplitude + ". Time: one run.";
  const std::string thr_reference =
      "decreasing law, sine, v0 = 1, R_T = 10: a is the zero of the simulated growth rate (fits over t = " +
      short_number(ConvergenceSpec{}.growth.duration, 4) + ", as the [verify] scenes) in [" + short_number(kThresholdLo, 3) + ", " +
      short_number(kThresholdHi, 3) + "], by Brent to 1e-13. Reference: " + ref.text + ": a_ref = " +
      short_number(ref.threshold.value, 12) + " (averaging: " + short_number(avg_lo, 6) + ")" + ref.check_threshold +
      ". Time: the whole search.";
  AccuracyStudy amp = retitled(sw, "integrator_rel_tol_amplitude",
                               "Integrator step tolerance: limit-cycle amplitude (Fig. 11 run, D_T = 8)",
                               "|A - A_ref|, A = max x - min x late in the run", amp_reference);
  AccuracyStudy thr = retitled(sw, "integrator_rel_tol_threshold",
                               "Integrator step tolerance: simulated stability threshold (sine, v0 = 1, R_T = 10)",
                               "|a - a_ref|, a the lower end of the simulated unstable a_T interval", thr_reference);
  return {sw, std::move(amp), std::move(thr)};
}

/// One (method, tol) of study 1: its switching, amplitude and threshold points, in that order.
StudyItem tolerance_item(IntegrationMethod method, double tol, const ToleranceReference& ref, const RunWindow& w) {
  const IntegratorOptions o = bounded(at_rel_tol(method, tol));
  const Fig11Run run = observe_fig11(o, w);
  const double seconds = time_fig11(o, w);
  const SwitchingError e = switching_error(ref.events, run.events, w.t_end);
  StudyItem item;
  AccuracyPoint p = switching_point(tol, std::string(to_string(method)), seconds, e);
  p.note = events_note(e, run.summary);
  item.points.push_back(p);
  p.error = std::abs(run.amplitude - ref.run.amplitude);
  p.value = run.amplitude;
  p.note = "A = " + short_number(run.amplitude, 12) + "; " + std::to_string(run.summary.steps) + " steps";
  item.points.push_back(p);
  Threshold t;
  p.seconds = time_best([&] { t = sine_threshold(o); }, 1).seconds;
  p.error = t.found ? std::abs(t.value - ref.threshold.value) : kThresholdHi - kThresholdLo;
  p.value = t.value;
  p.note = t.found ? "a = " + short_number(t.value, 12) + "; " + std::to_string(t.evaluations) + " growth-rate runs" : t.message;
  item.points.push_back(p);
  return item;
}

/// Study 1's conclusions: the defaults' errors and times, the slopes, and the threshold's share.
void finish_tolerance_studies(std::array<AccuracyStudy, 3>& studies, const ToleranceReference& ref, double avg_lo) {
  const IntegratorOptions defaults;
  auto& [sw, amp, thr] = studies;
  auto at_default = [&](const AccuracyStudy& s) {
    const AccuracyPoint* a = find_point(s, "dopri5", defaults.rel_tol);
    const AccuracyPoint* b = find_point(s, "dop853", defaults.rel_tol);
    const AccuracyPoint* c = find_point(s, "taylor", defaults.rel_tol);
    if (!a || !b || !c) return std::string();
    return "At the default rel_tol " + sci(defaults.rel_tol) + " Taylor gives " + sci(c->error) + " in " + run_time_text(c->seconds) +
           ", DOP853 " + sci(b->error) + " in " + run_time_text(b->seconds) + ", DOPRI5 " + sci(a->error) + " in " +
           run_time_text(a->seconds) + ".";
  };
  auto slopes = [&](const AccuracyStudy& s) {
    return "Log-log slope of error against rel_tol over rel_tol >= 1e-9: DOPRI5 " + short_number(log_log_slope(s, "dopri5", 1e-9)) +
           ", DOP853 " + short_number(log_log_slope(s, "dop853", 1e-9)) + ", Taylor " +
           short_number(log_log_slope(s, "taylor", 1e-9)) + ".";
  };
  finish_study(sw, {at_default(sw), slopes(sw),
                    "The largest error sits at a grazing event (the slip velocity touching zero with small acceleration), "
                    "where a state error delta moves the event by ~sqrt(delta): the median error (in the notes) is smaller."});
  finish_study(amp, {at_default(amp), slopes(amp)});
  std::string thr_default_text;
  if (const AccuracyPoint* d = find_point(thr, std::string(to_string(defaults.method)), defaults.rel_tol))
    thr_default_text = "The integrator's share of the threshold's error at the defaults (" + sci(d->error) +
                       ") is far below the bisection tolerance a_T_tol = " + sci(ConvergenceSpec{}.a_T_tol) +
                       " of the [verify] scenes and below averaging's own error at R_T = 10 (" +
                       sci(std::abs(avg_lo - ref.threshold.value)) + ").";
  finish_study(thr, {at_default(thr), slopes(thr), thr_default_text});
}

void step_tolerance_studies(bool quick, const RunContext& ctx, std::vector<AccuracyStudy>& out) {
  const RunWindow w = quick ? RunWindow{200.0, 100.0} : RunWindow{500.0, 300.0};
  const std::vector<double> tols =
      quick ? std::vector<double>{1e-5, 1e-8, 1e-11} : std::vector<double>{1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12};
  const std::vector<IntegrationMethod> methods{IntegrationMethod::dopri5, IntegrationMethod::dop853, IntegrationMethod::taylor};
  const ToleranceReference ref = tolerance_reference(quick, w);
  const auto avg = StabilityProblem(decreasing_law(), Waveform::sine(), kSystem).unstable_a_T(1.0, 0.3, 0.6);
  const double avg_lo = avg.empty() ? std::nan("") : avg.front().lo;
  std::array<AccuracyStudy, 3> studies = tolerance_studies(ref, w, avg_lo);
  const auto items = study_items(tols.size() * methods.size(), [&](std::size_t i) {
    return tolerance_item(methods[i / tols.size()], tols[i % tols.size()], ref, w);
  }, ctx, "integrator_rel_tol");
  for (const StudyItem& item : items)
    for (std::size_t k = 0; k < studies.size(); ++k) studies[k].points.push_back(item.points.at(k));
  finish_tolerance_studies(studies, ref, avg_lo);
  for (AccuracyStudy& s : studies) out.push_back(std::move(s));
}

// ---------------------------------------------------------------------------------------------
// Study 2: event_tol → switching times, at the default rel_tol and at the reference's.
void event_tolerance_study(bool quick, const RunContext& ctx, std::vector<AccuracyStudy>& out) {
  const IntegratorOptions defaults;
  const RunWindow w = quick ? RunWindow{200.0, 100.0} : RunWindow{500.0, 300.0};
  const std::vector<double> tols = quick ? std::vector<double>{1e-6, 1e-10, 1e-14}
                                         : std::vector<double>{1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13, 1e-14};
  const std::vector<double> rel_tols = quick ? std::vector<double>{defaults.rel_tol} : std::vector<double>{defaults.rel_tol, kRefRelTol};
  const Fig11Run ref = observe_fig11(reference_options(), w);  // for the amplitude
  const std::vector<SimEvent> ref_events = independent_events(w);

  AccuracyStudy s{
      .name = "integrator_event_tol",
      .title = "Integrator event tolerance: switching times (Fig. 11 run, D_T = 8)",
      .knob = "event_tol (event times located to event_tol max(1, |t|))",
      .quantity = "max |t - t_ref| over all switching events (time units)",
      .reference = "Fig. 11 run: decreasing law, v0 = 1, triangle, R_T = 10, D_T = 8, from rest, t = [0, " +
                   short_number(w.t_end, 4) + "], events matched event by event; one series per rel_tol (the amplitude error is "
                   "in the notes). Reference: the independent reference (reference.hpp; " + std::to_string(ref_events.size()) +
                   " events); the amplitude's: DOP853 at rel_tol " + sci(kRefRelTol) + ", abs_tol " + sci(kRefAbsTol) +
                   ", event_tol " + sci(kRefEventTol) + ". Time: one run.",
      .default_setting = defaults.event_tol,
      .tighter = -1};
  const auto items = study_items(tols.size() * rel_tols.size(), [&](std::size_t i) {
    const double rel = rel_tols[i / tols.size()], et = tols[i % tols.size()];
    IntegratorOptions o = bounded(at_rel_tol(IntegrationMethod::dop853, rel));
    if (rel == kRefRelTol) o.abs_tol = kRefAbsTol;
    o.event_tol = et;
    const Fig11Run run = observe_fig11(o, w);
    const SwitchingError e = switching_error(ref_events, run.events, w.t_end);
    StudyItem item;
    AccuracyPoint p = switching_point(et, "dop853_rel_tol_" + short_number(rel, 2), time_fig11(o, w), e);
    p.note = events_note(e, run.summary) + "; amplitude error " + sci(std::abs(run.amplitude - ref.amplitude));
    if (run.summary.termination != SimTermination::completed)  // a remark: the run that stalled
      item.remarks.push_back(tol_label(et) + " (rel_tol " + short_number(rel, 2) + ", " +
                             std::string(to_string(run.summary.termination)) + " at t = " +
                             short_number(run.summary.final_state.t, 4) + ")");
    item.points.push_back(p);
    return item;
  }, ctx, s.name);
  const std::vector<std::string> stalled = collect_items(items, s);
  std::string stall_text;
  if (!stalled.empty()) {
    stall_text = "Runs that did not complete within " + std::to_string(kMaxSteps) + " steps (a cascade of tiny steps after a "
                 "badly located event): event_tol ";
    for (std::size_t i = 0; i < stalled.size(); ++i) stall_text += (i ? ", " : "") + stalled[i];
    stall_text += ".";
  }
  std::string bend_text;
  const SeriesTrend at_default = series_trend(s, "dop853_rel_tol_" + short_number(defaults.rel_tol, 2));
  if (at_default.bend)
    bend_text = "Slip-to-stick and reversal events are refined by Newton on real steps to rounding whatever event_tol is; "
                "event_tol sets the Brent tolerance of stick ends and the bracket of the dense-output search, so from " +
                point_label(*at_default.bend) + " down it does not limit the switching times at the default rel_tol (" +
                sci(at_default.floor) + " is rel_tol's floor) and costs nothing.";
  finish_study(s, {bend_text, stall_text});
  out.push_back(std::move(s));
}

// ---------------------------------------------------------------------------------------------
// Study 3: the cost of resolving the dither. a_T = 0.8 fixed (Fig. 11's D_T = 8 at R_T = 10), so
// the averaged problem is the same for every R_T: the simulated slow motion (the Poincaré section
// x_n at R_T t = 2πn) against the solution Z(t) of the averaged equation (12) from the same start,
// which it approaches like 1/R_T², while every dither period costs a few steps.

// μ̄ as a friction law, so the averaged equation (12) is solved by the same integrator.
class AveragedLaw final : public FrictionLaw {
 public:
  AveragedLaw(const EffectiveFriction& ef, double velocity_scale) : ef_(ef), scale_(velocity_scale) {}
  std::string name() const override { return "averaged"; }
  double mu_plus(double w) const override { return ef_.value(w); }
  double dmu_plus(double w) const override { return ef_.slope(w); }
  double mu_plus_continued(double w) const override { return ef_.value(w); }  // μ̄ is odd and smooth here
  double velocity_scale() const override { return scale_; }
  std::vector<LawParameter> parameters() const override { return {}; }

 private:
  const EffectiveFriction& ef_;
  double scale_;
};
// Keeps every segment, for evaluation at arbitrary times afterwards.
class DenseRecord final : public SimObserver {
 public:
  void on_segment(const SimSegment& s) override { segments_.push_back(s); }
  double x_at(double t) const {
    const auto it = std::lower_bound(segments_.begin(), segments_.end(), t,
                                     [](const SimSegment& s, double tt) { return s.t1 < tt; });
    const SimSegment& s = it == segments_.end() ? segments_.back() : *it;
    double x = 0.0, y = 0.0;
    s.at(t, x, y);
    return x;
  }

 private:
  std::vector<SimSegment> segments_;
};

/// The dither study's setting: a_T, the start offset and the time span, its averaged reference.
struct DitherSetting {
  double a_T = kFig11DT / kFig11RT, v0 = 1.0, offset = 0.05, t_end = 50.0;
  Waveform wave = Waveform::triangle();
  double Z_bar = 0.0;       ///< the averaged equilibrium F mu_bar(v0)
  DenseRecord Z;            ///< the averaged equation's motion, the reference
  long avg_steps = 0;
  double avg_seconds = 0.0;  ///< the averaged equation's time at the defaults
};
/// A series of the dither study: an integrator pair at a tolerance.
struct DitherSeries {
  IntegrationMethod method;
  double rel_tol;
  std::string name;
};

void averaged_reference(DitherSetting& d) {
  const EffectiveFriction ef(decreasing_law(), d.wave, d.a_T);
  d.Z_bar = kSystem.F * ef.value(d.v0);
  const AveragedLaw averaged(ef, decreasing_law().velocity_scale());
  SimulationModel avg_model;
  avg_model.law = &averaged;
  avg_model.zeta = kSystem.zeta;
  avg_model.F = kSystem.F;
  avg_model.v0 = d.v0;
  const SimState avg_start{0.0, d.Z_bar + d.offset, 0.0, Phase::slip_positive};
  d.avg_steps = simulate(avg_model, avg_start, d.t_end, reference_options(), &d.Z).steps;
  d.avg_seconds = time_best([&] { (void)simulate(avg_model, avg_start, d.t_end); }).seconds;
}

/// The slow motion at R_T by one series, against the averaged reference on the Poincaré section.
AccuracyPoint dither_point(const DitherSetting& d, const DitherSeries& se, double R) {
  SimulationModel m = fig11_model();
  m.tangential->amplitude = d.a_T * R;
  m.tangential->frequency = R;
  IntegratorOptions o = at_rel_tol(se.method, se.rel_tol);
  o.max_steps = 100 * kMaxSteps;
  const SimState start{0.0, d.Z_bar + d.offset, d.a_T * d.wave.G(0.0), Phase::slip_positive};
  PoincareObserver section(R);
  const SimulationSummary run = simulate(m, start, d.t_end, o, &section);
  const double seconds = time_best([&] { (void)simulate(m, start, d.t_end, o); }).seconds;
  double err = 0.0;
  for (const auto& q : section.points()) err = std::max(err, std::abs(q.x - d.Z.x_at(q.t)));
  AccuracyPoint p;
  p.setting = R;
  p.label = "R_T = " + short_number(R, 5);
  p.series = se.name;
  p.seconds = seconds;
  p.value = err;
  p.error = err;
  p.note = std::to_string(run.steps) + " steps: " + short_number(static_cast<double>(run.steps) / d.t_end, 4) + " per unit time, " +
           short_number(static_cast<double>(run.steps) * 2.0 * std::numbers::pi / (R * d.t_end), 3) +
           " per dither period; error x R_T^2 = " + short_number(err * R * R, 3) + "; " +
           std::to_string(run.stick_events + run.reversal_events) + " switching events";
  if (run.termination != SimTermination::completed) p.note += "; stopped: " + run.message;
  return p;
}

/// One series' verdict: how far its error follows c/R_T², and how its time grows.
std::string dither_series_verdict(const AccuracyStudy& s, const DitherSeries& se, const std::vector<double>& Rs) {
  std::vector<const AccuracyPoint*> pts;
  for (double R : Rs)
    if (const AccuracyPoint* p = find_point(s, se.name, R)) pts.push_back(p);
  if (pts.size() < 2) return "";
  const double c = pts.front()->error * pts.front()->setting * pts.front()->setting;
  std::size_t follow = 0;
  while (follow + 1 < pts.size()) {
    const double ratio = pts[follow + 1]->error * pts[follow + 1]->setting * pts[follow + 1]->setting / c;
    if (ratio > 2.0 || ratio < 0.5) break;
    ++follow;
  }
  std::string v = se.name + ": the error is c/R_T^2 with c = " + short_number(c, 3) + " (within 2x) from R_T = " +
                  short_number(pts.front()->setting, 5) + " to " + short_number(pts[follow]->setting, 5) + " (" +
                  sci(pts.front()->error) + " -> " + sci(pts[follow]->error) + ")";
  for (std::size_t i = follow + 1; i < pts.size(); ++i)
    v += "; at R_T = " + short_number(pts[i]->setting, 5) + " it is " + sci(pts[i]->error) + ", " +
         short_number(pts[i]->error * pts[i]->setting * pts[i]->setting / c, 2) + "x c/R_T^2: the integrator's error dominates";
  const AccuracyPoint &lo = *pts.front(), &hi = *pts.back();
  v += "; the time grows like R_T^" + short_number(std::log(hi.seconds / lo.seconds) / std::log(hi.setting / lo.setting), 2) + " (" +
       run_time_text(lo.seconds) + " -> " + run_time_text(hi.seconds) + ").";
  return v;
}

void dither_cost_study(bool quick, const RunContext& ctx, std::vector<AccuracyStudy>& out) {
  DitherSetting d;
  averaged_reference(d);
  const std::vector<double> Rs = quick ? std::vector<double>{10.0, 100.0} : std::vector<double>{10.0, 100.0, 1000.0, 10000.0};
  // The pairs at the default tolerances, and (full set) DOPRI5 at rel_tol 1e-12: where the error
  // leaves c/R_T², the two tolerances tell averaging's error from the integrator's.
  const IntegratorOptions defaults;
  std::vector<DitherSeries> series{{IntegrationMethod::dopri5, defaults.rel_tol, "dopri5"}, {IntegrationMethod::dop853, defaults.rel_tol, "dop853"}};
  if (!quick) series.push_back({IntegrationMethod::dopri5, 1e-12, "dopri5_rel_tol_1e-12"});
  AccuracyStudy s{
      .name = "integrator_dither_frequency",
      .title = "Cost of resolving the dither: slow motion at fixed a_T = 0.8 as R_T grows",
      .knob = "R_T (D_T = a_T R_T, a_T = 0.8)",
      .quantity = "max_n |x(t_n) - Z(t_n)|: slow motion against the averaged equation (12)",
      .reference = "x(t_n) on the Poincare section R_T t_n = 2 pi n, t = [0, 50], of the simulated motion (decreasing law, "
                   "triangle, v0 = 1, from x = Z_bar + 0.05 on the fast orbit; default tolerances unless the series says "
                   "otherwise). Reference Z(t): the averaged equation (12) from the same start, with the closed-form mu_bar "
                   "(1e-10) as the friction law, integrated by DOP853 at rel_tol " + sci(kRefRelTol) + " (" +
                   std::to_string(d.avg_steps) + " steps; at the defaults it takes " + run_time_text(d.avg_seconds) +
                   "). Time: one simulated run.",
      .default_setting = TangentialDither{}.frequency,
      .tighter = +1};
  const auto items = study_items(Rs.size() * series.size(), [&](std::size_t i) {
    return StudyItem{{dither_point(d, series[i / Rs.size()], Rs[i % Rs.size()])}, {}};
  }, ctx, s.name);
  collect_items(items, s);
  for (const DitherSeries& se : series)
    if (const std::string v = dither_series_verdict(s, se, Rs); !v.empty()) s.verdict += (s.verdict.empty() ? "" : " ") + v;
  const AccuracyPoint* d5 = find_point(s, "dopri5", Rs.back());
  const AccuracyPoint* d8 = find_point(s, "dop853", Rs.back());
  if (d5 && d8)
    s.verdict += " At R_T = " + short_number(Rs.back(), 5) + " the step is bounded by h_max (a quarter of the dither period), "
                 "the triangle's kinks and the rounding of the phase R_T t, not by the order, and DOPRI5 takes " +
                 short_number(d5->seconds / d8->seconds, 2) + "x DOP853's time.";
  s.verdict += " The averaged equation gives the slow motion in " + run_time_text(d.avg_seconds) +
               " whatever R_T: resolving fast dither costs time in proportion to R_T for an error that averaging "
               "already makes small.";
  out.push_back(std::move(s));
}

// ---------------------------------------------------------------------------------------------
// Study 4: smoothed friction tanh(w/ε) against exact stick-slip: the undithered Stribeck cycle
// (long sticks: the stiff creep dominates) and the Fig. 11 run (short sticks under dither).
struct SmoothingCase {
  std::string name, title, system;
  SimulationModel model;
  double t_end = 100.0, late_from = 50.0;
};
/// The exact event-driven model's run of a smoothing case: the reference and the defaults.
struct SmoothingReference {
  SimulationSummary ref, def;
  double A_ref = 0.0, stick_ref = 0.0, exact_seconds = 0.0, exact_error = 0.0;
};
SmoothingReference smoothing_reference(const SmoothingCase& c) {
  SmoothingReference r;
  EventsAndExtrema ref_obs(c.late_from), def_obs(c.late_from);
  r.ref = simulate(c.model, {}, c.t_end, reference_options(), &ref_obs);
  r.A_ref = ref_obs.amplitude();
  r.stick_ref = r.ref.stick_time / c.t_end;
  r.def = simulate(c.model, {}, c.t_end, {}, &def_obs);
  r.exact_seconds = time_best([&] { (void)simulate(c.model, {}, c.t_end); }).seconds;
  r.exact_error = std::abs(def_obs.amplitude() - r.A_ref);
  return r;
}

/// The smoothed model at one ε: its amplitude and stick-fraction points.
StudyItem smoothing_item(const SmoothingCase& c, const SmoothingReference& r, double eps) {
  IntegratorOptions o;  // the defaults, as for the exact model
  o.max_steps = 40 * kMaxSteps;
  FrictionSmoothing sm;
  sm.epsilon = eps;
  EventsAndExtrema obs(c.late_from);
  const SmoothedSummary run = simulate_smoothed(c.model, sm, {}, c.t_end, o, &obs);
  const double seconds = time_best([&] { (void)simulate_smoothed(c.model, sm, {}, c.t_end, o); }).seconds;
  std::string note = std::to_string(run.steps) + " steps, " + std::to_string(run.rejected) + " rejected (" +
                     short_number(static_cast<double>(run.steps) / static_cast<double>(std::max(1L, r.def.steps)), 3) +
                     "x the exact model's), " + short_number(seconds / r.exact_seconds, 3) + "x its time; final x error " +
                     sci(std::abs(run.final_state.x - r.ref.final_state.x));
  if (run.termination != SimTermination::completed) note += "; stopped: " + run.message;
  AccuracyPoint p;
  p.setting = eps;
  p.label = short_number(eps, 2);
  p.seconds = seconds;
  p.series = "amplitude";
  p.value = obs.amplitude();
  p.error = std::abs(obs.amplitude() - r.A_ref);
  p.note = note;
  StudyItem item;
  item.points.push_back(p);
  p.series = "stick_fraction";
  p.value = run.creep_time / c.t_end;
  p.error = std::abs(run.creep_time / c.t_end - r.stick_ref);
  item.points.push_back(p);
  return item;
}

/// The verdict: how the error falls with ε (a power law, or a floor), what ε = the library's
/// default gives, what the smallest ε costs, and — extrapolated — what matching the exact model
/// at its defaults would cost.
std::string smoothing_verdict(const AccuracyStudy& s, const std::vector<double>& eps, const SmoothingReference& r) {
  const double p_amp = log_log_slope(s, "amplitude", 0.0);
  const AccuracyPoint* def_pt = find_point(s, "amplitude", s.default_setting);
  const AccuracyPoint* last = find_point(s, "amplitude", eps.back());
  const AccuracyPoint* prev = find_point(s, "amplitude", eps[eps.size() - 2]);
  const AccuracyPoint* st_def = find_point(s, "stick_fraction", s.default_setting);
  const AccuracyPoint* st_last = find_point(s, "stick_fraction", eps.back());
  std::string v = "amplitude: the error falls like eps^" + short_number(p_amp, 2) + " from " + sci(s.points.front().error) +
                  " at eps = " + short_number(eps.front(), 2);
  if (last && prev)
    v += last->error < prev->error ? " and is still falling at eps = " + short_number(eps.back(), 2) + " (" + sci(last->error) +
                                         "): it is the smoothing's own error, not the integrator's"
                                   : " and stops falling at eps = " + short_number(eps[eps.size() - 2], 2) + " (" +
                                         sci(prev->error) + ")";
  v += ".";
  if (def_pt)
    v += " At the smoothed model's default eps = " + short_number(s.default_setting, 2) + " the amplitude is off by " +
         sci(def_pt->error) + " (" + short_number(100.0 * def_pt->error / r.A_ref, 2) + "%) at " +
         short_number(def_pt->seconds / r.exact_seconds, 3) + "x the exact model's time";
  if (st_def && st_last)
    v += "; the stick fraction by " + sci(st_def->error) + " (" + sci(st_last->error) + " at eps = " + short_number(eps.back(), 2) + ")";
  v += ".";
  if (last)
    v += " At eps = " + short_number(eps.back(), 2) + " the run costs " + short_number(last->seconds / r.exact_seconds, 3) +
         "x the exact model's time (" + run_time_text(last->seconds) + " vs " + run_time_text(r.exact_seconds) +
         ") for an amplitude error of " + sci(last->error) + "; the exact model at its defaults reaches " + sci(r.exact_error) + ".";
  if (last && prev && p_amp > 0.0 && r.exact_error > 0.0 && last->error > r.exact_error) {
    // cost model t = a + c/ε (the creep's stability-bounded steps) through the last two points
    const double slope_c = std::max(0.0, (last->seconds - prev->seconds) / (1.0 / eps.back() - 1.0 / eps[eps.size() - 2]));
    const double eps_needed = eps.back() * std::pow(r.exact_error / last->error, 1.0 / p_amp);
    const double t_needed = last->seconds + slope_c * (1.0 / eps_needed - 1.0 / eps.back());
    v += " Extrapolated (error ~ eps^" + short_number(p_amp, 2) + ", time ~ a + c/eps through the last two points), matching "
         "the exact model's " + sci(r.exact_error) + " would need eps ~ " + sci(eps_needed) + " and ~" + run_time_text(t_needed) + ".";
  }
  v += " Near w = 0 the smoothed friction's slope in x' is -F mu_s/eps, so an explicit step is bounded by ~eps there: the cost "
       "grows like (time spent creeping)/eps.";
  return v;
}

void smoothed_friction_study(const SmoothingCase& c, bool quick, const RunContext& ctx, std::vector<AccuracyStudy>& out) {
  std::vector<double> eps;
  if (quick) {
    eps = {1e-1, 1e-2, 1e-3, 1e-4};
  } else {
    for (int k = 2; k <= 12; ++k) eps.push_back(std::pow(10.0, -0.5 * k));  // 1e-1 … 1e-6, half decades
  }
  const SmoothingReference r = smoothing_reference(c);
  AccuracyStudy s{
      .name = c.name,
      .title = c.title,
      .knob = "eps (velocity units): sign(w) -> tanh(w/eps)",
      .quantity = "|A - A_exact| (amplitude), |creep - stick fraction| (stick_fraction)",
      .reference = c.system + ", from rest, default tolerances. amplitude: A = max x - min x over t = [" +
                   short_number(c.late_from, 4) + ", " + short_number(c.t_end, 4) + "]; stick_fraction: the fraction of t = [0, " +
                   short_number(c.t_end, 4) + "] with |w| <= 10 eps against the exact model's stick fraction. Time: one run. "
                   "Reference: exact event-driven stick-slip, DOP853 at rel_tol " + sci(kRefRelTol) + ", event_tol " +
                   sci(kRefEventTol) + ": A = " + short_number(r.A_ref, 10) + ", stick fraction " + short_number(r.stick_ref, 8) +
                   "; the exact model at its defaults gives A to " + sci(r.exact_error) + " in " + run_time_text(r.exact_seconds) +
                   " (" + std::to_string(r.def.steps) + " steps)",
      .default_setting = FrictionSmoothing{}.epsilon,
      .tighter = -1};
  const auto items = study_items(eps.size(), [&](std::size_t i) { return smoothing_item(c, r, eps[i]); }, ctx, s.name);
  collect_items(items, s);
  s.verdict = smoothing_verdict(s, eps, r);
  out.push_back(std::move(s));
}

}  // namespace

std::vector<AccuracyStudy> integrator_accuracy_studies(bool quick, const RunContext& ctx) {
  std::vector<AccuracyStudy> out;
  work_precision_study(quick, ctx, out);
  step_tolerance_studies(quick, ctx, out);
  event_tolerance_study(quick, ctx, out);
  dither_cost_study(quick, ctx, out);
  const RunWindow w = quick ? RunWindow{200.0, 100.0} : RunWindow{500.0, 300.0};
  smoothed_friction_study({"integrator_smoothed_friction",
                           "Smoothed friction tanh(w/eps) vs exact stick-slip: undithered Stribeck cycle (v0 = 0.05)",
                           "undithered Stribeck law, v0 = 0.05 (long sticks)", stribeck_model(), 100.0, 50.0},
                          quick, ctx, out);
  smoothed_friction_study({"integrator_smoothed_friction_dithered",
                           "Smoothed friction tanh(w/eps) vs exact stick-slip: Fig. 11 run (D_T = 8, R_T = 10)",
                           "Fig. 11 run: decreasing law, v0 = 1, triangle, R_T = 10, D_T = 8 (short sticks)", fig11_model(),
                           w.t_end, w.late_from},
                          quick, ctx, out);
  return out;
}

}  // namespace quench::studies
