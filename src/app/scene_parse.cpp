// TOML → Scene: the input tables and every registered section read through their key tables
// (types, unknown keys, file positions). Value checks are in validate_scene.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <toml++/toml.h>

#include "app/input_tables.hpp"
#include "app/scene_parse.hpp"
#include "app/scene_section.hpp"
#include "app/scene_sections.hpp"

namespace quench::app {

namespace {

std::string leading_comments(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) {
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos) {
      if (!out.empty()) break;
      continue;
    }
    if (line[b] != '#') break;
    std::string c = line.substr(b + 1);
    if (!c.empty() && c.front() == ' ') c.erase(0, 1);
    while (!c.empty() && (c.back() == '\r' || c.back() == ' ')) c.pop_back();
    out += c + "\n";
  }
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

}  // namespace

Scene parse_scene_string(const std::string& text, const std::filesystem::path& file) {
  Scene scene = default_scene(file.stem().string());
  scene.file = file.string();
  scene.description = leading_comments(text);

  toml::table root;
  try {
    root = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw SceneError({scene.file, line_of(e.source())}, "", "TOML syntax error: " + std::string(e.description()));
  }

  std::vector<std::string> sections;
  for (const auto& t : input_tables()) sections.push_back(t.name);
  for (const auto& m : section_modules()) sections.push_back(m.name);
  for (auto&& [k, v] : root) {
    const std::string name = key_text(k.str());
    scene.lines[name] = line_of(k.source());
    if (std::find(sections.begin(), sections.end(), name) == sections.end())
      throw SceneError(scene.where(name), name, unknown_name_message("section", name, sections));
  }
  for (const auto& t : input_tables()) t.parse(root, scene);
  for (const auto& m : section_modules())
    if (auto t = sub_table(root, m.name, scene)) m.parse(Section(*t, m.name, scene), scene);
  if (output_sections(scene).empty()) {
    std::string names;
    for (const auto& m : section_modules()) names += (names.empty() ? "[" : ", [") + m.name + "]";
    throw SceneError({scene.file, 0}, "", "the scene asks for nothing: add at least one of " + names);
  }

  validate_scene(scene);
  return scene;
}

Scene parse_scene_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError({path.string(), 0}, "", "cannot open scene file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_scene_string(buffer.str(), path);
}

}  // namespace quench::app
