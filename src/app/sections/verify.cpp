// [verify]: the stability boundary in a_T found by simulation (growth rate of perturbed steady
// sliding) against averaging's, as the dither frequency ratio R_T grows (verify.csv, verify.png).
#include "app/cost_model.hpp"
#include "app/scene_sections.hpp"
#include "app/sections/shared_tables.hpp"

namespace quench::app {

SectionModule verify_section() {
  TypedSection<ConvergenceSpec, ConvergenceOutput> s;
  s.name = "verify";
  s.example = "[verify]\nv0 = 0.3\nR_T = [10.0]\nscan_points = 3\na_T_tol = 1e-3\nduration = 20.0\n";
  s.summary = "The stability boundary in a_T by simulation against averaging's, per waveform, belt speed and R_T, with the "
              "errors' observed order in 1/R_T. Writes verify.csv and verify.png.";
  s.keys = convergence_keys(true);
  s.validate = validate_verify;
  s.slots = member_slots(&Scene::verify, &SceneResults::verify);
  s.run = [](const Scene& scene, const ConvergenceSpec& spec, BuiltScene& built, SceneResults&, const RunContext& ctx) {
    std::vector<LabelledWaveform> waveforms;
    for (const auto& label : spec.waveforms)
      for (std::size_t i = 0; i < scene.waveforms.size(); ++i)
        if (scene.waveforms[i].label == label) waveforms.push_back({label, built.waveforms[i]});
    return run_convergence(scene, spec, *built.law, waveforms, ctx, "verify");
  };
  s.inputs_json = [](const ConvergenceSpec& spec) { return convergence_inputs_json(spec, true); };
  s.outputs_json = [](const ConvergenceOutput& out, const SceneResults&) { return convergence_json(out, "verify.csv"); };
  s.csv_files = [](const ConvergenceOutput& out, const SceneResults&, std::vector<OutputFile>& files) {
    files.push_back(convergence_csv(out, "verify.csv"));
  };
  s.plot_scripts = [](const ConvergenceOutput& out, const SceneResults& r, std::vector<PlotScript>& scripts) {
    convergence_plot(r, out, "verify", "", scripts);
  };
  s.console = [](const ConvergenceOutput& out, const SceneResults&) {
    return convergence_console(out, "stability boundary in a_T by simulation against averaging");
  };
  s.cost = [](const ConvergenceSpec& spec, const Scene&, const CostContext& ctx, CostEstimate& out) {
    cost_model::convergence_cost("verify", spec, static_cast<double>(spec.waveforms.size()), ctx.threads, out);
  };
  s.incomplete = [](const ConvergenceOutput& out, const SceneResults&, Notices& notices) {
    convergence_incomplete(out, "verify", notices);
  };
  return make_section(std::move(s));
}

}  // namespace quench::app
