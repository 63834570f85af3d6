#include <iostream>
#include <memory>

#include "app/scene_sections.hpp"
#include "commands.hpp"

namespace quench::cli {

Command add_check_command(CLI::App& parent) {
  auto file = std::make_shared<std::string>();
  CLI::App* sub = parent.add_subcommand("check", "Parse and validate a scene without computing anything.");
  sub->add_option("scene", *file, "scene file")->required()->check(CLI::ExistingFile);
  return {sub, [file] {
            const app::Scene scene = app::parse_scene_file(*file);
            std::cout << *file << ": ok: scene '" << scene.name << "', law " << scene.friction.law << ", "
                      << scene.waveforms.size() << " waveform(s) (";
            for (std::size_t i = 0; i < scene.waveforms.size(); ++i)
              std::cout << (i ? ", " : "") << scene.waveforms[i].label;
            std::cout << "); outputs: ";
            const auto sections = app::output_sections(scene);
            for (std::size_t i = 0; i < sections.size(); ++i) std::cout << (i ? ", " : "") << sections[i];
            std::cout << "\n";
            return 0;
          }};
}

}  // namespace quench::cli
