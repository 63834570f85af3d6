#include <catch2/catch.hpp>

#include <algorithm>

#include "app/reports.hpp"
#include "app/scene.hpp"
#include "app_test_util.hpp"

using namespace quench;
using namespace quench::app;
using quench::app::test::finite_everywhere;
using quench::app::test::TempDir;
using quench::app::test::write_file;

namespace {

// bSTAB's friction oscillator (no waveform needed: undithered).
const std::string system_text =
    "[system]\nzeta = 0.05\nF = 1.0\n\n[friction]\nlaw = \"decreasing\"\nmu_s = 1.0\nmu_m = 0.5\nv_m = 0.5\n\n";
const std::string basin_head = "[basin]\nv0 = 1.5\nx_range = [-2.0, 2.0]\nv_range = [0.0, 2.0]\n";

std::string error_of(const TempDir& dir, const std::string& text) { return test::scene_parse_error(dir, text, "basin.toml"); }

Scene parse(const TempDir& dir, const std::string& text) { return parse_scene_file(write_file(dir / "basin.toml", text)); }

// A 2 x 2 grid around steady sliding at v0 = 1.5 (x* = mu(1.5) = 0.525), 800 time units each.
const std::string small_grid =
    "[basin]\nv0 = 1.5\nt_end = 800.0\nx_range = [0.5, 0.55]\nv_range = [-0.025, 0.025]\n"
    "sampling = \"grid\"\ncells = [2, 2]\nreached = [\"steady_sliding\"]\n";

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST_CASE("app: a [basin] scene parses with every default filled in", "[app][basin]") {
  TempDir dir;
  const Scene s = parse(dir, system_text + basin_head);
  REQUIRE(s.basin);
  CHECK(s.output_sections() == std::vector<std::string>{"basin"});
  const BasinOptions& o = s.basin->options;
  CHECK(s.basin->v0 == 1.5);
  CHECK(!s.basin->waveform);
  CHECK(o.region.x_lo == -2.0);
  CHECK(o.region.v_hi == 2.0);
  CHECK(o.sampling == BasinSampling::random);
  CHECK(o.points == BasinOptions{}.points);
  CHECK(o.seed == BasinOptions{}.seed);
  CHECK(o.t_end == BasinOptions{}.t_end);
  CHECK(o.reached == BasinOptions{}.reached);
  CHECK(o.long_run.decay_ratio == LongRunOptions{}.decay_ratio);
  const Scene g = parse(dir, system_text + basin_head +
                                 "sampling = \"grid\"\ncells = [4, 3]\nreached = [\"steady_sliding\", \"decaying\"]\n"
                                 "[basin.verdict]\nspread_floor = 1e-8\n[basin.sweep]\nparameter = \"v0\"\nrange = [1.0, 2.0]\n"
                                 "range_points = 5\n");
  CHECK(g.basin->options.nx == 4);
  CHECK(g.basin->options.count() == 12);
  CHECK(g.basin->options.reached == std::vector<LongRunState>{LongRunState::steady_sliding, LongRunState::decaying});
  CHECK(g.basin->options.long_run.spread_floor == 1e-8);
  REQUIRE(g.basin->sweep);
  CHECK(g.basin->sweep->values == std::vector<double>{1.0, 1.25, 1.5, 1.75, 2.0});
}

TEST_CASE("app: [basin] and verdict errors name file, line and key", "[app][basin]") {
  TempDir dir;
  const std::string base = system_text + basin_head;  // [basin] opens on line 11
  SECTION("a missing region") {
    CHECK_THAT(error_of(dir, system_text + "[basin]\nv0 = 1.5\nv_range = [0.0, 2.0]\n"),
               Catch::Contains("basin.toml:11: key 'basin.x_range'") && Catch::Contains("missing"));
  }
  SECTION("an empty region") {
    CHECK_THAT(error_of(dir, system_text + "[basin]\nx_range = [1.0, 1.0]\nv_range = [0.0, 2.0]\n"),
               Catch::Contains(":12: key 'basin.x_range'") && Catch::Contains("lo < hi"));
  }
  SECTION("grid keys with random sampling and random keys with a grid") {
    CHECK_THAT(error_of(dir, base + "cells = [3, 3]\n"), Catch::Contains(":15: key 'basin.cells'") && Catch::Contains("grid"));
    CHECK_THAT(error_of(dir, base + "sampling = \"grid\"\nseed = 3\n"),
               Catch::Contains(":16: key 'basin.seed'") && Catch::Contains("random"));
  }
  SECTION("a point count out of range") {
    CHECK_THAT(error_of(dir, base + "points = 0\n"), Catch::Contains(":15: key 'basin.points'"));
  }
  SECTION("an unknown or repeated long-run state") {
    CHECK_THAT(error_of(dir, base + "reached = [\"steady_slidng\"]\n"),
               Catch::Contains(":15: key 'basin.reached'") && Catch::Contains("did you mean 'steady_sliding'"));
    CHECK_THAT(error_of(dir, base + "reached = [\"decaying\", \"decaying\"]\n"), Catch::Contains("listed twice"));
    CHECK_THAT(error_of(dir, base + "reached = [\"steady_sliding\", \"undecided\"]\n"),
               Catch::Contains(":15: key 'basin.reached'") && Catch::Contains("cannot hold undecided"));
  }
  SECTION("a dither waveform that does not exist, and a D_T sweep without dither") {
    CHECK_THAT(error_of(dir, base + "[basin.tangential]\nwaveform = \"sine\"\n"),
               Catch::Contains(":16: key 'basin.tangential.waveform'"));
    CHECK_THAT(error_of(dir, base + "[basin.sweep]\nparameter = \"D_T\"\nvalues = [1.0]\n"),
               Catch::Contains(":16: key 'basin.sweep.parameter'") && Catch::Contains("[basin.tangential]"));
  }
  SECTION("sweep values given twice, and range_points without a range") {
    CHECK_THAT(error_of(dir, base + "[basin.sweep]\nparameter = \"v0\"\nvalues = [1.0]\nrange = [1.0, 2.0]\n"),
               Catch::Contains(":18: key 'basin.sweep.range'") && Catch::Contains("exactly one"));
    CHECK_THAT(error_of(dir, base + "[basin.sweep]\nparameter = \"v0\"\nvalues = [1.0]\nrange_points = 3\n"),
               Catch::Contains(":18: key 'basin.sweep.range_points'"));
  }
  SECTION("every classifier option, in [basin.verdict] and [simulate.verdict]") {
    for (const std::string key : {"late_fraction = 1.0", "steady_spread = -1.0", "spread_floor = 0.0", "decay_ratio = 2.0"}) {
      const std::string name = key.substr(0, key.find(' '));
      INFO(key);
      CHECK_THAT(error_of(dir, base + "[basin.verdict]\n" + key + "\n"),
                 Catch::Contains(":16: key 'basin.verdict." + name + "'"));
      const std::string sim = "[[waveform]]\nshape = \"sine\"\n" + system_text +
                              "[simulate]\n[simulate.tangential]\nwaveform = \"sine\"\n[simulate.verdict]\n" + key + "\n";
      CHECK_THAT(error_of(dir, sim), Catch::Contains(":17: key 'simulate.verdict." + name + "'"));
    }
    CHECK_THAT(error_of(dir, base + "[basin.verdict]\nsprad_floor = 1.0\n"), Catch::Contains("did you mean 'spread_floor'"));
  }
}

TEST_CASE("app: a small [basin] scene with a sweep writes its CSVs, JSON, plots and console lines", "[app][basin]") {
  // A 2 x 2 grid around steady sliding x* = mu(1.5) = 0.525 (linearly stable, D = 0.050) and a
  // sweep over belt speeds 1.0 (steady sliding unstable, D = 0.1 - e^-2 < 0: nothing can reach it)
  // and 1.5.
  TempDir dir;
  const Scene s = parse(dir, system_text + small_grid + "[basin.sweep]\nparameter = \"v0\"\nvalues = [1.0, 1.5]\n");
  const SceneResults r = run_scene(s);
  REQUIRE(r.basin);
  CHECK(r.basin->basin.reached.fraction == 1.0);
  REQUIRE(r.basin->sweep.size() == 2);
  CHECK(r.basin->sweep[0].basin.reached.count == 0);
  CHECK(r.basin->sweep[1].basin.reached.count == 4);
  const auto files = csv_files(r);
  const auto csv = [&](const std::string& name) {
    for (const auto& f : files)
      if (f.name == name) return f.content;
    return std::string();
  };
  CHECK(lines(csv("basin.csv")) == 5);        // header + 4 initial conditions
  CHECK(lines(csv("basin_sweep.csv")) == 3);  // header + 2 values
  CHECK_THAT(csv("basin.csv"), Catch::Contains(",steady_sliding,1,"));
  const nlohmann::json j = results_json(r);
  CHECK(j["outputs"]["basin"]["reached"]["fraction"] == 1.0);
  CHECK(j["outputs"]["basin"]["sweep"]["rows"].size() == 2);
  CHECK(j["inputs"]["basin"]["cells"] == nlohmann::json::array({2, 2}));
  CHECK(finite_everywhere(j));
  std::vector<std::string> scripts;
  for (const auto& p : plot_scripts(r)) scripts.push_back(p.script_name);
  CHECK(scripts == std::vector<std::string>{"basin.gp", "basin_sweep.gp"});
  CHECK_THAT(console_summary(r), Catch::Contains("basin stability: 4 initial conditions"));
}

TEST_CASE("app: a [basin] with dither sweeps D_T through the dither-locked orbit into steady sliding", "[app][basin]") {
  // Fig. 11's system (decreasing law, v0 = 1, triangle, R_T = 10) from rest, one grid cell whose
  // centre is x = x' = 0: at D_T = 12.65 the orbit sticks once per dither period on a converged
  // section (long_run_test), at D_T = 14 it slides (restabilised from about 13).
  TempDir dir;
  const Scene s = parse(dir, "[friction]\nlaw = \"decreasing\"\n[[waveform]]\nshape = \"triangle\"\n"
                             "[basin]\nv0 = 1.0\nt_end = 400.0\nx_range = [-0.001, 0.001]\nv_range = [-0.001, 0.001]\n"
                             "sampling = \"grid\"\ncells = [1, 1]\n[basin.tangential]\nwaveform = \"triangle\"\n"
                             "D_T = 12.65\nR_T = 10.0\n[basin.sweep]\nparameter = \"D_T\"\nvalues = [12.65, 14.0]\n");
  const SceneResults r = run_scene(s);
  REQUIRE(r.basin);
  REQUIRE(r.basin->basin.outcomes.size() == 1);
  CHECK(r.basin->basin.outcomes[0].state == LongRunState::dither_locked_stick);
  CHECK(r.basin->basin.reached.count == 1);  // default reached: steady_sliding, dither_locked_stick
  REQUIRE(r.basin->sweep.size() == 2);
  const auto count = [](const BasinStability& b, LongRunState state) {
    return b.states[static_cast<std::size_t>(state)].count;
  };
  CHECK(count(r.basin->sweep[0].basin, LongRunState::dither_locked_stick) == 1);
  CHECK(count(r.basin->sweep[1].basin, LongRunState::steady_sliding) == 1);
  CHECK_THAT(basin_console(r), Catch::Contains("triangle D_T = 12.65"));
}

TEST_CASE("app: basin runs that stop before t_end are undecided, counted apart, and mark the basin incomplete",
          "[app][basin][incomplete]") {
  // The scene above with max_steps = 50: none of the 800-time-unit runs (thousands of steps) ends.
  // Their states are unknown, so the fraction reached is only bounded: [0, 0 + 4/4].
  TempDir dir;
  const Scene s = parse(dir, system_text + small_grid +
                                 "[basin.integrator]\nmax_steps = 50\n[basin.sweep]\nparameter = \"v0\"\nvalues = [1.0, 1.5]\n");
  const SceneResults r = run_scene(s);
  CHECK(r.basin->basin.stopped == 4);
  CHECK(r.basin->basin.reached.count == 0);
  for (const auto& p : r.basin->sweep) CHECK(p.basin.stopped == 4);
  const std::string console = console_summary(r);
  CHECK_THAT(console, Catch::Contains("undecided: 4 of 4 runs stopped early, so reached lies in [0, 1]"));
  REQUIRE(r.notices.incomplete.size() == 2);
  CHECK(r.notices.incomplete[0].key == "basin.integrator");
  CHECK_THAT(r.notices.incomplete[0].message, Catch::Contains("4 of 4 runs stopped before t_end"));
  CHECK(r.notices.incomplete[1].key == "basin.sweep");
  CHECK_THAT(r.notices.incomplete[1].message, Catch::Contains("8 runs stopped before t_end at v0 = 1, 1.5"));
  const nlohmann::json j = results_json(r);
  CHECK(j["outputs"]["basin"]["stopped_early"] == 4);
  std::string basin_csv;
  for (const auto& f : csv_files(r))
    if (f.name == "basin.csv") basin_csv = f.content;
  CHECK_THAT(basin_csv, Catch::Contains(",undecided,,") && !Catch::Contains(",undecided,0,"));
}

TEST_CASE("app: a basin whose runs all reach t_end reports no stopped runs and no notice", "[app][basin][incomplete]") {
  TempDir dir;
  const SceneResults r = run_scene(parse(dir, system_text + small_grid));
  CHECK(r.basin->basin.stopped == 0);
  CHECK(r.notices.complete());
  CHECK_THAT(console_summary(r), !Catch::Contains("undecided:"));
  CHECK(results_json(r)["outputs"]["basin"]["stopped_early"] == 0);
}
