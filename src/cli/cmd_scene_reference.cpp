// `quench scene-reference`: the generated reference of the registered sections' keys
// (docs/scene-reference.md is this output; a test keeps the two equal).
#include <iostream>

#include "app/scene_sections.hpp"
#include "commands.hpp"

namespace quench::cli {

Command add_scene_reference_command(CLI::App& parent) {
  CLI::App* sub = parent.add_subcommand(
      "scene-reference", "Print the scene reference (Markdown) of the registered sections: every key, its type, default and range.");
  return {sub, [] {
            std::cout << app::scene_reference_markdown();
            return 0;
          }};
}

}  // namespace quench::cli
