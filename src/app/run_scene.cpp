// run_scene: builds the scene's law and waveforms, then runs every section the scene has through
// its registered module (scene_sections.hpp), in the order the modules declare.
#include "app/run_scene.hpp"

#include <chrono>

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
  // Registry order within each stage: the sections that also draw the designs' waveforms run last.
  for (RunStage stage : {RunStage::evaluate, RunStage::after_designs})
    for (const auto& m : section_modules())
      if (m.stage == stage && m.present(scene)) in_section(scene, m.name, ctx, [&] { m.run(scene, built, r, ctx); });
  for (const auto& m : section_modules()) m.incomplete(r, r.notices);
  r.seconds = seconds_since(start);
  ctx.record("scene", r.seconds);
  r.timings = ctx.stats->timings();
  return r;
}

}  // namespace quench::app
