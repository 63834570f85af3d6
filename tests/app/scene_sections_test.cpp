// The section registry (app/scene_sections.hpp) through its one registered example,
// [damping_margin]: parsed from its key table, run by run_scene, reported in result.json and CSV,
// documented in docs/scene-reference.md.
#include <set>
#include <sstream>

#include <catch2/catch.hpp>

#include "app/run_scene.hpp"
#include "app/reports.hpp"
#include "app/scene_parse.hpp"
#include "app/scene_sections.hpp"
#include "app/input_tables.hpp"
#include "app_test_util.hpp"
#include "quench/model/friction.hpp"
#include "quench/averaging/stability.hpp"
#include "tolerances.hpp"

using namespace quench;
using namespace quench::app;
using quench::app::test::read_file;
using quench::app::test::scene_parse_error;
using quench::app::test::TempDir;

namespace {

const std::string margin_scene = R"([system]
zeta = 0.01
F = 1.5

[[waveform]]
shape = "square"
label = "square"

[damping_margin]
at = [[0.0, 0.05], [0.0, 0.3], [0.08, 0.05], [0.3, 0.05]]
)";

}  // namespace

TEST_CASE("app: [damping_margin] at a_T = 0 is the undithered law's own criterion", "[app][sections]") {
  const Scene scene = parse_scene_string(margin_scene, "margin.toml");
  REQUIRE(output_sections(scene) == std::vector<std::string>{"damping_margin"});
  const SceneResults r = run_scene(scene);
  const nlohmann::json rows = results_json(r)["outputs"]["damping_margin"];
  REQUIRE(rows.size() == 4);
  const auto law = make_friction_law(scene.friction.law, scene.friction.parameter_map());
  for (const auto& row : rows) {
    const double a_T = row["a_T"], v0 = row["v0"];
    if (a_T == 0.0) {
      // Without dither μ̄ = μ: ζ_c = −F μ'(v0)/2 straight from the law's derivative (eq. 20 with a_T = 0).
      CHECK(row["mu_bar"].get<double>() == Approx(law->mu_plus(v0)).epsilon(quench::test::exact_rel));
      CHECK(row["zeta_crit"].get<double>() == Approx(-0.5 * 1.5 * law->dmu_plus(v0)).epsilon(quench::test::exact_rel));
    }
    // The margin is half of the stability criterion D that StabilityProblem computes on its own.
    const StabilityProblem problem(*law, build_waveform(scene.waveforms[0]), scene.system, scene.stability);
    CHECK(row["margin"].get<double>() == Approx(0.5 * problem.damping(a_T, v0)).epsilon(quench::test::exact_rel).margin(1e-15));
    CHECK(row["stable"].get<bool>() == (problem.damping(a_T, v0) > 0.0));
  }
  // The settings a run used, from the same key table.
  CHECK(results_json(r)["inputs"]["damping_margin"]["at"] == "[[0.0, 0.05], [0.0, 0.3], [0.08, 0.05], [0.3, 0.05]]");
  // One CSV row per waveform and point.
  bool found = false;
  for (const auto& f : csv_files(r))
    if (f.name == "damping_margin.csv") {
      found = true;
      CHECK(std::count(f.content.begin(), f.content.end(), '\n') == 1 + 4);
    }
  CHECK(found);
}

TEST_CASE("app: a registered section's bad input names file, line and key", "[app][sections]") {
  TempDir dir;
  const std::string head = "[[waveform]]\nshape = \"sine\"\n\n[damping_margin]\n";
  const std::string unknown = scene_parse_error(dir, head + "att = [[0.1, 0.2]]\n");
  CHECK_THAT(unknown, Catch::Contains("scene.toml:5") && Catch::Contains("damping_margin.att") && Catch::Contains("at"));
  const std::string missing = scene_parse_error(dir, head);
  CHECK_THAT(missing, Catch::Contains("scene.toml:4") && Catch::Contains("damping_margin.at") && Catch::Contains("missing"));
  const std::string bad = scene_parse_error(dir, head + "at = [[0.1, -0.2]]\n");
  CHECK_THAT(bad, Catch::Contains("scene.toml:5") && Catch::Contains("v0 > 0"));
  const std::string wrong_type = scene_parse_error(dir, head + "at = 0.1\n");
  CHECK_THAT(wrong_type, Catch::Contains("damping_margin.at") && Catch::Contains("expected an array"));
}

TEST_CASE("app: docs/scene-reference.md is what the key tables generate", "[app][sections]") {
  // Regenerate with: ./build/quench scene-reference > docs/scene-reference.md
  CHECK(read_file(std::filesystem::path(QUENCH_SOURCE_DIR) / "docs" / "scene-reference.md") == scene_reference_markdown());
  for (const auto& m : section_modules()) {
    CHECK(find_section_module(m.name) == &m);
    CHECK_FALSE(m.summary.empty());
    REQUIRE_FALSE(m.tables.empty());
    CHECK(m.tables.front().path == m.name);
    for (const auto& t : m.tables)
      for (const auto& k : t.keys) {
        INFO(t.path << "." << k.name);
        CHECK_FALSE(k.doc.empty());
        CHECK_FALSE(k.type.empty());
        CHECK_FALSE(k.default_value.empty());
      }
  }
}

namespace {

/// The names after "(valid: " in an unknown-key message.
std::set<std::string> valid_names(const std::string& message) {
  const auto at = message.find("(valid: ");
  if (at == std::string::npos) return {};
  const auto end = message.find(')', at);
  std::set<std::string> names;
  std::stringstream list(message.substr(at + 8, end - at - 8));
  for (std::string name; std::getline(list, name, ',');) names.insert(name.substr(name.find_first_not_of(' ')));
  return names;
}

/// Every table the scene reference documents, as (TOML header, key names, the [friction] law).
struct DocumentedTable {
  std::string header, law;
  std::set<std::string> keys;
};
std::vector<DocumentedTable> documented_tables() {
  std::vector<TableDoc> docs;
  for (const auto& t : input_tables()) docs.insert(docs.end(), t.tables.begin(), t.tables.end());
  for (const auto& m : section_modules()) docs.insert(docs.end(), m.tables.begin(), m.tables.end());
  std::vector<DocumentedTable> out;
  for (const auto& d : docs) {
    DocumentedTable t{"[" + d.path + "]", "", {}};
    for (const auto& k : d.keys) t.keys.insert(k.name);
    if (d.path == "friction") t.law = d.summary.substr(7, d.summary.find('"', 7) - 7);  // summary: law = "name": ...
    out.push_back(t);
  }
  return out;
}

}  // namespace

TEST_CASE("app: the scene reference lists exactly the keys the parser accepts, table by table", "[app][sections]") {
  // For each documented table, a scene with one unknown key in it: the parser must refuse that key
  // and name as valid exactly the keys the reference documents, so a key cannot be accepted without
  // being documented, nor documented without being accepted.
  TempDir dir;
  const auto tables = documented_tables();
  CHECK(tables.size() >= 34);  // 6 input tables (2 friction laws), 12 sections, 16 sub-tables
  for (const auto& t : tables) {
    INFO(t.header << (t.law.empty() ? "" : " law " + t.law));
    std::string text = t.header + "\n";
    if (!t.law.empty()) text += "law = \"" + t.law + "\"\n";
    if (t.header == "[[waveform]]") text += "shape = \"sine\"\n";
    text += "zz_not_a_key = 1\n";
    const std::string message = scene_parse_error(dir, text);
    CHECK_THAT(message, Catch::Contains("zz_not_a_key") && Catch::Contains("unknown key"));
    CHECK(valid_names(message) == t.keys);
  }
}

TEST_CASE("app: every registered section runs end to end from its example", "[app][sections]") {
  // Parse, run, result.json, CSV, a file:line:key error and the reference, for each module.
  TempDir dir;
  const std::string reference = scene_reference_markdown();
  for (const auto& m : section_modules()) {
    INFO("[" << m.name << "]");
    const std::string head = "[[waveform]]\nshape = \"sine\"\nlabel = \"sine\"\n\n";
    const Scene scene = parse_scene_string(head + m.example, "example.toml");
    CHECK(output_sections(scene) == std::vector<std::string>{m.name});
    const SceneResults r = run_scene(scene);
    const nlohmann::json j = results_json(r);
    CHECK(j["inputs"].contains(m.name));
    CHECK(j["outputs"].contains(m.name));
    std::vector<OutputFile> files;
    m.csv_files(r, files);
    for (const auto& f : files) {
      INFO(f.name);
      std::stringstream lines(f.content);
      std::string header, line;
      REQUIRE(std::getline(lines, header));
      const auto columns = std::count(header.begin(), header.end(), ',');
      while (std::getline(lines, line)) CHECK(std::count(line.begin(), line.end(), ',') == columns);
      CHECK(f.content.find("nan") == std::string::npos);
    }
    CHECK(reference.find("\n## [" + m.name + "]\n") != std::string::npos);
    // The example's own table with one key too many: refused at its file, line and key.
    const std::string bad = head + "[" + m.name + "]\nzz_not_a_key = 1\n";
    CHECK_THAT(scene_parse_error(dir, bad), Catch::Contains("scene.toml:6") && Catch::Contains(m.name + ".zz_not_a_key"));
  }
}
