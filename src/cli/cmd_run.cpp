#include <memory>

#include "commands.hpp"

namespace quench::cli {

namespace {
struct RunArgs {
  std::string scene;
  OutputFlags output;
};
}  // namespace

Command add_run_command(CLI::App& parent) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* sub = parent.add_subcommand("run", "Run a scene: compute every output section it has and write results.");
  sub->add_option("scene", args->scene, "scene file (default: problems/default.toml)")->check(CLI::ExistingFile);
  add_output_flags(*sub, args->output,
                   {"parent directory of the results (default: results/ beside the scene's problems/ directory); "
                    "results go to OUT/<scene name>/"});
  return {sub, [args] {
            const std::filesystem::path file =
                args->scene.empty() ? default_root() / "problems" / "default.toml" : std::filesystem::path(args->scene);
            app::Scene scene = app::parse_scene_file(file);
            if (args->output.full_data) scene.full_data = true;
            return execute_scene(scene, execute_options(args->output, default_results_parent(file)));
          }};
}

}  // namespace quench::cli
