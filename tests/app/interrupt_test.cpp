// Interrupts (SIGINT/SIGTERM) and what they leave behind: nothing half-written, exit 130; and
// the staging folders of runs that were killed outright are removed at the next run.
#include <catch2/catch.hpp>
#include <random>
#include <nlohmann/json.hpp>

#include "app/atomic_output.hpp"
#include "app/interrupt.hpp"
#include "app/reports.hpp"
#include "app_process_util.hpp"
#include "app_test_util.hpp"

using namespace quench::app;
using namespace quench::studies;
using namespace quench::app::test;
namespace fs = std::filesystem;

namespace {
const char* const interrupted_scene = quick_map_scene;

/// True once the staging folder of scene `name` in `out` holds `file`.
bool staged(const fs::path& out, const std::string& name, const std::string& file) {
  for (const auto& p : entries_starting(out, "." + name + ".staging-"))
    if (fs::exists(p / file)) return true;
  return false;
}

/// "That gnuplot is running": a stand-in that takes `seconds` (quench kills it on an interrupt;
/// when quench itself is killed outright it lingers, so those tests use a short one).
std::string sleeping_gnuplot(const TempDir& dir, int seconds = 60) {
  return fake_gnuplot_path(dir, "sleep" + std::to_string(seconds), "exec sleep " + std::to_string(seconds));
}

/// The same stand-in, which first creates `started`: a script staged is not yet gnuplot running
/// (quench still writes its other files in between), so a test of "during plotting" waits for this.
std::string marking_gnuplot(const TempDir& dir, const fs::path& started) {
  return fake_gnuplot_path(dir, "marking", "touch '" + started.string() + "'\nexec sleep 60");
}
/// Scene NAME: the decreasing law at v0 = 1 from rest with triangle dither, R_T = 10, to T_END;
/// `d_t` gives the D_T values ([simulate.tangential] lines).
std::string simulate_scene(const std::string& name, const std::string& t_end, const std::string& d_t) {
  return "[scene]\nname = \"" + name + "\"\n[friction]\nlaw = \"decreasing\"\n[[waveform]]\nshape = \"triangle\"\n"
         "[simulate]\neffects = [\"damping\", \"friction\", \"tangential_dither\"]\nt_end = " + t_end +
         "\ninitial = \"rest\"\nv0 = 1.0\n[simulate.tangential]\nwaveform = \"triangle\"\nR_T = 10.0\n" + d_t + "\n";
}
}  // namespace

TEST_CASE("app: SIGINT while `quench run` plots stops gnuplot, leaves no staging folder, keeps the old results, exits 130",
          "[app][cli][interrupt]") {
  TempDir dir;
  const auto scene = write_file(dir / "tiny.toml", interrupted_scene);
  const auto out = dir / "out";
  REQUIRE(run_quench("run " + shell_quote(scene.string()) + " --no-plots --out " + shell_quote(out.string()), dir.path())
              .status == 0);
  const std::string before = read_file(out / "tiny" / "result.json");
  for (int sig : {SIGINT, SIGTERM}) {
    INFO("signal " << sig);
    const fs::path started = dir / "gnuplot-started";
    fs::remove(started);
    Child child({"run", scene.string(), "--out", out.string()}, dir.path(), marking_gnuplot(dir, started));
    REQUIRE(eventually([&] { return fs::exists(started); }));
    const auto t0 = std::chrono::steady_clock::now();
    child.signal(sig);
    const int status = child.wait_exit(std::chrono::seconds(10));
    INFO(child.out() << child.err());
    REQUIRE(status != -1);
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));  // not the stand-in's 60 s
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 130);
    CHECK_THAT(child.err(), Catch::Contains("interrupted during plotting"));
    CHECK(entries_starting(out, ".tiny.").empty());
    CHECK(read_file(out / "tiny" / "result.json") == before);
  }
}

TEST_CASE("app: SIGINT while `quench map --out` writes leaves neither a staging nor a results folder, exits 130",
          "[app][cli][interrupt]") {
  TempDir dir;
  const auto out = dir / "out";
  Child child({"map", "--cells", "50", "50", "--name", "m", "--out", out.string()}, dir.path(), sleeping_gnuplot(dir));
  REQUIRE(eventually([&] { return !entries_starting(out, ".m.staging-").empty(); }));
  child.signal(SIGINT);
  const int status = child.wait_exit(std::chrono::seconds(10));
  INFO(child.out() << child.err());
  REQUIRE(status != -1);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);
  CHECK(entries_starting(out, ".m.").empty());
  CHECK_FALSE(fs::exists(out / "m"));
}

TEST_CASE("app: SIGINT during a [simulate] sweep stops its workers within seconds and writes nothing, exit 130",
          "[app][cli][interrupt]") {
  TempDir dir;
  // 200 runs to t = 20000: tens of seconds of work on two cores.
  const auto scene = write_file(dir / "slow.toml", simulate_scene("slow", "20000.0", "D_T_range = [0.0, 16.0]\nD_T_points = 200"));
  const auto out = dir / "out";
  Child child({"run", scene.string(), "--out", out.string(), "--yes"}, dir.path());
  std::this_thread::sleep_for(std::chrono::seconds(1));  // well into the sweep
  const auto t0 = std::chrono::steady_clock::now();
  child.signal(SIGINT);
  const int status = child.wait_exit(std::chrono::seconds(20));
  INFO(child.out() << child.err());
  REQUIRE(status != -1);
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);
  CHECK_THAT(child.err(), Catch::Contains("interrupted during simulat"));  // a run or the sweep noticed it
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("app: SIGINT during one long simulation (no progress callback) stops it too, exit 130", "[app][cli][interrupt]") {
  TempDir dir;
  // One run to t = 1e7 (6e7 steps at least: minutes of work), checked by the integrator's checkpoint.
  const auto scene = write_file(dir / "long.toml", simulate_scene("long", "1e7", "D_T = [4.0]"));
  Child child({"run", scene.string(), "--out", (dir / "out").string(), "--yes"}, dir.path());
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const auto t0 = std::chrono::steady_clock::now();
  child.signal(SIGINT);
  const int status = child.wait_exit(std::chrono::seconds(20));
  INFO(child.out() << child.err());
  REQUIRE(status != -1);
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(1));
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);
  CHECK_THAT(child.err(), Catch::Contains("interrupted during simulation"));
  CHECK_THAT(child.err(), !Catch::Contains("quitting at once"));  // the first signal was enough
  CHECK_FALSE(fs::exists(dir / "out"));
}

namespace {
/// A scene per long computation, each running for 10 s or more on two cores.
struct LongSection {
  const char* what;
  const char* scene;
};
const LongSection long_sections[] = {
    {"[optimize], NLopt multistart at K = 256 (inside SLSQP)",
     R"([scene]
name = "s"
[optimize]
objective = "g2"
normalisation = "unit_peak"
harmonics = [256]
algorithm = "multistart"
starts = 1000
compare_solver = false
evidence_starts = 0
)"},
    {"[optimize], Ipopt at K = 256",
     R"([scene]
name = "s"
[optimize]
objective = "g2"
normalisation = "unit_peak"
harmonics = [256]
solver = "ipopt"
compare_solver = false
evidence_starts = 0
)"},
    {"[optimize]'s certificate evidence starts",
     R"([scene]
name = "s"
[optimize]
objective = "g2"
normalisation = "unit_peak"
harmonics = [16]
compare_solver = false
evidence_starts = 1000
)"},
    {"[optimize.robust], a worst case over 100 scenarios",
     R"([scene]
name = "s"
[friction]
law = "stribeck"
[optimize]
objective = "required_strength"
harmonics = [64]
normalisation = "unit_rms"
belt_speed_range = [0.02, 0.17]
belt_speed_points = 9
a_T_max = 4.0
compare_solver = false
evidence_starts = 0
[optimize.robust]
laws = ["stribeck", "decreasing"]
v_m_range = [0.1, 0.3]
v_m_points = 50
)"},
    {"[pareto], K = 256 with 2001 points",
     R"([scene]
name = "s"
[pareto]
normalisation = "unit_peak"
harmonics = [256]
points = 2001
)"},
    {"[map] by the quadrature kernel at rel_tol 1e-13, 2000 x 2000 cells",
     R"([scene]
name = "s"
[averaging]
method = "quadrature"
rel_tol = 1e-13
[[waveform]]
shape = "triangle"
[map]
a_T_range = [0.0, 0.25]
v0_range = [0.0, 0.25]
cells = [2000, 2000]
boundary_points = 0
)"},
    {"[verify]'s scans and bisections",
     R"([scene]
name = "s"
[friction]
law = "decreasing"
[[waveform]]
shape = "sine"
[verify]
waveform = ["sine"]
v0 = [1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7]
R_T = [10, 20, 50, 100]
a_T_range = [0.0, 1.5]
duration = 600.0
)"},
    {"[simulate] Floquet orbit searches and bisections, 10000 runs",
     R"([scene]
name = "s"
[friction]
law = "decreasing"
[[waveform]]
shape = "triangle"
[simulate]
t_end = 100.0
initial = "rest"
v0 = 1.0
[simulate.tangential]
waveform = "triangle"
D_T_range = [0.0, 16.0]
D_T_points = 10000
R_T = 10.0
[simulate.outputs]
floquet = true
)"},
    {"[basin], 50000 runs",
     R"([scene]
name = "s"
[friction]
law = "decreasing"
mu_s = 1.0
mu_m = 0.5
v_m = 0.5
[system]
zeta = 0.05
[basin]
v0 = 1.5
t_end = 1000.0
x_range = [-2.0, 2.0]
v_range = [0.0, 2.0]
sampling = "random"
points = 50000
seed = 1
reached = ["steady_sliding"]
)"},
};
}  // namespace

TEST_CASE("app: SIGINT at a random moment of every long section exits 130 within a second and leaves nothing",
          "[app][cli][interrupt]") {
  // The moment is drawn from Catch's seed (--rng-seed reproduces a failure), 0.3 ... 1.5 s in.
  std::mt19937 rng(Catch::rngSeed());
  std::uniform_int_distribution<int> moment_ms(300, 1500);
  for (const LongSection& section : long_sections) {
    TempDir dir;
    const auto scene = write_file(dir / "s.toml", section.scene);
    const auto out = dir / "out";
    const int delay = moment_ms(rng);
    INFO(section.what << ", SIGINT after " << delay << " ms");
    Child child({"run", scene.string(), "--out", out.string(), "--yes", "--no-plots", "--quiet"}, dir.path());
    std::this_thread::sleep_for(std::chrono::milliseconds(delay));
    const auto t0 = std::chrono::steady_clock::now();
    child.signal(SIGINT);
    const int status = child.wait_exit(std::chrono::seconds(20));
    const auto took = std::chrono::steady_clock::now() - t0;
    INFO(child.out() << child.err());
    REQUIRE(status != -1);
    CHECK(took < std::chrono::seconds(1));
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 130);
    CHECK_THAT(child.err(), Catch::Contains("nothing written"));
    CHECK_FALSE(fs::exists(out));  // neither results nor a staging folder
  }
}

TEST_CASE("app: the console summary reaches a pipe as it is printed, not at exit", "[app][cli][interrupt]") {
  TempDir dir;
  const auto scene = write_file(dir / "tiny.toml", interrupted_scene);
  const auto out = dir / "out";
  // stdout is a file here, which C would buffer fully; killed outright while plotting, the
  // process flushes nothing at exit, so what the file holds was written line by line.
  Child child({"run", scene.string(), "--out", out.string()}, dir.path(), sleeping_gnuplot(dir, 10));
  REQUIRE(eventually([&] { return staged(out, "tiny", "map.gp"); }));
  child.signal(SIGKILL);
  REQUIRE(child.wait_exit(std::chrono::seconds(10)) != -1);
  CHECK_THAT(child.out(), Catch::Contains("scene tiny"));
  CHECK_THAT(child.out(), Catch::Contains("stability map"));
}

TEST_CASE("app: staging folders of killed runs are removed at the next run of that scene, and said so",
          "[app][cli][interrupt]") {
  TempDir dir;
  const auto scene = write_file(dir / "tiny.toml", interrupted_scene);
  const auto out = dir / "out";
  std::string killed;
  {
    // A run killed outright (no chance to clean up) leaves its staging folder.
    Child child({"run", scene.string(), "--out", out.string()}, dir.path(), sleeping_gnuplot(dir, 10));
    REQUIRE(eventually([&] { return staged(out, "tiny", "map.gp"); }));
    child.signal(SIGKILL);
    REQUIRE(child.wait_exit(std::chrono::seconds(10)) != -1);
    const auto left = entries_starting(out, ".tiny.staging-");
    REQUIRE(left.size() == 1);
    killed = left[0].filename().string();
  }
  // One from before staging names carried a pid, one of a live process (this test), one of another scene.
  fs::create_directories(out / ".tiny.old-k3j4h5g6.tmp" / "x");
  const std::string live = ".tiny.staging-" + std::to_string(getpid()) + "-abcdefgh.tmp";
  fs::create_directories(out / live);
  fs::create_directories(out / ".other.staging-1a2b3c4d.tmp");
  const auto r = run_quench("run " + shell_quote(scene.string()) + " --no-plots --out " + shell_quote(out.string()), dir.path());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const std::string expected = "removed 2 staging folders left by an interrupted run: " +
                               std::min(killed, std::string(".tiny.old-k3j4h5g6.tmp")) + ", " +
                               std::max(killed, std::string(".tiny.old-k3j4h5g6.tmp"));
  CHECK_THAT(r.output, Catch::Contains(expected));
  CHECK_FALSE(fs::exists(out / killed));
  CHECK_FALSE(fs::exists(out / ".tiny.old-k3j4h5g6.tmp"));
  CHECK(fs::exists(out / live));
  CHECK(fs::exists(out / ".other.staging-1a2b3c4d.tmp"));
  CHECK(fs::exists(out / "tiny" / "result.json"));
}

TEST_CASE("app: an interrupt requested while results are written throws Interrupted and leaves the old results",
          "[app][interrupt]") {
  TempDir dir;
  Scene s = default_scene("tiny");
  s.waveforms.push_back({});
  s.table = TableSpec{};
  const SceneResults r = run_scene(s);
  write_results(r, dir / "tiny", {false});
  const std::string before = read_file(dir / "tiny" / "result.json");
  request_interrupt();
  CHECK_THROWS_AS(write_results(r, dir / "tiny", {false}), Interrupted);
  clear_interrupt();
  CHECK(read_file(dir / "tiny" / "result.json") == before);
  CHECK(entries_starting(dir.path(), ".tiny.").empty());
}

TEST_CASE("app: interruptible progress callbacks stop a loop even without progress bars", "[app][interrupt]") {
  const ProgressFactory factory = interruptible({});
  const quench::ProgressCallback cb = factory("map sine");
  REQUIRE(cb);
  CHECK_NOTHROW(cb(1, 10));
  request_interrupt();
  try {
    cb(2, 10);
    FAIL("no Interrupted thrown");
  } catch (const Interrupted& e) {
    CHECK(e.where == "map sine");
  }
  clear_interrupt();
}
