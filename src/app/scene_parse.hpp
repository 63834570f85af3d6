#pragma once
// Scenes from TOML files: the app reads the text (toml++), fills the studies layer's plain scene
// structs (quench/studies/scene.hpp) and validates them there. App code names the studies
// layer's types and jobs unqualified through the using-declarations of studies_names.hpp.
#include <filesystem>
#include <string>

#include "app/studies_names.hpp"

namespace quench::app {

/// Reads, parses and validates a scene file. Throws SceneError (file:line:key) for anything wrong.
Scene parse_scene_file(const std::filesystem::path& path);
/// Same from TOML text; `file` names it in messages and anchors relative data paths.
Scene parse_scene_string(const std::string& toml_text, const std::filesystem::path& file);

}  // namespace quench::app
