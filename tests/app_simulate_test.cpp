#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "app/reports.hpp"
#include "app/scene.hpp"
#include "app_test_util.hpp"

using namespace quench;
using namespace quench::app;
using quench::app::test::TempDir;
using quench::app::test::write_file;

namespace {

const std::string header =
    "[friction]\nlaw = \"decreasing\"\n\n[[waveform]]\nshape = \"triangle\"\n\n";

std::string scene_error(const TempDir& dir, const std::string& text) {
  const auto file = write_file(dir / "sim.toml", text);
  try {
    (void)parse_scene_file(file);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

Scene parse(const TempDir& dir, const std::string& text) { return parse_scene_file(write_file(dir / "sim.toml", text)); }

bool finite_everywhere(const nlohmann::json& j) {
  if (j.is_number_float()) return std::isfinite(j.get<double>());
  if (j.is_array() || j.is_object())
    for (const auto& e : j)
      if (!finite_everywhere(e)) return false;
  return true;
}

}  // namespace

TEST_CASE("app: a [simulate] scene parses with defaults filled in", "[app][simulate]") {
  TempDir dir;
  const Scene s = parse(dir, header + "[simulate]\n[simulate.tangential]\nwaveform = \"triangle\"\n");
  REQUIRE(s.simulate);
  CHECK(s.output_sections() == std::vector<std::string>{"simulate"});
  const SimulateSpec& sim = *s.simulate;
  CHECK(sim.effects == std::vector<SimEffect>{SimEffect::damping, SimEffect::friction, SimEffect::tangential_dither});
  CHECK(sim.t_end == 500.0);
  CHECK(sim.initial == SimInitial::rest);
  CHECK(sim.v0 == std::vector<double>{0.05});
  REQUIRE(sim.tangential);
  CHECK(sim.tangential->waveforms == std::vector<std::string>{"triangle"});
  CHECK(sim.tangential->R_T == 10.0);
  CHECK(!sim.outputs.any());
  CHECK(sim.integrator.rel_tol == IntegratorOptions{}.rel_tol);
  // a D_T range resolves to its points
  const Scene r = parse(dir, header + "[simulate]\n[simulate.tangential]\nwaveform = \"triangle\"\nD_T_range = [0, 16]\nD_T_points = 33\n");
  REQUIRE(r.simulate->tangential->D_T.size() == 33);
  CHECK(r.simulate->tangential->D_T[1] == Approx(0.5));
}

TEST_CASE("app: [simulate] errors name the key, with suggestions", "[app][simulate]") {
  TempDir dir;
  const std::string ok_tangential = "[simulate.tangential]\nwaveform = \"triangle\"\n";
  SECTION("unknown key") {
    const std::string e = scene_error(dir, header + "[simulate]\nt_ned = 5.0\n" + ok_tangential);
    CHECK_THAT(e, Catch::Contains("simulate.t_ned") && Catch::Contains("did you mean 't_end'"));
  }
  SECTION("unknown output key") {
    const std::string e = scene_error(dir, header + "[simulate]\n" + ok_tangential + "[simulate.outputs]\npoincar = true\n");
    CHECK_THAT(e, Catch::Contains("simulate.outputs.poincar") && Catch::Contains("poincare"));
  }
  SECTION("effects without friction") {
    const std::string e = scene_error(dir, header + "[simulate]\neffects = [\"damping\"]\n");
    CHECK_THAT(e, Catch::Contains("simulate.effects") && Catch::Contains("friction is required"));
  }
  SECTION("tangential_dither without [simulate.tangential]") {
    const std::string e = scene_error(dir, header + "[simulate]\neffects = [\"friction\", \"tangential_dither\"]\n");
    CHECK_THAT(e, Catch::Contains("simulate.effects") && Catch::Contains("[simulate.tangential]"));
  }
  SECTION("a waveform label that does not exist") {
    const std::string e = scene_error(dir, header + "[simulate]\n[simulate.tangential]\nwaveform = \"trinagle\"\n");
    CHECK_THAT(e, Catch::Contains("simulate.tangential.waveform") && Catch::Contains("trinagle") &&
                      Catch::Contains("did you mean 'triangle'"));
  }
  SECTION("an unknown effect") {
    const std::string e = scene_error(dir, header + "[simulate]\neffects = [\"friction\", \"dampng\"]\n");
    CHECK_THAT(e, Catch::Contains("simulate.effects") && Catch::Contains("damping"));
  }
}

TEST_CASE("app: [simulate] computes only the requested outputs", "[app][simulate]") {
  TempDir dir;
  const std::string base = header + "[simulate]\nt_end = 50.0\nv0 = 1.0\n[simulate.tangential]\nwaveform = \"triangle\"\nD_T = 8.0\n";
  SECTION("all outputs false: nothing observed") {
    const Scene s = parse(dir, base + "[simulate.outputs]\nseries = false\npoincare = false\nverdict = false\n");
    const SceneResults r = run_scene(s);
    REQUIRE(r.simulate);
    REQUIRE(r.simulate->runs.size() == 1);
    const SimRun& run = r.simulate->runs[0];
    CHECK(run.summary.status == SimStatus::completed);
    CHECK(run.series.empty());
    CHECK(run.poincare.empty());
    CHECK(run.envelope.empty());
    CHECK(!run.stick_fraction);
    CHECK(!run.frequency);
    CHECK(!run.verdict);
    CHECK(r.simulate->sweeps.empty());
  }
  SECTION("poincare = true: one point per dither period") {
    const Scene s = parse(dir, base + "[simulate.outputs]\npoincare = true\n");
    const SceneResults r = run_scene(s);
    const SimRun& run = r.simulate->runs.at(0);
    const double expected = 50.0 * 10.0 / (2.0 * std::numbers::pi);
    CHECK(std::abs(static_cast<double>(run.poincare.size()) - expected) <= 2.0);
    CHECK(run.series.empty());
    CHECK(!run.verdict);
  }
}

TEST_CASE("app: a small [simulate] D_T sweep produces sweep rows and finite JSON", "[app][simulate]") {
  TempDir dir;
  const Scene s = parse(dir, header +
                                 "[simulate]\nt_end = 60.0\nv0 = 1.0\n[simulate.tangential]\nwaveform = \"triangle\"\n"
                                 "D_T = [2.0, 8.0, 14.0]\n[simulate.outputs]\nverdict = true\nenergy = true\n"
                                 "frequency = true\nstick_fraction = true\n[simulate.verdict]\nduration = 60.0\n"
                                 "bisection_tol = 0.5\n");
  const SceneResults r = run_scene(s);
  REQUIRE(r.simulate);
  REQUIRE(r.simulate->runs.size() == 3);
  REQUIRE(r.simulate->sweeps.size() == 1);
  const SimSweep& sw = r.simulate->sweeps[0];
  CHECK(sw.runs.size() == 3);
  CHECK(!sw.averaging_unstable_D_T.empty());
  for (const auto& run : r.simulate->runs) REQUIRE(run.verdict);
  // D_T = 8 is inside averaging's unstable interval, 2 and 14 outside
  CHECK(r.simulate->runs[1].verdict->averaging_rate > 0.0);
  CHECK(r.simulate->runs[2].verdict->averaging_rate < 0.0);
  const auto files = csv_files(r);
  bool sweep_csv = false;
  for (const auto& f : files)
    if (f.name == "sweep.csv") {
      sweep_csv = true;
      CHECK(std::count(f.content.begin(), f.content.end(), '\n') == 4);  // header + 3 rows
    }
  CHECK(sweep_csv);
  const nlohmann::json j = results_json(r);
  CHECK(j["outputs"]["simulate"]["runs"].size() == 3);
  CHECK(j["outputs"]["simulate"]["sweeps"].size() == 1);
  CHECK(finite_everywhere(j));
  CHECK(j.dump().find("NaN") == std::string::npos);
  CHECK(!console_summary(r).empty());
}
