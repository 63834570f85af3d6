#pragma once
// Registered output sections: a section written as one module — its spec, its key table
// (scene_keys.hpp), its job and its report in one file under src/app/sections/ — and one line in
// scene_sections.cpp. The parser, run_scene, the report writers, result.json and the generated
// scene reference all go through this table, so nothing else changes when a section is added
// (docs/extending.md walks through one). The job calls the library or the studies layer; the
// module only formats what they return.
#include <any>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/run_scene.hpp"
#include "app/reports.hpp"
#include "app/scene_keys.hpp"

namespace quench::app {

/// One output section, type-erased (make_section builds it from typed functions).
struct SectionModule {
  std::string name;     ///< the TOML table, e.g. "damping_margin"
  std::string summary;  ///< one sentence for the scene reference: what it computes
  std::vector<KeyDoc> keys;
  /// Reads the section's table into its spec; SceneErrors at file:line:key for anything wrong.
  std::function<std::any(const Section&, const Scene&)> parse;
  /// Computes the section's output (library calls only; no I/O).
  std::function<std::any(const Scene&, const std::any& spec, const BuiltScene&)> run;
  std::function<nlohmann::json(const std::any& spec)> inputs_json;     ///< its settings in result.json
  std::function<nlohmann::json(const std::any& output)> outputs_json;  ///< its results in result.json
  std::function<void(const std::any& output, std::vector<OutputFile>&)> csv_files;
  std::function<void(const SceneResults&, const std::any& output, std::vector<PlotScript>&)> plot_scripts;
  std::function<std::string(const std::any& output)> console;  ///< its part of the console summary
};

/// The typed form of a section: Spec is its settings (a plain struct, defaults in its members),
/// Output what its job returns. Every function but `run` may be left empty.
template <class Spec, class Output>
struct TypedSection {
  std::string name, summary;
  KeyTable<Spec> keys;
  /// Checks that need more than one key or the scene (labels, lo < hi), after the keys are read.
  std::function<void(const Section&, const Scene&, Spec&)> check;
  std::function<Output(const Scene&, const Spec&, const BuiltScene&)> run;
  std::function<nlohmann::json(const Output&)> outputs_json;
  std::function<void(const Output&, std::vector<OutputFile>&)> csv_files;
  std::function<void(const SceneResults&, const Output&, std::vector<PlotScript>&)> plot_scripts;
  std::function<std::string(const Output&)> console;
};

template <class Spec, class Output>
SectionModule make_section(TypedSection<Spec, Output> t) {
  SectionModule m;
  m.name = t.name;
  m.summary = t.summary;
  m.keys = key_docs(t.keys);
  m.parse = [keys = t.keys, check = t.check](const Section& s, const Scene& scene) -> std::any {
    Spec spec;
    read_keys(s, keys, spec);
    if (check) check(s, scene, spec);
    return spec;
  };
  m.run = [run = t.run](const Scene& scene, const std::any& spec, const BuiltScene& built) -> std::any {
    return run(scene, std::any_cast<const Spec&>(spec), built);
  };
  m.inputs_json = [keys = t.keys](const std::any& spec) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [k, v] : key_values(keys, std::any_cast<const Spec&>(spec))) j[k] = v;
    return j;
  };
  if (t.outputs_json)
    m.outputs_json = [f = t.outputs_json](const std::any& out) { return f(std::any_cast<const Output&>(out)); };
  if (t.csv_files)
    m.csv_files = [f = t.csv_files](const std::any& out, std::vector<OutputFile>& files) {
      f(std::any_cast<const Output&>(out), files);
    };
  if (t.plot_scripts)
    m.plot_scripts = [f = t.plot_scripts](const SceneResults& r, const std::any& out, std::vector<PlotScript>& s) {
      f(r, std::any_cast<const Output&>(out), s);
    };
  if (t.console) m.console = [f = t.console](const std::any& out) { return f(std::any_cast<const Output&>(out)); };
  return m;
}

/// Every registered section, in registry order (the order they run and report in).
const std::vector<SectionModule>& section_modules();
/// The registered section called `name`, or nullptr.
const SectionModule* find_section_module(const std::string& name);

/// The scene reference (docs/scene-reference.md): every registered section's keys, with type,
/// default, allowed values and doc. `quench scene-reference` prints it; a test checks the
/// committed file is current.
std::string scene_reference_markdown();

}  // namespace quench::app
