// run_scene: the one place that runs a scene's sections, in order, through the studies layer.
#include "app/run_scene.hpp"

#include <chrono>

#include "app/incomplete.hpp"
#include "app/sampled_data.hpp"
#include "app/scene_sections.hpp"

namespace quench::app {

namespace {

template <class F>
auto in_section(const Scene& scene, const std::string& section, F&& f) {
  try {
    return f();
  } catch (const InputError& e) {
    rethrow_in_scene(scene, section, e);
  }
}

}  // namespace

SceneResults run_scene(const Scene& scene, const ProgressFactory& progress) {
  const auto start = std::chrono::steady_clock::now();
  SceneResults r;
  r.scene = scene;
  BuiltScene built;
  built.law = in_section(scene, "friction", [&] { return make_friction_law(scene.friction.law, scene.friction.parameter_map()); });
  for (std::size_t i = 0; i < scene.waveforms.size(); ++i) {
    const std::string section = "waveform[" + std::to_string(i + 1) + "]";
    built.waveforms.push_back(in_section(scene, section, [&] { return build_waveform(scene.waveforms[i]); }));
    r.waveforms.push_back(describe(scene.waveforms[i], built.waveforms.back()));
    if (auto change = symmetrize_change(scene.waveforms[i])) r.notices.warn(section + ".symmetrize", *change);
  }
  if (scene.table) r.table = in_section(scene, "table", [&] { return run_table(scene, *scene.table, r.waveforms); });
  if (scene.friction_curves)
    r.friction_curves = in_section(scene, "friction_curves", [&] { return run_curves(scene, *scene.friction_curves, built); });
  if (scene.thresholds)
    r.thresholds = in_section(scene, "thresholds", [&] { return run_thresholds(scene, *scene.thresholds, built); });
  if (scene.intervals)
    r.intervals = in_section(scene, "intervals", [&] { return run_intervals(scene, *scene.intervals, built); });
  if (scene.points) r.points = in_section(scene, "points", [&] { return run_points(scene, *scene.points, built); });
  if (scene.optimize) {
    try {
      r.optimize = run_optimize(scene, *scene.optimize, *built.law, progress);
    } catch (const InputError& e) {
      rethrow_in_optimize(scene, e);
    }
    // The map draws the optimum of the largest K against the named waveforms (laws with a map).
    const bool mapped_law = has_structured_kernel(*built.law);
    if (scene.map && mapped_law)
      if (auto w = optimum_waveform(r.scene, *r.optimize)) {
        r.optimize->map_waveform = w->label;
        built.waveforms.push_back(in_section(scene, "optimize", [&] { return build_waveform(*w); }));
        r.waveforms.push_back(describe(*w, built.waveforms.back()));
        r.scene.waveforms.push_back(std::move(*w));
      }
  }
  if (scene.pareto)
    r.pareto = in_section(scene, "pareto", [&] { return run_pareto(scene, *scene.pareto, *built.law, progress); });
  if (scene.simulate)
    r.simulate = in_section(scene, "simulate", [&] { return run_simulate(scene, *scene.simulate, *built.law, progress); });
  if (scene.verify)
    r.verify = in_section(scene, "verify", [&] {
      std::vector<LabelledWaveform> waveforms;
      for (const auto& label : scene.verify->waveforms)
        for (std::size_t i = 0; i < scene.waveforms.size(); ++i)
          if (scene.waveforms[i].label == label) waveforms.push_back({label, built.waveforms[i]});
      return run_convergence(scene, *scene.verify, *built.law, waveforms, progress ? progress("verify") : ProgressCallback{});
    });
  if (scene.basin)
    r.basin = in_section(scene, "basin", [&] { return run_basin(scene, *scene.basin, *built.law, progress); });
  for (const auto& [name, spec] : scene.registered)
    r.registered.emplace_back(name, in_section(scene, name, [&, &name = name, &spec = spec] {
                                return find_section_module(name)->run(scene, spec, built);
                              }));
  if (r.scene.map) r.map = in_section(scene, "map", [&] { return run_map(r.scene, *r.scene.map, built, progress); });
  collect_incomplete(r, r.notices);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace quench::app
