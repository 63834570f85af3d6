// The section registry (app/scene_sections.hpp) through its one registered example,
// [damping_margin]: parsed from its key table, run by run_scene, reported in result.json and CSV,
// documented in docs/scene-reference.md.
#include <catch2/catch.hpp>

#include "app/run_scene.hpp"
#include "app/reports.hpp"
#include "app/scene_parse.hpp"
#include "app/scene_sections.hpp"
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
  REQUIRE(scene.output_sections() == std::vector<std::string>{"damping_margin"});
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
    for (const auto& k : m.keys) CHECK_FALSE(k.doc.empty());
  }
}
