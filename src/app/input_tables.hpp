#pragma once
// The input tables of a scene — [scene], [system], [friction], [[waveform]], [averaging],
// [stability] — read through key tables like the output sections (scene_sections.hpp), which
// also document them. Their value rules are checked by validate_scene and the library's
// validate() (the key tables document them), so the messages are those checks'.
#include <functional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "app/scene_keys.hpp"

namespace quench::app {

/// One input table: its documentation and how it is read from the document's root.
struct InputTable {
  std::string name;              ///< "system", "waveform" (an array of tables [[waveform]])
  std::vector<TableDoc> tables;  ///< for the scene reference ([friction]: one per registered law)
  std::function<void(const toml::table& root, Scene&)> parse;  ///< reads it when present
};

/// The input tables, in the order they are read (before the output sections).
const std::vector<InputTable>& input_tables();

}  // namespace quench::app
