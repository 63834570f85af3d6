// Messages a user sees when something is refused or looks odd: each names the
// real cause, the flag or key the user wrote, and the value given.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "app_test_util.hpp"

using namespace quench::app::test;

namespace {
// Exit 2 and the output contains `text`.
void check_refused(const std::string& args, const std::string& text) {
  TempDir dir;
  const auto r = run_quench(args, dir.path());
  INFO("quench " << args << "\n" << r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains(text));
}

std::string check_scene(const std::string& body) {
  TempDir dir;
  const auto scene = write_file(dir / "s.toml", "[scene]\nname = \"s\"\n" + body);
  const auto r = run_quench("check " + shell_quote(scene.string()), dir.path());
  CHECK(r.status == 2);
  return r.output;
}
}  // namespace

TEST_CASE("app: an unknown subcommand is named, with the valid ones", "[app][cli][messages]") {
  check_refused("xyz", "error: unknown command 'xyz' (valid: run, check, table, friction, map, accuracy, scene-reference)");
  check_refused("rnu", "did you mean 'run'?");
}

TEST_CASE("app: a non-integer for an integer flag names the flag and says it expects an integer", "[app][cli][messages]") {
  check_refused("table --harmonics abc", "--harmonics: expects an integer in 1..100000, got 'abc'");
  check_refused("friction --points 2.5", "--points: expects an integer, got '2.5'");
  check_refused("map --cells 10 x", "--cells: expects an integer, got 'x'");
}

TEST_CASE("app: errors of a subcommand name its flag, not the scene key it builds", "[app][cli][messages]") {
  check_refused("friction --a-T -1", "error: --a-T: dither strength a_T must be >= 0, got -1");
  check_refused("friction --points 1", "error: --points: must be between 2 and 100000, got 1");
  check_refused("friction --zeta -1", "error: --zeta: must be >= 0, got -1");
  check_refused("friction --F 0", "error: --F: must be > 0, got 0");
  check_refused("friction -p v_m=-1", "error: --param: v_m: must be > 0, got -1");
  check_refused("friction --law bogus", "error: --law: unknown friction law 'bogus'");
  check_refused("friction --waveform square_series --harmonics 0", "error: --harmonics: must be between 1 and 100000, got 0");
  check_refused("map --a-T-range 1 0", "error: --a-T-range: range needs lo < hi, got [1, 0]");
  check_refused("map --cells 1 10", "error: --cells: must be between 2 and 4000, got 1");
  check_refused("map --boundary-points 1", "error: --boundary-points: must be 0 (no boundaries) or between 2 and 100000, got 1");
  TempDir dir;
  for (const char* args : {"friction --a-T -1", "map --cells 1 10", "friction --zeta -1"}) {
    const auto r = run_quench(args, dir.path());
    CHECK_THAT(r.output, !Catch::Contains("<scene built in code>") && !Catch::Contains("key '"));
  }
}

TEST_CASE("app: --waveform lists only the shapes a flag can give", "[app][cli][messages]") {
  check_refused("friction --waveform fourier", "'fourier' needs coefficients b: write a scene file for it");
  check_refused("friction --waveform xyz", "unknown shape 'xyz' (valid: sine, triangle, square, square_series)");
  TempDir dir;
  for (const char* args : {"friction --waveform fourier", "friction --waveform xyz", "friction --waveform sampled"}) {
    const auto r = run_quench(args, dir.path());
    CHECK_THAT(r.output, !Catch::Contains("fourier,") && !Catch::Contains(", fourier") && !Catch::Contains("sampled)"));
  }
}

TEST_CASE("app: an all-zero waveform is called identically zero, not infinite", "[app][scene][messages]") {
  for (const char* w : {"shape = \"fourier\"\nb = [0.0, 0.0]\n", "shape = \"sampled\"\nsamples = [0.0, 0.0, 0.0]\n",
                        "shape = \"fourier\"\nb = [0.0]\nnormalisation = \"as_given\"\n"}) {
    const std::string out = check_scene(std::string("[[waveform]]\n") + w + "[table]\n");
    INFO(out);
    CHECK_THAT(out, Catch::Contains("s.toml:5: key 'waveform[1].") && Catch::Contains("the waveform is identically zero"));
    CHECK_THAT(out, !Catch::Contains("inf"));
  }
}

TEST_CASE("app: integrator tolerance errors say the value given", "[app][scene][messages]") {
  const std::string head = "[simulate]\neffects = [\"damping\", \"friction\"]\nv0 = 0.1\n[simulate.integrator]\n";
  CHECK_THAT(check_scene(head + "event_tol = -1\n"),
             Catch::Contains("s.toml:7: key 'simulate.integrator.event_tol': must be in (0, 1e-3), got -1"));
  CHECK_THAT(check_scene(head + "rel_tol = 0.5\n"),
             Catch::Contains("s.toml:7: key 'simulate.integrator.rel_tol': must be in (0, 1e-2], got 0.5"));
  CHECK_THAT(check_scene(head + "max_steps = 0\n"), Catch::Contains("must be >= 1, got 0"));
}

TEST_CASE("app: the thresholds printout names each quantity by one symbol, the paper's", "[app][messages]") {
  TempDir dir;
  const auto scene = write_file(dir / "t.toml", "[scene]\nname = \"t\"\n[[waveform]]\nshape = \"sine\"\n[thresholds]\n");
  const auto r = run_quench("check " + shell_quote(scene.string()), dir.path());
  REQUIRE(r.status == 0);
  const auto run = run_quench("run " + shell_quote(scene.string()) + " --no-plots --out " + shell_quote((dir / "o").string()),
                              dir.path());
  INFO(run.output);
  REQUIRE(run.status == 0);
  // Stribeck defaults: one line of closed forms, one of numerical values, the same three symbols.
  CHECK_THAT(run.output, Catch::Contains("closed form: v_2^S = ") && Catch::Contains(", a_T^L = ") &&
                             Catch::Contains(", v_1^S = "));
  CHECK_THAT(run.output, Catch::Contains("numerical:   v_2^S = "));
  for (const char* old : {"v2S", "aL =", "v1S", "v_nose", "a_full_quench"}) CHECK_THAT(run.output, !Catch::Contains(old));
}

TEST_CASE("app: quench friction marks the slope at |v| = a_T G_max singular instead of printing rounding noise",
          "[app][cli][messages]") {
  TempDir dir;
  // v = -0.6 ... 0.6 in 13 points puts grid points at v = -0.1 and 0.1 = a_T G_max (sine, G_max = 1).
  const auto r = run_quench("friction --waveform sine --a-T 0.1 --v-range -0.6 0.6 --points 13", dir.path());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("-0.100000") && Catch::Contains("singular (|v| = a_T G_max)"));
  CHECK_THAT(r.output, !Catch::Contains("108081159"));
  // Away from it the slope is printed: mu_bar'(0.2) = 0.103125 for the Stribeck law (README Fig. 5).
  CHECK_THAT(r.output, Catch::Contains("0.103125"));

  // friction_curves.csv leaves the slope empty there (mu_bar itself is finite and kept).
  const auto w = run_quench("friction --waveform sine --a-T 0.1 --v-range -0.6 0.6 --points 13 --no-plots --out " + shell_quote((dir / "out").string()), dir.path());
  REQUIRE(w.status == 0);
  const std::string csv = read_file(dir / "out" / "friction" / "friction_curves.csv");
  std::istringstream lines(csv);
  int singular_rows = 0, rows = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("sine,", 0) != 0) continue;
    ++rows;
    // waveform,a_T,v,mu_bar,slope: the edge |v| = a_T G_max = 0.1 to rounding of the grid
    std::istringstream fields(line);
    std::string field;
    for (int i = 0; i < 3; ++i) std::getline(fields, field, ',');
    const bool at_edge = std::abs(std::abs(std::stod(field)) - 0.1) < 1e-12;
    const bool slope_empty = line.back() == ',';
    CHECK(slope_empty == at_edge);
    singular_rows += at_edge;
  }
  CHECK(rows == 13);
  CHECK(singular_rows == 2);
}

TEST_CASE("app: the top-level help describes averaging, optimisation and simulation", "[app][cli][messages]") {
  TempDir dir;
  const auto r = run_quench("--help", dir.path());
  CHECK(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("averaging") && Catch::Contains("optimises") && Catch::Contains("simulation"));
}
