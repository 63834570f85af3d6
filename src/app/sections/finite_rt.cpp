// [finite_rt]: waveform design at finite dither frequencies R_T, scored by the forced periodic
// orbit's Floquet multipliers instead of averaging (studies/finite_rt_design.hpp). One design per
// (normalisation, R_T, K); each compared with averaging's optimum and the square, sine and
// triangle at that R_T. The report is finite_rt_report.cpp.
#include "app/sections/finite_rt.hpp"

#include <algorithm>
#include <chrono>

#include "app/scene_sections.hpp"
#include "app/sections/belt_speed_keys.hpp"

namespace quench::app {

FiniteRtSpec::FiniteRtSpec() = default;

namespace {

KeyTable<FiniteRtSpec> finite_rt_keys() {
  using S = FiniteRtSpec;
  KeyTable<S> keys = {
      scene_key<S>("objective", [](S& s) -> auto& { return s.design.objective; },
                   "required_strength (max over belt speeds of the least a_T = D_T/R_T above which the orbit is stable) or "
                   "unstable_width (measure of the unstable a_T set at one belt speed)",
                   checked_by_validation("required_strength or unstable_width")),
      scene_key<S>("R_T", [](S& s) -> auto& { return s.R_T; }, "dither frequencies: one design per value",
                   checked_by_validation("at least one, each > 0")),
      scene_key<S>("harmonics", [](S& s) -> auto& { return s.harmonics; }, "bandwidths K: one design per value",
                   checked_by_validation("at least one, each in [1, 64]")),
      scene_key<S>("normalisations", [](S& s) -> auto& { return s.normalisations; }, "design constraints, one design each",
                   checked_by_validation("unit_peak and/or unit_rms"))};
  const KeyTable<S> speeds = belt_speed_keys<S>("the belt speeds v0 (unstable_width: one)",
                                                "belt speeds equally spaced on [lo, hi]", "in [2, 100]");
  keys.insert(keys.end(), speeds.begin(), speeds.end());
  const KeyTable<S> rest = {
      scene_key<S>("a_T_max", [](S& s) -> auto& { return s.design.a_T_max; },
                   "largest dither strength scanned: D_T up to a_T_max R_T", checked_by_validation("> 0")),
      scene_key<S>("scan_points", [](S& s) -> auto& { return s.design.evaluator.scan_points; },
                   "D_T grid of each Floquet picture (an unstable set narrower than its spacing can be missed)",
                   checked_by_validation("in [4, 10000]")),
      scene_key<S>("edge_tol", [](S& s) -> auto& { return s.design.evaluator.edge_tol; }, "accuracy of each edge in D_T",
                   checked_by_validation("> 0")),
      scene_key<S>("random_starts", [](S& s) -> auto& { return s.design.random_starts; },
                   "local solves from random points, beyond averaging's optimum, the sine and the square series",
                   checked_by_validation("in [0, 64]")),
      scene_key<S>("seed", [](S& s) -> auto& { return s.design.optimizer.seed; }, "seed of the random starts", at_least(0)),
      scene_key<S>("verify_t_end", [](S& s) -> auto& { return s.design.verify_t_end; },
                   "runs from rest to this time just above each required amplitude (0 = none)", at_least(0)),
      scene_key<S>("max_seconds", [](S& s) -> auto& { return s.design.optimizer.max_seconds; },
                   "wall-time limit of one local solve", checked_by_validation("in (0, 1e6]")),
      scene_key<S>("waveforms", [](S& s) -> auto& { return s.waveforms; },
                   "write finite_rt_waveforms.csv and its plot (the optima over one period)")};
  keys.insert(keys.end(), rest.begin(), rest.end());
  return keys;
}

void check_finite_rt(const Section& sec, FiniteRtSpec& s) {
  if (s.R_T.empty()) sec.fail("R_T", "missing: give at least one dither frequency");
  for (double R : s.R_T)
    if (!(R > 0.0)) sec.fail("R_T", "every R_T must be > 0, got " + scene_number(R));
  if (s.harmonics.empty()) sec.fail("harmonics", "needs at least one K");
  for (int K : s.harmonics)
    if (K < 1 || K > 64) sec.fail("harmonics", "each K must be in [1, 64], got " + std::to_string(K));
  if (s.normalisations.empty()) sec.fail("normalisations", "needs at least one of unit_peak, unit_rms");
  for (Normalisation n : s.normalisations)
    if (n == Normalisation::as_given) sec.fail("normalisations", "a design needs unit_peak or unit_rms, not as_given");
  check_belt_speed_keys(sec);
  if (s.belt_speeds_from_range) {
    if (s.belt_speed_points < 2 || s.belt_speed_points > 100)
      sec.fail("belt_speed_points", "must be in [2, 100], got " + std::to_string(s.belt_speed_points));
    s.belt_speeds = linspace(s.belt_speed_range[0], s.belt_speed_range[1], s.belt_speed_points);
  }
  if (s.belt_speeds.empty()) sec.fail("belt_speeds", "missing: give belt_speeds or belt_speed_range");
  for (double v : s.belt_speeds)
    if (!(v > 0.0)) sec.fail(s.belt_speeds_from_range ? "belt_speed_range" : "belt_speeds", "every belt speed must be > 0");
  if (s.design.objective == ObjectiveKind::unstable_width && s.belt_speeds.size() != 1)
    sec.fail("belt_speeds", "unstable_width is measured at exactly one belt speed");
  s.design.evaluator.belt_speeds = s.belt_speeds;
  try {
    s.design.validate();
  } catch (const InputError& e) {
    std::string problem = e.what();
    problem.erase(0, e.key().size() + 2);  // what() is "key: problem"
    sec.fail(e.key(), problem);
  }
  const double smallest_D_T_max = s.design.a_T_max * *std::min_element(s.R_T.begin(), s.R_T.end());
  if (!(s.design.evaluator.edge_tol > 0.0 && s.design.evaluator.edge_tol < smallest_D_T_max))
    sec.fail("edge_tol", "must be in (0, a_T_max R_T) for every R_T, got " + scene_number(s.design.evaluator.edge_tol));
  if (s.design.evaluator.scan_points < 4 || s.design.evaluator.scan_points > 10000)
    sec.fail("scan_points", "must be in [4, 10000], got " + std::to_string(s.design.evaluator.scan_points));
}

FiniteRtOutput run_finite_rt(const Scene& scene, const FiniteRtSpec& spec, BuiltScene& built, SceneResults&, const RunContext& ctx) {
  FiniteRtOutput out;
  const std::size_t total = spec.normalisations.size() * spec.R_T.size() * spec.harmonics.size();
  const ProgressCallback progress = ctx.progress_for("finite_rt");
  for (Normalisation n : spec.normalisations)
    for (double R_T : spec.R_T)
      for (int K : spec.harmonics) {
        studies::FiniteRtDesignOptions o = spec.design;
        o.evaluator.law = built.law.get();
        o.evaluator.system = scene.system;
        o.optimizer.constraints.normalisation = n;
        FiniteRtRow row{n, studies::design_at_finite_rt(o, R_T, K, ctx)};
        const std::string label = "finite_rt " + std::string(to_string(n)) + " R_T = " + scene_number(R_T) +
                                  " K = " + std::to_string(K);
        const studies::FiniteRtDesign& d = row.design;
        ctx.record(label + ": total", d.seconds);
        ctx.record(label + ": local solves, objective excluded", d.optimizer_seconds - d.objective_seconds);
        ctx.record(label + ": orbit scans (summed over belt speeds)", d.work.scan_seconds);
        ctx.record(label + ": edges (summed over belt speeds)", d.work.edge_seconds);
        ctx.record(label + ": gradients", d.work.gradient_seconds);
        ctx.record(label + ": candidates scored and checked", d.verify_seconds);
        out.push_back(std::move(row));
        progress(out.size(), total);
      }
  return out;
}

/// One design ~ (starts) local solves of (40 + 10 K) evaluations, each a Floquet picture per
/// belt speed (~8 ms at 24 grid points on one core) and, for a gradient, ~2K + 6 orbit solves more.
void finite_rt_cost(const FiniteRtSpec& spec, const Scene&, const CostContext&, CostEstimate& out) {
  constexpr double seconds_per_picture = 8.5e-3, seconds_per_orbit = 4e-4;  // measured, one core
  double total = 0.0;
  const double starts = 3.0 + spec.design.random_starts;
  const double pictures = static_cast<double>(spec.belt_speeds.size()) * spec.design.evaluator.scan_points / 24.0;
  for (int K : spec.harmonics) {
    const double evaluations = 40.0 + 10.0 * K;
    total += starts * evaluations * (pictures * seconds_per_picture + (2.0 * K + 6.0) * seconds_per_orbit);
  }
  // A slower dither makes each orbit longer and, below R_T ~ 3, stick: measured 6x at R_T = 2
  // against R_T >= 3 in the Stribeck study, 2-3x in the decreasing one), modelled as (4/R_T)^2 below R_T = 4.
  double per_R_T = 0.0;
  for (double R : spec.R_T) per_R_T += std::max(1.0, (4.0 / R) * (4.0 / R));
  total *= static_cast<double>(spec.normalisations.size()) * per_R_T;
  out.parts.push_back({"finite_rt: " + std::to_string(spec.normalisations.size() * spec.R_T.size() * spec.harmonics.size()) +
                           " designs",
                       total, 0.0, ""});
}

void finite_rt_incomplete(const FiniteRtOutput& out, const SceneResults&, Notices& notices) {
  for (const FiniteRtRow& row : out) {
    const studies::FiniteRtDesign& d = row.design;
    const std::string where = std::string(to_string(row.normalisation)) + " R_T = " + scene_number(d.R_T) +
                              " K = " + std::to_string(d.harmonics);
    if (!d.optimal())
      notices.mark_incomplete("finite_rt", where + ": not optimal: " + std::string(to_string(d.optimum.summary.termination)) +
                                               " — " + d.optimum.summary.message);
    for (const studies::FiniteRtCandidate& c : d.candidates) {
      if (c.verdict_above && c.verdict_above->state == LongRunState::undecided)  // no verdict is no answer
        notices.mark_incomplete("finite_rt", where + ": " + c.name + "'s run from rest above its required amplitude "
                                                 "has no verdict: " + c.verdict_above->message);
      else if (c.floquet_above && !c.verified())
        notices.warn("finite_rt", where + ": " + c.name + " is not confirmed just above its required amplitude");
    }
  }
}

}  // namespace

const FiniteRtSpec& finite_rt_spec(const SceneResults& r) {
  static const auto slots = registered_slots<FiniteRtSpec, FiniteRtOutput>("finite_rt");
  return *slots.spec(r.scene);
}

SectionModule finite_rt_section() {
  TypedSection<FiniteRtSpec, FiniteRtOutput> s;
  s.name = "finite_rt";
  s.example = "[finite_rt]\nR_T = [10]\nharmonics = [2]\nbelt_speeds = [1.0]\na_T_max = 1.6\nrandom_starts = 0\n";
  s.summary =
      "Waveform design at finite dither frequencies: the Fourier coefficients minimising the finite-R_T objective (Floquet "
      "multipliers of the forced periodic orbit, not averaging), per normalisation, R_T and K, against averaging's optimum "
      "and the square, sine and triangle at that R_T. Writes finite_rt.csv, finite_rt_waveforms.csv and their plots.";
  s.keys = finite_rt_keys();
  s.check = check_finite_rt;
  s.works_without_waveforms = true;
  s.slots = registered_slots<FiniteRtSpec, FiniteRtOutput>(s.name);
  s.run = run_finite_rt;
  s.outputs_json = [](const FiniteRtOutput& out, const SceneResults&) { return finite_rt_json(out); };
  s.csv_files = finite_rt_csv;
  s.plot_scripts = finite_rt_plots;
  s.console = [](const FiniteRtOutput& out, const SceneResults&) { return finite_rt_console(out); };
  s.cost = finite_rt_cost;
  s.incomplete = finite_rt_incomplete;
  return make_section(std::move(s));
}

}  // namespace quench::app
