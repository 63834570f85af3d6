// [simulate]: direct integration of (1) with the requested effects, one run per v0 x waveform x
// D_T, observing only the outputs asked for; sweeps over D_T get their long-run and Floquet
// changes bisected (report_simulate_*.cpp, report_floquet.cpp).
#include "app/cost_model.hpp"
#include "app/incomplete.hpp"
#include "app/output_detail.hpp"
#include "app/scene_sections.hpp"
#include "app/sections/shared_tables.hpp"

namespace quench::app {

namespace {

KeyTable<SimTangentialSpec> simulate_tangential_keys() {
  using T = SimTangentialSpec;
  return {required(scene_key<T>("waveform", [](T& t) -> auto& { return t.waveforms; },
                                "[[waveform]] labels of the tangential dither g_T (one run per label)",
                                checked_by_validation("labels of the scene")),
                   "name a [[waveform]] label (or a list of labels)"),
          scene_key<T>("D_T", [](T& t) -> auto& { return t.D_T; }, "dither amplitudes D_T (one run per value; 0 = undithered)",
                       checked_by_validation("each >= 0; exclusive with D_T_range")),
          custom_key<T>(
              "D_T_range", "[lo, hi]", "dither amplitudes equally spaced on [lo, hi] (a sweep)", "0 <= lo < hi",
              [](const Section& s, T& t) {
                if (auto r = s.range("D_T_range")) {
                  t.D_T_from_range = true;
                  t.D_T_range = *r;
                }
              },
              [](const T& t) { return detail::KeyCodec<Range>::text(t.D_T_range); }),
          scene_key<T>("D_T_points", [](T& t) -> auto& { return t.D_T_points; }, "amplitudes on D_T_range",
                       checked_by_validation("in [2, 10000]")),
          scene_key<T>("R_T", [](T& t) -> auto& { return t.R_T; }, "dither frequency ratio R_T", checked_by_validation("> 0"))};
}

void tangential_check(const Section& s, SimTangentialSpec&) {
  if (s.has("D_T") && s.has("D_T_range")) s.fail("D_T_range", "give exactly one of D_T and D_T_range");
  if (s.has("D_T_points") && !s.has("D_T_range")) s.fail("D_T_points", "only applies with D_T_range = [lo, hi]");
}

KeyTable<SimNormalSpec> normal_keys() {
  using N = SimNormalSpec;
  return {required(scene_key<N>("waveform", [](N& n) -> auto& { return n.waveform; }, "[[waveform]] label of the normal dither g_N",
                                checked_by_validation("a label of the scene")),
                   "name a [[waveform]] label"),
          scene_key<N>("a_N", [](N& n) -> auto& { return n.a_N; }, "relative amplitude a_N of F(t) = F (1 + a_N g_N(R_N t))"),
          scene_key<N>("R_N", [](N& n) -> auto& { return n.R_N; }, "frequency ratio R_N of the normal dither", checked_by_validation("> 0"))};
}

KeyTable<SimOutputsSpec> outputs_keys() {
  using O = SimOutputsSpec;
  const auto flag = [](const std::string& name, bool O::*member, const std::string& doc) {
    return scene_key<O>(name, [member](O& o) -> auto& { return o.*member; }, doc);
  };
  const auto time = [](const std::string& name, double O::*member, const std::string& doc, KeyBounds bounds) {
    return scene_key<O>(name, [member](O& o) -> auto& { return o.*member; }, doc, bounds);
  };
  return {flag("series", &O::series, "the time series x, x', t (time_series.csv)"),
          time("series_interval", &O::series_interval, "time between series samples", checked_by_validation("> 0")),
          time("series_from", &O::series_from, "series recorded from this time on", {}),
          flag("poincare", &O::poincare, "the Poincaré section once per dither period (poincare.csv)"),
          time("poincare_from", &O::poincare_from, "Poincaré points kept from this time on", {}),
          flag("envelope", &O::envelope, "the per-period envelope of x (envelope.csv)"),
          flag("stick_fraction", &O::stick_fraction, "the fraction of time spent sticking"),
          flag("frequency", &O::frequency, "the dominant oscillation frequency"),
          flag("dither_power", &O::dither_power, "the mean power the dither puts in"),
          flag("energy", &O::energy, "the energy balance (work of damping, friction and dither)"),
          flag("verdict", &O::verdict, "the growth rate and long-run state of each run ([simulate.verdict])"),
          flag("floquet", &O::floquet, "the Floquet multipliers of the forced periodic orbit ([simulate.floquet])")};
}

KeyTable<SimVerdictSpec> verdict_keys() {
  using V = SimVerdictSpec;
  KeyTable<V> keys{
      scene_key<V>("perturbation", [](V& v) -> auto& { return v.growth.perturbation; },
                   "initial offset from steady sliding of the growth-rate run", checked_by_validation("> 0")),
      scene_key<V>("duration", [](V& v) -> auto& { return v.growth.duration; }, "simulated time of the growth-rate run",
                   checked_by_validation("> 0")),
      scene_key<V>("skip", [](V& v) -> auto& { return v.growth.skip; }, "initial time left out of the growth-rate fit",
                   checked_by_validation("in [0, duration)"))};
  const KeyTable<V> long_run = long_run_rows<V>([](V& v) -> LongRunOptions& { return v.long_run; });
  keys.insert(keys.end(), long_run.begin(), long_run.end());
  keys.push_back(scene_key<V>("bisection_tol", [](V& v) -> auto& { return v.bisection_tol; },
                              "sweeps: transitions refined to this in D_T (0 = no refinement)", checked_by_validation(">= 0")));
  return keys;
}

KeyTable<SimFloquetSpec> floquet_keys() {
  using F = SimFloquetSpec;
  return {scene_key<F>("section_phase", [](F& f) -> auto& { return f.options.section_phase; },
                       "dither phase of the Poincaré section the orbit is sought on", checked_by_validation("in [0, 2 pi)")),
          scene_key<F>("max_iterations", [](F& f) -> auto& { return f.options.max_iterations; }, "Newton iterations of the orbit search",
                       checked_by_validation("in [1, 1000]")),
          scene_key<F>("tolerance", [](F& f) -> auto& { return f.options.tolerance; }, "convergence tolerance of the fixed point",
                       checked_by_validation("in (0, 1e-3]")),
          scene_key<F>("bisection_tol", [](F& f) -> auto& { return f.bisection_tol; },
                       "sweeps: stability edges and grazing bisected to this in D_T (0 = none)", checked_by_validation(">= 0"))};
}

KeyTable<SimulateSpec> simulate_keys() {
  using S = SimulateSpec;
  return {
      scene_key<S>("effects", [](S& s) -> auto& { return s.effects; }, "the terms of (1) that are simulated"),
      scene_key<S>("t_end", [](S& s) -> auto& { return s.t_end; }, "simulated time of each run", checked_by_validation("> 0")),
      scene_key<S>("initial", [](S& s) -> auto& { return s.initial; },
                   "initial condition: at rest, on the averaged steady-sliding orbit, or initial_x/initial_v"),
      scene_key<S>("initial_x", [](S& s) -> auto& { return s.initial_x; }, "initial displacement (initial = \"given\")"),
      scene_key<S>("initial_v", [](S& s) -> auto& { return s.initial_v; }, "initial velocity (initial = \"given\")"),
      scene_key<S>("v0", [](S& s) -> auto& { return s.v0; }, "belt speeds (one run per value)", checked_by_validation("at least one")),
      sub_table_key<S, SimTangentialSpec>("tangential", [](S& s) -> auto& { return s.tangential; }, simulate_tangential_keys(),
                                          "The tangential dither D_T g_T(R_T t): waveform, amplitudes and frequency.",
                                          tangential_check),
      sub_table_key<S, SimNormalSpec>("normal", [](S& s) -> auto& { return s.normal; }, normal_keys(),
                                      "The normal-load dither F(t) = F (1 + a_N g_N(R_N t)) (simulation only)."),
      sub_table_key<S, SimOutputsSpec>("outputs", [](S& s) -> auto& { return s.outputs; }, outputs_keys(),
                                       "What each run observes and reports (only what is asked for is computed)."),
      sub_table_key<S, SimVerdictSpec>("verdict", [](S& s) -> auto& { return s.verdict; }, verdict_keys(),
                                       "The growth-rate fit, the long-run classification and the sweeps' refinement."),
      sub_table_key<S, SimFloquetSpec>("floquet", [](S& s) -> auto& { return s.floquet; }, floquet_keys(),
                                       "The periodic-orbit search behind the Floquet multipliers, and the sweeps' bisections."),
      sub_table_key<S, IntegratorOptions>("integrator", [](S& s) -> auto& { return s.integrator; }, integrator_keys(),
                                          integrator_summary)};
}

void simulate_check(const Section& s, SimulateSpec& spec) {
  if (!s.has("initial_x") && !s.has("initial_v")) return;
  if (s.has("initial") && spec.initial != SimInitial::given)
    s.fail(s.has("initial_x") ? "initial_x" : "initial_v", "initial_x / initial_v only apply with initial = \"given\" (or without initial)");
  spec.initial = SimInitial::given;
}

/// An orbit search per run, and per stability edge of a D_T sweep about log2(spacing / tol)
/// searches more (two edges assumed: the common stable-unstable-stable pattern).
void floquet_cost(const SimulateSpec& s, double runs, const CostContext& ctx, CostEstimate& out) {
  using namespace cost_model;
  double searches = runs;
  const std::size_t amplitudes = s.tangential ? s.tangential->D_T.size() : 1;
  if (amplitudes > 1 && s.floquet.bisection_tol > 0.0) {
    const double spacing = (s.tangential->D_T.back() - s.tangential->D_T.front()) / static_cast<double>(amplitudes - 1);
    searches += 2.0 * runs / static_cast<double>(amplitudes) * std::max(1.0, std::log2(std::abs(spacing) / s.floquet.bisection_tol));
  }
  const double seconds = searches * seconds_per_floquet_search * tolerance_factor(s.integrator);
  out.parts.push_back({"simulate floquet: ~" + count_text(searches) + " orbit searches", seconds / std::min<double>(ctx.threads, runs), 0.0, ""});
}

void simulate_cost(const SimulateSpec& s, const Scene& scene, const CostContext& ctx, CostEstimate& out) {
  using namespace cost_model;
  const double R_T = s.tangential ? s.tangential->R_T : 0.0;
  double runs = static_cast<double>(s.v0.size());
  if (s.tangential) runs *= static_cast<double>(s.tangential->waveforms.size() * s.tangential->D_T.size());
  double steps = runs * run_steps(s.t_end, R_T, s.integrator);
  // observers that sample or accumulate along the run cost more than the steps themselves
  const SimOutputsSpec& w = s.outputs;
  const bool observed = w.series || w.poincare || w.envelope || w.stick_fraction || w.frequency || w.dither_power || w.energy;
  if (s.outputs.verdict) steps += runs * run_steps(s.verdict.growth.duration, R_T, s.integrator);
  out.parts.push_back({"simulate: " + count_text(runs) + " run(s) to t = " + format_number(s.t_end, 3) + ", ~" + format_number(steps, 2) +
                           " steps",
                       steps * (observed ? seconds_per_step : seconds_per_bare_step) / std::min<double>(ctx.threads, runs), 0.0, ""});
  const double row = bytes_per_label + 6 * bytes_per_number + 2;
  const double t_reached = s.t_end;
  if (s.outputs.series) {
    const double per_run = std::max(0.0, t_reached - s.outputs.series_from) / s.outputs.series_interval;
    // reduced: the (at most 6) panel runs, each decimated (output_detail.hpp)
    const double points =
        scene.full_data ? runs * per_run : std::min(runs, 6.0) * std::min(per_run, static_cast<double>(series_rows_per_run));
    out.parts.push_back({"simulate series: " + count_text(points) + " points", 0.0, points * row, "time_series.csv"});
  }
  // one section point per dither period (or per unit of 2π without dither) of the recorded time
  const auto section = [&](const char* file, double from) {
    const double points = runs * std::max(0.0, t_reached - from) * std::max(R_T, 1.0) / (2.0 * M_PI);
    out.parts.push_back({std::string("simulate ") + file + ": " + count_text(points) + " points", 0.0, points * row, file});
  };
  if (s.outputs.poincare) section("poincare.csv", s.outputs.poincare_from);
  if (s.outputs.envelope) section("envelope.csv", 0.0);
  if (s.outputs.floquet) floquet_cost(s, runs, ctx, out);
}

}  // namespace

SectionModule simulate_section() {
  TypedSection<SimulateSpec, SimulateOutput> s;
  s.name = "simulate";
  s.example = "[simulate]\nt_end = 5.0\nv0 = 0.1\n\n[simulate.tangential]\nwaveform = \"sine\"\nD_T = 0.5\n\n[simulate.outputs]\nseries = true\nverdict = true\n\n[simulate.verdict]\nduration = 20.0\n";
  s.summary = "Direct integration of (1) with the requested effects, one run per v0 x waveform x D_T, with the outputs asked "
              "for in [simulate.outputs]. Writes runs.csv and the files of those outputs.";
  s.keys = simulate_keys();
  s.check = simulate_check;
  s.validate = validate_simulate;
  s.works_without_waveforms = true;
  s.slots = member_slots(&Scene::simulate, &SceneResults::simulate);
  s.run = [](const Scene& scene, const SimulateSpec& spec, BuiltScene& built, SceneResults&, const RunContext& ctx) {
    return run_simulate(scene, spec, *built.law, ctx);
  };
  s.inputs_json = simulate_inputs_json;
  s.outputs_json = [](const SimulateOutput&, const SceneResults& r) { return simulate_json(r); };
  s.csv_files = [](const SimulateOutput&, const SceneResults& r, std::vector<OutputFile>& files) { simulate_csv_files(r, files); };
  s.plot_scripts = [](const SimulateOutput&, const SceneResults& r, std::vector<PlotScript>& scripts) {
    simulate_plot_scripts(r, scripts);
  };
  s.console = [](const SimulateOutput&, const SceneResults& r) { return simulate_console(r); };
  s.cost = simulate_cost;
  s.incomplete = [](const SimulateOutput& out, const SceneResults& r, Notices& notices) {
    simulate_notices(r, notices);
    floquet_notices(out, notices);
  };
  return make_section(std::move(s));
}

}  // namespace quench::app
