// Sampled waveforms from data files and inline samples: the time column is used
// (checked for equal steps), the default value column is the values, and what symmetrize = true
// changed is reported.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

#include "app/run_scene.hpp"
#include "app/reports.hpp"
#include "app/scene_parse.hpp"
#include "app_test_util.hpp"

using namespace quench::app;
using namespace quench::studies;
using quench::app::test::scene_parse_error;
using quench::app::test::TempDir;
using quench::app::test::write_file;

namespace {
const double pi = 3.14159265358979323846;

std::string file_scene(const std::string& keys) {
  return "[scene]\nname = \"s\"\n[[waveform]]\nshape = \"sampled\"\nfile = \"pad.csv\"\n" + keys + "[table]\n";
}

// Half a period of the triangle-like samples 0, 0.5, 1, 0.5, 0 at times t0 + i h.
std::string timed_file(double t0, double h, int digits) {
  std::ostringstream os;
  os.precision(digits);
  os << "t,g\n";
  const double g[] = {0.0, 0.5, 1.0, 0.5, 0.0};
  for (int i = 0; i < 5; ++i) os << t0 + h * i << "," << g[i] << "\n";
  return os.str();
}
}  // namespace

TEST_CASE("app: a data file's default column is the values, not the times", "[app][scene][sampled]") {
  TempDir dir;
  SECTION("time, value with a header") {
    write_file(dir / "pad.csv", timed_file(0.0, 0.25, 6));
  }
  SECTION("time value, whitespace separated, no header") {
    write_file(dir / "pad.csv", "0 0\n1 0.5\n2 1\n3 0.5\n4 0\n");
  }
  SECTION("one column: values only") {
    write_file(dir / "pad.csv", "0\n0.5\n1\n0.5\n0\n");
  }
  const Scene s = parse_scene_file(write_file(dir / "s.toml", file_scene("")));
  CHECK(s.waveforms[0].samples == std::vector<double>{0.0, 0.5, 1.0, 0.5, 0.0});
  CHECK(s.waveforms[0].column == (s.waveforms[0].time_column == 1 ? 2 : 1));
}

TEST_CASE("app: the time column is checked for equal steps; unequal times are refused with file and line",
          "[app][scene][sampled]") {
  TempDir dir;
  const std::string pad = (dir / "pad.csv").string();
  SECTION("times written with 5 significant digits pass") {
    write_file(dir / "pad.csv", timed_file(0.0, pi / 4.0, 5));  // 0, 0.7854, 1.5708, ...: off by < 1e-5
    const Scene s = parse_scene_file(write_file(dir / "s.toml", file_scene("")));
    CHECK(s.waveforms[0].time_column == 1);
    CHECK(s.waveforms[0].samples.size() == 5);
  }
  SECTION("a sample taken late is refused, naming the line of that sample") {
    // Times 0, 1, 2.5, 3, 4: the third sample (file line 4) sits 0.5 off the equal step 1.
    write_file(dir / "pad.csv", "t,g\n0,0\n1,0.5\n2.5,1\n3,0.5\n4,0\n");
    const std::string msg = scene_parse_error(dir, file_scene(""), "s.toml");
    CHECK_THAT(msg, Catch::Contains("key 'waveform[1].file'") && Catch::Contains(pad + ":4: sample times are not equally spaced") &&
                        Catch::Contains("t = 2.5 where the equal step 1 puts 2"));
    // time_column = 0 says the times are to be ignored: then the file is read as equal steps.
    const Scene s = parse_scene_file(write_file(dir / "s.toml", file_scene("time_column = 0\n")));
    CHECK(s.waveforms[0].samples == std::vector<double>{0.0, 0.5, 1.0, 0.5, 0.0});
  }
  SECTION("decreasing times are refused") {
    write_file(dir / "pad.csv", "4,0\n3,0.5\n2,1\n1,0.5\n0,0\n");
    CHECK_THAT(scene_parse_error(dir, file_scene(""), "s.toml"), Catch::Contains(pad + ":5: times must increase"));
  }
  SECTION("a time column equal to the value column is refused") {
    write_file(dir / "pad.csv", timed_file(0.0, 1.0, 6));
    CHECK_THAT(scene_parse_error(dir, file_scene("column = 2\ntime_column = 2\n"), "s.toml"),
               Catch::Contains("key 'waveform[1].time_column': is the value column too"));
    // time_column = 2 alone: the default value column is 2 too.
    CHECK_THAT(scene_parse_error(dir, file_scene("time_column = 2\n"), "s.toml"),
               Catch::Contains("column 2 cannot be both the values and the times"));
  }
}

TEST_CASE("app: symmetrize = true reports the DC offset it removed, in the console and result.json",
          "[app][sampled][notices]") {
  // One period of sin t + 0.3 at t_i = 2 pi i / 8: its odd, antiperiodic part is sin t, so
  // symmetrizing removes the mean 0.3 and changes every sample by exactly 0.3, 0.3/1.3 = 23.0769 %
  // of the peak 1.3 (sin(pi/2) + 0.3).
  std::string samples;
  for (int i = 0; i < 8; ++i) samples += (i ? ", " : "") + std::to_string(std::sin(2.0 * pi * i / 8.0) + 0.3);
  TempDir dir;
  const Scene scene = parse_scene_file(write_file(
      dir / "s.toml", "[scene]\nname = \"s\"\n[[waveform]]\nshape = \"sampled\"\nspan = \"period\"\nsymmetrize = true\nsamples = [" +
                          samples + "]\n[table]\n"));
  const SceneResults r = run_scene(scene);
  REQUIRE(r.notices.warnings.size() == 1);
  CHECK(r.notices.warnings[0].key == "waveform[1].symmetrize");
  const std::string& m = r.notices.warnings[0].message;
  CHECK_THAT(m, Catch::Contains("removed a mean (DC offset) of 0.3"));
  CHECK_THAT(m, Catch::Contains("changed the samples by up to 0.3 (23.0769 % of their peak 1.3)"));
  CHECK(r.notices.complete());
  CHECK_THAT(console_summary(r), Catch::Contains("waveform[1].symmetrize: symmetrize = true changed the samples"));
  const auto j = results_json(r);
  REQUIRE(j["warnings"].size() == 1);
  CHECK(j["warnings"][0]["key"] == "waveform[1].symmetrize");
  CHECK_THAT(j["warnings"][0]["message"].get<std::string>(), Catch::Contains("DC offset) of 0.3"));
}

TEST_CASE("app: symmetrize = true on half-period samples says which pairs it averaged, and nothing when none changed",
          "[app][sampled][notices]") {
  TempDir dir;
  auto run = [&](const std::string& samples) {
    return run_scene(parse_scene_file(write_file(
        dir / "s.toml", "[scene]\nname = \"s\"\n[[waveform]]\nshape = \"sampled\"\nsymmetrize = true\nsamples = [" +
                            samples + "]\n[table]\n")));
  };
  // 0.4 and 0.6 are averaged to 0.5: each changes by 0.1, 10 % of the peak 1.
  const SceneResults r = run("0, 0.4, 1, 0.6, 0");
  REQUIRE(r.notices.warnings.size() == 1);
  CHECK_THAT(r.notices.warnings[0].message,
             Catch::Contains("by up to 0.1 (10 % of their peak 1): averaged each pair g(t), g(pi - t)"));
  CHECK(run("0, 0.5, 1, 0.5, 0").notices.warnings.empty());  // already symmetric: nothing to say
}

TEST_CASE("app: a data file that is a device or a directory is refused at once, naming the file key",
          "[app][scene][sampled]") {
  // /dev/zero has no end and no newline: reading it as rows held `quench check` for minutes
  TempDir dir;
  for (const std::string path : {"/dev/zero", "."}) {
    const std::string scene = "[[waveform]]\nshape = \"sampled\"\nfile = \"" + path + "\"\n[table]\n";
    const std::string msg = scene_parse_error(dir, scene);
    CHECK_THAT(msg, Catch::StartsWith((dir / "scene.toml").string() + ":3: key 'waveform[1].file': "));
    CHECK_THAT(msg, Catch::Contains("not a regular file"));
  }
}
