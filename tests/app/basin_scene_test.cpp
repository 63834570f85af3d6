#include <catch2/catch.hpp>

#include "app/scene_sections.hpp"

#include <algorithm>

#include "app/reports.hpp"
#include "app/scene_parse.hpp"
#include "app_test_util.hpp"

using namespace quench;
using namespace quench::app;
using namespace quench::studies;
using namespace quench::app::test;

namespace {

// bSTAB's friction oscillator (no waveform needed: undithered).
const std::string system_text =
    "[system]\nzeta = 0.05\nF = 1.0\n\n[friction]\nlaw = \"decreasing\"\nmu_s = 1.0\nmu_m = 0.5\nv_m = 0.5\n\n";
const std::string basin_head = "[basin]\nv0 = 1.5\nx_range = [-2.0, 2.0]\nv_range = [0.0, 2.0]\n";

const SceneFile basin_file{"basin.toml"};

// A 2 x 2 grid around steady sliding at v0 = 1.5 (x* = mu(1.5) = 0.525), 800 time units each.
const std::string small_grid =
    "[basin]\nv0 = 1.5\nt_end = 800.0\nx_range = [0.5, 0.55]\nv_range = [-0.025, 0.025]\n"
    "sampling = \"grid\"\ncells = [2, 2]\nreached = [\"steady_sliding\"]\n";

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST_CASE("app: a [basin] scene parses with every default filled in", "[app][basin]") {
  TempDir dir;
  const Scene s = basin_file.parse(dir, system_text + basin_head);
  REQUIRE(s.basin);
  CHECK(output_sections(s) == std::vector<std::string>{"basin"});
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
  const Scene g = basin_file.parse(dir, system_text + basin_head +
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
    CHECK_THAT(basin_file.error(dir, system_text + "[basin]\nv0 = 1.5\nv_range = [0.0, 2.0]\n"),
               Catch::Contains("basin.toml:11: key 'basin.x_range'") && Catch::Contains("missing"));
  }
  SECTION("an empty region") {
    CHECK_THAT(basin_file.error(dir, system_text + "[basin]\nx_range = [1.0, 1.0]\nv_range = [0.0, 2.0]\n"),
               Catch::Contains(":12: key 'basin.x_range'") && Catch::Contains("lo < hi"));
  }
  SECTION("grid keys with random sampling and random keys with a grid") {
    CHECK_THAT(basin_file.error(dir, base + "cells = [3, 3]\n"), Catch::Contains(":15: key 'basin.cells'") && Catch::Contains("grid"));
    CHECK_THAT(basin_file.error(dir, base + "sampling = \"grid\"\nseed = 3\n"),
               Catch::Contains(":16: key 'basin.seed'") && Catch::Contains("random"));
  }
  SECTION("a point count out of range") {
    CHECK_THAT(basin_file.error(dir, base + "points = 0\n"), Catch::Contains(":15: key 'basin.points'"));
  }
  SECTION("an unknown or repeated long-run state") {
    CHECK_THAT(basin_file.error(dir, base + "reached = [\"steady_slidng\"]\n"),
               Catch::Contains(":15: key 'basin.reached'") && Catch::Contains("did you mean 'steady_sliding'"));
    CHECK_THAT(basin_file.error(dir, base + "reached = [\"decaying\", \"decaying\"]\n"), Catch::Contains("listed twice"));
    CHECK_THAT(basin_file.error(dir, base + "reached = [\"steady_sliding\", \"undecided\"]\n"),
               Catch::Contains(":15: key 'basin.reached'") && Catch::Contains("cannot hold undecided"));
  }
  SECTION("a dither waveform that does not exist, and a D_T sweep without dither") {
    CHECK_THAT(basin_file.error(dir, base + "[basin.tangential]\nwaveform = \"sine\"\n"),
               Catch::Contains(":16: key 'basin.tangential.waveform'"));
    CHECK_THAT(basin_file.error(dir, base + "[basin.sweep]\nparameter = \"D_T\"\nvalues = [1.0]\n"),
               Catch::Contains(":16: key 'basin.sweep.parameter'") && Catch::Contains("[basin.tangential]"));
  }
  SECTION("sweep values given twice, and range_points without a range") {
    CHECK_THAT(basin_file.error(dir, base + "[basin.sweep]\nparameter = \"v0\"\nvalues = [1.0]\nrange = [1.0, 2.0]\n"),
               Catch::Contains(":18: key 'basin.sweep.range'") && Catch::Contains("exactly one"));
    CHECK_THAT(basin_file.error(dir, base + "[basin.sweep]\nparameter = \"v0\"\nvalues = [1.0]\nrange_points = 3\n"),
               Catch::Contains(":18: key 'basin.sweep.range_points'"));
  }
  SECTION("every classifier option, in [basin.verdict] and [simulate.verdict]") {
    for (const std::string key : {"late_fraction = 1.0", "steady_spread = -1.0", "spread_floor = 0.0", "decay_ratio = 2.0"}) {
      const std::string name = key.substr(0, key.find(' '));
      INFO(key);
      CHECK_THAT(basin_file.error(dir, base + "[basin.verdict]\n" + key + "\n"),
                 Catch::Contains(":16: key 'basin.verdict." + name + "'"));
      const std::string sim = "[[waveform]]\nshape = \"sine\"\n" + system_text +
                              "[simulate]\n[simulate.tangential]\nwaveform = \"sine\"\n[simulate.verdict]\n" + key + "\n";
      CHECK_THAT(basin_file.error(dir, sim), Catch::Contains(":17: key 'simulate.verdict." + name + "'"));
    }
    CHECK_THAT(basin_file.error(dir, base + "[basin.verdict]\nsprad_floor = 1.0\n"), Catch::Contains("did you mean 'spread_floor'"));
  }
}

TEST_CASE("app: a small [basin] scene with a sweep writes its CSVs, JSON, plots and console lines", "[app][basin]") {
  // A 2 x 2 grid around steady sliding x* = mu(1.5) = 0.525 (linearly stable, D = 0.050) and a
  // sweep over belt speeds 1.0 (steady sliding unstable, D = 0.1 - e^-2 < 0: nothing can reach it)
  // and 1.5.
  TempDir dir;
  const Scene s = basin_file.parse(dir, system_text + small_grid + "[basin.sweep]\nparameter = \"v0\"\nvalues = [1.0, 1.5]\n");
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
  const Scene s = basin_file.parse(dir, "[friction]\nlaw = \"decreasing\"\n[[waveform]]\nshape = \"triangle\"\n"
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
  const Scene s = basin_file.parse(dir, system_text + small_grid +
                                 "[basin.integrator]\nmax_steps = 50\n[basin.sweep]\nparameter = \"v0\"\nvalues = [1.0, 1.5]\n");
  const SceneResults r = run_scene(s);
  CHECK(r.basin->basin.stopped == 4);
  CHECK(r.basin->basin.reached.count == 0);
  for (const auto& p : r.basin->sweep) CHECK(p.basin.stopped == 4);
  const std::string console = console_summary(r);
  CHECK_THAT(console, Catch::Contains("reached (steady_sliding): undecided (4 of 4 runs undecided: 4 stopped before t_end") &&
                          Catch::Contains("of all runs, reached lies in [0, 1])"));
  REQUIRE(r.notices.incomplete.size() == 2);
  CHECK(r.notices.incomplete[0].key == "basin.integrator");
  CHECK_THAT(r.notices.incomplete[0].message, Catch::Contains("4 of 4 runs undecided: 4 stopped before t_end"));
  CHECK(r.notices.incomplete[1].key == "basin.sweep.integrator");
  CHECK_THAT(r.notices.incomplete[1].message, Catch::Contains("8 runs undecided (8 stopped before t_end") &&
                                                  Catch::Contains("at v0 = 1, 1.5"));
  const nlohmann::json j = results_json(r);
  CHECK(j["outputs"]["basin"]["stopped_early"] == 4);
  // no verdict, so no fraction: null, never 0
  CHECK(j["outputs"]["basin"]["reached"]["fraction"].is_null());
  CHECK(j["outputs"]["basin"]["states"]["undecided"]["fraction"] == 1.0);
  std::string basin_csv;
  for (const auto& f : csv_files(r))
    if (f.name == "basin.csv") basin_csv = f.content;
  CHECK_THAT(basin_csv, Catch::Contains(",undecided,,") && !Catch::Contains(",undecided,0,"));
}

TEST_CASE("app: a basin whose runs all reach t_end reports no stopped runs and no notice", "[app][basin][incomplete]") {
  TempDir dir;
  const SceneResults r = run_scene(basin_file.parse(dir, system_text + small_grid));
  CHECK(r.basin->basin.stopped == 0);
  CHECK(r.notices.complete());
  CHECK_THAT(console_summary(r), !Catch::Contains("undecided:"));
  CHECK(results_json(r)["outputs"]["basin"]["stopped_early"] == 0);
}

namespace {

// Fig. 11's system (decreasing law, triangle dither, R_T = 10): a 2 x 2 (D_T, v0) map, 3 random
// initial conditions per cell, short runs (the map's cells against single [basin] scenes).
const std::string map_head =
    "[friction]\nlaw = \"decreasing\"\n[[waveform]]\nshape = \"triangle\"\n"
    "[basin]\nv0 = 1.0\nt_end = 150.0\nx_range = [-1.0, 1.0]\nv_range = [-1.0, 1.0]\npoints = 3\nseed = 5\n"
    "[basin.tangential]\nwaveform = \"triangle\"\nR_T = 10.0\n";  // [basin.map] opens on line 15
const std::string small_map = "[basin.map]\nD_T_range = [4.0, 14.0]\nD_T_points = 2\nv0_range = [0.8, 1.2]\nv0_points = 2\n";

}  // namespace

TEST_CASE("app: [basin.map] parses its ranges; its errors name file, line and key", "[app][basin]") {
  TempDir dir;
  const Scene s = basin_file.parse(dir, map_head + small_map);
  REQUIRE(s.basin->map);
  CHECK(s.basin->map->D_T == std::vector<double>{4.0, 14.0});
  CHECK(s.basin->map->v0 == std::vector<double>{0.8, 1.2});
  CHECK_THAT(basin_file.error(dir, map_head + "[basin.map]\nv0_range = [0.8, 1.2]\n"),
             Catch::Contains("basin.toml:15: key 'basin.map.D_T_range'") && Catch::Contains("missing"));
  CHECK_THAT(basin_file.error(dir, map_head + "[basin.map]\nD_T_range = [4.0, 14.0]\n"),
             Catch::Contains("basin.toml:15: key 'basin.map.v0_range'") && Catch::Contains("missing"));
  CHECK_THAT(basin_file.error(dir, map_head + small_map + "v0_pionts = 3\n"),
             Catch::Contains("basin.toml:20: key 'basin.map.v0_pionts'") && Catch::Contains("did you mean 'v0_points'"));
  CHECK_THAT(basin_file.error(dir, map_head + "[basin.map]\nD_T_range = [4.0, 14.0]\nD_T_points = 1\nv0_range = [0.8, 1.2]\n"),
             Catch::Contains("basin.toml:17: key 'basin.map.D_T_points'") && Catch::Contains("between 2 and"));
  CHECK_THAT(basin_file.error(dir, map_head + "[basin.map]\nD_T_range = [-1.0, 14.0]\nv0_range = [0.8, 1.2]\n"),
             Catch::Contains("basin.toml:16: key 'basin.map.D_T_range'") && Catch::Contains(">= 0"));
  CHECK_THAT(basin_file.error(dir, map_head + "[basin.map]\nD_T_range = [4.0, 14.0]\nv0_range = [1.2, 0.8]\n"),
             Catch::Contains("basin.toml:17: key 'basin.map.v0_range'") && Catch::Contains("lo < hi"));
  CHECK_THAT(basin_file.error(dir, system_text + basin_head + small_map),
             Catch::Contains("basin.toml:15: key 'basin.map'") && Catch::Contains("[basin.tangential]"));
}

TEST_CASE("app: every [basin.map] cell equals the single [basin] at its (D_T, v0) with the cell's seed", "[app][basin]") {
  TempDir dir;
  const SceneResults r = run_scene(basin_file.parse(dir, map_head + small_map));
  REQUIRE(r.basin->map);
  const BasinMapOutput& map = *r.basin->map;
  REQUIRE(map.cells.size() == 4);
  const std::vector<std::pair<double, double>> at{{4.0, 0.8}, {4.0, 1.2}, {14.0, 0.8}, {14.0, 1.2}};  // D_T-major
  for (std::size_t c = 0; c < at.size(); ++c) {
    INFO("cell " << c);
    CHECK(map.cells[c].D_T == at[c].first);
    CHECK(map.cells[c].v0 == at[c].second);
    // independent path: a scene of its own, no map, the cell's parameters and seed
    const std::string single = "[friction]\nlaw = \"decreasing\"\n[[waveform]]\nshape = \"triangle\"\n[basin]\nv0 = " +
                               scene_number(at[c].second) +
                               "\nt_end = 150.0\nx_range = [-1.0, 1.0]\nv_range = [-1.0, 1.0]\npoints = 3\nseed = " +
                               std::to_string(basin_cell_seed(5, c)) + "\n[basin.tangential]\nwaveform = \"triangle\"\nD_T = " +
                               scene_number(at[c].first) + "\nR_T = 10.0\n";
    const SceneResults alone = run_scene(basin_file.parse(dir, single));
    for (std::size_t s = 0; s < alone.basin->basin.states.size(); ++s)
      CHECK(map.cells[c].basin.states[s].count == alone.basin->basin.states[s].count);
    CHECK(map.cells[c].basin.reached.count == alone.basin->basin.reached.count);
    CHECK(map.cells[c].basin.stopped == alone.basin->basin.stopped);
  }
  // averaging: at v0 = 0.8 and 1.2 sliding is averaging-unstable somewhere in D_T 4 ... 14 (Fig. 11: 5.54 ... 12.73 at v0 = 1)
  REQUIRE(map.averaging_unstable_D_T.size() == 2);
  CHECK(!map.averaging_unstable_D_T[1].empty());
}

TEST_CASE("app: a [basin.map] writes basin_map.csv, the heat map, JSON and the projected cost", "[app][basin]") {
  TempDir dir;
  const SceneResults r = run_scene(basin_file.parse(dir, map_head + small_map));
  const BasinMapOutput& map = *r.basin->map;
  std::string csv, averaging;
  for (const auto& f : csv_files(r)) {
    if (f.name == "basin_map.csv") csv = f.content;
    if (f.name == "basin_map_averaging.csv") averaging = f.content;
  }
  CHECK(lines(csv) == 5);  // header + 4 cells
  CHECK_THAT(csv, Catch::StartsWith("D_T,v0,points,reached_count,reached_fraction,reached_standard_error,stopped,"));
  CHECK_THAT(csv, Catch::Contains("\n4,0.8,3,"));
  CHECK_THAT(averaging, Catch::StartsWith("v0,D_T_lo,D_T_hi\n"));
  std::string script;
  for (const auto& p : plot_scripts(r))
    if (p.script_name == "basin_map.gp") script = p.content;
  CHECK_THAT(script, Catch::Contains("with image") && Catch::Contains("set cbrange [0:1]") &&
                         Catch::Contains("basin_map_averaging.csv"));
  // the projection: runs x time per run / cores, time per run = CPU time / runs (4 cells x 3)
  CHECK(map.per_run_seconds == Approx(map.cpu_seconds / 12.0).epsilon(1e-12));
  CHECK(map.cpu_seconds > 0.0);
  CHECK(projected_seconds(4e7, 0.01, 64) == Approx(4e7 * 0.01 / 64).epsilon(1e-15));
  const nlohmann::json j = results_json(r);
  const nlohmann::json& p = j["outputs"]["basin"]["map"]["publication_map"];
  CHECK(p["runs"] == 200.0 * 200.0 * 1000.0);
  REQUIRE(p["on_cores"].size() == 3);
  // the projected wall times are the run's timings (timings.json), not results
  CHECK_FALSE(p.contains("core_seconds"));
  const auto timing = [&](const std::string& name) {
    for (const auto& t : r.timings)
      if (t.name == name) return t.seconds;
    FAIL("no timing " << name);
    return 0.0;
  };
  CHECK(timing("basin publication map on 1 core (projected)") == Approx(4e7 * map.per_run_seconds).epsilon(1e-12));
  for (const auto& c : p["on_cores"]) {
    CHECK_FALSE(c.contains("wall_seconds"));
    const int n = c["cores"].get<int>();
    CHECK(timing("basin publication map on " + std::to_string(n) + " cores (projected)") ==
          Approx(4e7 * map.per_run_seconds / n).epsilon(1e-12));
  }
  CHECK(timing("basin map cpu") == map.cpu_seconds);
  CHECK(j["outputs"]["basin"]["map"]["cells"].size() == 4);
  CHECK(finite_everywhere(j));
  CHECK_THAT(console_summary(r), Catch::Contains("time per run") && Catch::Contains("200 x 200 x 1000 map (40000000 runs)") &&
                                     Catch::Contains("on 1024 cores"));
}

TEST_CASE("app: map runs that stop before t_end mark basin.map incomplete", "[app][basin][incomplete]") {
  TempDir dir;
  const SceneResults r = run_scene(basin_file.parse(dir, map_head + "[basin.integrator]\nmax_steps = 50\n" + small_map));
  long stopped = 0;
  for (const auto& c : r.basin->map->cells) stopped += c.basin.stopped;
  CHECK(stopped == 12);
  bool marked = false;
  for (const auto& n : r.notices.incomplete)
    marked = marked || (n.key == "basin.map.integrator" &&
                        n.message.find("12 runs undecided (12 stopped before t_end, the others too short for the long-run "
                                       "classifier) in 4 of 4 cells; 4 cells have too few verdicts") != std::string::npos);
  CHECK(marked);
  // Cells without verdicts have no fraction: blank in the CSV (never 0 with standard error 0),
  // grey with their own key in the plot, "?" on the console.
  std::string csv, script;
  for (const auto& f : csv_files(r))
    if (f.name == "basin_map.csv") csv = f.content;
  for (const auto& p : plot_scripts(r))
    if (p.script_name == "basin_map.gp") script = p.content;
  CHECK_THAT(csv, Catch::Contains("\n4,0.8,3,0,,,3,,,,,,1\n"));
  CHECK_THAT(script, Catch::Contains("(strcol(5) eq \"\" ? NaN : column(5)) with image") &&
                         Catch::Contains("with boxxyerror") && Catch::Contains("title 'undecided:"));
  CHECK_THAT(console_summary(r), Catch::Contains("v0 0.8     ?     ?      (6 runs undecided; ? = a cell without a fraction)"));
  for (const auto& c : results_json(r)["outputs"]["basin"]["map"]["cells"]) CHECK(c["reached"]["fraction"].is_null());
}

TEST_CASE("app: a [basin] too short for the long-run classifier is undecided with its reason, never a fraction of 0",
          "[app][basin][incomplete]") {
  // bSTAB's oscillator undithered to t_end = 100: every run reaches t_end, but the slow motion's
  // tail holds too few section points for a verdict. Before, basin.csv said reached = 0 and the
  // console "reached 0 +- 0", with nothing incomplete.
  TempDir dir;
  const SceneResults r = basin_file.run(dir, system_text + basin_head + "t_end = 100.0\npoints = 10\n");
  const BasinStability& b = r.basin->basin;
  CHECK(b.stopped == 0);
  CHECK(b.undecided == 10);
  CHECK_FALSE(b.decided());
  for (const LongRun& o : b.outcomes) CHECK(o.termination == LongRunTermination::tail_too_short);
  std::string csv;
  for (const auto& f : csv_files(r))
    if (f.name == "basin.csv") csv = f.content;
  CHECK_THAT(csv, Catch::Contains(",undecided,,") && !Catch::Contains(",undecided,0,"));
  CHECK_THAT(console_summary(r), Catch::Contains("undecided (10 of 10 runs undecided: 10 too short for the long-run classifier"));
  REQUIRE(r.notices.incomplete.size() == 1);
  CHECK(r.notices.incomplete[0].key == "basin.t_end");
  CHECK_THAT(r.notices.incomplete[0].message, Catch::Contains("raise t_end") && Catch::Contains("too few verdicts"));
  CHECK(results_json(r)["outputs"]["basin"]["reached"]["fraction"].is_null());
}

TEST_CASE("app: a [basin] dither below R_T = 1 is refused naming its key", "[app][basin]") {
  TempDir dir;
  CHECK_THAT(basin_file.error(dir, map_head.substr(0, map_head.find("R_T = 10.0")) + "R_T = 0.5\nD_T = 4.0\n"),
             Catch::Contains("key 'basin.tangential.R_T'") && Catch::Contains("is below 1"));
}
