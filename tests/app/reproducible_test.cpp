// A re-run of a committed scene reproduces its files byte for byte (issue 10, item 8): numbers are
// written in shortest round-trip form, which is exact and deterministic, and wall-clock times go
// to timings.json, which is not committed.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <set>
#include <sstream>

#include "app/timings.hpp"
#include "quench/optimize/optimize.hpp"
#include "app_test_util.hpp"

using namespace quench::app::test;

namespace fs = std::filesystem;

namespace {
std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}
}  // namespace

TEST_CASE("app: timings leave result.json and the CSV files for timings.json", "[app][output][reproducible]") {
  using nlohmann::json;
  json j = json::parse(R"({"seconds": 2.5, "outputs": {"optimize": {"solves": [{"K": 1, "seconds": 0.1, "objective_seconds": 0.01},
                          {"K": 2}]}, "t_end": 300}})");
  const json t = quench::app::take_timings(j);
  CHECK(j == json::parse(R"({"outputs": {"optimize": {"solves": [{"K": 1}, {"K": 2}]}, "t_end": 300}})"));
  CHECK(t == json::parse(R"({"seconds": 2.5, "outputs": {"optimize": {"solves": [{"seconds": 0.1, "objective_seconds": 0.01},
                          null]}}})"));
  json none = json::parse(R"({"a": [1, 2], "b": {"c": 3}})");
  CHECK(quench::app::take_timings(none).is_null());

  CHECK(quench::app::without_timing_columns("K,solver,seconds,objective_seconds,rounds\n1,nlopt,0.5,0.25,3\n2,ipopt,,0.1,4\n") ==
        "K,solver,rounds\n1,nlopt,3\n2,ipopt,4\n");
  const std::string plain = "waveform,a_T,v0,D\nsine,0.1,0.2,-0.5\n";
  CHECK(quench::app::without_timing_columns(plain) == plain);
}

TEST_CASE("app: the optimizer's one-line report in result.json leaves out its wall time", "[app][output][reproducible]") {
  quench::OptimizerSummary s;
  s.solver = "nlopt slsqp";
  s.termination = quench::Termination::max_iterations;
  s.message = "the evaluation limit";
  s.seconds = 0.25;
  s.objective_seconds = 0.125;
  CHECK_THAT(s.brief_report(), !Catch::Contains("0.25") && !Catch::Contains("0.125") &&
                                   Catch::StartsWith("nlopt slsqp: max_iterations — the evaluation limit; "));
}

TEST_CASE("app: re-running the committed fig9a scene reproduces its files byte for byte", "[app][cli][reproducible]") {
  const fs::path source = QUENCH_SOURCE_DIR;
  const fs::path scene = source / "problems" / "fig9a_decreasing_map.toml";
  const fs::path committed = source / "results" / "fig9a_decreasing_map";
  TempDir dir;
  for (const char* out : {"a", "b"}) {
    const auto r = run_quench("run " + shell_quote(scene.string()) + " --out " + shell_quote((dir / out).string()), dir.path());
    INFO(r.output);
    REQUIRE(r.status == 0);
  }
  const fs::path a = dir / "a" / "fig9a_decreasing_map", b = dir / "b" / "fig9a_decreasing_map";
  const auto files = names_in(a);
  CHECK(files == names_in(b));
  CHECK(files.count("timings.json") == 1);
  for (const auto& name : files) {
    INFO(name);
    if (name != "timings.json") CHECK(read_file(a / name) == read_file(b / name));
  }
  CHECK(read_file(a / "result.json").find("seconds") == std::string::npos);
  // Against the committed files: the data, scripts and result.json (whose "scene_file" is
  // the path the scene was given as: relative in the committed run, absolute here).
  const auto without_scene_file = [](const std::string& text) {
    std::string out;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
      if (line.find("\"scene_file\":") == std::string::npos) out += line + "\n";
    return out;
  };
  CHECK(without_scene_file(read_file(a / "result.json")) == without_scene_file(read_file(committed / "result.json")));
  // Not map.png: its bytes depend on the machine's gnuplot build and fonts (a fresh Debian 12 with
  // only gnuplot-nox renders other glyphs), not on quench; the two runs above compare it.
  for (const char* name : {"map.csv", "boundaries.csv", "intervals.csv", "map.gp"}) {
    INFO(name);
    CHECK(read_file(a / name) == read_file(committed / name));
  }
}
