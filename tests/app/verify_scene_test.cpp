#include <catch2/catch.hpp>

#include "app/scene_sections.hpp"

#include <cmath>

#include "app/reports.hpp"
#include "app/scene_parse.hpp"
#include "app_test_util.hpp"

using namespace quench;
using namespace quench::app;
using namespace quench::studies;
using namespace quench::app::test;

namespace {

const std::string decreasing_sine = "[friction]\nlaw = \"decreasing\"\n\n[[waveform]]\nshape = \"sine\"\n\n";

const SceneFile verify_file{"verify.toml"};

}  // namespace

TEST_CASE("app: a [verify] scene parses with every default filled in", "[app][verify]") {
  TempDir dir;
  const Scene s = verify_file.parse(dir, decreasing_sine + "[[waveform]]\nshape = \"square\"\n\n[verify]\nv0 = 1.0\n");
  REQUIRE(s.verify);
  CHECK(output_sections(s) == std::vector<std::string>{"verify"});
  const ConvergenceSpec& v = *s.verify;
  CHECK(v.waveforms == std::vector<std::string>{"sine", "square"});  // every [[waveform]]
  CHECK(v.v0 == std::vector<double>{1.0});
  CHECK(v.R_T == std::vector<double>{10.0, 20.0, 50.0, 100.0});
  CHECK(v.a_T_range == Range{0.0, 2.0});
  CHECK(v.scan_points == 16);
  CHECK(v.a_T_tol == 1e-5);
  CHECK(v.growth.perturbation == 1e-3);
  CHECK(v.growth.duration == 150.0);
  CHECK(v.growth.skip == 10.0);
  CHECK(v.growth.integrator.rel_tol == IntegratorOptions{}.rel_tol);
  // the same keys under [optimize.verify], with references instead of waveform labels
  const Scene o = verify_file.parse(dir, "[friction]\nlaw = \"decreasing\"\n[optimize]\nobjective = \"required_strength\"\n"
                             "belt_speeds = [1.0]\n[optimize.verify]\nv0 = [0.9, 1.1]\nR_T = 20\n"
                             "[optimize.verify.integrator]\nrel_tol = 1e-9\n");
  REQUIRE(o.optimize->verify);
  CHECK(o.optimize->verify->v0 == std::vector<double>{0.9, 1.1});
  CHECK(o.optimize->verify->R_T == std::vector<double>{20.0});
  CHECK(o.optimize->verify->references);
  CHECK(o.optimize->verify->growth.integrator.rel_tol == 1e-9);
}

TEST_CASE("app: [verify] and [optimize.verify] errors name file, line and key", "[app][verify]") {
  TempDir dir;
  const std::string file = (dir / "verify.toml").string();
  CHECK(verify_file.error(dir, decreasing_sine + "[verify]\nv0 = 1.0\nR_t = [10]\n") ==
        file + ":9: key 'verify.R_t': unknown key 'R_t', did you mean 'R_T'? (valid: waveform, v0, R_T, a_T_range, "
               "scan_points, a_T_tol, perturbation, duration, skip, integrator)");
  CHECK(verify_file.error(dir, decreasing_sine + "[verify]\nR_T = [10]\n") ==
        file + ":7: key 'verify.v0': missing: name the belt speeds, v0 = [...] (the boundary in a_T is found at each)");
  CHECK_THAT(verify_file.error(dir, decreasing_sine + "[verify]\nv0 = 1.0\nR_T = [10, 0]\n"),
             Catch::StartsWith(file + ":9: key 'verify.R_T': must be > 0, got 0"));
  CHECK_THAT(verify_file.error(dir, decreasing_sine + "[verify]\nv0 = 1.0\nR_T = [10, 10]\n"),
             Catch::StartsWith(file + ":9: key 'verify.R_T': value 10 listed twice"));
  CHECK_THAT(verify_file.error(dir, decreasing_sine + "[verify]\nv0 = [1.0, -1.0]\n"),
             Catch::StartsWith(file + ":8: key 'verify.v0': must be > 0"));
  CHECK_THAT(verify_file.error(dir, decreasing_sine + "[verify]\nv0 = 1.0\na_T_range = [1.0, 0.5]\n"),
             Catch::StartsWith(file + ":9: key 'verify.a_T_range': range needs lo < hi"));
  CHECK_THAT(verify_file.error(dir, decreasing_sine + "[verify]\nv0 = 1.0\na_T_range = [0.4, 0.5]\na_T_tol = 0.2\n"),
             Catch::StartsWith(file + ":10: key 'verify.a_T_tol': must be smaller than the a_T_range width"));
  CHECK_THAT(verify_file.error(dir, decreasing_sine + "[verify]\nv0 = 1.0\nscan_points = 1\n"),
             Catch::StartsWith(file + ":9: key 'verify.scan_points': must be between 2 and 10000"));
  CHECK_THAT(verify_file.error(dir, decreasing_sine + "[verify]\nv0 = 1.0\nduration = 20.0\nskip = 20.0\n"),
             Catch::StartsWith(file + ":10: key 'verify.skip': must be in [0, duration)"));
  CHECK_THAT(verify_file.error(dir, decreasing_sine + "[verify]\nv0 = 1.0\nwaveform = \"sin\"\n"),
             Catch::StartsWith(file + ":9: key 'verify.waveform': unknown waveform label 'sin', did you mean 'sine'?"));
  CHECK_THAT(verify_file.error(dir, decreasing_sine + "[verify]\nv0 = 1.0\n[verify.integrator]\nrel_tol = 0.5\n"),
             Catch::StartsWith(file + ":10: key 'verify.integrator.rel_tol': "));
  CHECK_THAT(verify_file.error(dir, "[friction]\nlaw = \"decreasing\"\n[verify]\nv0 = 1.0\n"),
             Catch::Contains("key 'waveform': the scene needs at least one [[waveform]]"));
  CHECK_THAT(verify_file.error(dir, "[simulate]\neffects = [\"friction\"]\n[verify]\nv0 = 1.0\n"),
             Catch::StartsWith(file + ":3: key 'verify.waveform': needs at least one waveform"));
  // [optimize.verify]: no waveform labels (it verifies the optimum), same value checks
  CHECK_THAT(verify_file.error(dir, "[optimize]\n[optimize.verify]\nv0 = 1.0\nwaveform = \"sine\"\n"),
             Catch::StartsWith(file + ":4: key 'optimize.verify.waveform': unknown key 'waveform'") &&
                 Catch::Contains("references"));
  CHECK_THAT(verify_file.error(dir, "[optimize]\n[optimize.verify]\nv0 = 1.0\nperturbation = 0.0\n"),
             Catch::StartsWith(file + ":4: key 'optimize.verify.perturbation': must be > 0"));
}

TEST_CASE("app: [verify] finds the simulated boundary converging to averaging's like 1/R_T^2, with CSV, JSON and plot",
          "[app][verify]") {
  // Decreasing law, sine, v0 = 1: averaging's lower end 0.447121; simulation 0.44263 (R_T = 10)
  // and 0.44600 (R_T = 20) (tests/studies/simulated_map_test.cpp,
  // docs/guide/verifying-by-simulation.md). Only the lower end lies inside the range; the
  // bisection tolerance 1e-4 resolves errors of 4.5e-3 and 1.1e-3.
  TempDir dir;
  const Scene s = verify_file.parse(dir, decreasing_sine + "[verify]\nv0 = 1.0\nR_T = [20, 10]\na_T_range = [0.3, 0.6]\n"
                                               "scan_points = 4\na_T_tol = 1e-4\nduration = 80.0\n");
  const SceneResults r = run_scene(s);
  REQUIRE(r.verify);
  const ConvergenceOutput& out = *r.verify;
  REQUIRE(out.points.size() == 2);
  CHECK(out.points[0].R_T == 20.0);  // spec order
  for (const auto& p : out.points) {
    REQUIRE(p.averaging.size() == 1);
    CHECK(p.averaging[0].lo == Approx(0.447121).margin(1e-6));
    CHECK(p.averaging[0].hi == 0.6);  // the range edge
    REQUIRE(p.simulated.size() == 1);
    CHECK(p.match == std::vector<int>{0});
    REQUIRE(p.uncertainty.size() == 1);
    CHECK(p.uncertainty[0].lo < 1e-3);  // the sine's growth-rate fit resolves the end (1.5e-4 at duration 80)
    CHECK(std::isnan(p.uncertainty[0].hi));  // a range edge
  }
  REQUIRE(out.ends.size() == 1);  // the upper end is the range edge, not a boundary
  const ConvergenceEnd& e = out.ends[0];
  CHECK_FALSE(e.upper);
  REQUIRE(e.R_T == std::vector<double>{10.0, 20.0});  // ascending
  CHECK(e.error[0] == Approx(-0.00449).margin(1e-4));
  CHECK(e.error[1] == Approx(-0.00112).margin(1e-4));
  REQUIRE(e.order.value);
  CHECK(*e.order.value == Approx(-2.0).margin(0.25));

  const auto files = csv_files(r);
  const auto csv = std::find_if(files.begin(), files.end(), [](const OutputFile& f) { return f.name == "verify.csv"; });
  REQUIRE(csv != files.end());
  CHECK_THAT(csv->content, Catch::StartsWith("waveform,v0,R_T,interval,sim_lo,sim_hi,avg_lo,avg_hi,error_lo,error_hi,"));
  CHECK(std::count(csv->content.begin(), csv->content.end(), '\n') == 3);  // header + one row per R_T
  const auto scripts = plot_scripts(r);
  const auto gp = std::find_if(scripts.begin(), scripts.end(), [](const PlotScript& p) { return p.script_name == "verify.gp"; });
  REQUIRE(gp != scripts.end());
  CHECK(gp->image_name == "verify.png");
  CHECK_THAT(gp->content, Catch::Contains("set logscale xy") && Catch::Contains("C*x**-2") &&
                              Catch::Contains("'verify.csv'") && Catch::Contains("yerrorbars"));
  const nlohmann::json j = results_json(r);
  CHECK(j["inputs"]["verify"]["R_T"].size() == 2);
  CHECK(j["outputs"]["verify"]["points"].size() == 2);
  CHECK(j["outputs"]["verify"]["ends"][0]["end"] == "lower");
  CHECK(finite_everywhere(j));
  CHECK_THAT(console_summary(r), Catch::Contains("lower end of interval 1"));
}

TEST_CASE("app: growth-rate runs that stop early leave the simulated set undecided and mark [verify] incomplete",
          "[app][verify][incomplete]") {
  // R_T = 10, 100 time units per perturbation run: the dithered probes (a_T = 0.5, 1, 1.5) need
  // several thousand steps, so max_steps = 1500 stops them; the undithered a_T = 0 run completes.
  // A stopped run has no rate and used to count as stable, giving "none" for [0.447, 1].
  TempDir dir;
  const std::string search = "[verify]\nwaveform = [\"sine\"]\nv0 = [1.0]\nR_T = [10]\na_T_range = [0.0, 1.5]\n"
                             "scan_points = 4\na_T_tol = 0.1\nduration = 100.0\n";
  const SceneResults r = run_scene(verify_file.parse(dir, decreasing_sine + search + "[verify.integrator]\nmax_steps = 1500\n"));
  const ConvergencePoint& p = r.verify->points.at(0);
  CHECK(p.stopped_a_T == std::vector<double>{0.5, 1.0, 1.5});
  CHECK_THAT(console_summary(r), Catch::Contains("undecided") && Catch::Contains("3 growth-rate runs stopped early"));
  REQUIRE(r.notices.incomplete.size() == 1);
  CHECK(r.notices.incomplete[0].key == "verify.integrator");
  CHECK_THAT(r.notices.incomplete[0].message, Catch::Contains("3 growth-rate runs stopped before their duration in 1 of 1"));
  CHECK(results_json(r)["outputs"]["verify"]["points"][0]["stopped_a_T"].size() == 3);

  const SceneResults full = run_scene(verify_file.parse(dir, decreasing_sine + search));
  CHECK(full.verify->points.at(0).stopped_a_T.empty());
  CHECK(full.verify->points.at(0).simulated.size() == 1);  // close to averaging's [0.447, 1] at tol 0.1
  CHECK(full.notices.complete());
}
