#pragma once
// The section registry: every output section of a scene is one module — its key table
// (scene_keys.hpp) with its sub-tables, where its spec and output live, its job (a studies-layer
// call), its place in the run order, its report (result.json, CSV, gnuplot, console), its cost
// estimate and its incomplete parts — in one file under src/app/sections/, plus one line in
// scene_sections.cpp. The parser, run_scene, the report writers, the cost estimate and the
// generated scene reference loop over this table and know no section by name
// (docs/extending.md walks through adding one).
#include <any>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cost_estimate.hpp"
#include "app/reports.hpp"
#include "app/run_scene.hpp"
#include "app/scene_keys.hpp"

namespace quench::app {

/// When a section runs: `evaluate` in registry order, then `after_designs` (a section that also
/// draws the waveforms the design sections found, as [map] draws [optimize]'s optimum).
enum class RunStage { evaluate, after_designs };

/// What a cost estimate knows besides the scene.
struct CostContext {
  unsigned threads = 1;  ///< worker threads the parallel parts run on
};

/// One output section, type-erased (make_section builds it from a TypedSection). Every function
/// is set; it does nothing when the section is absent from the scene or its results.
struct SectionModule {
  std::string name;     ///< the TOML table, e.g. "map"
  std::string summary;  ///< one sentence for the scene reference: what it computes and writes
  std::vector<TableDoc> tables;  ///< its table, then its sub-tables ([name.sub]), keys documented
  /// A small instance of the section's table(s) that runs in about a second beside one
  /// [[waveform]] labelled "sine": the registry's end-to-end test runs every module's example.
  std::string example;
  RunStage stage = RunStage::evaluate;
  /// The section computes something for a scene without [[waveform]] (it designs or simulates).
  bool works_without_waveforms = false;
  /// Reads the section's table into the scene; SceneErrors at file:line:key for anything wrong.
  std::function<void(const Section&, Scene&)> parse;
  std::function<bool(const Scene&)> present;
  /// Checks and resolves the section's spec against the scene (SceneError at its key).
  std::function<void(Scene&)> validate;
  /// Computes the section's output into the results (a studies-layer job; no I/O).
  std::function<void(const Scene&, BuiltScene&, SceneResults&, const RunContext&)> run;
  std::function<void(const Scene&, nlohmann::json& inputs)> inputs_json;           ///< sets inputs[name]
  std::function<void(const SceneResults&, nlohmann::json& outputs)> outputs_json;  ///< sets outputs[name]
  std::function<void(const SceneResults&, std::vector<OutputFile>&)> csv_files;
  std::function<void(const SceneResults&, std::vector<PlotScript>&)> plot_scripts;
  std::function<std::string(const SceneResults&)> console;  ///< its part of the console summary
  std::function<void(const Scene&, const CostContext&, CostEstimate&)> cost;
  std::function<void(const SceneResults&, Notices&)> incomplete;  ///< marks its incomplete parts
};

/// Where a section's spec lives in a Scene and its output in SceneResults.
template <class Spec, class Output>
struct SectionSlots {
  std::function<const Spec*(const Scene&)> spec;
  std::function<void(Scene&, Spec)> set_spec;
  std::function<const Output*(const SceneResults&)> output;
  std::function<void(SceneResults&, Output)> set_output;
};

/// The typed members of the built-in sections (scene.map, results.map): programs that build a
/// Scene in code set them directly.
template <class Spec, class Output>
SectionSlots<Spec, Output> member_slots(std::optional<Spec> Scene::*spec, std::optional<Output> SceneResults::*output) {
  return {[spec](const Scene& s) -> const Spec* { return (s.*spec) ? &*(s.*spec) : nullptr; },
          [spec](Scene& s, Spec v) { s.*spec = std::move(v); },
          [output](const SceneResults& r) -> const Output* { return (r.*output) ? &*(r.*output) : nullptr; },
          [output](SceneResults& r, Output v) { r.*output = std::move(v); }};
}

/// Generic slots (scene.registered, results.registered) for a section whose types only its own
/// module knows: adding it changes neither Scene nor SceneResults.
template <class Spec, class Output>
SectionSlots<Spec, Output> registered_slots(const std::string& name) {
  const auto find = [name](const auto& list) -> const std::any* {
    for (const auto& [n, value] : list)
      if (n == name) return &value;
    return nullptr;
  };
  return {[find](const Scene& s) -> const Spec* {
            const std::any* a = find(s.registered);
            return a ? std::any_cast<Spec>(a) : nullptr;
          },
          [name](Scene& s, Spec v) { s.registered.emplace_back(name, std::move(v)); },
          [find](const SceneResults& r) -> const Output* {
            const std::any* a = find(r.registered);
            return a ? std::any_cast<Output>(a) : nullptr;
          },
          [name](SceneResults& r, Output v) { r.registered.emplace_back(name, std::move(v)); }};
}

/// The typed form of a section: Spec is its settings (a plain struct, defaults in its members),
/// Output what its job returns. Every function but `run` may be left empty.
template <class Spec, class Output>
struct TypedSection {
  std::string name, summary;
  std::string example;  ///< SectionModule::example
  KeyTable<Spec> keys;
  TableCheck<Spec> check;  ///< checks over several keys, after they are read
  SectionSlots<Spec, Output> slots;
  RunStage stage = RunStage::evaluate;
  bool works_without_waveforms = false;  ///< SectionModule::works_without_waveforms
  /// Checks over the scene once every table is read (a studies-layer validator; may be empty).
  std::function<void(Scene&)> validate;
  std::function<Output(const Scene&, const Spec&, BuiltScene&, SceneResults&, const RunContext&)> run;
  /// Its settings in result.json (default: every key's TOML text, from the key table).
  std::function<nlohmann::json(const Spec&)> inputs_json;
  std::function<nlohmann::json(const Output&, const SceneResults&)> outputs_json;
  std::function<void(const Output&, const SceneResults&, std::vector<OutputFile>&)> csv_files;
  std::function<void(const Output&, const SceneResults&, std::vector<PlotScript>&)> plot_scripts;
  std::function<std::string(const Output&, const SceneResults&)> console;
  std::function<void(const Spec&, const Scene&, const CostContext&, CostEstimate&)> cost;
  std::function<void(const Output&, const SceneResults&, Notices&)> incomplete;
};

namespace detail {
/// An erased hook over the section's output: nothing when the results lack it or `f` is empty.
template <class Output, class F, class... Args>
auto on_output(const std::function<const Output*(const SceneResults&)>& output, F f) {
  return [output, f](const SceneResults& r, Args&... args) {
    if (!f) return;
    if (const Output* out = output(r)) f(*out, r, args...);
  };
}
}  // namespace detail

template <class Spec, class Output>
SectionModule make_section(TypedSection<Spec, Output> t) {
  SectionModule m;
  m.name = t.name;
  m.summary = t.summary;
  m.example = t.example;
  m.tables = table_docs(t.name, t.summary, t.keys);
  m.stage = t.stage;
  m.works_without_waveforms = t.works_without_waveforms;
  const SectionSlots<Spec, Output> slots = t.slots;
  m.parse = [keys = t.keys, check = t.check, slots](const Section& s, Scene& scene) {
    Spec spec;
    read_keys(s, keys, spec, check);
    slots.set_spec(scene, std::move(spec));
  };
  m.present = [slots](const Scene& s) { return slots.spec(s) != nullptr; };
  m.validate = [f = t.validate, slots](Scene& s) {
    if (f && slots.spec(s)) f(s);
  };
  m.run = [run = t.run, slots](const Scene& scene, BuiltScene& built, SceneResults& r, const RunContext& ctx) {
    if (const Spec* spec = slots.spec(scene)) slots.set_output(r, run(scene, *spec, built, r, ctx));
  };
  m.inputs_json = [name = t.name, keys = t.keys, f = t.inputs_json, slots](const Scene& s, nlohmann::json& inputs) {
    const Spec* spec = slots.spec(s);
    if (!spec) return;
    if (f) {
      inputs[name] = f(*spec);
      return;
    }
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [k, v] : key_values(keys, *spec)) j[k] = v;
    inputs[name] = j;
  };
  m.outputs_json = [name = t.name, f = t.outputs_json, slots](const SceneResults& r, nlohmann::json& outputs) {
    if (!f) return;
    if (const Output* out = slots.output(r)) outputs[name] = f(*out, r);
  };
  m.csv_files = detail::on_output<Output, decltype(t.csv_files), std::vector<OutputFile>>(slots.output, t.csv_files);
  m.plot_scripts = detail::on_output<Output, decltype(t.plot_scripts), std::vector<PlotScript>>(slots.output, t.plot_scripts);
  m.incomplete = detail::on_output<Output, decltype(t.incomplete), Notices>(slots.output, t.incomplete);
  m.console = [f = t.console, slots](const SceneResults& r) -> std::string {
    const Output* out = slots.output(r);
    return f && out ? f(*out, r) : std::string();
  };
  m.cost = [f = t.cost, slots](const Scene& s, const CostContext& ctx, CostEstimate& estimate) {
    if (const Spec* spec = slots.spec(s); spec && f) f(*spec, s, ctx, estimate);
  };
  return m;
}

/// Every registered section, in registry order (the order they are read, reported and, within a
/// RunStage, run in).
const std::vector<SectionModule>& section_modules();
/// The registered section called `name`, or nullptr.
const SectionModule* find_section_module(const std::string& name);
/// Names of the output sections a scene has, in registry order.
std::vector<std::string> output_sections(const Scene& scene);
/// Validates a scene (parsed, or built in code) before anything is computed: the input tables
/// (validate_scene_inputs), that it has a [[waveform]] unless a section it has works without
/// one, and every section it has through its module. SceneError at file:line:key.
void validate_scene(Scene& scene);

/// The scene reference (docs/scene-reference.md): every key of every table — the input tables,
/// each registered section and its sub-tables — with type, default, allowed values and doc.
/// `quench scene-reference` prints it; a test checks the committed file is current.
std::string scene_reference_markdown();

}  // namespace quench::app
