// Accuracy-vs-time studies of the waveform optimizer: the bandwidth K against the known
// limit π/2 of study (a); the initial constraint grid and the exchange tolerance against the
// optimum at fixed K and against the constraint violation found by an independent dense scan; the
// solver tolerance against the optimum; each per solver (NLopt SLSQP, and Ipopt at small K — an
// Ipopt solve costs ~0.2 s and the exchange loop needs up to 15 of them).
//
// Problems (docs/guide/optimal-waveforms.md; tests/optimize/optimize_test.cpp):
//   (a) unit peak, maximise G_max: the square wave's G_max = π/2 is the supremum (paper Table 1);
//       at K = 2 the optimum is √(3/2) exactly;
//   (c) unit rms, maximise G_max: b_k ∝ 1/k, G_max = √(2 Σ 1/k²) exactly (Lagrange), → π/2;
//   (e) unit rms, minimise a_T^L (full_quench) and the Stribeck area, paper's Stribeck system:
//       nonlinear objectives, where the solver tolerance matters.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "quench/studies/accuracy.hpp"
#include "quench/studies/accuracy_common.hpp"
#include "quench/optimize/certificate.hpp"
#include "quench/model/friction.hpp"
#include "quench/optimize/optimize.hpp"

namespace quench::studies {

namespace {

using std::numbers::pi;

const StribeckLaw& stribeck_law() {
  static const StribeckLaw law(0.4, 0.29, 0.2);  // the paper's parameters (tests/support/paper_params.hpp)
  return law;
}
ObjectiveContext stribeck_context() {
  ObjectiveContext c;
  c.law = &stribeck_law();
  c.system = {0.005, 1.0};
  return c;
}

enum class Problem { a_peak_gmax, c_rms_gmax, e_full_quench, e_stribeck_area };

std::string problem_label(Problem p) {
  switch (p) {
    case Problem::a_peak_gmax: return "(a) peak gmax";
    case Problem::c_rms_gmax: return "(c) rms gmax";
    case Problem::e_full_quench: return "(e) rms full_quench";
    case Problem::e_stribeck_area: return "(e) rms stribeck_area";
  }
  return "";
}

OptimizerOptions problem_options(Problem p, int K, SolverKind solver) {
  OptimizerOptions o;
  o.harmonics = K;
  o.solver = solver;
  switch (p) {
    case Problem::a_peak_gmax: break;
    case Problem::c_rms_gmax: o.constraints.normalisation = Normalisation::unit_rms; break;
    case Problem::e_full_quench:
      o.objective = ObjectiveKind::full_quench;
      o.constraints.normalisation = Normalisation::unit_rms;
      break;
    case Problem::e_stribeck_area:
      o.objective = ObjectiveKind::stribeck_area;
      o.constraints.normalisation = Normalisation::unit_rms;
      break;
  }
  return o;
}

ObjectiveContext problem_context(Problem p) {
  return p == Problem::e_full_quench || p == Problem::e_stribeck_area ? stribeck_context() : ObjectiveContext{};
}

std::string solver_label(SolverKind s) { return s == SolverKind::ipopt ? "ipopt" : "nlopt_slsqp"; }

/// Worst violation of positivity (q(t) = g(t)/sin t ≥ 0) and, under unit peak, of g ≤ 1 on a
/// dense uniform grid of 200 001 points of [0, π]; under unit rms also |½Σb² − 1|. Independent of
/// the optimizer's own continuum check (which scans and refines by Brent); sin(kt) by recurrence.
double dense_violation(const std::vector<double>& b, Normalisation n) {
  if (b.empty()) return 0.0;
  constexpr int N = 200000;
  double worst = 0.0;
  for (int i = 1; i < N; ++i) {
    const double t = pi * i / N, s1 = std::sin(t), c2 = 2.0 * std::cos(2.0 * t);
    double prev = -s1, cur = s1, g = 0.0;  // sin(−t), sin(t); then sin((k+2)t) = 2cos(2t) sin(kt) − sin((k−2)t)
    for (double bk : b) {
      g += bk * cur;
      const double next = c2 * cur - prev;
      prev = cur;
      cur = next;
    }
    worst = std::max(worst, -g / s1);
    if (n == Normalisation::unit_peak) worst = std::max(worst, g - 1.0);
  }
  if (n == Normalisation::unit_rms) {
    double h = 0.0;
    for (double x : b) h += 0.5 * x * x;
    worst = std::max(worst, std::abs(h - 1.0));
  }
  return worst;
}

struct Run {
  OptimizationResult result;
  double seconds = 0.0;
  std::string timing;
};

Run timed_run(const OptimizerOptions& o, const ObjectiveContext& ctx) {
  Run r;
  volatile double sink = 0.0;  // keeps the timed calls from being optimised away (local: shared by no thread)
  const Timing t = time_best([&] {
    r.result = optimize_waveform(o, ctx);
    sink = sink + r.result.objective;
  });
  r.seconds = t.seconds;
  r.timing = t.text();
  return r;
}

std::string run_note(const Run& r, Normalisation n) {
  const OptimizerSummary& s = r.result.summary;
  std::string note = std::string(to_string(s.termination)) + "; " + std::to_string(s.exchange_rounds) + " exchange round(s), " +
                     std::to_string(s.cuts) + " cuts, " + std::to_string(s.evaluations) + " evaluations";
  if (s.peak_rescale != 1.0) note += ", peak projection x" + short_number(s.peak_rescale, 15);
  note += "; violation after projection (dense scan) " + short_number(dense_violation(r.result.b, n), 2) + "; " + r.timing;
  return note;
}

// "3.1e-14", or "rounding" for an agreement below one unit of double rounding.
std::string accuracy_text(double x) { return x < 2.2e-16 ? "rounding (< 2.2e-16)" : short_number(x, 2); }

/// The optimum at fixed K to which the knobs at that K are compared: NLopt SLSQP with every
/// tolerance at its floor (x_tol_rel 1e-15, f_tol_rel 0, feasibility_tol 1e-13, 40 rounds); its own
/// accuracy is its difference to the same run at feasibility_tol 1e-12.
struct FixedKReference {
  double value = 0.0;
  double own_error = 0.0;  ///< relative
  std::string text;
};

/// The references one run of the optimizer studies has computed, by (problem, K): several studies
/// compare against the same one, which costs seconds. Owned by that run
/// (optimizer_accuracy_studies), so two runs share nothing.
using FixedKReferences = std::map<std::pair<int, int>, FixedKReference>;

FixedKReference fixed_k_reference(FixedKReferences& cache, Problem p, int K) {
  const auto key = std::make_pair(static_cast<int>(p), K);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  auto tight = [&](double feas) {
    OptimizerOptions o = problem_options(p, K, SolverKind::nlopt);
    o.x_tol_rel = 1e-15;
    o.f_tol_rel = 0.0;
    o.feasibility_tol = feas;
    o.max_evaluations = 20000;
    return optimize_waveform(o, problem_context(p));
  };
  const OptimizationResult r = tight(1e-13), r2 = tight(1e-12);
  FixedKReference ref;
  ref.value = r.objective;
  ref.own_error = std::abs(r.objective - r2.objective) / std::abs(r.objective);
  ref.text = problem_label(p) + " at K = " + std::to_string(K) + ": " + short_number(r.objective, 16) +
             " by NLopt SLSQP at x_tol_rel 1e-15, f_tol_rel 0, feasibility_tol 1e-13 (" +
             std::string(to_string(r.summary.termination)) + ", dense-scan violation " +
             short_number(dense_violation(r.b, problem_options(p, K, SolverKind::nlopt).constraints.normalisation), 2) +
             "); own accuracy " + accuracy_text(ref.own_error) + " (difference to feasibility_tol 1e-12)";
  if (p == Problem::a_peak_gmax && K == 2)
    ref.text += "; exact sqrt(3/2) differs by " + short_number(std::abs(r.objective - std::sqrt(1.5)) / std::sqrt(1.5), 2);
  cache[key] = ref;
  return ref;
}

std::string join_sentences(const AccuracyStudy& s, double noise, const std::string& floor_meaning = "") {
  std::string v;
  for (const auto& name : study_series(s)) {
    if (!v.empty()) v += ' ';
    v += trend_sentence(s, name, floor_meaning, noise);
  }
  return v;
}

// ---------------------------------------------------------------------------------------------
// (1) harmonics K against the limit π/2.

struct HarmonicsJob {
  Problem p;
  SolverKind solver;
  int K;
};

/// One run of the harmonics study; for (c) also its deviation from the exact optimum.
AccuracyPoint harmonics_point(const HarmonicsJob& j, double& worst_exact_c) {
  const OptimizerOptions o = problem_options(j.p, j.K, j.solver);
  const Run r = timed_run(o, {});
  AccuracyPoint p;
  p.setting = j.K;
  p.series = solver_label(j.solver) + " " + problem_label(j.p);
  p.value = r.result.objective;
  p.error = std::abs(pi / 2 - p.value) / (pi / 2);
  p.seconds = r.seconds;
  p.note = run_note(r, o.constraints.normalisation);
  if (j.p == Problem::c_rms_gmax) {
    double sum = 0.0;
    for (int k = 1; k <= 2 * j.K - 1; k += 2) sum += 1.0 / (static_cast<double>(k) * k);
    const double exact = std::sqrt(2.0 * sum), dev = std::abs(p.value - exact) / exact;
    worst_exact_c = std::max(worst_exact_c, dev);
    p.note += "; exact sqrt(2 sum 1/k^2) differs by " + short_number(dev, 2);
  }
  return p;
}

/// Verdict from the data: the gap's decay, the default's gap and cost, the solvers' agreement.
std::string harmonics_verdict(const AccuracyStudy& s, double worst_exact_c) {
  const std::string a_nlopt = "nlopt_slsqp " + problem_label(Problem::a_peak_gmax);
  const std::string a_ipopt = "ipopt " + problem_label(Problem::a_peak_gmax);
  const std::string c_nlopt = "nlopt_slsqp " + problem_label(Problem::c_rms_gmax);
  auto find = [&](const std::string& series, double K) -> const AccuracyPoint* {
    for (const auto& p : s.points)
      if (p.series == series && p.setting == K) return &p;
    return nullptr;
  };
  const double slope_a = log_log_slope(s, a_nlopt, 4.0), slope_c = log_log_slope(s, c_nlopt, 4.0);
  std::string v = "K is the actuator's bandwidth, a modelling choice rather than a numerical knob: the gap to pi/2 has no floor. ";
  v += "Under unit peak (a) it falls like K^" + short_number(slope_a, 3) + " (fit over K >= 4), under unit rms (c) like K^" +
       short_number(slope_c, 3) + ". ";
  if (const AccuracyPoint* d = find(a_nlopt, s.default_setting)) {
    v += "At the default K = " + short_number(s.default_setting) + ", (a) is " + short_number(100 * d->error, 3) + "% below pi/2 in " +
         short_number(d->seconds, 3) + " s";
    if (const AccuracyPoint* d2 = find(a_nlopt, 2 * s.default_setting))
      v += "; doubling K to " + short_number(2 * s.default_setting) + " gives " + short_number(100 * d2->error, 3) + "% at " +
           short_number(d2->seconds / d->seconds, 3) + "x the time";
    v += ". ";
  }
  double worst_agree = 0.0, ratio_lo = HUGE_VAL, ratio_hi = 0.0;
  for (const auto& p : s.points) {
    if (p.series != a_ipopt) continue;
    if (const AccuracyPoint* q = find(a_nlopt, p.setting)) {
      worst_agree = std::max(worst_agree, std::abs(p.value - q->value) / q->value);
      ratio_lo = std::min(ratio_lo, p.seconds / q->seconds);
      ratio_hi = std::max(ratio_hi, p.seconds / q->seconds);
    }
  }
  if (ratio_hi > 0.0)
    v += "Ipopt agrees with NLopt to " + short_number(worst_agree, 2) + " (relative) wherever both ran and takes " +
         short_number(ratio_lo, 3) + "x to " + short_number(ratio_hi, 3) + "x NLopt's time. ";
  v += "(c) matches its exact optimum sqrt(2 sum 1/k^2) to " + short_number(worst_exact_c, 2) + " at every K.";
  return v;
}

AccuracyStudy harmonics_study(bool quick, const RunContext& ctx) {
  const OptimizerOptions defaults{};
  AccuracyStudy s{.name = "optimizer_harmonics",
                  .title = "Optimizer: harmonics K (actuator bandwidth) against the limit pi/2 of G_max",
                  .knob = "harmonics K (OptimizerOptions), every other option at its default",
                  .quantity = "relative gap (pi/2 - G_max(K)) / (pi/2) of the optimum",
                  .reference = "pi/2, the square wave's G_max: the supremum of G_max under unit peak and under unit rms "
                               "(paper Table 1; docs/model.md section 4); for (c) each K also has the exact optimum "
                               "sqrt(2 sum_{k<=2K-1, odd} 1/k^2)",
                  .default_setting = static_cast<double>(defaults.harmonics),
                  .tighter = +1};
  const std::vector<int> nlopt_K = quick ? std::vector<int>{1, 2, 4, 8} : std::vector<int>{1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64};
  const std::vector<int> ipopt_K = quick ? std::vector<int>{1, 2} : std::vector<int>{1, 2, 4, 8};
  const std::vector<int> rms_K = quick ? std::vector<int>{1, 2, 4, 8} : std::vector<int>{1, 2, 4, 8, 16, 32, 64};
  std::vector<HarmonicsJob> jobs;
  for (int K : nlopt_K) jobs.push_back({Problem::a_peak_gmax, SolverKind::nlopt, K});
  for (int K : ipopt_K) jobs.push_back({Problem::a_peak_gmax, SolverKind::ipopt, K});
  for (int K : rms_K) jobs.push_back({Problem::c_rms_gmax, SolverKind::nlopt, K});
  std::size_t done = 0;
  double worst_exact_c = 0.0;
  for (const HarmonicsJob& j : jobs) {
    s.points.push_back(harmonics_point(j, worst_exact_c));
    report_progress(ctx, s.name, ++done, jobs.size());
  }
  s.verdict = harmonics_verdict(s, worst_exact_c);
  return s;
}

// ---------------------------------------------------------------------------------------------
// (2) exchange tolerance, (3) initial grid: objective error at fixed K and violation before the
// final projection (the dense scan of b / peak_rescale), two studies from the same runs.

struct KnobRun {
  std::string series;
  double setting;
  OptimizerOptions options;
  std::string label;
};

const char* kProjectedGmaxError = "relative error of the optimum G_max (after the exact unit-peak projection)";

// The violation study of an objective study: the same knob and runs, its own name, title and quantity.
AccuracyStudy violation_twin(const AccuracyStudy& objective, std::string name, std::string title) {
  return retitled(objective, std::move(name), std::move(title), "worst constraint violation before the final projection (dense scan)");
}

std::pair<AccuracyStudy, AccuracyStudy> objective_and_violation(AccuracyStudy obj, AccuracyStudy vio, Problem problem, int K,
                                                                const std::vector<KnobRun>& runs, const RunContext& ctx,
                                                                FixedKReferences& references) {
  const FixedKReference ref = fixed_k_reference(references, problem, K);
  obj.reference = ref.text;
  vio.reference = "dense uniform scan of 200 001 points of [0, pi] (positivity of g/sin t and g <= 1), independent of the "
                  "optimizer's own continuum search, applied to the coefficients before the final unit-peak projection "
                  "(b / peak_rescale); exact 0 when feasible";
  std::size_t done = 0;
  for (const KnobRun& k : runs) {
    const Run r = timed_run(k.options, problem_context(problem));
    const Normalisation n = k.options.constraints.normalisation;
    AccuracyPoint p;
    p.setting = k.setting;
    p.series = k.series;
    p.label = k.label;
    p.seconds = r.seconds;
    p.note = run_note(r, n);
    if (r.result.b.empty()) {
      p.value = 0.0;
      p.error = 1.0;
      p.note = "no waveform produced (error set to 1); " + p.note;
    } else {
      p.value = r.result.objective;
      p.error = std::abs(p.value - ref.value) / std::abs(ref.value);
    }
    obj.points.push_back(p);
    if (!r.result.b.empty()) {
      std::vector<double> before = r.result.b;
      for (double& x : before) x /= r.result.summary.peak_rescale;
      AccuracyPoint q = p;
      q.value = dense_violation(before, n);
      q.error = q.value;
      vio.points.push_back(q);
    }
    report_progress(ctx, obj.name, ++done, runs.size());
  }
  (void)ref;
  return {obj, vio};
}

std::vector<AccuracyStudy> exchange_studies(bool quick, const RunContext& ctx, FixedKReferences& references) {
  const OptimizerOptions defaults{};
  const int K = defaults.harmonics;
  const AccuracyStudy obj{
      .name = "optimizer_exchange_tol",
      .title = "Optimizer: exchange-loop feasibility tolerance, (a) unit-peak G_max at the default K = " + std::to_string(K),
      .knob = "feasibility_tol (OptimizerOptions): the exchange loop stops when the worst continuum violation is below it",
      .quantity = kProjectedGmaxError,
      .default_setting = defaults.feasibility_tol,
      .tighter = -1};
  const AccuracyStudy vio = violation_twin(
      obj, "optimizer_exchange_tol_violation",
      "Optimizer: exchange-loop feasibility tolerance against the constraint violation it leaves, (a) at K = " + std::to_string(K));
  const std::vector<double> nl = quick ? std::vector<double>{1e-2, 1e-6, 1e-11}
                                       : std::vector<double>{1e-1, 1e-2, 1e-3, 1e-4, 1e-6, 1e-8, 1e-10, 1e-11, 1e-12, 1e-13};
  const std::vector<double> ip = quick ? std::vector<double>{1e-2, 1e-6} : std::vector<double>{1e-2, 1e-4, 1e-6, 1e-8, 1e-11};
  std::vector<KnobRun> runs;
  for (double t : nl) {
    OptimizerOptions o = problem_options(Problem::a_peak_gmax, K, SolverKind::nlopt);
    o.feasibility_tol = t;
    runs.push_back({"nlopt_slsqp", t, o, ""});
  }
  for (double t : ip) {
    OptimizerOptions o = problem_options(Problem::a_peak_gmax, K, SolverKind::ipopt);
    o.feasibility_tol = t;
    runs.push_back({"ipopt", t, o, ""});
  }
  auto [o2, v2] = objective_and_violation(obj, vio, Problem::a_peak_gmax, K, runs, ctx, references);
  const FixedKReference ref = fixed_k_reference(references, Problem::a_peak_gmax, K);
  // Verdicts: how the objective error scales with the tolerance, and whether the loop keeps its promise.
  double lo = HUGE_VAL, hi = 0.0;
  for (const auto& p : o2.points)
    if (p.series == "nlopt_slsqp" && p.setting >= 1e-10 && p.error > 0.0) {
      lo = std::min(lo, p.error / p.setting);
      hi = std::max(hi, p.error / p.setting);
    }
  o2.verdict = "The loop stops once the violation is below the tolerance; the final projection then divides by the true peak, "
               "so the objective loses about G_max x the violation: for NLopt the error is " +
               short_number(lo, 2) + " to " + short_number(hi, 2) + " times the tolerance for tolerances >= 1e-10. " +
               join_sentences(o2, std::max(ref.own_error, 2.2e-16), "reference accurate to " + accuracy_text(ref.own_error));
  bool kept = true;
  for (const auto& p : v2.points) kept = kept && p.error <= 1.5 * p.setting;
  v2.verdict = std::string("The violation left before the projection is ") + (kept ? "within" : "NOT always within") +
               " 1.5x the tolerance at every setting (the dense scan confirms the loop's own continuum check). " +
               join_sentences(v2, 1e-15, "violations below 1e-15 count as rounding");
  return {o2, v2};
}

std::vector<AccuracyStudy> grid_studies(bool quick, const RunContext& ctx, FixedKReferences& references) {
  const OptimizerOptions defaults{};
  const int K = defaults.harmonics;
  // initial_cuts = 0 means 4K + 16 per family (OptimizerOptions::initial_cuts; optimize.cpp).
  const int default_cuts = defaults.initial_cuts > 0 ? defaults.initial_cuts : 4 * K + 16;
  const AccuracyStudy obj{
      .name = "optimizer_grid",
      .title = "Optimizer: initial constraint grid (cuts per family on [0, pi/2]), (a) unit-peak G_max at K = " + std::to_string(K),
      .knob = "initial_cuts (OptimizerOptions; default 0 = 4K + 16 = " + std::to_string(default_cuts) +
              "): grid only (max_exchange_rounds = 1) and grid followed by the default exchange loop",
      .quantity = kProjectedGmaxError,
      .default_setting = static_cast<double>(default_cuts),
      .tighter = +1};
  const AccuracyStudy vio = violation_twin(
      obj, "optimizer_grid_violation",
      "Optimizer: initial constraint grid against the constraint violation it leaves, (a) at K = " + std::to_string(K));
  const std::vector<int> grid = quick ? std::vector<int>{16, default_cuts, 256}
                                      : std::vector<int>{12, 16, 24, 32, default_cuts, 64, 128, 256, 512, 1024, 4096};
  std::vector<KnobRun> runs;
  for (SolverKind solver : {SolverKind::nlopt, SolverKind::ipopt})
    for (int n : grid) {
      if (solver == SolverKind::ipopt && n > 1024) continue;
      OptimizerOptions o = problem_options(Problem::a_peak_gmax, K, solver);
      o.initial_cuts = n;
      o.max_exchange_rounds = 1;
      runs.push_back({solver_label(solver) + " grid only", static_cast<double>(n), o, ""});
    }
  for (int n : grid) {
    OptimizerOptions o = problem_options(Problem::a_peak_gmax, K, SolverKind::nlopt);
    o.initial_cuts = n;
    runs.push_back({"nlopt_slsqp grid + exchange", static_cast<double>(n), o, ""});
  }
  auto [o2, v2] = objective_and_violation(obj, vio, Problem::a_peak_gmax, K, runs, ctx, references);
  const FixedKReference ref = fixed_k_reference(references, Problem::a_peak_gmax, K);
  // The grid a grid-only solve needs for 1e-6, and what the exchange loop makes of every grid.
  std::string need;
  const AccuracyPoint* best = nullptr;
  for (const AccuracyPoint* p : series_trend(o2, "nlopt_slsqp grid only").points) {
    if (best == nullptr || p->error < best->error) best = p;
    if (need.empty() && p->error <= 1e-6)
      need = "first reaches 1e-6 with " + point_label(*p) + " cuts (" + short_number(p->error, 2) + ", " +
             short_number(p->seconds * 1e3, 3) + " ms)";
  }
  if (need.empty() && best != nullptr)
    need = "does not reach 1e-6 on any grid studied (best " + short_number(best->error, 2) + " with " + point_label(*best) + " cuts)";
  double worst_exchange = 0.0;
  for (const auto& p : o2.points)
    if (p.series == "nlopt_slsqp grid + exchange") worst_exchange = std::max(worst_exchange, p.error);
  o2.verdict = "Without exchange the grid's gaps are where the peak overshoots: a grid-only NLopt solve " + need + "; with the exchange loop every initial grid ends within " + short_number(worst_exchange, 2) +
               " of the reference, so the grid only sets the number of rounds and the cost. " +
               join_sentences(o2, std::max(ref.own_error, 2.2e-16), "reference accurate to " + accuracy_text(ref.own_error));
  v2.verdict = "Violations below the default feasibility_tol " + short_number(defaults.feasibility_tol) +
               " (the exchange loop's target) count as the floor. " +
               join_sentences(v2, defaults.feasibility_tol, "the exchange loop's target");
  return {o2, v2};
}

// ---------------------------------------------------------------------------------------------
// (4) solver tolerance.

AccuracyStudy solver_tol_study(bool quick, const RunContext& ctx, FixedKReferences& references) {
  const OptimizerOptions defaults{};
  const int K = defaults.harmonics;
  const double ratio = defaults.f_tol_rel / defaults.x_tol_rel;
  AccuracyStudy s{.name = "optimizer_solver_tol",
                  .title = "Optimizer: solver tolerance (NLopt x_tol_rel with f_tol_rel in the default ratio; Ipopt tol) at K = " +
                           std::to_string(K),
                  .knob = "x_tol_rel = tau, f_tol_rel = tau x " + short_number(ratio) +
                          " (the defaults' ratio); Ipopt's tol is 1e3 x max(f_tol_rel, 1e-14) = max(tau, 1e-11)",
                  .quantity = "relative error of the optimum objective",
                  .default_setting = defaults.x_tol_rel,
                  .tighter = -1};
  const std::vector<double> taus =
      quick ? std::vector<double>{1e-2, 1e-8, 1e-12} : std::vector<double>{1e-1, 1e-2, 1e-3, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14};
  struct Job {
    Problem p;
    SolverKind solver;
  };
  std::vector<Job> jobs{{Problem::e_full_quench, SolverKind::nlopt}, {Problem::e_full_quench, SolverKind::ipopt},
                        {Problem::e_stribeck_area, SolverKind::nlopt}};
  if (!quick) jobs.push_back({Problem::a_peak_gmax, SolverKind::nlopt});
  std::string refs;
  double worst_own = 0.0;
  std::size_t done = 0;
  const std::size_t total = jobs.size() * taus.size();
  for (const Job& j : jobs) {
    const FixedKReference ref = fixed_k_reference(references, j.p, K);
    if (refs.find(problem_label(j.p)) == std::string::npos) refs += (refs.empty() ? "" : "; ") + ref.text;
    worst_own = std::max(worst_own, ref.own_error);
    for (double tau : taus) {
      OptimizerOptions o = problem_options(j.p, K, j.solver);
      o.x_tol_rel = tau;
      o.f_tol_rel = tau * ratio;
      const Run r = timed_run(o, problem_context(j.p));
      AccuracyPoint p;
      p.setting = tau;
      p.series = solver_label(j.solver) + " " + problem_label(j.p);
      p.value = r.result.objective;
      p.error = r.result.b.empty() ? 1.0 : std::abs(p.value - ref.value) / std::abs(ref.value);
      p.seconds = r.seconds;
      p.note = run_note(r, o.constraints.normalisation);
      s.points.push_back(p);
      report_progress(ctx, s.name, ++done, total);
    }
  }
  s.reference = refs;
  // Where a loose tolerance stops NLopt at its start: the sine (the unit-rms start) is a
  // stationary point of the unit-rms objectives.
  std::string stall;
  for (const char* series : {"nlopt_slsqp (e) rms full_quench", "nlopt_slsqp (e) rms stribeck_area"}) {
    const SeriesTrend t = series_trend(s, series, 10.0, 2.2e-16);
    double loosest_good = 0.0;
    for (const AccuracyPoint* p : t.points)
      if (p->error <= 1e-9) {
        loosest_good = p->setting;
        break;
      }
    if (loosest_good > 0.0)
      stall += std::string(series) + " reaches 1e-9 from tau = " + short_number(loosest_good) + " on; ";
  }
  s.verdict = "At looser tolerances NLopt stops on the unit-rms problems at (or near) its start, the sine sqrt(2) sin t, "
              "which is stationary for them (error = the sine's excess over the optimum); Ipopt does not. " + stall +
              join_sentences(s, std::max(worst_own, 2.2e-16), "references accurate to " + accuracy_text(worst_own));
  return s;
}

// One optimisation and its certificate, timed: the point of a certificate-gap study.
AccuracyPoint certified_point(Problem problem, const OptimizerOptions& o, double setting, const std::string& series) {
  OptimizationResult r;
  Certificate c;
  const ObjectiveContext context = problem_context(problem);
  const Timing t = time_best([&] {
    r = optimize_waveform(o, context);
    c = certify(o, context, r.b, r.objective);
  });
  AccuracyPoint p;
  p.setting = setting;
  p.series = series;
  p.value = c.bound.value_or(std::nan(""));
  p.error = c.gap ? std::max(*c.gap, 0.0) : std::nan("");
  p.seconds = t.seconds;
  p.note = std::string(to_string(r.summary.termination)) + "; optimum " + short_number(r.objective, 12) + "; " + c.message;
  return p;
}

const char* certificate_reference =
    "none needed: the bound is a proof (include/quench/optimize/certificate.hpp: weak LP duality for unit-peak G_max, the "
    "front-family scan for unit-rms moment objectives), so its gap is an upper bound on the optimum's distance to the "
    "global optimum of its class. Time: optimisation plus certificate (NLopt SLSQP).";

// One series of a certificate-gap study: a certified problem at a bandwidth K.
struct CertifiedSeries {
  Problem problem;
  int K;
  std::string label;
};

// A certificate-gap study as data: one knob swept over every series, the optimiser's options at
// each (series, setting) from `at`, and the sentence that closes its verdict.
struct CertificateSweep {
  AccuracyStudy header;  ///< name, title, knob, quantity, reference, default, direction; no points
  std::vector<double> quick_settings, full_settings;
  std::vector<CertifiedSeries> series;
  std::size_t quick_series;  ///< how many of the series (from the first) a quick run keeps
  void (*set)(OptimizerOptions& options, double setting);  ///< the knob, on the series' NLopt options
  std::string closing;
};

std::vector<CertificateSweep> certificate_sweeps() {
  const OptimizerOptions defaults{};
  const std::string gap_units = "|optimum - bound|, in the objective's units (>= 0)";
  const auto both_at = [](int K) {
    return std::vector<CertifiedSeries>{{Problem::a_peak_gmax, K, problem_label(Problem::a_peak_gmax)},
                                        {Problem::e_full_quench, K, problem_label(Problem::e_full_quench)}};
  };
  return {
      {{.name = "optimizer_certificate_gap",
        .title = "Optimizer: certified gap of the unit-peak G_max optimum against the exchange tolerance",
        .knob = "feasibility_tol (the exchange loop's target violation on the continuum)",
        .quantity = "bound - G_max, the dual-LP bound on every K-harmonic unit-peak waveform minus the optimum (>= 0)",
        .reference = certificate_reference,
        .default_setting = defaults.feasibility_tol,
        .tighter = -1},
       {1e-6, 1e-11},
       {1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12},
       {{Problem::a_peak_gmax, 8, "K = 8"}, {Problem::a_peak_gmax, 32, "K = 32"}},
       1,
       [](OptimizerOptions& o, double tol) { o.feasibility_tol = tol; },
       "The gap is what the optimum is proven to be within, not an estimate: below it no K-harmonic unit-peak waveform "
       "can be better."},
      {{.name = "optimizer_certificate_gap_solver_tol",
        .title = "Optimizer: certified gap against the solver tolerance x_tol_rel (K = 8)",
        .knob = "x_tol_rel (NLopt SLSQP's relative tolerance on b; f_tol_rel at its default 1e-15)",
        .quantity = gap_units,
        .reference = certificate_reference,
        .default_setting = defaults.x_tol_rel,
        .tighter = -1},
       {1e-4, 1e-12},
       {1e-2, 1e-3, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14},
       both_at(8),
       2,
       [](OptimizerOptions& o, double tol) { o.x_tol_rel = tol; },
       "Unit-rms full_quench is certified by the front family (exact, attained), so its gap is the solver's own error; "
       "unit-peak G_max by the dual LP, which also carries the exchange tolerance."},
      {{.name = "optimizer_certificate_gap_harmonics",
        .title = "Optimizer: certified gap against the bandwidth K (default tolerances)",
        .knob = "harmonics K",
        .quantity = gap_units,
        .reference = certificate_reference,
        .default_setting = static_cast<double>(defaults.harmonics),
        .tighter = 0},
       {2, 8},
       {2, 4, 8, 16, 32, 64},
       both_at(defaults.harmonics),  // the setting replaces K
       2,
       [](OptimizerOptions& o, double K) { o.harmonics = static_cast<int>(K); },
       "The dual-LP gap grows with K (more nearly active touch points, each located to the exchange tolerance); the "
       "family-scan gap stays at rounding."}};
}

// Every (series, setting) of one certificate sweep, certified and timed, series by series.
AccuracyStudy run_certificate_sweep(const CertificateSweep& c, bool quick, const RunContext& ctx) {
  AccuracyStudy s = c.header;
  const std::vector<double>& settings = quick ? c.quick_settings : c.full_settings;
  const std::vector<CertifiedSeries> series(c.series.begin(),
                                            c.series.begin() + static_cast<std::ptrdiff_t>(quick ? c.quick_series : c.series.size()));
  std::size_t done = 0;
  for (const CertifiedSeries& one : series)
    for (double setting : settings) {
      OptimizerOptions o = problem_options(one.problem, one.K, SolverKind::nlopt);
      c.set(o, setting);
      s.points.push_back(certified_point(one.problem, o, setting, one.label));
      report_progress(ctx, s.name, ++done, series.size() * settings.size());
    }
  finish_study(s, {c.closing});
  return s;
}

}  // namespace

std::vector<AccuracyStudy> optimizer_accuracy_studies(bool quick, const RunContext& ctx) {
  std::vector<AccuracyStudy> out;
  FixedKReferences references;
  out.push_back(harmonics_study(quick, ctx));
  for (auto& s : exchange_studies(quick, ctx, references)) out.push_back(std::move(s));
  for (auto& s : grid_studies(quick, ctx, references)) out.push_back(std::move(s));
  out.push_back(solver_tol_study(quick, ctx, references));
  for (const CertificateSweep& c : certificate_sweeps()) out.push_back(run_certificate_sweep(c, quick, ctx));
  return out;
}

}  // namespace quench::studies
