#include <iostream>
#include <memory>

#include "commands.hpp"

namespace quench::cli {

namespace {
struct MapArgs {
  LawOptions law;
  WaveformOptions waveform;
  std::vector<double> a_T_range{0.0, 1.0};
  std::vector<double> v0_range{0.0, 1.0};
  std::vector<int> cells{100, 100};
  int boundary_points = 100;
  bool no_area = false;
  std::string name;
  std::string out;
  bool no_plots = false;
  bool full_data = false;
  bool yes = false;
  bool quiet = false;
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
  sub->add_option("--out", args->out, "write results (map.csv, boundaries.csv, map.png, result.json) to OUT/<name>/");
  sub->add_flag("--no-plots", args->no_plots, "with --out: do not run gnuplot");
  sub->add_flag("--full-data", args->full_data, "with --out: write every cell of map.csv in round-trip form (as run --full-data)");
  add_yes_flag(*sub, args->yes);
  add_quiet_flag(*sub, args->quiet);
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
            scene.full_data = args->full_data;
            app::validate_scene(scene);
            ExecuteOptions options;
            options.plots = !args->no_plots;
            options.yes = args->yes;
            options.quiet = args->quiet;
            if (!args->out.empty()) options.out_parent = std::filesystem::path(args->out);
            const int status = execute_scene(scene, options);
            if (args->out.empty()) std::cout << "(no files written: use --out DIR for map.csv, boundaries.csv, map.png)\n";
            return status;
          })};
}

}  // namespace quench::cli
