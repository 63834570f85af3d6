// Progress lines: done/total, rate and ETA from fixed inputs; --quiet silences them.
#include <catch2/catch.hpp>

#include "app/progress.hpp"
#include "app_test_util.hpp"

using namespace quench::app;
using namespace quench::studies;

TEST_CASE("app progress: the line says done/total, the rate so far and the time left at that rate", "[app][progress]") {
  // 12 of 40 in 4.8 s: 2.5 items/s, 28 left -> 11.2 s.
  CHECK(progress_text(12, 40, 4.8) == "12/40 (30.0%), 2.5/s, ETA 11 s");
  // 500 of 1000 in 10 s: 50/s, 10 s left.
  CHECK(progress_text(500, 1000, 10.0) == "500/1000 (50.0%), 50/s, ETA 10 s");
  // 3 of 1000 in 60 s: 0.05/s, 997 left -> 19940 s = 5 h 32 min.
  CHECK(progress_text(3, 1000, 60.0) == "3/1000 (0.3%), 0.05/s, ETA 5 h 32 min");
  CHECK(progress_text(0, 40, 3.0) == "0/40 (0.0%), ETA --");
  CHECK(progress_text(40, 40, 16.0) == "40/40 (100.0%), 2.5/s, done in 16 s");
  CHECK(duration_text(59.4) == "59 s");
  CHECK(duration_text(200.0) == "3 min 20 s");
  CHECK(duration_text(7500.0) == "2 h 05 min");
}

TEST_CASE("app progress: a sweep over a second prints progress lines on stderr, none with --quiet",
          "[app][progress][cli]") {
  // bSTAB's oscillator, 8000 initial conditions to t = 1000: a few seconds on 2 cores.
  quench::app::test::TempDir dir;
  const auto scene = quench::app::test::write_file(dir / "slow.toml", R"([scene]
name = "slow"
[system]
zeta = 0.05
[friction]
law = "decreasing"
mu_s = 1.0
mu_m = 0.5
v_m = 0.5
[basin]
v0 = 1.5
t_end = 1000.0
x_range = [-2.0, 2.0]
v_range = [0.0, 2.0]
points = 8000
)");
  const std::string args = "run " + quench::app::test::shell_quote(scene.string()) + " --no-plots --out " + quench::app::test::shell_quote(dir.path().string());
  const quench::app::test::RunResult loud = quench::app::test::run_quench(args, dir.path());
  REQUIRE(loud.status == 0);
  // Not a terminal: plain lines, one per quarter after the first second, the last one "done".
  CHECK_THAT(loud.output, Catch::Contains("basin: 8000/8000 (100.0%)") && Catch::Contains("/s, done in"));
  const quench::app::test::RunResult quiet = quench::app::test::run_quench(args + " --quiet", dir.path());
  REQUIRE(quiet.status == 0);
  CHECK_THAT(quiet.output, !Catch::Contains("basin: ") && !Catch::Contains("ETA"));
  CHECK_THAT(quiet.output, Catch::Contains("basin stability: 8000 initial conditions"));
}
