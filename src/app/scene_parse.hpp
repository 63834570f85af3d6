#pragma once
// Scenes from TOML files: the app reads the text (toml++), fills the studies layer's plain scene
// structs (quench/studies/scene.hpp) and validates them there. The studies layer's names are the
// app's too (the using-directive below), so app code says Scene, run_optimize, ... unqualified.
#include <filesystem>
#include <string>

#include "quench/studies/scene.hpp"

namespace quench::app {

using namespace quench::studies;

/// Reads, parses and validates a scene file. Throws SceneError (file:line:key) for anything wrong.
Scene parse_scene_file(const std::filesystem::path& path);
/// Same from TOML text; `file` names it in messages and anchors relative data paths.
Scene parse_scene_string(const std::string& toml_text, const std::filesystem::path& file);

}  // namespace quench::app
