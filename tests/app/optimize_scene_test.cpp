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

const SceneFile optimize_file{"opt.toml"};

const std::string decreasing = "[friction]\nlaw = \"decreasing\"\n\n";

}  // namespace

TEST_CASE("app: an [optimize] scene without waveforms parses with defaults filled in", "[app][optimize]") {
  TempDir dir;
  const Scene s = parse_scene_file(write_file(dir / "opt.toml", "[optimize]\n"));
  REQUIRE(s.optimize);
  CHECK(s.waveforms.empty());
  CHECK(output_sections(s) == std::vector<std::string>{"optimize"});
  const OptimizeSpec& o = *s.optimize;
  const OptimizerOptions defaults;
  CHECK(o.harmonics == std::vector<int>{defaults.harmonics});
  CHECK(o.options.objective == ObjectiveKind::gmax);
  CHECK(o.options.constraints.normalisation == Normalisation::unit_peak);
  CHECK(o.options.solver == SolverKind::nlopt);
  CHECK(o.options.algorithm == NloptAlgorithm::slsqp);
  CHECK(o.options.x_tol_rel == defaults.x_tol_rel);
  CHECK(o.options.max_exchange_rounds == defaults.max_exchange_rounds);
  CHECK_FALSE(o.compare_solver);
  CHECK(o.a_T_max == ObjectiveContext{}.a_T_max);

  const Scene t = parse_scene_file(write_file(dir / "opt2.toml",
      decreasing + "[optimize]\nobjective = \"required_strength\"\nharmonics = 4\nbelt_speed_range = [0.4, 1.2]\n"
                   "belt_speed_points = 5\nslew_rate = 3.0\n"));
  CHECK(t.optimize->harmonics == std::vector<int>{4});
  CHECK(t.optimize->belt_speeds == std::vector<double>{0.4, 0.6, 0.8, 1.0, 1.2});
  CHECK(t.optimize->options.constraints.slew_rate == 3.0);
}

TEST_CASE("app: [optimize] errors name file, line and key", "[app][optimize]") {
  TempDir dir;
  const std::string file = (dir / "opt.toml").string();
  CHECK(optimize_file.error(dir, "[optimize]\nobjective = \"gmax\"\nharmonic = [1, 2]\n") ==
        file + ":3: key 'optimize.harmonic': unknown key 'harmonic', did you mean 'harmonics'? (valid: objective, "
               "harmonics, normalisation, solver, algorithm, compare_solver, compare_max_harmonics, start, seed, starts, "
               "x_tol_rel, f_tol_rel, max_evaluations, feasibility_tol, max_exchange_rounds, initial_cuts, max_seconds, evidence_starts, "
               "slew_rate, coefficient_bound, belt_speeds, belt_speed_range, belt_speed_points, a_T_max, window_a_T, window_v0, "
               "window_nodes, verify, robust)");
  const std::string area = optimize_file.error(dir, decreasing + "[optimize]\nharmonics = [2]\nobjective = \"stribeck_area\"\n");
  CHECK_THAT(area, Catch::StartsWith(file + ":6: key 'optimize.objective': "));
  CHECK_THAT(area, Catch::Contains("Stribeck"));
  CHECK_THAT(optimize_file.error(dir, "[optimize]\nx_tol_rel = 0.0\n"), Catch::StartsWith(file + ":2: key 'optimize.x_tol_rel': "));
  CHECK_THAT(optimize_file.error(dir, "[optimize]\nharmonics = [1, 300]\n"), Catch::StartsWith(file + ":2: key 'optimize.harmonics': "));
  CHECK_THAT(optimize_file.error(dir, "[optimize]\nsolver = \"ipop\"\n"), Catch::Contains("did you mean 'ipopt'?"));
  CHECK_THAT(optimize_file.error(dir, "[optimize]\nstarts = \"many\"\n"), Catch::Contains("key 'optimize.starts': expected an integer"));
  CHECK_THAT(optimize_file.error(dir, "[table]\n"), Catch::Contains("needs at least one [[waveform]]"));
  CHECK_THAT(optimize_file.error(dir, "[optimize]\nmax_seconds = -1.0\n"), Catch::StartsWith(file + ":2: key 'optimize.max_seconds': "));
  // MMA cannot do unit-peak problems: refused with the reason before anything is computed
  const std::string mma = optimize_file.error(dir, "[optimize]\nnormalisation = \"unit_peak\"\nalgorithm = \"mma\"\n");
  CHECK_THAT(mma, Catch::StartsWith(file + ":3: key 'optimize.algorithm': "));
  CHECK_THAT(mma, Catch::Contains("mma cannot solve unit-peak problems"));
}

TEST_CASE("app: unit-rms moment optima carry a family-scan bound, others multistart evidence", "[app][optimize]") {
  TempDir dir;
  // unit rms g2: the sine is the whole class's optimum (bound 1, attained) at every K
  const SceneResults rms = run_scene(parse_scene_file(write_file(dir / "rms.toml",
      "[optimize]\nobjective = \"g2\"\nharmonics = [3]\nnormalisation = \"unit_rms\"\ncompare_solver = true\n")));
  const nlohmann::json jr = results_json(rms)["outputs"]["optimize"]["runs"][0];
  CHECK(jr["result"]["certificate"] == "family scan");
  CHECK(jr["result"]["bound"].get<double>() == Approx(1.0).epsilon(1e-12));
  CHECK(jr["result"]["certificate_detail"]["attained"] == true);
  CHECK(jr["compare"]["certificate"] == "family scan");
  CHECK_THAT(console_summary(rms), Catch::Contains("certificate (family scan): no waveform of the class does better than 1, gap"));
  // unit peak g2: no bound; evidence_starts solves from random starts, reported with their spread
  const SceneResults peak = run_scene(parse_scene_file(write_file(dir / "peak.toml",
      "[optimize]\nobjective = \"g2\"\nharmonics = [3]\nnormalisation = \"unit_peak\"\nevidence_starts = 3\n")));
  const nlohmann::json jp = results_json(peak)["outputs"]["optimize"]["runs"][0]["result"];
  CHECK(jp["certificate"] == "local");
  CHECK(jp["bound"].is_null());
  CHECK(jp["certificate_detail"]["evidence_starts"] == 3);
  CHECK(jp["certificate_detail"]["evidence_beats_optimum"] == false);
  CHECK(results_json(peak)["inputs"]["optimize"]["evidence_starts"] == 3);
  CHECK_THAT(optimize_file.error(dir, "[optimize]\nevidence_starts = -2\n"), Catch::Contains("key 'optimize.evidence_starts': "));
}

TEST_CASE("app: run_scene optimises each K and reports coefficients, termination and comparison", "[app][optimize]") {
  TempDir dir;
  const SceneResults r = optimize_file.run(dir, "[optimize]\nobjective = \"gmax\"\nharmonics = [1, 2]\nnormalisation = \"unit_peak\"\ncompare_solver = true\n");
  REQUIRE(r.optimize);
  REQUIRE(r.optimize->rows.size() == 2);
  CHECK(r.optimize->rows[1].primary.result.objective == Approx(std::sqrt(1.5)).epsilon(1e-9));
  CHECK(r.optimize->rows[1].solver_difference < 1e-6);

  const nlohmann::json j = results_json(r);
  const auto& runs = j["outputs"]["optimize"]["runs"];
  REQUIRE(runs.size() == 2);
  for (const auto& run : runs) {
    CHECK(run["result"]["summary"]["termination"] == "converged");
    CHECK(run["result"]["worst_violation"].get<double>() <= 1e-9);
    CHECK(run["compare"]["summary"]["termination"] == "converged");
  }
  CHECK(runs[1]["result"]["b"].size() == 2);
  // every result carries its certificate: unit-peak gmax has the dual-LP bound, sqrt(3/2) at K = 2
  for (const auto& run : runs) {
    CHECK(run["result"]["certificate"] == "dual LP");
    CHECK(run["result"]["gap"].get<double>() >= -1e-12);
    CHECK(run["result"]["gap"].get<double>() <= 1e-8);
  }
  CHECK(runs[1]["result"]["bound"].get<double>() == Approx(std::sqrt(1.5)).epsilon(1e-9));
  CHECK_THAT(console_summary(r), Catch::Contains("certificate (dual LP): no waveform of the class does better than"));
  CHECK(j["inputs"]["optimize"]["x_tol_rel"] == 1e-12);
  const auto& comparison = j["outputs"]["optimize"]["comparison"];
  REQUIRE(comparison.size() == 2);
  CHECK(comparison[0]["sine"].get<double>() == Approx(1.0));
  CHECK(comparison[0]["square"].get<double>() == Approx(M_PI / 2));

  std::size_t checked = 0;
  for (const auto& f : csv_files(r)) {
    INFO(f.name);
    CHECK(f.content.find("nan") == std::string::npos);
    CHECK(f.content.find("inf") == std::string::npos);
    ++checked;
  }
  CHECK(checked == 4);
  const std::string console = console_summary(r);
  CHECK_THAT(console, Catch::Contains("converged"));
  CHECK_THAT(console, !Catch::Contains("NOT converged"));
}

TEST_CASE("app: a run that did not converge is shown as NOT converged, never as optimal", "[app][optimize]") {
  TempDir dir;
  // feasibility_tol = 1e-15 is below what rounding allows: the run cannot be proven optimal.
  const SceneResults r = optimize_file.run(dir, "[optimize]\nharmonics = [4, 16]\nfeasibility_tol = 1e-15\n");
  REQUIRE(r.optimize);
  std::size_t not_optimal = 0;
  for (const auto& row : r.optimize->rows) not_optimal += row.primary.optimal() ? 0 : 1;
  REQUIRE(not_optimal >= 1);
  const std::string console = console_summary(r);
  std::size_t shown = 0;
  for (auto at = console.find("NOT converged: "); at != std::string::npos; at = console.find("NOT converged: ", at + 1)) ++shown;
  CHECK(shown == not_optimal);
  const nlohmann::json j = results_json(r);
  for (std::size_t i = 0; i < r.optimize->rows.size(); ++i)
    CHECK(j["outputs"]["optimize"]["runs"][i]["result"]["optimal"] == r.optimize->rows[i].primary.optimal());
}

TEST_CASE("app: the map of a Stribeck scene includes the optimum of the largest K", "[app][optimize]") {
  TempDir dir;
  const SceneResults r = optimize_file.run(dir, "[[waveform]]\nshape = \"sine\"\n\n[optimize]\nharmonics = [1, 3]\n\n"
      "[map]\na_T_range = [0.0, 0.2]\nv0_range = [0.0, 0.25]\ncells = [8, 8]\nboundary_points = 0\narea = false\n");
  REQUIRE(r.map);
  REQUIRE(r.map->waveforms.size() == 2);
  CHECK(r.map->waveforms[1].waveform == "optimum K=3");
  CHECK(r.optimize->map_waveform == "optimum K=3");
}

TEST_CASE("app: the map takes the largest K that is optimal, not a larger one that stopped early", "[app][optimize]") {
  // One exchange round of 10 evaluations cannot settle K = 8 (its continuum check fails), while
  // K = 1 under unit peak is the sine itself: the map must draw K = 1 and call nothing else optimum.
  TempDir dir;
  const SceneResults r = optimize_file.run(dir, "[[waveform]]\nshape = \"sine\"\n\n[optimize]\nharmonics = [1, 8]\nmax_evaluations = 10\nmax_exchange_rounds = 1\n\n"
      "[map]\na_T_range = [0.0, 0.2]\nv0_range = [0.0, 0.25]\ncells = [8, 8]\nboundary_points = 0\narea = false\n");
  REQUIRE(r.optimize->rows.size() == 2);
  REQUIRE(r.optimize->rows[0].primary.optimal());
  REQUIRE_FALSE(r.optimize->rows[1].primary.optimal());
  CHECK(r.optimize->map_waveform == "optimum K=1");
  CHECK_FALSE(r.notices.complete());

  // With no optimal K at all, the largest K's coefficients are drawn under a label that says so.
  OptimizeOutput none = *r.optimize;
  none.rows.erase(none.rows.begin());
  const auto w = optimum_waveform(r.scene, none);
  REQUIRE(w);
  CHECK(w->label == "best found K=8 (max_iterations)");
}

TEST_CASE("app: an infeasible optimisation scene ends with a clear message and no optimum", "[app][optimize]") {
  TempDir dir;
  const SceneResults r = optimize_file.run(dir, "[optimize]\nobjective = \"gmax\"\nnormalisation = \"unit_rms\"\nharmonics = 4\ncoefficient_bound = 0.1\n");
  REQUIRE(r.optimize);
  const auto& run = r.optimize->rows.front().primary;
  CHECK(run.result.summary.termination == Termination::infeasible);
  CHECK(run.result.b.empty());
  CHECK_THAT(console_summary(r), Catch::Contains("NOT converged: infeasible") && Catch::Contains("coefficient_bound"));
  const nlohmann::json j = results_json(r);
  CHECK(j["outputs"]["optimize"]["comparison"][0]["optimum"].is_null());
  for (const auto& f : csv_files(r)) CHECK_THAT(f.content, !Catch::Contains("nan"));
}

TEST_CASE("app: [optimize.verify] checks the optimum and the exact shapes by simulation, as [verify] does",
          "[app][optimize][verify]") {
  TempDir dir;
  // Unit-peak gmax with K = 1 is the sine itself: its simulated boundary is the sine's.
  const std::string verify = "[optimize.verify]\nv0 = 1.0\nR_T = 10\na_T_range = [0.3, 0.6]\nscan_points = 4\n"
                             "a_T_tol = 1e-3\nduration = 60.0\n";
  const SceneResults r = optimize_file.run(dir, decreasing + "[optimize]\nobjective = \"gmax\"\nharmonics = [1]\n" + verify);
  REQUIRE(r.optimize);
  REQUIRE(r.optimize->verify);
  const ConvergenceOutput& out = *r.optimize->verify;
  REQUIRE(out.points.size() == 4);  // the optimum, then sine, triangle, square
  CHECK(out.points[0].waveform == "optimum K=1");
  CHECK(out.points[1].waveform == "sine");
  CHECK(out.points[3].waveform == "square");
  REQUIRE(out.points[0].simulated.size() == 1);
  REQUIRE(out.points[1].simulated.size() == 1);
  CHECK(out.points[0].simulated[0].lo == Approx(out.points[1].simulated[0].lo).margin(1e-3));
  CHECK(out.points[1].simulated[0].lo == Approx(0.44263).margin(1e-3));  // tests/studies/simulated_map_test.cpp
  CHECK(out.points[1].averaging[0].lo == Approx(0.447121).margin(1e-6));

  const auto files = csv_files(r);
  CHECK(std::any_of(files.begin(), files.end(), [](const OutputFile& f) { return f.name == "optimize_verify.csv"; }));
  const auto scripts = plot_scripts(r);
  CHECK(std::any_of(scripts.begin(), scripts.end(), [](const PlotScript& p) { return p.script_name == "optimize_verify.gp"; }));
  const nlohmann::json j = results_json(r);
  CHECK(j["inputs"]["optimize"]["verify"]["references"] == true);
  CHECK(j["outputs"]["optimize"]["verify"]["points"].size() == 4);
  CHECK_THAT(console_summary(r), Catch::Contains("optimum verified by simulation"));

  // No optimum (infeasible): nothing to verify, and the result says why.
  const Scene none = parse_scene_file(write_file(dir / "none.toml",
      decreasing + "[optimize]\nnormalisation = \"unit_rms\"\nharmonics = 4\ncoefficient_bound = 0.1\n" + verify));
  const SceneResults n = run_scene(none);
  CHECK(!n.optimize->verify);
  CHECK_THAT(n.optimize->verify_reason, Catch::Contains("no optimum"));
  CHECK_THAT(console_summary(n), Catch::Contains("optimum not verified"));
}

TEST_CASE("app: a unit-peak optimum held below peak 1 by a slew bound is not reported converged, and marks incomplete",
          "[app][optimize][incomplete]") {
  // K = 1: g = b sin t has slew |b|, so slew_rate = 0.7 caps the peak at 0.7 (> 2/pi: not ruled
  // out before the solve). The solver converges on peak <= 1; the label says peak = 1.
  TempDir dir;
  const std::string text = "[optimize]\nobjective = \"gmax\"\nnormalisation = \"unit_peak\"\nharmonics = 1\nslew_rate = 0.7\n";
  const SceneResults r = run_scene(parse_scene_file(write_file(dir / "capped.toml", text)));
  const OptimizeRun& run = r.optimize->rows.front().primary;
  CHECK(run.result.summary.termination == Termination::converged);
  CHECK(run.result.moments.peak == Approx(0.7).epsilon(1e-9));
  CHECK(run.below_unit_peak);
  CHECK_FALSE(run.optimal());
  CHECK_THAT(console_summary(r), Catch::Contains("NOT unit peak: peak 0.7 < 1"));
  REQUIRE(r.notices.incomplete.size() == 1);
  CHECK(r.notices.incomplete[0].key == "optimize");
  CHECK_THAT(r.notices.incomplete[0].message, Catch::Contains("K = 1 (nlopt): peaks at 0.7, not 1"));
  CHECK(results_json(r)["outputs"]["optimize"]["runs"][0]["result"]["below_unit_peak"] == true);

  const auto cli = app::test::run_quench("run " + app::test::shell_quote((dir / "capped.toml").string()) + " --no-plots --out " +
                                        app::test::shell_quote((dir / "out").string()),
                                    dir.path());
  CHECK(cli.status == exit_code::incomplete);
}

TEST_CASE("app: an infeasible slew bound gives the same verdict and reason at every K; a converged optimum no notice",
          "[app][optimize][incomplete]") {
  TempDir dir;
  const SceneResults r = run_scene(parse_scene_file(write_file(
      dir / "slew.toml", "[optimize]\nobjective = \"g2\"\nnormalisation = \"unit_rms\"\nharmonics = [4, 8]\nslew_rate = 0.5\n")));
  REQUIRE(r.optimize->rows.size() == 2);
  for (const auto& row : r.optimize->rows) CHECK(row.primary.result.summary.termination == Termination::infeasible);
  CHECK(r.optimize->rows[0].primary.result.summary.message == r.optimize->rows[1].primary.result.summary.message);
  REQUIRE(r.notices.incomplete.size() == 2);
  CHECK_THAT(r.notices.incomplete[1].message, Catch::Contains("K = 8 (nlopt): infeasible") && Catch::Contains("slew_rate = 0.5"));

  // K = 1 unit peak gmax is the sine b = [1], converged, peak exactly 1
  const SceneResults ok = run_scene(parse_scene_file(
      write_file(dir / "sine.toml", "[optimize]\nobjective = \"gmax\"\nnormalisation = \"unit_peak\"\nharmonics = 1\n")));
  CHECK(ok.optimize->rows.front().primary.optimal());
  CHECK(ok.notices.complete());
}

TEST_CASE("app: an optimum that breaks (32) is INCOMPLETE, and one that keeps it is not", "[app][optimize][condition_32]") {
  TempDir dir;
  // K = 1 at unit peak is the sine. With mu_m = 0 (a1 = -3, a3 = 25) its least D below a_T G_max
  // is 0.01 + 0.8/(pi a) - 3 + 37.5 a^2 at a^3 = 0.8/(75 pi): -0.449 (by hand, v0 = 0).
  const std::string scene = "[friction]\nlaw = \"stribeck\"\nmu_s = 0.4\nmu_m = 0.0\nv_m = 0.2\n"
                            "[optimize]\nobjective = \"stribeck_area\"\nharmonics = 1\n";
  const SceneResults r = optimize_file.run(dir, scene);
  REQUIRE(r.optimize.has_value());
  const auto& c = r.optimize->rows.at(0).primary.result.condition_32;
  REQUIRE(c.has_value());
  CHECK(c->min_D == Approx(-0.449).margin(1e-3));
  CHECK(c->v == Approx(0.0).margin(1e-12));
  CHECK(results_json(r)["outputs"]["optimize"]["runs"][0]["result"]["condition_32"]["holds"] == false);
  REQUIRE_FALSE(r.notices.complete());
  const auto it = std::find_if(r.notices.incomplete.begin(), r.notices.incomplete.end(),
                               [](const Notice& n) { return n.key == "optimize.objective"; });
  REQUIRE(it != r.notices.incomplete.end());
  CHECK_THAT(it->message, Catch::Contains("breaks (32)") && Catch::Contains("at a_T = ") && Catch::Contains("stribeck_area"));

  // the paper's mu_m = 0.29: the sine keeps (32) (least D 0.8377), no notice and no field
  const SceneResults ok = optimize_file.run(dir, "[optimize]\nobjective = \"stribeck_area\"\nharmonics = 1\n");
  REQUIRE(ok.optimize->rows.at(0).primary.result.condition_32.has_value());
  CHECK(ok.optimize->rows.at(0).primary.result.condition_32->holds());
  CHECK_FALSE(results_json(ok)["outputs"]["optimize"]["runs"][0]["result"].contains("condition_32"));
  CHECK(std::none_of(ok.notices.incomplete.begin(), ok.notices.incomplete.end(),
                     [](const Notice& n) { return n.key == "optimize.objective"; }));
}
