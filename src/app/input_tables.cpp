#include "app/input_tables.hpp"

#include <filesystem>

#include "app/sampled_data.hpp"

namespace quench::app {

namespace {

KeyTable<Scene> scene_keys() {
  using S = Scene;
  return {defaulting_to(scene_key<S>("name", [](S& s) -> auto& { return s.name; }, "results go to <out>/<name>/",
                                     checked_by_validation("a plain directory name: letters, digits, - _ .")),
                        "(the file's stem)"),
          scene_key<S>("title", [](S& s) -> auto& { return s.title; }, "title of the plots and the console summary"),
          scene_key<S>("full_data", [](S& s) -> auto& { return s.full_data; },
                       "every row and digit in the data files (default: the resolution the plots need)")};
}

KeyTable<SystemParams> system_keys() {
  using S = SystemParams;
  return {scene_key<S>("zeta", [](S& s) -> auto& { return s.zeta; }, "damping ratio zeta of (1)", checked_by_validation(">= 0")),
          scene_key<S>("F", [](S& s) -> auto& { return s.F; }, "normal-load factor F of (1) (friction force F mu)",
                       checked_by_validation("> 0"))};
}

KeyTable<AveragingOptions> averaging_keys() {
  using A = AveragingOptions;
  return {scene_key<A>("method", [](A& a) -> auto& { return a.method; },
                       "automatic: closed forms or the structured panel kernel where the law has one; quadrature: always GSL QAG"),
          scene_key<A>("rel_tol", [](A& a) -> auto& { return a.quadrature.rel_tol; },
                       "relative tolerance of the general quadrature kernel", checked_by_validation("in [0, 1)")),
          scene_key<A>("panel_nodes", [](A& a) -> auto& { return a.panel_nodes; },
                       "Gauss-Legendre nodes per panel of the decreasing law's structured kernel",
                       checked_by_validation("in [2, 64]"))};
}

KeyTable<StabilityOptions> stability_keys() {
  using S = StabilityOptions;
  return {scene_key<S>("scan_points", [](S& s) -> auto& { return s.scan_points; },
                       "scan nodes per continuous piece when locating sign changes of D", checked_by_validation("in [8, 100000]")),
          scene_key<S>("area_rel_tol", [](S& s) -> auto& { return s.area_rel_tol; },
                       "relative tolerance of the unstable-area quadrature over a_T", checked_by_validation("in (0, 1)"))};
}

KeyTable<WaveformSpec> waveform_keys() {
  using W = WaveformSpec;
  const auto column = [](const std::string& name, const std::string& doc, const std::string& bounds, int W::*member) {
    return read_elsewhere(custom_key<W>(name, "integer", doc, bounds, {}, [member](const W& w) { return std::to_string(w.*member); }));
  };
  return {scene_key<W>("label", [](W& w) -> auto& { return w.label; }, "name in results and plots (default: from the shape)",
                       checked_by_validation("unique, not empty")),
          required(scene_key<W>("shape", [](W& w) -> auto& { return w.shape; }, "the waveform's kind"),
                   "every [[waveform]] needs shape = " + enum_choices<ShapeKeyword>()),
          scene_key<W>("normalisation", [](W& w) -> auto& { return w.normalisation; }, "scaled to unit peak or unit rms"),
          scene_key<W>("b", [](W& w) -> auto& { return w.b; }, "fourier: the sine coefficients b_1, b_3, b_5, ...",
                       checked_by_validation("shape = \"fourier\"; at least one")),
          scene_key<W>("harmonics", [](W& w) -> auto& { return w.harmonics; }, "square_series: K harmonics b_k = 4/(pi k)",
                       checked_by_validation("shape = \"square_series\"; in [1, 100000]")),
          scene_key<W>("samples", [](W& w) -> auto& { return w.samples; }, "sampled: the values, equally spaced in time",
                       checked_by_validation("shape = \"sampled\"; exclusive with file")),
          read_elsewhere(custom_key<W>("file", "string", "sampled: a data file of the values (relative to the scene)",
                                       "shape = \"sampled\"; exclusive with samples", {},
                                       [](const W& w) { return "\"" + w.file + "\""; })),
          column("column", "sampled: 1-based value column of file (default 2 in a file of 2+ columns)", ">= 1", &W::column),
          column("time_column", "sampled: 1-based time column of file, checked for equal steps (0 = none)", ">= 0", &W::time_column),
          scene_key<W>("span", [](W& w) -> auto& { return w.span; }, "sampled: the samples cover half a period [0, pi] or a period"),
          scene_key<W>("symmetrize", [](W& w) -> auto& { return w.symmetrize; },
                       "sampled: enforce the symmetries of assumptions 3-4 instead of checking them")};
}

/// The keys of `shape` beyond label, shape and normalisation.
std::vector<std::string> shape_keys(ShapeKeyword shape) {
  switch (shape) {
    case ShapeKeyword::fourier: return {"b"};
    case ShapeKeyword::square_series: return {"harmonics"};
    case ShapeKeyword::sampled: return {"samples", "file", "column", "time_column", "span", "symmetrize"};
    default: return {};
  }
}

void load_samples(const Section& sec, WaveformSpec& w) {
  std::optional<int> column, time_column;
  if (auto c = sec.integer("column")) {
    if (*c < 1) sec.fail("column", "columns are numbered from 1, got " + std::to_string(*c));
    column = *c;
  }
  if (auto c = sec.integer("time_column")) {
    if (*c < 0) sec.fail("time_column", "columns are numbered from 1 (0 = no time column), got " + std::to_string(*c));
    if (column && *c == *column) sec.fail("time_column", "is the value column too (column = " + std::to_string(*c) + ")");
    time_column = *c;
  }
  const bool inline_samples = sec.has("samples");
  if (inline_samples == sec.has("file")) sec.fail(inline_samples ? "file" : "samples", "give exactly one of samples = [...] or file = \"...\"");
  if (inline_samples) {
    for (const char* k : {"column", "time_column"})
      if (sec.has(k)) sec.fail(k, "only applies with file = \"...\"");
    return;
  }
  w.file = *sec.string("file");
  const std::filesystem::path dir = std::filesystem::path(sec.scene().file).parent_path();
  const std::filesystem::path p = std::filesystem::path(w.file).is_absolute() ? std::filesystem::path(w.file) : dir / w.file;
  try {
    SampledFile data = read_sampled_file(p, column, time_column);
    w.samples = std::move(data.values);
    w.column = data.column;
    w.time_column = data.time_column;
  } catch (const std::runtime_error& e) {
    sec.fail("file", e.what());
  }
}

void waveform_check(const Section& sec, WaveformSpec& w) {
  for (ShapeKeyword other : {ShapeKeyword::fourier, ShapeKeyword::square_series, ShapeKeyword::sampled})
    if (other != w.shape)
      for (const auto& k : shape_keys(other))
        if (sec.has(k)) sec.fail(k, "only applies with shape = \"" + std::string(to_string(other)) + "\"");
  if (sec.has("label") && w.label.empty()) sec.fail("label", "must not be empty (omit it for the default)");
  if (w.shape == ShapeKeyword::fourier && !sec.has("b")) sec.fail("b", "missing: a fourier waveform needs b = [b_1, b_3, b_5, ...]");
  if (w.shape == ShapeKeyword::square_series && !sec.has("harmonics"))
    sec.fail("harmonics", "missing: a square_series waveform needs harmonics = K");
  if (w.shape == ShapeKeyword::sampled) load_samples(sec, w);
}

void parse_waveforms(const toml::table& root, Scene& scene) {
  const toml::node* n = root.get("waveform");
  if (!n) return;
  const toml::array* arr = n->as_array();
  if (!arr || !arr->is_array_of_tables())
    throw SceneError(scene.where("waveform"), "waveform", "expected [[waveform]] tables, got " + type_name(*n));
  for (std::size_t i = 0; i < arr->size(); ++i) {
    WaveformSpec w;
    read_keys(Section(*arr->get(i)->as_table(), "waveform[" + std::to_string(i + 1) + "]", scene), waveform_keys(), w,
              TableCheck<WaveformSpec>(waveform_check));
    scene.waveforms.push_back(std::move(w));
  }
}

/// [friction]: `law` picks the registered law, whose parameters are the other keys.
void parse_friction(const toml::table& root, Scene& scene) {
  const toml::table* t = sub_table(root, "friction", scene);
  if (!t) return;
  Section s(*t, "friction", scene);
  if (auto law = s.string("law")) scene.friction.law = *law;
  std::vector<std::string> valid{"law"};
  std::vector<std::string> names;
  for (const auto& info : friction_laws()) {
    names.push_back(info.name);
    if (info.name == scene.friction.law)
      for (const auto& p : info.defaults) valid.push_back(p.name);
  }
  if (std::find(names.begin(), names.end(), scene.friction.law) == names.end())
    s.fail("law", unknown_name_message("friction law", scene.friction.law, names));
  s.allow(valid);
  scene.friction.parameters.clear();
  for (std::size_t i = 1; i < valid.size(); ++i)
    if (auto x = s.number(valid[i])) scene.friction.parameters.push_back({valid[i], *x, ""});
}

std::vector<TableDoc> friction_docs() {
  std::vector<TableDoc> docs;
  for (const auto& law : friction_laws()) {
    TableDoc f{"friction", "law = \"" + law.name + "\": " + law.doc + ".", {}};
    f.keys.push_back({"law", "string: a registered law", "\"stribeck\"", "", "the friction law (registry: friction_registry.cpp)"});
    for (const auto& p : law.defaults) f.keys.push_back({p.name, "number", toml_number(p.value), "", p.doc});
    docs.push_back(std::move(f));
  }
  return docs;
}

/// A table [name] read by `keys` into `member(scene)`.
template <class Spec, class Member>
InputTable keyed_table(const std::string& name, const std::string& summary, KeyTable<Spec> keys, Member member) {
  const Scene defaults = default_scene("reference");
  InputTable t{name, table_docs(name, summary, keys, member(const_cast<Scene&>(defaults))), {}};
  t.parse = [name, keys, member](const toml::table& root, Scene& scene) {
    if (const toml::table* table = sub_table(root, name, scene)) read_keys(Section(*table, name, scene), keys, member(scene));
  };
  return t;
}

std::vector<InputTable> make_input_tables() {
  std::vector<InputTable> tables;
  tables.push_back(keyed_table("scene", "The scene itself: its name, title and data resolution.", scene_keys(),
                               [](Scene& s) -> Scene& { return s; }));
  tables.push_back(keyed_table("system", "The mechanical system of (1): damping and normal load.", system_keys(),
                               [](Scene& s) -> auto& { return s.system; }));
  tables.push_back({"friction", friction_docs(), parse_friction});
  tables.push_back({"waveform",
                    table_docs("[waveform]",
                               "One dither waveform g (repeat the table for more); the keys after normalisation apply to "
                               "their shape only.",
                               waveform_keys()),
                    parse_waveforms});
  tables.push_back(keyed_table("averaging", "How the effective friction is computed.", averaging_keys(),
                               [](Scene& s) -> auto& { return s.averaging; }));
  tables.push_back(keyed_table("stability", "Boundary search and area of the unstable region.", stability_keys(),
                               [](Scene& s) -> auto& { return s.stability; }));
  return tables;
}

}  // namespace

const std::vector<InputTable>& input_tables() {
  static const std::vector<InputTable> tables = make_input_tables();
  return tables;
}

}  // namespace quench::app
