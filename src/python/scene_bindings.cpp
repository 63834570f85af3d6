// quench.run_scene: the whole program from Python. A scene file or a dict of its tables is parsed
// and run as `quench run` does, and its results come back as Python objects: result.json's
// structure as dicts and lists, every CSV table as a dict of NumPy columns (and as a pandas
// DataFrame when pandas is installed). write=True also writes results/<scene>/ as the CLI does.
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <dlfcn.h>
#include <toml++/toml.h>

#include "app/reports.hpp"
#include "app/results_folder.hpp"
#include "app/run_scene.hpp"
#include "app/scene_parse.hpp"
#include "bindings.hpp"

namespace quench::python {

namespace {

namespace fs = std::filesystem;

py::object from_json(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<long long>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<unsigned long long>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& x : j) l.append(from_json(x));
      return l;
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = from_json(v);
      return d;
    }
    default: return py::none();
  }
}

void insert_toml(toml::table& t, const std::string& key, const py::handle& v);

toml::array to_toml_array(const py::handle& seq) {
  toml::array a;
  for (const py::handle& x : seq) {
    if (py::isinstance<py::dict>(x)) {
      toml::table t;
      for (const auto& [k, v] : x.cast<py::dict>()) insert_toml(t, py::str(k), v);
      a.push_back(std::move(t));
    } else if (py::isinstance<py::bool_>(x)) a.push_back(x.cast<bool>());
    else if (py::isinstance<py::int_>(x)) a.push_back(x.cast<long long>());
    else if (py::isinstance<py::float_>(x)) a.push_back(x.cast<double>());
    else if (py::isinstance<py::str>(x)) a.push_back(x.cast<std::string>());
    else if (py::isinstance<py::list>(x) || py::isinstance<py::tuple>(x)) a.push_back(to_toml_array(x));
    else throw InputError("scene", "a scene dict holds tables, lists, strings, numbers and booleans, got " +
                                       std::string(py::str(py::type::of(x))));
  }
  return a;
}

void insert_toml(toml::table& t, const std::string& key, const py::handle& v) {
  if (py::isinstance<py::dict>(v)) {
    toml::table sub;
    for (const auto& [k, x] : v.cast<py::dict>()) insert_toml(sub, py::str(k), x);
    t.insert_or_assign(key, std::move(sub));
  } else if (py::isinstance<py::bool_>(v)) t.insert_or_assign(key, v.cast<bool>());
  else if (py::isinstance<py::int_>(v)) t.insert_or_assign(key, v.cast<long long>());
  else if (py::isinstance<py::float_>(v)) t.insert_or_assign(key, v.cast<double>());
  else if (py::isinstance<py::str>(v)) t.insert_or_assign(key, v.cast<std::string>());
  else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    toml::array a = to_toml_array(v);
    // a list of dicts is an array of tables ([[waveform]]); TOML writes those in [[...]] form
    t.insert_or_assign(key, std::move(a));
  } else
    throw InputError(key, "a scene dict holds tables, lists, strings, numbers and booleans, got " +
                              std::string(py::str(py::type::of(v))));
}

/// Where a relative scene path not found from the working directory is looked up: QUENCH_HOME,
/// the folder two levels above this module (build/python/quench*.so in a checkout), and the
/// source tree the module was built from.
std::vector<fs::path> project_roots() {
  std::vector<fs::path> roots;
  if (const char* home = std::getenv("QUENCH_HOME"); home != nullptr && *home != '\0') roots.emplace_back(home);
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&project_roots), &info) != 0 && info.dli_fname != nullptr)
    roots.push_back(fs::path(info.dli_fname).parent_path().parent_path().parent_path());
#ifdef QUENCH_PROJECT_DIR
  roots.emplace_back(QUENCH_PROJECT_DIR);
#endif
  return roots;
}

app::Scene parse(const py::object& scene) {
  if (py::isinstance<py::dict>(scene)) {
    toml::table t;
    for (const auto& [k, v] : scene.cast<py::dict>()) insert_toml(t, py::str(k), v);
    std::ostringstream text;
    text << t;
    return app::parse_scene_string(text.str(), "scene.toml");
  }
  fs::path path = py::str(py::module_::import("os").attr("fspath")(scene)).cast<std::string>();
  if (path.is_relative() && !fs::exists(path))
    for (const fs::path& root : project_roots())
      if (fs::exists(root / path)) {
        path = root / path;
        break;
      }
  return app::parse_scene_file(path);
}

/// One CSV as {column: NumPy float64 array, or a list of strings for a text column}.
py::dict csv_columns(const std::string& content) {
  std::istringstream in(content);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream header(line); std::getline(header, line, ',');) names.push_back(line);
  std::vector<std::vector<std::string>> cells(names.size());
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream row(line);
    std::string cell;
    for (std::size_t c = 0; c < names.size(); ++c) cells[c].push_back(std::getline(row, cell, ',') ? cell : "");
  }
  py::dict out;
  for (std::size_t c = 0; c < names.size(); ++c) {
    std::vector<double> numbers;
    bool numeric = true;
    for (const std::string& s : cells[c]) {
      if (s.empty()) {
        numbers.push_back(std::nan(""));  // an absent value (a field the row has not)
        continue;
      }
      char* end = nullptr;
      const double x = std::strtod(s.c_str(), &end);
      if (end == s.c_str() || *end != '\0') {
        numeric = false;
        break;
      }
      numbers.push_back(x);
    }
    if (numeric) out[py::str(names[c])] = to_array(numbers);
    else out[py::str(names[c])] = py::cast(cells[c]);
  }
  return out;
}

py::dict run_scene_py(const py::object& scene, bool write, const std::optional<std::string>& out, bool plots) {
  const app::Scene s = parse(scene);
  studies::RunContext ctx;
  // Ctrl-C: Python's handlers run at every progress tick of the run's loops (on this thread).
  ctx.progress = [](const std::string&) -> ProgressCallback { return check_signals_on_progress; };
  const app::SceneResults r = app::run_scene(s, ctx);
  py::dict result = from_json(app::results_json(r)).cast<py::dict>();
  py::dict tables;
  for (const app::OutputFile& f : app::csv_files(r)) tables[py::str(fs::path(f.name).stem().string())] = csv_columns(f.content);
  result["tables"] = tables;
  try {
    const py::object pandas = py::module_::import("pandas");
    py::dict frames;
    for (const auto& [name, columns] : tables) frames[name] = pandas.attr("DataFrame")(columns);
    result["frames"] = frames;
  } catch (const py::error_already_set& e) {
    if (!e.matches(PyExc_ImportError)) throw;  // pandas is optional
  }
  if (write) {
    const fs::path parent = out ? fs::path(*out) : fs::path("results");
    app::check_results_destination(parent / s.name);
    const app::WriteReport report = app::write_results(r, parent / s.name, {plots});
    result["written"] = py::str(report.directory.string());
  }
  return result;
}

}  // namespace

void bind_scene(py::module_& m) {
  m.def("run_scene", &run_scene_py, py::arg("scene"), py::kw_only(), py::arg("write") = true,
        py::arg("out") = py::none(), py::arg("plots") = true,
        "Runs a scene as `quench run` does. `scene`: a path to a TOML scene (relative paths are also looked "
        "up in the project this module was built in) or a dict of its tables ({'friction': {'law': "
        "'decreasing'}, 'waveform': [{'shape': 'sine'}], 'map': {...}}). Returns result.json's structure as "
        "dicts and lists, plus 'tables' (every CSV as {column: NumPy array, or a list for text columns}) and, "
        "when pandas is installed, 'frames' (the same as DataFrames). write=False skips results/; otherwise "
        "the results go to OUT/<scene name>/ (OUT defaults to ./results) and 'written' says where. A bad "
        "scene raises quench.InputError whose key is the scene key and whose message names file and line.");
}

}  // namespace quench::python
