// A re-run of a committed scene reproduces its files byte for byte: numbers are written in
// shortest round-trip form, which is exact and deterministic, and wall-clock times are never
// written into the results: the run's timings sink goes to timings.json, which is not committed.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <map>
#include <set>
#include <sstream>

#include "app/reports.hpp"
#include "quench/optimize/optimize.hpp"
#include "app_test_util.hpp"

using namespace quench::app;
using namespace quench::app::test;

namespace fs = std::filesystem;

namespace {
std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}
}  // namespace

namespace {
/// Every member of `j`, at any depth, whose name is a wall time ("seconds", "*_seconds").
void timing_members(const nlohmann::json& j, const std::string& path, std::vector<std::string>& out) {
  const auto timing = [](const std::string& k) {
    return k == "seconds" || (k.size() > 8 && k.compare(k.size() - 8, 8, "_seconds") == 0);
  };
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (timing(it.key())) out.push_back(path + "." + it.key());
      timing_members(*it, path + "." + it.key(), out);
    }
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) timing_members(j[i], path + "[" + std::to_string(i) + "]", out);
}

// Every section that measures wall times: the optimizer's solves, the simulated runs, the
// convergence searches, the basin and its map.
const char* const timed_scene = R"([scene]
name = "timed"
[friction]
law = "decreasing"
[[waveform]]
shape = "triangle"
[optimize]
objective = "gmax"
normalisation = "unit_peak"
harmonics = [2]
[simulate]
effects = ["damping", "friction", "tangential_dither"]
t_end = 60.0
initial = "rest"
v0 = 1.0
[simulate.tangential]
waveform = "triangle"
R_T = 10.0
D_T = [2.0, 4.0, 6.0]
[verify]
v0 = 1.0
R_T = [10.0]
a_T_range = [0.3, 0.6]
scan_points = 3
a_T_tol = 1e-2
duration = 40.0
[basin]
v0 = 1.0
t_end = 100.0
x_range = [-1.0, 1.0]
v_range = [-1.0, 1.0]
points = 3
seed = 5
[basin.tangential]
waveform = "triangle"
R_T = 10.0
[basin.map]
D_T_range = [4.0, 14.0]
D_T_points = 2
v0_range = [0.8, 1.2]
v0_points = 2
)";
}  // namespace

TEST_CASE("app: result.json and the CSV files hold no wall time; timings.json holds the sections' and jobs'",
          "[app][output][reproducible]") {
  TempDir dir;
  const SceneResults r = run_scene(parse_scene_file(write_file(dir / "timed.toml", timed_scene)));
  const WriteReport report = write_results(r, dir / "timed", {false});
  const fs::path out = dir / "timed";

  std::vector<std::string> found;
  timing_members(nlohmann::json::parse(read_file(out / "result.json")), "", found);
  std::string listed;
  for (const auto& f : found) listed += f + " ";
  INFO("timing members: " << listed);
  CHECK(found.empty());
  std::size_t csvs = 0;
  for (const auto& name : report.files) {
    if (fs::path(name).extension() != ".csv") continue;
    ++csvs;
    INFO(name);
    std::istringstream lines(read_file(out / name));
    std::string header;
    std::getline(lines, header);
    for (std::size_t start = 0;;) {
      const auto comma = header.find(',', start);
      const std::string column = header.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      CHECK(column != "seconds");
      CHECK_FALSE((column.size() > 8 && column.compare(column.size() - 8, 8, "_seconds") == 0));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  CHECK(csvs >= 5);  // optimize, runs, verify, basin, basin map at least

  const nlohmann::json t = nlohmann::json::parse(read_file(out / "timings.json"));
  CHECK(t["scene"] == "timed");
  std::map<std::string, double> times;
  for (const auto& e : t["times"]) times[e["name"].get<std::string>()] = e["seconds"].get<double>();
  for (const char* section : {"friction", "optimize", "simulate", "verify", "basin", "scene"}) {
    INFO(section);
    CHECK(times.count(section) == 1);
  }
  CHECK(times.count("optimize K=2 nlopt") == 1);
  CHECK(times.count("optimize K=2 nlopt objective") == 1);
  for (const char* run : {"simulate run 0", "simulate run 1", "simulate run 2"}) CHECK(times.count(run) == 1);
  CHECK(times.count("verify triangle v0=1 R_T=10") == 1);
  CHECK(times.count("basin map") == 1);
  CHECK(times.count("basin publication map on 64 cores (projected)") == 1);
  for (const auto& [name, seconds] : times) {
    INFO(name);
    CHECK(seconds >= 0.0);
  }
  // the run's own wall time is the sum of its sections' and more
  CHECK(times["scene"] >= times["simulate"] + times["basin"]);
  // the values are the results' own measurements, not a second clock
  CHECK(times["simulate run 1"] == r.simulate->runs[1].seconds);
  CHECK(times["basin map"] == r.basin->map->seconds);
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
