#include <memory>

#include "app/reports.hpp"
#include "app/scene_sections.hpp"
#include "commands.hpp"

namespace quench::cli {

namespace {
struct FrictionArgs {
  LawOptions law;
  WaveformOptions waveform;
  app::FrictionCurvesSpec defaults;  ///< a scene's [friction_curves] without keys
  std::vector<double> a_T{0.1};      ///< one curve (the scene's default is five, in units of v_m)
  std::vector<double> v_range{defaults.v_range.begin(), defaults.v_range.end()};
  int points = 13;  ///< a table read on screen: 13 rows, not the scene's 601 points of a plotted curve
  OutputFlags output;
};
}  // namespace

Command add_friction_command(CLI::App& parent) {
  auto args = std::make_shared<FrictionArgs>();
  CLI::App* sub = parent.add_subcommand(
      "friction", "Print the effective friction mu_bar(v) and its slope for one waveform and dither strength(s).");
  add_law_options(*sub, args->law);
  add_waveform_options(*sub, args->waveform);
  sub->add_option("--a-T", args->a_T, "dither strength(s) a_T >= 0")->capture_default_str();
  sub->add_option("--v-range", args->v_range, "slow slip velocity range LO HI")->expected(2)->capture_default_str();
  sub->add_option("--points", args->points, "number of v values (>= 2)")->capture_default_str()->check(integer_option());
  add_output_flags(*sub, args->output, {"also write results (CSV, JSON, plot) to OUT/friction/", true, false});
  FlagKeys flags = law_and_waveform_flags();
  flags.insert(flags.end(), {{"friction_curves.a_T", "--a-T"},
                             {"friction_curves.v_range", "--v-range"},
                             {"friction_curves.points", "--points"}});
  return {sub, with_flags(flags, [args] {
            app::Scene scene = app::default_scene("friction");
            scene.title = "Effective friction, law " + args->law.law;
            apply_law_options(scene, args->law);
            apply_waveform_options(scene, args->waveform);
            app::FrictionCurvesSpec spec;
            spec.a_T_given_over_v_m = false;
            spec.a_T = args->a_T;
            spec.v_range = {args->v_range[0], args->v_range[1]};
            spec.points = args->points;
            scene.friction_curves = spec;
            app::validate_scene(scene);
            ExecuteOptions options = execute_options(args->output);
            options.summary = false;
            options.extra = [](const app::SceneResults& r) { return app::friction_table(r); };
            return execute_scene(scene, options);
          })};
}

}  // namespace quench::cli
