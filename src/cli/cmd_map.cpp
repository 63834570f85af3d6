#include <iostream>
#include <memory>

#include "app/scene_sections.hpp"
#include "commands.hpp"

namespace quench::cli {

namespace {
/// The flags' defaults are a scene's: those of a [map] table that leaves the keys out.
struct MapArgs {
  LawOptions law;
  WaveformOptions waveform;
  app::MapSpec defaults;
  std::vector<double> a_T_range{defaults.a_T_range.begin(), defaults.a_T_range.end()};
  std::vector<double> v0_range{defaults.v0_range.begin(), defaults.v0_range.end()};
  std::vector<int> cells{defaults.cells.begin(), defaults.cells.end()};
  int boundary_points = defaults.boundary_points;
  bool no_area = !defaults.area;
  std::string name;
  OutputFlags output;
};
}  // namespace

Command add_map_command(CLI::App& parent) {
  auto args = std::make_shared<MapArgs>();
  CLI::App* sub = parent.add_subcommand(
      "map", "Stability map D(a_T, v0) on a grid, traced unstable boundaries and the unstable area.");
  add_law_options(*sub, args->law);
  add_waveform_options(*sub, args->waveform);
  sub->add_option("--a-T-range", args->a_T_range, "dither strength range LO HI")->expected(2)->capture_default_str();
  sub->add_option("--v0-range", args->v0_range, "belt speed range LO HI")->expected(2)->capture_default_str();
  sub->add_option("--cells", args->cells, "grid cells N_A N_V (2..4000 each)")->expected(2)->capture_default_str()
      ->check(integer_option());
  sub->add_option("--boundary-points", args->boundary_points, "a_T values where boundaries are traced (0 = off)")
      ->capture_default_str()
      ->check(integer_option());
  sub->add_flag("--no-area", args->no_area, "skip the unstable-area quadrature");
  sub->add_option("--name", args->name, "scene name, i.e. results sub-directory (default map-<law>)");
  add_output_flags(*sub, args->output, {"write results (map.csv, boundaries.csv, map.png, result.json) to OUT/<name>/"});
  FlagKeys flags = law_and_waveform_flags();
  flags.insert(flags.end(), {{"map.a_T_range", "--a-T-range"},
                             {"map.v0_range", "--v0-range"},
                             {"map.cells", "--cells"},
                             {"map.boundary_points", "--boundary-points"},
                             {"scene.name", "--name"}});
  return {sub, with_flags(flags, [args] {
            app::Scene scene = app::default_scene(args->name.empty() ? "map-" + args->law.law : args->name);
            scene.title = "Stability map, law " + args->law.law;
            apply_law_options(scene, args->law);
            apply_waveform_options(scene, args->waveform);
            app::MapSpec spec;
            spec.a_T_range = {args->a_T_range[0], args->a_T_range[1]};
            spec.v0_range = {args->v0_range[0], args->v0_range[1]};
            spec.cells = {args->cells[0], args->cells[1]};
            spec.boundary_points = args->boundary_points;
            spec.area = !args->no_area;
            scene.map = spec;
            scene.full_data = args->output.full_data;
            app::validate_scene(scene);
            const int status = execute_scene(scene, execute_options(args->output));
            if (args->output.out.empty()) std::cout << "(no files written: use --out DIR for map.csv, boundaries.csv, map.png)\n";
            return status;
          })};
}

}  // namespace quench::cli
