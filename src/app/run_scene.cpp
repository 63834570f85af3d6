// run_scene: the one place that runs a scene's sections, in order, through the studies layer.
#include "app/run_scene.hpp"

#include <chrono>

#include "app/incomplete.hpp"
#include "app/sampled_data.hpp"
#include "app/scene_sections.hpp"

namespace quench::app {

namespace {

/// f() with the section's InputErrors re-thrown as SceneErrors, its wall time recorded under `section`.
template <class F>
auto in_section(const Scene& scene, const std::string& section, const RunContext& ctx, F&& f) {
  const ScopedTiming timing(*ctx.stats, section);
  try {
    return f();
  } catch (const InputError& e) {
    rethrow_in_scene(scene, section, e);
  }
}

/// [optimize], then the optimum of its largest K added to the waveforms the map draws (laws with a map).
void optimize_section(const Scene& scene, BuiltScene& built, const RunContext& ctx, SceneResults& r) {
  {
    const ScopedTiming timing(*ctx.stats, "optimize");
    try {
      r.optimize = run_optimize(scene, *scene.optimize, *built.law, ctx);
    } catch (const InputError& e) {
      rethrow_in_optimize(scene, e);
    }
  }
  if (!scene.map || !has_structured_kernel(*built.law)) return;
  if (auto w = optimum_waveform(r.scene, *r.optimize)) {
    r.optimize->map_waveform = w->label;
    try {
      built.waveforms.push_back(build_waveform(*w));
    } catch (const InputError& e) {
      rethrow_in_scene(scene, "optimize", e);
    }
    r.waveforms.push_back(describe(*w, built.waveforms.back()));
    r.scene.waveforms.push_back(std::move(*w));
  }
}

/// The simulation sections: [simulate], [verify], [basin].
void simulation_sections(const Scene& scene, const BuiltScene& built, const RunContext& ctx, SceneResults& r) {
  if (scene.simulate)
    r.simulate = in_section(scene, "simulate", ctx, [&] { return run_simulate(scene, *scene.simulate, *built.law, ctx); });
  if (scene.verify)
    r.verify = in_section(scene, "verify", ctx, [&] {
      std::vector<LabelledWaveform> waveforms;
      for (const auto& label : scene.verify->waveforms)
        for (std::size_t i = 0; i < scene.waveforms.size(); ++i)
          if (scene.waveforms[i].label == label) waveforms.push_back({label, built.waveforms[i]});
      return run_convergence(scene, *scene.verify, *built.law, waveforms, ctx, "verify");
    });
  if (scene.basin)
    r.basin = in_section(scene, "basin", ctx, [&] { return run_basin(scene, *scene.basin, *built.law, ctx); });
}

}  // namespace

SceneResults run_scene(const Scene& scene, const RunContext& ctx) {
  const auto start = std::chrono::steady_clock::now();
  SceneResults r;
  r.scene = scene;
  BuiltScene built;
  built.law = in_section(scene, "friction", ctx, [&] { return make_friction_law(scene.friction.law, scene.friction.parameter_map()); });
  for (std::size_t i = 0; i < scene.waveforms.size(); ++i) {
    const std::string section = "waveform[" + std::to_string(i + 1) + "]";
    built.waveforms.push_back(in_section(scene, section, ctx, [&] { return build_waveform(scene.waveforms[i]); }));
    r.waveforms.push_back(describe(scene.waveforms[i], built.waveforms.back()));
    if (auto change = symmetrize_change(scene.waveforms[i])) r.notices.warn(section + ".symmetrize", *change);
  }
  if (scene.table) r.table = in_section(scene, "table", ctx, [&] { return run_table(scene, *scene.table, r.waveforms, ctx); });
  if (scene.friction_curves)
    r.friction_curves =
        in_section(scene, "friction_curves", ctx, [&] { return run_curves(scene, *scene.friction_curves, built, ctx); });
  if (scene.thresholds)
    r.thresholds = in_section(scene, "thresholds", ctx, [&] { return run_thresholds(scene, *scene.thresholds, built, ctx); });
  if (scene.intervals)
    r.intervals = in_section(scene, "intervals", ctx, [&] { return run_intervals(scene, *scene.intervals, built, ctx); });
  if (scene.points) r.points = in_section(scene, "points", ctx, [&] { return run_points(scene, *scene.points, built, ctx); });
  if (scene.optimize) optimize_section(scene, built, ctx, r);
  if (scene.pareto)
    r.pareto = in_section(scene, "pareto", ctx, [&] { return run_pareto(scene, *scene.pareto, *built.law, ctx); });
  simulation_sections(scene, built, ctx, r);
  for (const auto& [name, spec] : scene.registered)
    r.registered.emplace_back(name, in_section(scene, name, ctx, [&, &name = name, &spec = spec] {
                                return find_section_module(name)->run(scene, spec, built);
                              }));
  if (r.scene.map) r.map = in_section(scene, "map", ctx, [&] { return run_map(r.scene, *r.scene.map, built, ctx); });
  collect_incomplete(r, r.notices);
  r.seconds = seconds_since(start);
  ctx.record("scene", r.seconds);
  r.timings = ctx.stats->timings();
  return r;
}

}  // namespace quench::app
