// The cost estimate of a scene (cost_estimate.hpp) and the refusal of costly scenes without --yes.
#include <catch2/catch.hpp>

#include "app/cost_estimate.hpp"
#include "app/reports.hpp"
#include "app_test_util.hpp"
#include <ctime>

using namespace quench;
using namespace quench::app;
using namespace quench::studies;
using namespace quench::app::test;

namespace fs = std::filesystem;

namespace {

std::string map_scene(int cells, bool full_data = false) {
  return "[scene]\nname = \"costly\"\nfull_data = " + std::string(full_data ? "true" : "false") + "\n[[waveform]]\nshape = \"sine\"\n[map]\na_T_range = [0.0, 0.25]\n"
         "v0_range = [0.0, 0.25]\ncells = [" + std::to_string(cells) + ", " + std::to_string(cells) +
         "]\nboundary_points = 0\narea = false\n";
}

std::string simulate_scene(double t_end, const std::string& D_T = "D_T = [8.0]") {
  return "[friction]\nlaw = \"decreasing\"\n[[waveform]]\nshape = \"triangle\"\n[simulate]\nt_end = " + std::to_string(t_end) +
         "\nv0 = 1.0\n[simulate.tangential]\nwaveform = \"triangle\"\n" + D_T + "\n";
}

std::string series_scene(int K) {
  return "[[waveform]]\nshape = \"square_series\"\nharmonics = " + std::to_string(K) + "\n[table]\n";
}

CostEstimate estimate(const std::string& toml) { return estimate_cost(parse_scene_string(toml, "cost.toml"), 1); }

}  // namespace

namespace {
/// A scene's measured time on one thread against its one-thread estimate. The time is the
/// process's CPU time, not the wall clock: ctest runs other tests beside this one, and a core
/// shared with them stretches the wall time of a run but not the CPU time it spends.
struct Timed {
  double measured = 0.0, estimated = 0.0;
};
Timed timed(const std::string& toml) {
  const Scene s = parse_scene_string(toml, "cost.toml");
  RunContext ctx;
  ctx.parallel.threads = 1;
  const std::clock_t start = std::clock();
  run_scene(s, ctx);
  const double cpu = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  return {cpu, estimate_cost(s, 1).seconds()};
}
/// The fastest of a few runs: the machine's speed, with caches warm and no other load counted.
Timed fastest_of(int runs, const std::string& toml) {
  Timed best = timed(toml);
  for (int i = 1; i < runs; ++i) {
    const Timed t = timed(toml);
    if (t.measured < best.measured) best = t;
  }
  return best;
}

std::string optimize_scene(const std::string& keys) {
  return "[scene]\nname = \"costly\"\n[optimize]\ncompare_solver = false\n" + keys;
}
std::string pareto_scene(int K, int points) {
  return "[scene]\nname = \"costly\"\n[pareto]\nnormalisation = \"unit_peak\"\nharmonics = [" + std::to_string(K) +
         "]\npoints = " + std::to_string(points) + "\nstarts = 2\noptima = false\n";
}
std::string floquet_scene(int runs) {
  return "[friction]\nlaw = \"decreasing\"\n[[waveform]]\nshape = \"triangle\"\n[simulate]\nt_end = 20.0\nv0 = 1.0\n"
         "[simulate.tangential]\nwaveform = \"triangle\"\nD_T_range = [0.0, 16.0]\nD_T_points = " + std::to_string(runs) +
         "\n[simulate.outputs]\nfloquet = true\n";
}
std::string finite_rt_scene(int K, const std::string& belt_speeds) {
  return "[friction]\nlaw = \"decreasing\"\n[finite_rt]\nR_T = [10]\nharmonics = [" + std::to_string(K) +
         "]\nbelt_speeds = " + belt_speeds + "\na_T_max = 1.6\nrandom_starts = 0\n";
}
std::string quadrature_map_scene(int cells, const std::string& rel_tol) {
  return "[averaging]\nmethod = \"quadrature\"\nrel_tol = " + rel_tol + "\n" + map_scene(cells);
}
}  // namespace

TEST_CASE("app cost: the estimate grows with cells, simulated time and harmonics", "[app][cost]") {
  CHECK(estimate(map_scene(200)).seconds() < estimate(map_scene(400)).seconds());
  CHECK(estimate(map_scene(200, true)).bytes() < estimate(map_scene(400, true)).bytes());
  CHECK(estimate(simulate_scene(1e3)).seconds() < estimate(simulate_scene(1e4)).seconds());
  CHECK(estimate(series_scene(100)).seconds() < estimate(series_scene(1000)).seconds());
  // The cases are all above the thresholds: K = 10^5, a 4000 x 4000 map; a dithered run to
  // t_end = 1e12 is refused outright (no max_steps lets it finish: simulate_scene_test).
  CHECK(estimate(series_scene(100000)).above({}));
  CHECK_THROWS_WITH(estimate(simulate_scene(1e12, "D_T_range = [0.0, 16.0]\nD_T_points = 33")),
                    Catch::Contains("shorten t_end or raise max_steps"));
  CHECK(estimate(map_scene(4000, true)).above({}));
  CHECK_FALSE(estimate(map_scene(100)).above({}));
  // The Pareto front at K = 256 with 2001 points (minutes, no estimate) is now above;
  // its quadrature map of 4000 x 4000 cells at rel_tol = 1e-300, measured there at 118 s on two
  // cores, was estimated at ~20 s: now within 3x of that.
  CHECK(estimate(pareto_scene(256, 2001)).above({}));
  const double quadrature_map = estimate_cost(parse_scene_string(quadrature_map_scene(4000, "1e-300"), "cost.toml"), 2).seconds();
  CHECK(quadrature_map > 118.0 / 3.0);
  CHECK(quadrature_map < 118.0 * 3.0);
  // The estimate does not depend on max_steps: a run it would cut short is estimated at its length.
  const std::string capped = simulate_scene(1e4) + "[simulate.integrator]\nmax_steps = 1000\n";
  CHECK(estimate(capped).seconds() == Approx(estimate(simulate_scene(1e4)).seconds()));
  // A 4000 x 4000 map with full data: 16e6 rows of about 48 bytes, the ~773 MB the issue
  // measured; by default map.csv holds 20 x 20 of its cells.
  CHECK(estimate(map_scene(4000, true)).bytes() == Approx(773e6).epsilon(0.25));
  CHECK(estimate(map_scene(4000)).bytes() < 1e5);
  CHECK_THAT(cost_text(estimate(map_scene(4000, true))), Catch::Contains("map.csv ~"));
}

TEST_CASE("app cost: the estimate is within a small factor of what a run takes and writes", "[app][cost]") {
  for (bool full_data : {false, true}) {
    INFO("full_data = " << full_data);
    const Scene map = parse_scene_string(map_scene(300, full_data), "cost.toml");
    const SceneResults m = run_scene(map);
    double written = 0.0;
    for (const auto& f : csv_files(m))
      if (f.name == "map.csv") written = static_cast<double>(f.content.size());
    const double estimated = estimate_cost(map).bytes();
    CHECK(estimated / written == Approx(1.0).margin(0.5));
  }
  // A simulated run of 3000 time units: CPU time within a factor of 8 of the estimate (one thread,
  // so the comparison is fair on a loaded machine as well as an idle one, up to the factor).
  const Scene sim = parse_scene_string(simulate_scene(3000.0), "cost.toml");
  const SceneResults s = run_scene(sim);
  const double measured = s.simulate->runs.at(0).seconds;
  const double predicted = estimate_cost(sim, 1).seconds();
  INFO("measured " << measured << " s, estimated " << predicted << " s");
  CHECK(predicted > measured / 8.0);
  CHECK(predicted < measured * 8.0);
}

TEST_CASE("app cost: quench run refuses a costly scene without --yes, runs it with --yes", "[app][cost][cli]") {
  TempDir dir;
  const auto out = dir / "out";
  SECTION("a 4000 x 4000 map is refused: exit 2, the estimate and --yes named, nothing written") {
    const auto scene = write_file(dir / "costly.toml", map_scene(4000, true));
    const auto r = run_quench("run " + shell_quote(scene.string()) + " --out " + shell_quote(out.string()), dir.path());
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains("costly.toml: this scene is estimated at"));
    CHECK_THAT(r.output, Catch::Contains("map.csv ~") && Catch::Contains("rerun with --yes to proceed"));
    CHECK_FALSE(fs::exists(out));
  }
  SECTION("under a lowered limit (QUENCH_MAX_MB) a small map is refused, and runs with --yes") {
    const auto scene = write_file(dir / "costly.toml", map_scene(300, true));  // ~4 MB of map.csv
    const std::string args = "run " + shell_quote(scene.string()) + " --no-plots --out " + shell_quote(out.string());
    auto r = run_quench(args, dir.path(), "env QUENCH_MAX_MB=1");
    CHECK(r.status == 2);
    CHECK_FALSE(fs::exists(out));
    r = run_quench(args + " --yes", dir.path(), "env QUENCH_MAX_MB=1");
    INFO(r.output);
    CHECK(r.status == 0);
    CHECK_THAT(r.output, Catch::Contains("(--yes given)"));
    CHECK(fs::exists(out / "costly" / "map.csv"));
  }
  SECTION("a limit that is not a positive number is an error naming the variable, never the default") {
    // Before, QUENCH_MAX_SECONDS=abc, -1, nan or 0 was silently replaced by 300 s.
    const auto scene = write_file(dir / "small.toml", map_scene(10, false));
    const std::string args = "run " + shell_quote(scene.string()) + " --no-plots --out " + shell_quote(out.string());
    for (const char* bad : {"abc", "-1", "nan", "0", "inf", "5s"}) {
      const auto r = run_quench(args, dir.path(), std::string("env QUENCH_MAX_SECONDS=") + bad);
      INFO(bad << ": " << r.output);
      CHECK(r.status == 2);
      CHECK_THAT(r.output, Catch::Contains("QUENCH_MAX_SECONDS must be a positive finite number, got '" + std::string(bad) + "'"));
      CHECK_FALSE(fs::exists(out));
    }
    const auto r = run_quench(args, dir.path(), "env QUENCH_MAX_MB=-3");
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains("QUENCH_MAX_MB must be a positive finite number, got '-3'"));
    CHECK(run_quench(args, dir.path(), "env QUENCH_MAX_SECONDS=2.5").status == 0);
  }
  SECTION("quench map and quench table refuse too") {
    auto r = run_quench("map --cells 4000 4000 --full-data --out " + shell_quote(out.string()), dir.path());
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains("--yes"));
    r = run_quench("table --harmonics 100000", dir.path());
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains("K = 100000"));
    CHECK_FALSE(fs::exists(out));
  }
}

namespace {

std::string basin_map_scene(int cells, int points) {
  return "[friction]\nlaw = \"decreasing\"\n[[waveform]]\nshape = \"triangle\"\n[basin]\nv0 = 1.0\nt_end = 200.0\n"
         "x_range = [-1.0, 1.0]\nv_range = [-1.0, 1.0]\npoints = " + std::to_string(points) +
         "\n[basin.tangential]\nwaveform = \"triangle\"\nR_T = 10.0\n[basin.map]\nD_T_range = [2.0, 14.0]\nD_T_points = " +
         std::to_string(cells) + "\nv0_range = [0.6, 1.4]\nv0_points = " + std::to_string(cells) + "\n";
}

double part_seconds(const CostEstimate& c, const std::string& prefix) {
  for (const auto& p : c.parts)
    if (p.what.rfind(prefix, 0) == 0) return p.seconds;
  return -1.0;
}

}  // namespace

TEST_CASE("app cost: a basin map is estimated, within a small factor of its measured time per run", "[app][cost][basin]") {
  // A publication-size map (200 x 200 cells x 1000 initial conditions) is far above the thresholds.
  CHECK(estimate(basin_map_scene(200, 1000)).above({}));
  CHECK(part_seconds(estimate(basin_map_scene(4, 10)), "basin map: 16 cells x 10 runs") > 0.0);
  CHECK(part_seconds(estimate(basin_map_scene(8, 10)), "basin map") ==
        Approx(4.0 * part_seconds(estimate(basin_map_scene(4, 10)), "basin map")));
  // measured: the map's own time per run (CPU time / runs) against the estimate per run
  const Scene s = parse_scene_string(basin_map_scene(2, 4), "cost.toml");
  const SceneResults r = run_scene(s);
  const double measured = r.basin->map->per_run_seconds;
  const double predicted = part_seconds(estimate_cost(s, 1), "basin map") / 16.0;
  INFO("measured " << measured << " s per run, estimated " << predicted << " s");
  CHECK(predicted > measured / 8.0);
  CHECK(predicted < measured * 8.0);
}


TEST_CASE("app cost: every section's estimate is within 3x of its measured time at a few sizes", "[app][cost]") {
  // The constants were measured on the development machine; this one may be faster or slower, so
  // its speed is measured first in the same process, on a baseline the model has long covered (a
  // simulated run), and every estimate is scaled by it before it is compared.
  const Timed baseline = fastest_of(3, simulate_scene(20000.0));
  const double speed = baseline.measured / baseline.estimated;
  INFO("machine: baseline measured " << baseline.measured << " s, estimated " << baseline.estimated << " s");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"optimize nlopt K = 32", optimize_scene("objective = \"g2\"\nnormalisation = \"unit_peak\"\nharmonics = [32]\nevidence_starts = 0\n")},
      {"optimize nlopt K = 64", optimize_scene("objective = \"g2\"\nnormalisation = \"unit_peak\"\nharmonics = [64]\nevidence_starts = 0\n")},
      {"optimize ipopt K = 16, 32", optimize_scene("objective = \"g2\"\nnormalisation = \"unit_peak\"\nsolver = \"ipopt\"\nharmonics = [16, 32]\nevidence_starts = 0\n")},
      {"optimize ipopt gmax K = 48", optimize_scene("objective = \"gmax\"\nnormalisation = \"unit_peak\"\nsolver = \"ipopt\"\nharmonics = [48]\n")},
      {"optimize evidence 8 starts K = 16", optimize_scene("objective = \"g2\"\nnormalisation = \"unit_peak\"\nharmonics = [16]\nevidence_starts = 8\n")},
      {"optimize evidence 32 starts K = 16", optimize_scene("objective = \"g2\"\nnormalisation = \"unit_peak\"\nharmonics = [16]\nevidence_starts = 32\n")},
      {"optimize required_strength K = 8", optimize_scene("objective = \"required_strength\"\nnormalisation = \"unit_rms\"\nharmonics = [8]\nbelt_speed_range = [0.02, 0.17]\nbelt_speed_points = 9\nevidence_starts = 0\n")},
      {"optimize required_strength, decreasing law, K = 2", "[friction]\nlaw = \"decreasing\"\n" + optimize_scene("objective = \"required_strength\"\nnormalisation = \"unit_rms\"\nharmonics = [2]\nbelt_speed_range = [0.4, 1.2]\nbelt_speed_points = 9\nevidence_starts = 0\n")},
      {"optimize robust K = 8, 6 scenarios", optimize_scene("objective = \"required_strength\"\nnormalisation = \"unit_rms\"\nharmonics = [8]\nbelt_speed_range = [0.02, 0.17]\nbelt_speed_points = 9\nevidence_starts = 0\n[optimize.robust]\nlaws = [\"stribeck\", \"decreasing\"]\nv_m = [0.15, 0.2, 0.25]\n")},
      {"pareto K = 16, 11 points", pareto_scene(16, 11)},
      {"pareto K = 32, 11 points", pareto_scene(32, 11)},
      {"finite_rt K = 2, one belt speed", finite_rt_scene(2, "[1.0]")},
      {"finite_rt K = 4, three belt speeds", finite_rt_scene(4, "[0.6, 0.8, 1.0]")},
      {"floquet 40 runs", floquet_scene(40)},
      {"floquet 160 runs", floquet_scene(160)},
      {"quadrature map 200 x 200 at 1e-10", quadrature_map_scene(200, "1e-10")},
      {"quadrature map 100 x 100 at 1e-300", quadrature_map_scene(100, "1e-300")}};
  for (const auto& [what, toml] : cases) {
    const Timed t = timed(toml);
    const double ratio = t.measured / (t.estimated * speed);
    INFO(what << ": measured " << t.measured << " s, estimated " << t.estimated << " s x speed " << speed);
    WARN(what << ": measured / estimated = " << ratio << " (machine speed " << speed << ")");
    CHECK(ratio > 1.0 / 3.0);
    CHECK(ratio < 3.0);
  }
}
