// Accuracy-vs-time studies of the verifier: the Floquet multipliers of the forced
// periodic orbit against the step tolerance and the event tolerance, and the basin-stability
// fraction against the number of initial conditions (the 1/√N law of a binomial estimate).
// References: the multipliers at the integrator's reference tolerances (accuracy_systems.hpp)
// with Newton to 1e-13; the basin fraction of a separate, larger sample (its own standard error is
// stated with it).
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "quench/studies/accuracy.hpp"
#include "quench/studies/accuracy_common.hpp"
#include "accuracy_systems.hpp"
#include "quench/averaging/averaging.hpp"
#include "quench/simulate/basin.hpp"
#include "quench/simulate/floquet.hpp"

namespace quench::studies {

namespace {

using namespace accuracy;

struct Orbit {
  std::string series;
  double D_T;
};

FloquetResult orbit_of(double D_T, const IntegratorOptions& integrator, double tolerance) {
  const SimulationModel m = fig11_model(D_T);
  const double Z = m.F * EffectiveFriction(decreasing_law(), m.tangential->waveform, D_T / kFig11RT).value(m.v0);
  FloquetOptions fo;
  fo.integrator = integrator;
  fo.tolerance = tolerance;
  return floquet_stability(m, Z, fo);
}

// One knob of the integrator against max |multiplier| of Fig. 11 orbits.
struct FloquetKnob {
  std::string name, title, knob;
  std::vector<Orbit> orbits;
  std::vector<double> settings;
  double default_setting;
  IntegratorOptions (*options)(double setting);
};

void floquet_study(const FloquetKnob& k, const RunContext& ctx, std::vector<AccuracyStudy>& out) {
  AccuracyStudy s{
      .name = k.name,
      .title = k.title,
      .knob = k.knob,
      .quantity = "|max |lambda| - reference| (the spectral radius of the monodromy matrix)",
      .reference = "Fig. 11 system (decreasing law, v0 = 1, triangle, R_T = 10); the forced orbit by Newton to 1e-13 at rel_tol " +
                   sci(kRefRelTol) + ", abs_tol " + sci(kRefAbsTol) + ", event_tol " + sci(kRefEventTol) +
                   ". Newton's own tolerance at each point: the default 1e-11, or rel_tol where the map is too noisy for 1e-11. "
                   "Time: one floquet_stability call, best of 3.",
      .default_setting = k.default_setting,
      .tighter = -1};
  std::vector<std::string> failed;
  // the references first (one orbit each), then one item per (orbit, setting)
  std::vector<FloquetResult> refs;
  for (const Orbit& orbit : k.orbits) {
    refs.push_back(orbit_of(orbit.D_T, reference_options(), 1e-13));
    if (!refs.back().converged()) failed.push_back(orbit.series + " (reference: " + refs.back().message + ")");
  }
  const auto items = study_items(k.orbits.size() * k.settings.size(), [&](std::size_t i) {
    const Orbit& orbit = k.orbits[i / k.settings.size()];
    const FloquetResult& ref = refs[i / k.settings.size()];
    const double setting = k.settings[i % k.settings.size()];
    StudyItem item;
    if (!ref.converged()) return item;
    const IntegratorOptions o = k.options(setting);
    // Newton to the app's own tolerance; where the map is too noisy for it (loose rel_tol),
    // to rel_tol, which the map's error does not exceed
    double tolerance = FloquetOptions{}.tolerance;
    FloquetResult r = orbit_of(orbit.D_T, o, tolerance);
    if (!r.converged() && o.rel_tol > tolerance) r = orbit_of(orbit.D_T, o, tolerance = o.rel_tol);
    if (!r.converged()) {
      item.remarks.push_back(orbit.series + " at " + short_number(setting, 3) + " (" + r.message + ")");
      return item;
    }
    AccuracyPoint p;
    p.setting = setting;
    p.series = orbit.series;
    p.value = r.spectral_radius;
    p.error = std::abs(r.spectral_radius - ref.spectral_radius);
    p.seconds = time_best([&] { (void)orbit_of(orbit.D_T, o, tolerance); }).seconds;
    p.note = std::string(to_string(r.kind)) + " orbit, " + std::to_string(r.iterations) + " Newton iterations; det M off by " +
             sci(std::abs(r.det - ref.det)) + "; reference max |lambda| = " + short_number(ref.spectral_radius, 12);
    item.points.push_back(p);
    return item;
  }, ctx, s.name);
  for (std::string& remark : collect_items(items, s)) failed.push_back(std::move(remark));
  std::string failed_text;
  if (!failed.empty()) {
    failed_text = "No orbit (left out): ";
    for (std::size_t i = 0; i < failed.size(); ++i) failed_text += (i ? "; " : "") + failed[i];
    failed_text += ".";
  }
  finish_study(s, {failed_text});
  out.push_back(std::move(s));
}

IntegratorOptions by_rel_tol(double rel_tol) { return at_rel_tol(IntegrationMethod::dop853, rel_tol); }
IntegratorOptions by_event_tol(double event_tol) {
  IntegratorOptions o;
  o.event_tol = event_tol;
  return o;
}

// The basin fraction of bSTAB's friction oscillator (problems/basin_friction_bstab.toml) against
// N: the rms over independent seeds of the fraction's deviation from a large reference sample.
void basin_study(bool quick, const RunContext& ctx, std::vector<AccuracyStudy>& out) {
  static const DecreasingLaw law(1.0, 0.5, 0.5);
  SimulationModel m;
  m.law = &law;
  m.zeta = 0.05;
  m.F = 1.0;
  m.v0 = 1.5;
  BasinOptions o;
  o.region = {-2.0, 2.0, 0.0, 2.0};
  o.t_end = 1000.0;
  o.reached = {LongRunState::steady_sliding};
  const std::vector<long> sizes = quick ? std::vector<long>{50, 200} : std::vector<long>{50, 100, 200, 400, 1000, 2000};
  const int seeds = quick ? 4 : 8;
  const long n_ref = quick ? 2000 : 10000;

  BasinOptions ref_options = o;
  ref_options.points = n_ref;
  ref_options.seed = 1000003;  // not one of the study's seeds 1 … seeds
  const BasinFraction ref = basin_stability(m, ref_options, ctx.parallel).reached;

  AccuracyStudy s{
      .name = "verifier_basin_sample_size",
      .title = "Basin stability: fraction of steady sliding against the number of initial conditions (bSTAB friction oscillator)",
      .knob = "N, random initial conditions (uniform in x in [-2, 2], x' in [0, 2])",
      .quantity = "rms over " + std::to_string(seeds) + " seeds of |fraction - reference|",
      .reference = "bSTAB's friction oscillator (zeta = 0.05, decreasing law mu_s = 1, mu_m = 0.5, v_m = 0.5, belt speed 1.5, "
                   "t_end = 1000): the fraction " + short_number(ref.fraction, 4) + " of an independent sample of " +
                   std::to_string(n_ref) + " (standard error " + sci(ref.standard_error) +
                   ", which floors the rms). Time: one basin of N points on all cores.",
      .default_setting = static_cast<double>(BasinOptions{}.points),
      .tighter = +1};
  std::size_t done = 0;
  for (long n : sizes) {
    double sum2 = 0.0, mean = 0.0, seconds = 0.0;
    for (int seed = 1; seed <= seeds; ++seed) {
      BasinOptions b = o;
      b.points = n;
      b.seed = static_cast<std::uint64_t>(seed);
      const auto start = std::chrono::steady_clock::now();
      const BasinFraction f = basin_stability(m, b, ctx.parallel).reached;
      if (seed == 1) seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      sum2 += (f.fraction - ref.fraction) * (f.fraction - ref.fraction);
      mean += f.fraction / seeds;
      report_progress(ctx, s.name, ++done, sizes.size() * static_cast<std::size_t>(seeds));
    }
    AccuracyPoint p;
    p.setting = static_cast<double>(n);
    p.series = "random";
    p.value = mean;
    p.error = std::sqrt(sum2 / seeds);
    p.seconds = seconds;
    // expected rms: the sample's binomial error and the reference's, independent
    const double predicted = std::sqrt(ref.fraction * (1.0 - ref.fraction) / static_cast<double>(n) +
                                       ref.standard_error * ref.standard_error);
    p.note = "expected rms sqrt(p(1-p)/N + SE_ref^2) = " + sci(predicted) + "; measured/expected " +
             short_number(p.error / predicted, 3) + "; mean fraction " + short_number(mean, 4);
    s.points.push_back(p);
  }
  // No trend sentence: the curve has no floor to reach, only the 1/sqrt(N) law (and the
  // reference's own standard error under it).
  const double slope = log_log_slope(s, "random", 0.0);
  s.verdict = "The rms error falls like N^" + short_number(slope, 2) +
              " (a binomial estimate: N^-0.5, flattened at large N by the reference's own standard error " +
              sci(ref.standard_error) + ") while the time grows like N, so one more digit costs 100x the runs. The default N = " +
              std::to_string(BasinOptions{}.points) + " gives a standard error of about " +
              sci(std::sqrt(ref.fraction * (1.0 - ref.fraction) / static_cast<double>(BasinOptions{}.points))) +
              " here; the committed scene uses N = 5000 (0.0065).";
  out.push_back(std::move(s));
}

}  // namespace

std::vector<AccuracyStudy> verifier_accuracy_studies(bool quick, const RunContext& ctx) {
  std::vector<AccuracyStudy> out;
  const IntegratorOptions defaults;
  const std::vector<Orbit> sliding_and_sticking{{"sliding orbit, D_T = 8", 8.0}, {"sticking orbit, D_T = 12.65", 12.65}};
  floquet_study({"verifier_floquet_rel_tol", "Floquet multipliers: step tolerance (Fig. 11 orbits, DOP853)",
                 "rel_tol (abs_tol = rel_tol/100)", sliding_and_sticking,
                 quick ? std::vector<double>{1e-7, 1e-10} : std::vector<double>{1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12},
                 defaults.rel_tol, &by_rel_tol},
                ctx, out);
  floquet_study({"verifier_floquet_event_tol", "Floquet multipliers: event tolerance (Fig. 11 orbits with events)",
                 "event_tol (events located to event_tol max(1, |t|))",
                 {{"sticking orbit, D_T = 12.65", 12.65}, {"reversing orbit, D_T = 13", 13.0}},
                 quick ? std::vector<double>{1e-6, 1e-12}
                       : std::vector<double>{1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13, 1e-14},
                 defaults.event_tol, &by_event_tol},
                ctx, out);
  basin_study(quick, ctx, out);
  return out;
}

}  // namespace quench::studies
