// The gnuplot scripts and the data they read: readable plots (keys, branches, scales, sections)
// that gnuplot draws without error.
#include <algorithm>
#include <map>
#include <cmath>
#include <sstream>

#include <catch2/catch.hpp>

#include "app/boundary_branches.hpp"
#include "app/output_detail.hpp"
#include "app/plot_data.hpp"
#include "app/reports.hpp"
#include "app_test_util.hpp"

using namespace quench;
using namespace quench::app;
using namespace quench::studies;
using quench::app::test::read_file;
using quench::app::test::TempDir;

namespace fs = std::filesystem;

namespace {

/// The paper's friction parameters under `law` ("stribeck" or "decreasing").
std::string friction(const std::string& law) {
  return "\n[friction]\nlaw = \"" + law + "\"\nmu_s = 0.4\nmu_m = 0.29\nv_m = 0.2\n";
}
const std::string stribeck_friction = friction("stribeck");

SceneResults run(const std::string& toml) { return run_scene(parse_scene_string(toml, "plots.toml")); }

const PlotScript& script(const std::vector<PlotScript>& scripts, const std::string& name) {
  const auto it = std::find_if(scripts.begin(), scripts.end(), [&](const PlotScript& s) { return s.script_name == name; });
  REQUIRE(it != scripts.end());
  return *it;
}

const OutputFile& csv(const std::vector<OutputFile>& files, const std::string& name) {
  const auto it = std::find_if(files.begin(), files.end(), [&](const OutputFile& f) { return f.name == name; });
  REQUIRE(it != files.end());
  return *it;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

/// The rows of a CSV text (header dropped), split at commas.
std::vector<std::vector<std::string>> rows(const std::string& text) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::string f;
    std::istringstream l(line);
    while (std::getline(l, f, ',')) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    out.push_back(fields);
  }
  return out;
}

/// Writes the results with plots and returns the notes (gnuplot's complaints); "skip" without gnuplot.
std::vector<std::string> plot_notes(const SceneResults& r, const TempDir& dir) {
  if (find_on_path("gnuplot").empty()) return {"skip"};
  return write_results(r, dir / "out").notes;
}

}  // namespace

TEST_CASE("app plots: boundary branches follow overlapping intervals one to one", "[app][plots]") {
  // Two bands at each a_T, then one band splitting into two: the split starts two new branches.
  const std::vector<BoundaryColumn> columns{{0.0, {{-0.2, -0.1}, {0.1, 0.2}}},
                                            {0.1, {{-0.19, -0.11}, {0.11, 0.19}}},
                                            {0.2, {{-0.15, 0.3}}},
                                            {0.3, {{0.0, 0.1}, {0.2, 0.3}}},
                                            {0.4, {}}};
  const auto b = boundary_branches(columns);
  REQUIRE(b.size() == 5);
  CHECK(b[0] == std::vector<int>{0, 1});
  CHECK(b[1] == std::vector<int>{0, 1});
  CHECK(b[2] == std::vector<int>{2});  // overlaps both bands before it: joins neither
  CHECK(b[3] == std::vector<int>{3, 4});
  CHECK(b[4].empty());
  CHECK(branch_count(b) == 5);
}

TEST_CASE("app plots: a map with two unstable bands per a_T draws each boundary branch as its own curve",
          "[app][plots]") {
  // v0 in [-0.25, 0.25]: sliding is unstable for v0 in (a_T, v_upper) and, mirrored, in
  // (-v_upper, -a_T) (the law is odd in v), so each a_T below the nose has two bands.
  const SceneResults r = run(stribeck_friction + R"(
[[waveform]]
shape = "sine"
[map]
a_T_range = [0.0, 0.25]
v0_range = [-0.25, 0.25]
cells = [4, 4]
boundary_points = 21
area = false
)");
  const auto table = rows(csv(csv_files(r), "boundaries.csv").content);
  REQUIRE(!table.empty());
  // Two branches: the one below v0 = 0 first (all its rows), then the one above, each a_T ascending.
  std::vector<std::string> branch_of_row;
  for (const auto& row : table) {
    REQUIRE(row.size() == 5);
    branch_of_row.push_back(row[4]);
    const double lo = std::stod(row[2]), hi = std::stod(row[3]);
    if (row[4] == "0") CHECK(hi <= 0.0);
    else CHECK(lo >= 0.0);
  }
  CHECK(std::is_sorted(branch_of_row.begin(), branch_of_row.end()));
  CHECK(branch_of_row.front() == "0");
  CHECK(branch_of_row.back() == "1");
  const std::string gp = script(plot_scripts(r), "map.gp").content;
  CHECK(count(gp, "with filledcurves") == 2);  // one band per branch
  CHECK(count(gp, "title 'unstable, sine'") == 1);  // keyed once
  CHECK_THAT(gp, Catch::Contains("$5 == 0") && Catch::Contains("$5 == 1"));
}

TEST_CASE("app plots: an infeasible coefficient bound leaves a convergence plot gnuplot draws without error",
          "[app][plots]") {
  // unit rms needs (1/2) sum b_k^2 = 1, but |b_k| <= 0.1 allows at most K/200: no K has an
  // optimum, so no gap pi/2 - G_max either (gnuplot refused the all-undefined log axis).
  for (const char* objective : {"gmax", "g2"}) {
    INFO(objective);
    const SceneResults r = run(std::string("[optimize]\nobjective = \"") + objective +
                               "\"\nharmonics = [1, 2, 4]\nnormalisation = \"unit_rms\"\ncoefficient_bound = 0.1\n");
    for (const auto& row : r.optimize->rows) REQUIRE(row.primary.result.b.empty());
    const auto scripts = plot_scripts(r);
    const std::string gp = script(scripts, "optimize_convergence.gp").content;
    CHECK_THAT(gp, Catch::Contains("no K produced an optimum"));
    CHECK_THAT(gp, !Catch::Contains("logscale y2") && !Catch::Contains("using 1:2 "));
    CHECK(count(gp, "title 'exact ") == 3);  // the exact shapes still drawn
    TempDir dir;
    const auto notes = plot_notes(r, dir);
    if (notes == std::vector<std::string>{"skip"}) {
      WARN("gnuplot not on PATH: script not run");
      continue;
    }
    CHECK(notes.empty());
    CHECK(fs::file_size(dir / "out" / "optimize_convergence.png") > 0);
  }
}

TEST_CASE("app plots: the optimum plot draws every K that produced coefficients, labelled in symbols",
          "[app][plots]") {
  const SceneResults r = run("[optimize]\nobjective = \"gmax\"\nharmonics = [1, 2, 3, 4, 6, 8]\nnormalisation = \"unit_peak\"\n");
  const auto scripts = plot_scripts(r);
  const std::string g = script(scripts, "optimum_g.gp").content;
  for (int K : {1, 2, 3, 4, 6, 8}) CHECK_THAT(g, Catch::Contains("($1 == " + std::to_string(K) + " ? $3 : NaN)"));
  CHECK(count(g, "title 'optimum K = ") == 6);
  const std::string c = script(scripts, "optimize_convergence.gp").content;
  CHECK_THAT(c, Catch::Contains("set ylabel '{/:Italic G}_{max}'"));  // not the scene key 'gmax'
  CHECK_THAT(c, Catch::Contains("logscale y2"));                      // unit peak G_max < pi/2: a gap to draw
}

namespace {
const std::string long_simulation = friction("decreasing") + R"(
[[waveform]]
shape = "triangle"
[simulate]
t_end = 600.0
v0 = 1.0
[simulate.tangential]
waveform = "triangle"
D_T = [0.0, 8.0]
[simulate.outputs]
series = true
series_interval = 0.02
poincare = true
verdict = true
)";
}  // namespace

TEST_CASE("app plots: min/max decimation is bounded and keeps the extremes, ends and time order", "[app][plots]") {
  std::vector<SimPoint> p;
  for (int i = 0; i < 100001; ++i) p.push_back({0.01 * i, std::sin(0.37 * i) * (1.0 + 1e-5 * i), 0.0});
  p[54321].x = 7.0;  // a spike between samples: a stride would miss it
  const auto d = decimate_min_max(p, 4000);
  CHECK(d.size() <= 4000);
  CHECK(d.size() >= 3000);
  CHECK(d.front().t == p.front().t);
  CHECK(d.back().t == p.back().t);
  CHECK(std::is_sorted(d.begin(), d.end(), [](const SimPoint& a, const SimPoint& b) { return a.t < b.t; }));
  CHECK(std::any_of(d.begin(), d.end(), [](const SimPoint& q) { return q.x == 7.0; }));
  const auto lowest = std::min_element(p.begin(), p.end(), [](const SimPoint& a, const SimPoint& b) { return a.x < b.x; });
  CHECK(std::any_of(d.begin(), d.end(), [&](const SimPoint& q) { return q.t == lowest->t; }));
  CHECK(decimate_min_max(std::vector<SimPoint>(p.begin(), p.begin() + 10), 4000).size() == 10);  // short: untouched
}

TEST_CASE("app plots: a long simulation's plots read bounded data; Poincare skips the transient; one x scale",
          "[app][plots]") {
  Scene scene = parse_scene_string(long_simulation, "plots.toml");
  scene.full_data = true;
  SceneResults r = run_scene(scene);
  REQUIRE(r.simulate->runs.size() == 2);
  REQUIRE(r.simulate->runs[0].series.size() > 20000);  // 600 / 0.02
  // By default time_series.csv is itself bounded and the plot reads it.
  r.scene.full_data = false;
  CHECK(rows(csv(csv_files(r), "time_series.csv").content).size() <= 2 * series_rows_per_run);
  CHECK_THAT(script(plot_scripts(r), "displacement.gp").content, Catch::Contains("plot 'time_series.csv'"));
  r.scene.full_data = true;
  const auto files = csv_files(r);
  const auto scripts = plot_scripts(r);
  // Full data: the plot reads the reduced copy, at most plot_points_per_run rows per run.
  const auto full = rows(csv(files, "time_series.csv").content);
  const auto reduced = rows(csv(files, "time_series_plot.csv").content);
  CHECK(full.size() == r.simulate->runs[0].series.size() + r.simulate->runs[1].series.size());
  CHECK(reduced.size() <= 2 * plot_points_per_run);
  const std::string d = script(scripts, "displacement.gp").content;
  CHECK_THAT(d, Catch::Contains("plot 'time_series_plot.csv'") && !Catch::Contains("plot 'time_series.csv'"));
  // One y range for both panels, set once before the multiplot, holding every x of both runs.
  CHECK(count(d, "set yrange") == 1);
  CHECK_THAT(d, Catch::Contains("one x scale for all panels"));
  // Poincare: the tail the long-run verdict judges, t >= (1 - 0.2) 600 = 480, said in the title.
  const std::string p = script(scripts, "poincare.gp").content;
  CHECK_THAT(p, Catch::Contains("$5 >= 480)"));
  CHECK_THAT(p, Catch::Contains("section t = 2 pi n / R_T (R_T = 10), t >= 480 (transient skipped)"));
  // 600 R_T / 2 pi = 954 section points per run: under the bound, so the plot reads poincare.csv itself.
  CHECK_THAT(p, Catch::Contains("'poincare.csv'"));
  TempDir dir;
  const auto notes = plot_notes(r, dir);
  if (notes != std::vector<std::string>{"skip"}) CHECK(notes.empty());
}

TEST_CASE("app plots: the Poincare plot data of a long run holds only the tail, bounded", "[app][plots]") {
  std::vector<SimPoint> p;
  for (int n = 0; n < 20000; ++n) p.push_back({2.0 * M_PI * n / 10.0, 0.0, 0.0});
  const auto tail = tail_points(p, 10000.0, 4000);
  REQUIRE(!tail.empty());
  CHECK(tail.size() <= 4000);
  CHECK(tail.front().t >= 10000.0);
  CHECK(tail.back().t == p.back().t);  // the state the run ended in
}

TEST_CASE("app plots: write_results reports progress while writing files and running each plot", "[app][plots]") {
  const SceneResults r = run(stribeck_friction + "[[waveform]]\nshape = \"sine\"\n[map]\na_T_range = [0.0, 0.25]\n"
                                        "v0_range = [0.0, 0.25]\ncells = [4, 4]\nboundary_points = 5\n");
  std::map<std::string, std::vector<std::pair<std::size_t, std::size_t>>> calls;
  const ProgressFactory record = [&](const std::string& label) -> ProgressCallback {
    return [&calls, label](std::size_t done, std::size_t total) { calls[label].push_back({done, total}); };
  };
  TempDir dir;
  (void)write_results(r, dir / "out", {false}, record);
  REQUIRE(calls.count("writing results") == 1);
  const auto& w = calls["writing results"];
  CHECK(w.back().first == w.back().second);  // ends at 100 %
  CHECK(w.size() == csv_files(r).size());    // one step per file
  CHECK(calls.count("plots") == 0);          // --no-plots: no gnuplot, no bar
  if (find_on_path("gnuplot").empty()) return;
  calls.clear();
  (void)write_results(r, dir / "out2", {true}, record);
  const auto& p = calls["plots"];
  REQUIRE(p.size() == plot_scripts(r).size());  // a step per plot
  CHECK(p.back() == std::make_pair(p.size(), p.size()));
}

TEST_CASE("app plots: a map without traced boundaries keys its unstable cells per waveform, distinguishably",
          "[app][plots]") {
  const SceneResults r = run(stribeck_friction + "[[waveform]]\nshape = \"sine\"\n[[waveform]]\nshape = \"square\"\n[map]\n"
                                        "a_T_range = [0.0, 0.25]\nv0_range = [0.0, 0.25]\ncells = [6, 6]\nboundary_points = 0\n");
  const std::string gp = script(plot_scripts(r), "map.gp").content;
  CHECK_THAT(gp, Catch::Contains("title 'unstable, sine'") && Catch::Contains("title 'unstable, square'"));
  // Each waveform its own colour, the later one drawn smaller so the earlier one shows around it.
  CHECK_THAT(gp, Catch::Contains("ps 0.6 lc 1 title 'unstable, sine'"));
  CHECK_THAT(gp, Catch::Contains("ps 0.45 lc 2 title 'unstable, square'"));
  CHECK_THAT(gp, Catch::Contains("set xlabel 'dither strength {/:Italic a_T}'"));
}
