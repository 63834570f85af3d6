// [optimize.robust] end to end: the scenarios resolved from the factors, the worst-case rows in
// result.json and robust.csv, the console table, and errors naming their keys.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "app/reports.hpp"
#include "app/scene_parse.hpp"
#include "app_test_util.hpp"

using namespace quench;
using namespace quench::app;
using namespace quench::studies;
using namespace quench::app::test;

namespace {

/// The error a scene file named robust.toml with `text` raises.
const SceneFile robust_file{"robust.toml"};

const std::string robust_scene =
    "[friction]\nlaw = \"stribeck\"\n"
    "[optimize]\nobjective = \"required_strength\"\nharmonics = [2]\nnormalisation = \"unit_rms\"\n"
    "belt_speed_range = [0.02, 0.17]\nbelt_speed_points = 5\nevidence_starts = 0\n"
    "[optimize.robust]\nlaws = [\"stribeck\", \"decreasing\"]\nv_m_range = [0.15, 0.25]\nv_m_points = 2\n";

}  // namespace

TEST_CASE("app: [optimize.robust] reports the worst case of both optima and the price of robustness", "[app][robust]") {
  TempDir dir;
  const SceneResults r = run_scene(parse_scene_file(write_file(dir / "r.toml", robust_scene)));
  REQUIRE(r.optimize);
  REQUIRE(r.optimize->scenarios.size() == 4);  // 2 laws x 2 values of v_m
  CHECK(r.optimize->scenarios[3].law == "decreasing");
  CHECK(r.optimize->scenarios[3].parameters.at("v_m") == Approx(0.25));
  const nlohmann::json j = results_json(r);
  const auto& row = j["outputs"]["optimize"]["robust"]["rows"][0];
  // the minimax optimum's worst case is 0.17/G_max of b_k ~ 1/k (tests/optimize/robust_test.cpp): K = 2
  const double expected = 0.17 / std::sqrt(2.0 * (1.0 + 1.0 / 9.0));
  CHECK(row["worst_case"].get<double>() == Approx(expected).epsilon(1e-6));
  CHECK(row["nominal_worst_case"].get<double>() >= row["worst_case"].get<double>());
  CHECK(row["price_of_robustness"].get<double>() >= 0.0);
  CHECK(row["scenario_values"].size() == 4);
  CHECK(j["inputs"]["optimize"]["robust"]["scenarios"].size() == 4);
  std::vector<std::string> names;
  for (const auto& f : csv_files(r)) names.push_back(f.name);
  CHECK(std::find(names.begin(), names.end(), "robust.csv") != names.end());
  CHECK_THAT(console_summary(r), Catch::Contains("robust: worst case over 4 scenarios"));
}

TEST_CASE("app: [optimize.robust] errors name file, line and key", "[app][robust]") {
  TempDir dir;
  const std::string file = (dir / "robust.toml").string();
  const std::string base = "[optimize]\nobjective = \"required_strength\"\nbelt_speeds = [0.1]\n[optimize.robust]\n";
  CHECK_THAT(robust_file.error(dir, base + "laws = [\"stribek\"]\n"), Catch::StartsWith(file + ":5: key 'optimize.robust.laws': "));
  CHECK_THAT(robust_file.error(dir, base + "v_m = [0.1]\nv_m_range = [0.1, 0.2]\n"), Catch::Contains("key 'optimize.robust.v_m_range': "));
  CHECK_THAT(robust_file.error(dir, base + "smoothing = 0.5\n"), Catch::Contains("key 'optimize.robust.smoothing': "));
  CHECK_THAT(robust_file.error(dir, base + "vm = [0.1]\n"), Catch::Contains("did you mean 'v_m'?"));
  CHECK_THAT(robust_file.error(dir, "[optimize]\nobjective = \"gmax\"\n[optimize.robust]\nzeta = [0.01]\n"),
             Catch::Contains("optimize.robust") && Catch::Contains("minimised objective"));
}

TEST_CASE("app: a robust scenario without an unstable band names its cause (delta_mu = 0), not the damping",
          "[app][robust]") {
  // Before: "no unstable band: v_2^S = 0 for this damping" for a scenario whose law is flat.
  TempDir dir;
  const std::string text =
      "[friction]\nlaw = \"stribeck\"\n[optimize]\nobjective = \"full_quench\"\nharmonics = [2]\nnormalisation = \"unit_rms\"\n"
      "evidence_starts = 0\n[optimize.robust]\nlaws = [\"stribeck\"]\ndelta_mu = [0.0]\n";
  CHECK_THAT(robust_file.error(dir, text), Catch::Contains("robust.toml:8: key 'optimize.robust'") &&
                                              Catch::Contains("mu_s - mu_m = 0") &&
                                              Catch::Contains("does not weaken with speed") && !Catch::Contains("this damping"));
}
