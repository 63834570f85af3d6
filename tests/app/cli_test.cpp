#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "app_test_util.hpp"

using quench::app::test::read_file;
using quench::app::test::run_quench;
using quench::app::test::shell_quote;
using quench::app::test::TempDir;
using quench::app::test::write_file;

namespace fs = std::filesystem;

namespace {
const char* tiny_scene = R"(# Tiny scene: sine moments and one verdict.
[scene]
name = "tiny"
[[waveform]]
shape = "sine"
[table]
[points]
at = [[0.04, 0.05]]
[map]
a_T_range = [0.0, 0.2]
v0_range = [0.0, 0.25]
cells = [6, 6]
boundary_points = 4
)";
}

TEST_CASE("app: quench run on a bad scene exits non-zero and writes nothing", "[app][cli]") {
  TempDir dir;
  const auto scene = write_file(dir / "bad.toml", "[system]\nzetta = 0.01\n[[waveform]]\nshape = \"sine\"\n[table]\n");
  const auto out = dir / "results";
  const auto r = run_quench("run " + shell_quote(scene.string()) + " --out " + shell_quote(out.string()), dir.path());
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("bad.toml:2: key 'system.zetta'"));
  CHECK_THAT(r.output, Catch::Contains("did you mean 'zeta'?"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("app: quench run on a good scene writes result.json with the resolved inputs", "[app][cli]") {
  TempDir dir;
  fs::create_directories(dir / "problems");
  const auto scene = write_file(dir / "problems" / "tiny.toml", tiny_scene);
  // --out defaults to results/ beside problems/
  const auto r = run_quench("run " + shell_quote(scene.string()) + " --no-plots", dir.path());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const auto result = dir / "results" / "tiny" / "result.json";
  REQUIRE(fs::exists(result));
  const auto j = nlohmann::json::parse(read_file(result));
  CHECK(j["quench_version"].is_string());
  CHECK(j["scene_file"].get<std::string>() == scene.string());
  CHECK(j["inputs"]["system"]["zeta"] == 0.005);
  CHECK(j["inputs"]["system"]["F"] == 1.0);
  CHECK(j["inputs"]["friction"]["law"] == "stribeck");
  CHECK(j["inputs"]["friction"]["mu_s"] == 0.4);
  CHECK(j["inputs"]["waveforms"][0]["normalisation"] == "unit_peak");
  CHECK(j["inputs"]["averaging"]["method"] == "automatic");
  CHECK(j["inputs"]["stability"]["scan_points"] == 200);
  CHECK(j["inputs"]["map"]["area"] == true);
  CHECK(j["outputs"]["points"]["verdicts"][0]["verdict"] == "unstable");
  CHECK(fs::exists(dir / "results" / "tiny" / "map.csv"));
  CHECK(fs::exists(dir / "results" / "tiny" / "map.gp"));
  CHECK_THAT(r.output, Catch::Contains("UNSTABLE"));
}

TEST_CASE("app: scenes of the same name in different folders under problems/ write different results", "[app][cli]") {
  TempDir dir;
  for (const char* sub : {"a", "b"}) {
    fs::create_directories(dir / "problems" / sub);
    const auto scene = write_file(dir / "problems" / sub / "same.toml", tiny_scene);
    const auto r = run_quench("run -q " + shell_quote(scene.string()) + " --no-plots", dir.path());
    INFO(r.output);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.output, Catch::Contains(std::string("/results/") + sub + "/tiny/"));  // tiny_scene's [scene] name
  }
  const auto a = dir / "results" / "a" / "tiny" / "result.json", b = dir / "results" / "b" / "tiny" / "result.json";
  REQUIRE(fs::exists(a));
  REQUIRE(fs::exists(b));
  CHECK(nlohmann::json::parse(read_file(a))["scene_file"] != nlohmann::json::parse(read_file(b))["scene_file"]);
  CHECK_FALSE(fs::exists(dir / "results" / "tiny"));
}

TEST_CASE("app: without gnuplot on PATH the data and scripts are still written", "[app][cli]") {
  TempDir dir;
  const auto scene = write_file(dir / "tiny.toml", tiny_scene);
  const auto r = run_quench("run " + shell_quote(scene.string()) + " --out " + shell_quote((dir / "out").string()),
                            dir.path(), "env PATH=" + shell_quote((dir / "empty-path").string()));
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("gnuplot not found: wrote data and .gp scripts, no images"));
  CHECK(fs::exists(dir / "out" / "tiny" / "map.csv"));
  CHECK(fs::exists(dir / "out" / "tiny" / "map.gp"));
  CHECK_FALSE(fs::exists(dir / "out" / "tiny" / "map.png"));
}

TEST_CASE("app: quench check, table, friction, map and --help", "[app][cli]") {
  TempDir dir;
  const auto scene = write_file(dir / "tiny.toml", tiny_scene);
  auto r = run_quench("check " + shell_quote(scene.string()), dir.path());
  CHECK(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("ok"));
  CHECK_FALSE(fs::exists(dir / "results"));

  r = run_quench("table --harmonics 8", dir.path());
  CHECK(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("0.7854"));  // triangle G_max = pi/4
  CHECK_THAT(r.output, Catch::Contains("0.3290"));  // triangle <G^2> = pi^2/30
  CHECK_THAT(r.output, Catch::Contains("1.3603"));  // unit-rms triangle G_max = pi sqrt(3)/4

  r = run_quench("friction --law stribeck --waveform sine --normalisation unit_peak --a-T 0.1 --v-range -0.6 0.6 --points 13",
                 dir.path());
  CHECK(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("mu_bar"));
  CHECK_THAT(r.output, Catch::Contains("0.310625"));  // mu_bar(0.2) for the Stribeck law, sine, a_T = 0.1

  r = run_quench("map --law decreasing --waveform triangle --a-T-range 0 2 --v0-range 0 2.5 --cells 10 10 --boundary-points 5 --no-plots --out " +
                     shell_quote((dir / "maps").string()),
                 dir.path());
  CHECK(r.status == 0);
  CHECK(fs::exists(dir / "maps" / "map-decreasing" / "map.csv"));

  r = run_quench("map --cells 5000 10", dir.path());
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("--cells"));

  r = run_quench("friction --normalisation unit_pk", dir.path());
  CHECK(r.status == 2);

  r = run_quench("--help", dir.path());
  CHECK(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("run") && Catch::Contains("table") && Catch::Contains("map"));
}
