// [pareto] end to end: parsing and its errors, the fronts and marks in result.json, the CSVs and
// the plot scripts, the console table.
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

/// The error a scene file named pareto.toml with `text` raises.
const SceneFile pareto_file{"pareto.toml"};

const char* stribeck_system = "[system]\nzeta = 0.005\nF = 1.0\n[friction]\nlaw = \"stribeck\"\nmu_s = 0.4\nmu_m = 0.29\nv_m = 0.2\n";

}  // namespace

TEST_CASE("app: [pareto] writes the fronts, the shapes, the certified optima and the K -> inf limits", "[app][pareto]") {
  TempDir dir;
  const SceneResults r = run_scene(parse_scene_file(write_file(
      dir / "p.toml", std::string(stribeck_system) + "[pareto]\nnormalisation = \"unit_rms\"\nharmonics = [2, 4]\npoints = 9\n")));
  REQUIRE(r.pareto);
  REQUIRE(r.pareto->fronts.size() == 2);
  CHECK(r.pareto->objectives.size() == 4);  // a Stribeck law: all four moment objectives
  const nlohmann::json j = results_json(r)["outputs"]["pareto"];
  CHECK(j["fronts"][0]["method"] == "family");
  CHECK(j["fronts"][1]["points"] == 9);
  CHECK(j["optima"].size() == 8);
  for (const auto& o : j["optima"]) {
    CHECK(o["certificate"] == "family scan");
    CHECK(std::abs(o["gap"].get<double>()) <= 1e-12);
  }
  // K -> inf: gmax's limit is the square wave's pi/2, g2's the sine's 1 (independent closed forms)
  CHECK(j["limits"][0]["values"]["gmax"].get<double>() == Approx(M_PI / 2).epsilon(1e-12));
  CHECK(j["limits"][1]["values"]["g2"].get<double>() == Approx(1.0).epsilon(1e-12));
  CHECK(results_json(r)["inputs"]["pareto"]["points"] == 9);
  std::vector<std::string> names;
  for (const auto& f : csv_files(r)) {
    names.push_back(f.name);
    CHECK(f.content.find("nan") == std::string::npos);
  }
  for (const char* want : {"pareto.csv", "pareto_coefficients.csv", "pareto_marks.csv", "pareto_limit.csv"})
    CHECK(std::find(names.begin(), names.end(), want) != names.end());
  std::vector<std::string> plots;
  for (const auto& p : plot_scripts(r)) plots.push_back(p.image_name);
  CHECK(plots == std::vector<std::string>{"pareto_front.png", "pareto_tradeoff.png", "pareto_approach.png"});
  CHECK_THAT(console_summary(r), Catch::Contains("family") && Catch::Contains("concave") && Catch::Contains("K -> inf: full_quench"));
}

TEST_CASE("app: [pareto] without a Stribeck law marks gmax and g2 only; errors name the key", "[app][pareto]") {
  TempDir dir;
  const SceneResults r = run_scene(parse_scene_file(write_file(
      dir / "q.toml", "[friction]\nlaw = \"decreasing\"\n[pareto]\nnormalisation = \"unit_peak\"\nharmonics = [2]\npoints = 5\nstarts = 2\n")));
  REQUIRE(r.pareto);
  CHECK(r.pareto->objectives.size() == 2);
  CHECK(r.pareto->fronts[0].method == ParetoMethod::epsilon_constraint);
  CHECK(r.pareto->fronts[0].points.size() == 5);
  const std::string file = (dir / "pareto.toml").string();
  CHECK_THAT(pareto_file.error(dir, "[pareto]\npoints = 1\n"), Catch::StartsWith(file + ":2: key 'pareto.points': "));
  CHECK_THAT(pareto_file.error(dir, "[pareto]\nharmonics = [0]\n"), Catch::StartsWith(file + ":2: key 'pareto.harmonics': "));
  CHECK_THAT(pareto_file.error(dir, "[pareto]\npoint = 3\n"), Catch::Contains("did you mean 'points'?"));
}
