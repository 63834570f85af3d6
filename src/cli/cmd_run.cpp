#include <memory>

#include "commands.hpp"

namespace quench::cli {

namespace {
struct RunArgs {
  std::string scene;
  std::string out;
  bool no_plots = false;
  bool full_data = false;
  bool yes = false;
  bool quiet = false;
};
}  // namespace

Command add_run_command(CLI::App& parent) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* sub = parent.add_subcommand("run", "Run a scene: compute every output section it has and write results.");
  sub->add_option("scene", args->scene, "scene file (default: problems/default.toml)")->check(CLI::ExistingFile);
  sub->add_option("--out", args->out,
                  "parent directory of the results (default: results/ beside the scene's problems/ directory); "
                  "results go to OUT/<scene name>/");
  sub->add_flag("--no-plots", args->no_plots, "write data and .gp scripts but do not run gnuplot");
  sub->add_flag("--full-data", args->full_data,
                "write every row and digit of the data files (as [scene] full_data = true); by default long "
                "series and maps are written at the resolution their plot needs");
  add_yes_flag(*sub, args->yes);
  add_quiet_flag(*sub, args->quiet);
  return {sub, [args] {
            const std::filesystem::path file =
                args->scene.empty() ? default_root() / "problems" / "default.toml" : std::filesystem::path(args->scene);
            app::Scene scene = app::parse_scene_file(file);
            if (args->full_data) scene.full_data = true;
            ExecuteOptions options;
            options.out_parent = args->out.empty() ? default_results_parent(file) : std::filesystem::path(args->out);
            options.plots = !args->no_plots;
            options.yes = args->yes;
            options.quiet = args->quiet;
            return execute_scene(scene, options);
          }};
}

}  // namespace quench::cli
