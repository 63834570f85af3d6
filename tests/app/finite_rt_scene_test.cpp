// [finite_rt] end to end: a design's shapes scored at R_T against [simulate.floquet]'s own
// bisection of the same waveform in the same scene, what result.json, the CSVs and plots hold,
// and errors that name the key.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "app/reports.hpp"
#include "app/scene_parse.hpp"
#include "app_test_util.hpp"

using namespace quench;
using namespace quench::app;
using namespace quench::app::test;

namespace {

const SceneFile finite_rt_file{"finite_rt.toml"};

// Fig. 11's system at v0 = 1, R_T = 10: the triangle's unstable D_T set is [5.48801, 12.6018].
const char* const fig11_system = R"([system]
zeta = 0.005
[friction]
law = "decreasing"
mu_s = 0.4
mu_m = 0.29
v_m = 0.2
[[waveform]]
shape = "triangle"
)";

const char* const design = R"([finite_rt]
R_T = [10]
harmonics = [2]
belt_speeds = [1.0]
a_T_max = 1.6
random_starts = 0
verify_t_end = 200
)";

// The same waveform's orbit swept by [simulate] across the top edge, bisected to 1e-6.
const char* const floquet_sweep = R"([simulate]
effects = ["damping", "friction", "tangential_dither"]
t_end = 10.0
initial = "rest"
v0 = 1.0
[simulate.tangential]
waveform = "triangle"
D_T_range = [12.4, 12.8]
D_T_points = 3
R_T = 10.0
[simulate.outputs]
floquet = true
[simulate.floquet]
bisection_tol = 1e-6
)";

}  // namespace

TEST_CASE("app: [finite_rt] scores the triangle at the top edge that [simulate.floquet] bisects, and writes its tables",
          "[app][finite_rt]") {
  TempDir dir;
  const SceneResults r = finite_rt_file.run(dir, std::string(fig11_system) + design + floquet_sweep);
  const nlohmann::json all = results_json(r);
  const nlohmann::json& designs = all["outputs"]["finite_rt"]["designs"];
  REQUIRE(designs.size() == 1);
  const nlohmann::json& d = designs[0];
  CHECK(d["optimal"] == true);
  CHECK(d["normalisation"] == "unit_peak");
  double triangle = 0.0;
  std::vector<std::string> names;
  for (const auto& c : d["candidates"]) {
    names.push_back(c["name"]);
    CHECK(c["verified"] == true);
    if (c["name"] == "triangle") triangle = c["objective"].get<double>();
  }
  CHECK(names == std::vector<std::string>{"optimum", "averaging_optimum", "square", "sine", "triangle"});
  // The independent computation: [simulate.floquet]'s sweep bisects its own flags (no
  // continuation, no least-slip root) to 1e-6; the edges agree to that.
  double edge = 0.0;
  for (const auto& e : all["outputs"]["simulate"]["floquet"]["sweeps"][0]["edges"])
    if (e["kind"] == "stability") edge = e["D_T"].get<double>();
  CHECK(triangle * 10.0 == Approx(edge).margin(2e-6));
  // By averaging the triangle's top is the cut a_T G_max = v0: 4/π.
  for (const auto& c : d["candidates"])
    if (c["name"] == "triangle") CHECK(c["averaging_objective"].get<double>() == Approx(4.0 / M_PI).epsilon(1e-9));
  CHECK(finite_everywhere(all));
  std::vector<std::string> files;
  for (const auto& f : csv_files(r)) files.push_back(f.name);
  CHECK(std::find(files.begin(), files.end(), "finite_rt.csv") != files.end());
  CHECK(std::find(files.begin(), files.end(), "finite_rt_waveforms.csv") != files.end());
  std::vector<std::string> plots;
  for (const auto& p : plot_scripts(r)) plots.push_back(p.image_name);
  CHECK(std::find(plots.begin(), plots.end(), "finite_rt.png") != plots.end());
  CHECK_THAT(console_summary(r), Catch::Contains("finite-R_T design") && Catch::Contains("R_T = 10"));
}

TEST_CASE("app: [finite_rt] refuses bad input with the file, line and key", "[app][finite_rt]") {
  TempDir dir;
  const std::string file = (dir / finite_rt_file.name).string();
  const auto error = [&](const std::string& body) { return finite_rt_file.error(dir, std::string(fig11_system) + body); };
  CHECK_THAT(error("[finite_rt]\nR_T = [0]\nbelt_speeds = [1.0]\n"), Catch::StartsWith(file + ":11: key 'finite_rt.R_T': "));
  CHECK_THAT(error("[finite_rt]\nR_T = [10]\n"), Catch::Contains("finite_rt.belt_speeds") && Catch::Contains("missing"));
  CHECK_THAT(error("[finite_rt]\nR_T = [10]\nbelt_speeds = [1.0]\nobjective = \"gmax\"\n"),
             Catch::Contains("finite_rt.objective"));
  CHECK_THAT(error("[finite_rt]\nR_T = [10]\nbelt_speeds = [0.5, 1.0]\nobjective = \"unstable_width\"\n"),
             Catch::Contains("exactly one belt speed"));
  CHECK_THAT(error("[finite_rt]\nR_T = [10]\nbelt_speeds = [1.0]\nharmonics = [0]\n"), Catch::Contains("finite_rt.harmonics"));
  CHECK_THAT(error("[finite_rt]\nR_T = [10]\nbelt_speeds = [1.0]\nnormalisations = [\"as_given\"]\n"),
             Catch::Contains("finite_rt.normalisations"));
  CHECK_THAT(error("[finite_rt]\nR_T = [10]\nbelt_speed = [1.0]\n"), Catch::Contains("did you mean 'belt_speeds'?"));
  // the belt-speed keys' combinations, checked as [optimize] checks them
  CHECK_THAT(error("[finite_rt]\nR_T = [10]\nbelt_speeds = [1.0]\nbelt_speed_points = 3\n"),
             Catch::Contains("finite_rt.belt_speed_points") && Catch::Contains("only applies with belt_speed_range"));
  CHECK_THAT(error("[finite_rt]\nR_T = [10]\nbelt_speeds = [1.0]\nbelt_speed_range = [0.5, 1.0]\n"),
             Catch::Contains("finite_rt.belt_speed_range") && Catch::Contains("exactly one"));
  CHECK_THAT(error("[finite_rt]\nR_T = [10]\nbelt_speed_range = [0.5, 1.0]\nbelt_speed_points = 101\n"),
             Catch::Contains("finite_rt.belt_speed_points"));
}

TEST_CASE("app: [finite_rt] with D_T_max below the edge ends not optimal and says so", "[app][finite_rt]") {
  TempDir dir;
  // a_T_max = 0.8 ends inside every K = 2 unit-peak design's unstable set at v0 = 1.
  const SceneResults r = finite_rt_file.run(
      dir, std::string(fig11_system) + "[finite_rt]\nR_T = [10]\nharmonics = [2]\nbelt_speeds = [1.0]\na_T_max = 0.8\nrandom_starts = 0\n");
  const nlohmann::json d = results_json(r)["outputs"]["finite_rt"]["designs"][0];
  CHECK(d["optimal"] == false);
  CHECK(d["summary"]["termination"] == "infeasible");
  CHECK_THAT(console_summary(r), Catch::Contains("NOT optimal (infeasible)"));
}
