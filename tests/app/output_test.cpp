#include <cmath>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "app/atomic_output.hpp"
#include "app/run_scene.hpp"
#include "app/reports.hpp"
#include "app/scene_sections.hpp"
#include "quench/core/version.hpp"
#include "app_test_util.hpp"

using namespace quench;
using namespace quench::app;
using namespace quench::studies;
using quench::app::test::read_file;
using quench::app::test::TempDir;
using quench::app::test::write_file;

namespace fs = std::filesystem;

namespace {
std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

Scene tiny_scene_spec() {
  Scene s = default_scene("tiny");
  for (ShapeKeyword k : {ShapeKeyword::sine, ShapeKeyword::square}) {
    WaveformSpec w;
    w.shape = k;
    s.waveforms.push_back(w);
  }
  s.table = TableSpec{{1, 4}};
  FrictionCurvesSpec fc;
  fc.a_T_over_v_m = {0.0, 0.5};
  fc.points = 5;  // includes v = 0 at a_T = 0: set-valued, must not become NaN
  s.friction_curves = fc;
  s.thresholds = ThresholdsSpec{};
  s.points = PointsSpec{{{0.04, 0.05}}};
  MapSpec m;
  m.a_T_range = {0.0, 0.2};
  m.v0_range = {0.0, 0.25};
  m.cells = {8, 8};
  m.boundary_points = 5;
  s.map = m;
  validate_scene(s);
  return s;
}

bool all_finite(const nlohmann::json& j) {
  if (j.is_number_float()) return std::isfinite(j.get<double>());
  if (j.is_array() || j.is_object())
    for (const auto& e : j)
      if (!all_finite(e)) return false;
  return true;
}
}  // namespace

TEST_CASE("app: atomic output: a writer that throws midway leaves the destination untouched", "[app][output]") {
  TempDir dir;
  const fs::path dest = dir / "results" / "scene";

  SECTION("destination did not exist") {
    CHECK_THROWS_AS(write_atomically(dest,
                                     [](AtomicOutput& out) {
                                       out.write("result.json", "{}");
                                       throw std::runtime_error("disk full (simulated)");
                                     }),
                    std::runtime_error);
    CHECK_FALSE(fs::exists(dest));
    CHECK(entries(dir / "results") == 0);  // no staging directory left behind
  }
  SECTION("destination existed: old contents survive") {
    fs::create_directories(dest);
    write_file(dest / "result.json", "old");
    CHECK_THROWS(write_atomically(dest, [](AtomicOutput& out) {
      out.write("result.json", "new");
      out.write("map.csv", "partial");
      throw std::runtime_error("simulated failure");
    }));
    CHECK(read_file(dest / "result.json") == "old");
    CHECK_FALSE(fs::exists(dest / "map.csv"));
    CHECK(entries(dir / "results") == 1);
  }
  SECTION("a successful write replaces the destination as a whole") {
    fs::create_directories(dest);
    write_file(dest / "stale.csv", "stale");
    write_atomically(dest, [](AtomicOutput& out) { out.write("result.json", "new"); });
    CHECK(read_file(dest / "result.json") == "new");
    CHECK_FALSE(fs::exists(dest / "stale.csv"));
    CHECK(entries(dir / "results") == 1);
  }
}

TEST_CASE("app: run_scene computes exactly the sections asked, and reports carry them", "[app][jobs]") {
  const Scene scene = tiny_scene_spec();
  const SceneResults r = run_scene(scene);
  REQUIRE(r.table.has_value());
  CHECK_FALSE(r.intervals.has_value());
  REQUIRE(r.table->rows.size() == 2);
  CHECK(r.table->rows[0].moments.G_max == Approx(1.0).epsilon(1e-12));
  CHECK(r.table->rows[1].moments.mean_G2 == Approx(M_PI * M_PI / 12).epsilon(1e-12));
  CHECK(r.table->series.size() == 4);  // K = 1, 4 in two normalisations
  REQUIRE(r.friction_curves.has_value());
  CHECK(r.friction_curves->curves.size() == 4);
  CHECK_FALSE(r.friction_curves->curves[0].points[2].defined);  // a_T = 0, v = 0
  REQUIRE(r.points.has_value());
  CHECK(r.points->verdicts[0].unstable);         // sine at (0.04, 0.05): unstable
  CHECK_FALSE(r.points->verdicts[1].unstable);   // square: stable (paper section 5)
  REQUIRE(r.thresholds.has_value());
  CHECK(r.thresholds->waveforms[0].v2S.value.has_value());
  REQUIRE(r.map.has_value());
  CHECK(r.map->waveforms[0].map.D.size() == 64);
  CHECK(r.map->waveforms[0].area.has_value());

  const nlohmann::json j = results_json(r);
  CHECK(all_finite(j));
  CHECK(j["quench_version"] == std::string(quench::version));
  CHECK(j["inputs"]["friction"]["v_m"] == 0.2);
  CHECK(j["inputs"]["waveforms"][0]["moments"]["G_max"].get<double>() == Approx(1.0));
  CHECK(j["outputs"]["friction_curves"]["file"] == "friction_curves.csv");  // curves live in the CSV
  CHECK(j["outputs"]["friction_curves"]["curves"][0]["points"] == r.friction_curves->curves[0].points.size());
  CHECK(j["outputs"].contains("map"));
  CHECK_FALSE(j["outputs"].contains("intervals"));

  const auto csvs = csv_files(r);
  std::vector<std::string> names;
  for (const auto& f : csvs) names.push_back(f.name);
  CHECK(names == std::vector<std::string>{"table.csv", "series.csv", "friction_curves.csv", "points.csv", "map.csv",
                                          "boundaries.csv"});
  CHECK_THAT(csvs[2].content, Catch::StartsWith("waveform,a_T,v,mu_bar,slope\n"));
  CHECK_THAT(csvs[2].content, Catch::Contains("sine,0,0,,\n"));  // undefined point: empty fields, never nan
  for (const auto& f : csvs) CHECK_THAT(f.content, !Catch::Contains("nan") && !Catch::Contains("inf"));

  const std::string summary = console_summary(r);
  CHECK_THAT(summary, Catch::Contains("UNSTABLE"));
  CHECK_THAT(summary, Catch::Contains("v_2^S = "));
}

TEST_CASE("app: write_results writes everything into the scene directory", "[app][output]") {
  TempDir dir;
  const SceneResults r = run_scene(tiny_scene_spec());
  const WriteReport report = write_results(r, dir / "tiny", {false});
  for (const char* name : {"result.json", "table.csv", "friction_curves.csv", "map.csv", "boundaries.csv",
                           "friction_curves.gp", "map.gp"})
    CHECK(fs::exists(dir / "tiny" / name));
  CHECK_FALSE(fs::exists(dir / "tiny" / "map.png"));  // --no-plots
  const auto j = nlohmann::json::parse(read_file(dir / "tiny" / "result.json"));
  CHECK(j["inputs"]["scene"]["name"] == "tiny");
  CHECK(entries(dir.path()) == 1);
}
