#include <catch2/catch.hpp>

#include "app/scene_sections.hpp"

#include "app/scene_parse.hpp"
#include "app_test_util.hpp"

using namespace quench;
using namespace quench::app;
using namespace quench::studies;
using quench::app::test::TempDir;
using quench::app::test::write_file;
using quench::app::test::scene_parse_error;

namespace {

const std::string sine_and_table = "[[waveform]]\nshape = \"sine\"\n\n[table]\n";

}  // namespace

TEST_CASE("app: a minimal scene parses with every default filled in", "[app][scene]") {
  TempDir dir;
  const auto file = write_file(dir / "minimal.toml", "# A minimal scene.\n# Expect the sine moments.\n" + sine_and_table);
  const Scene s = parse_scene_file(file);
  CHECK(s.name == "minimal");
  CHECK(s.file == file.string());
  CHECK(s.description == "A minimal scene.\nExpect the sine moments.");
  CHECK(s.system.zeta == 0.005);
  CHECK(s.system.F == 1.0);
  CHECK(s.friction.law == "stribeck");
  REQUIRE(s.friction.parameters.size() == 3);
  CHECK(s.friction.parameter("mu_s") == 0.4);
  CHECK(s.friction.parameter("mu_m") == 0.29);
  CHECK(s.friction.parameter("v_m") == 0.2);
  REQUIRE(s.waveforms.size() == 1);
  CHECK(s.waveforms[0].label == "sine");
  CHECK(s.waveforms[0].shape == ShapeKeyword::sine);
  CHECK(s.waveforms[0].normalisation == Normalisation::unit_peak);
  CHECK(s.averaging.method == AveragingMethod::automatic);
  CHECK(s.averaging.quadrature.rel_tol == 1e-13);
  CHECK(s.averaging.panel_nodes == 10);
  CHECK(s.stability.scan_points == 200);
  CHECK(s.stability.area_rel_tol == 1e-7);
  REQUIRE(s.table.has_value());
  CHECK(s.table->series_harmonics.empty());
  CHECK_FALSE(s.map.has_value());
  CHECK_FALSE(s.friction_curves.has_value());
  CHECK(output_sections(s) == std::vector<std::string>{"table"});
}

TEST_CASE("app: a full scene resolves a_T_over_v_m, labels and law parameters", "[app][scene]") {
  TempDir dir;
  write_file(dir / "pad.csv", "t,g\n0,0\n1,0.5\n2,1\n3,0.5\n4,0\n");
  const auto file = write_file(dir / "full.toml", R"(
[scene]
name = "fig"
title = "Full"
[system]
zeta = 0.01
[friction]
law = "decreasing"
v_m = 0.5
[[waveform]]
shape = "square_series"
harmonics = 8
normalisation = "unit_rms"
[[waveform]]
label = "pad"
shape = "sampled"
file = "pad.csv"
column = 2
[[waveform]]
shape = "fourier"
b = [1.0, 0.1]
[friction_curves]
a_T_over_v_m = [0, 1, 2]
points = 11
[map]
a_T_range = [0, 1]
v0_range = [0, 2]
cells = [10, 20]
boundary_points = 0
area = false
)");
  const Scene s = parse_scene_file(file);
  CHECK(s.name == "fig");
  CHECK(s.friction.parameter("v_m") == 0.5);
  CHECK(s.friction.parameter("mu_s") == 0.4);  // registry default
  CHECK(s.waveforms[0].label == "square_series K=8");
  CHECK(s.waveforms[1].samples == std::vector<double>{0, 0.5, 1, 0.5, 0});
  CHECK(s.waveforms[2].label == "fourier");
  REQUIRE(s.friction_curves.has_value());
  CHECK(s.friction_curves->a_T == std::vector<double>{0.0, 0.5, 1.0});
  REQUIRE(s.map.has_value());
  CHECK(s.map->cells == std::array<int, 2>{10, 20});
  CHECK_FALSE(s.map->area);
}

TEST_CASE("app: scene errors name file, line, key and what is wrong", "[app][scene]") {
  TempDir dir;
  const std::string f = (dir / "scene.toml").string();

  SECTION("unknown key with suggestion") {
    const auto msg = scene_parse_error(dir, "[system]\nzetta = 0.01\n" + sine_and_table);
    CHECK_THAT(msg, Catch::StartsWith(f + ":2: key 'system.zetta': unknown key"));
    CHECK_THAT(msg, Catch::Contains("did you mean 'zeta'?"));
  }
  SECTION("unknown section with suggestion") {
    const auto msg = scene_parse_error(dir, sine_and_table + "\n[mapp]\n");
    CHECK_THAT(msg, Catch::StartsWith(f + ":6: key 'mapp'"));
    CHECK_THAT(msg, Catch::Contains("did you mean 'map'?"));
  }
  SECTION("the empty key \"\" (legal TOML) is named as the scene spells it") {
    // SceneError takes an empty key for "no key": the message would name none
    const auto top = scene_parse_error(dir, sine_and_table + "[\"\"]\n");
    CHECK_THAT(top, Catch::StartsWith(f + ":5: key '\"\"': unknown section '\"\"'"));
    const auto inner = scene_parse_error(dir, "[system]\n\"\" = 1\n" + sine_and_table);
    CHECK_THAT(inner, Catch::StartsWith(f + ":2: key 'system.\"\"': unknown key '\"\"'"));
  }
  SECTION("unknown law parameter") {
    const auto msg = scene_parse_error(dir, "[friction]\nlaw = \"decreasing\"\nvm = 0.2\n" + sine_and_table);
    CHECK_THAT(msg, Catch::StartsWith(f + ":3: key 'friction.vm'"));
    CHECK_THAT(msg, Catch::Contains("did you mean 'v_m'?"));
  }
  SECTION("wrong type: expected vs got") {
    const auto msg = scene_parse_error(dir, "[system]\nzeta = \"small\"\n" + sine_and_table);
    CHECK_THAT(msg, Catch::StartsWith(f + ":2: key 'system.zeta'"));
    CHECK_THAT(msg, Catch::Contains("expected a number, got string"));
  }
  SECTION("v_m <= 0 (library check, re-thrown with the line of the key)") {
    const auto msg = scene_parse_error(dir, "[friction]\nlaw = \"stribeck\"\nv_m = 0\n" + sine_and_table);
    CHECK_THAT(msg, Catch::StartsWith(f + ":3: key 'friction.v_m'"));
  }
  SECTION("zeta < 0") {
    const auto msg = scene_parse_error(dir, "[system]\nF = 1\nzeta = -0.1\n" + sine_and_table);
    CHECK_THAT(msg, Catch::StartsWith(f + ":3: key 'system.zeta'"));
  }
  SECTION("F <= 0") {
    const auto msg = scene_parse_error(dir, "[system]\nF = 0\n" + sine_and_table);
    CHECK_THAT(msg, Catch::StartsWith(f + ":2: key 'system.F'"));
  }
  SECTION("nan and inf are rejected") {
    auto msg = scene_parse_error(dir, "[system]\nzeta = nan\n" + sine_and_table);
    CHECK_THAT(msg, Catch::StartsWith(f + ":2: key 'system.zeta'"));
    CHECK_THAT(msg, Catch::Contains("finite"));
    msg = scene_parse_error(dir, sine_and_table + "[friction_curves]\na_T = [0.1, inf]\n");
    CHECK_THAT(msg, Catch::StartsWith(f + ":6: key 'friction_curves.a_T'"));
  }
  SECTION("a fourier waveform that breaks assumption 5") {
    // g = sin t - sin 5t: g'(0) = 1 - 5 < 0, so g < 0 just after t = 0.
    const Waveform w = Waveform::fourier({1.0, 0.0, -1.0});
    const auto violations = w.check_assumptions();
    REQUIRE_FALSE(violations.empty());
    CHECK(violations.front().assumption == 5);
    const auto msg = scene_parse_error(dir, "[[waveform]]\nshape = \"fourier\"\nb = [1, 0, -1]\n[table]\n");
    CHECK_THAT(msg, Catch::StartsWith(f + ":3: key 'waveform[1].b'"));
    CHECK_THAT(msg, Catch::Contains("assumption 5"));
  }
  SECTION("a fourier waveform of more coefficients than a check can build in seconds") {
    // 20000 coefficients held `quench check` for minutes (the fuzzer's finding); 4096 pass
    const auto series = [](int n) {
      std::string b = "[[waveform]]\nshape = \"fourier\"\nb = [1.0";
      for (int i = 1; i < n; ++i) b += ", 0.0";
      return b + "]\n[table]\n";
    };
    const auto msg = scene_parse_error(dir, series(20000));
    CHECK_THAT(msg, Catch::StartsWith(f + ":3: key 'waveform[1].b'"));
    CHECK_THAT(msg, Catch::Contains("at most 4096 coefficients, got 20000"));
    CHECK_NOTHROW(parse_scene_string(series(4096), "ok.toml"));
  }
  SECTION("duplicate labels") {
    const auto msg = scene_parse_error(dir, "[[waveform]]\nshape = \"sine\"\n[[waveform]]\nlabel = \"sine\"\nshape = \"triangle\"\n[table]\n");
    CHECK_THAT(msg, Catch::StartsWith(f + ":4: key 'waveform[2].label'"));
    CHECK_THAT(msg, Catch::Contains("duplicate label 'sine'"));
  }
  SECTION("ranges need lo < hi, counts are bounded, a_T >= 0") {
    CHECK_THAT(scene_parse_error(dir, sine_and_table + "[map]\na_T_range = [0, 1]\nv0_range = [1, 1]\n"),
               Catch::StartsWith(f + ":7: key 'map.v0_range'"));
    CHECK_THAT(scene_parse_error(dir, sine_and_table + "[map]\na_T_range = [0, 1]\nv0_range = [0, 1]\ncells = [5000, 10]\n"),
               Catch::StartsWith(f + ":8: key 'map.cells'"));
    CHECK_THAT(scene_parse_error(dir, sine_and_table + "[points]\nat = [[-0.1, 0.05]]\n"),
               Catch::StartsWith(f + ":6: key 'points.at'"));
    CHECK_THAT(scene_parse_error(dir, sine_and_table + "[friction_curves]\npoints = 1\n"),
               Catch::StartsWith(f + ":6: key 'friction_curves.points'"));
    // 10^7 curve points in all: 100 curves of 100000 points pass, 101 are refused at check (they
    // ran out of memory in the run)
    std::string curves = "[friction_curves]\npoints = 100000\na_T = [0.0";
    for (int i = 1; i < 100; ++i) curves += ", 0.1";
    CHECK(scene_parse_error(dir, sine_and_table + curves + "]\n").empty());
    CHECK_THAT(scene_parse_error(dir, sine_and_table + curves + ", 0.2]\n"),
               Catch::StartsWith(f + ":7: key 'friction_curves.a_T': 101 dither strengths x 1 waveform(s) x 100000 points"));
  }
  SECTION("enum values use the library vocabulary") {
    const auto msg = scene_parse_error(dir, "[[waveform]]\nshape = \"sine\"\nnormalisation = \"unit_pk\"\n[table]\n");
    CHECK_THAT(msg, Catch::StartsWith(f + ":3: key 'waveform[1].normalisation'"));
    CHECK_THAT(msg, Catch::Contains("did you mean 'unit_peak'?"));
  }
  SECTION("TOML syntax errors carry the line") {
    CHECK_THAT(scene_parse_error(dir, "[[waveform]]\nshape = \"sine\"\n[table\n"), Catch::StartsWith(f + ":3: TOML syntax error"));
  }
  SECTION("a scene that asks for nothing") {
    CHECK_THAT(scene_parse_error(dir, "[[waveform]]\nshape = \"sine\"\n"), Catch::Contains("asks for nothing"));
  }
}

TEST_CASE("app: closest-key suggestions use edit distance", "[app][scene]") {
  CHECK(edit_distance("zetta", "zeta") == 1);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(closest_match("zetta", {"zeta", "F"}) == "zeta");
  CHECK(closest_match("cels", {"a_T_range", "v0_range", "cells", "area"}) == "cells");
  CHECK(closest_match("completely_unrelated", {"zeta", "F"}).empty());
}

TEST_CASE("app: scenes built in code are validated like parsed ones", "[app][scene]") {
  Scene s = default_scene("code");
  WaveformSpec w;
  w.shape = ShapeKeyword::square_series;
  w.harmonics = 4;
  s.waveforms.push_back(w);
  s.table = TableSpec{};
  validate_scene(s);
  CHECK(s.waveforms[0].label == "square_series K=4");
  s.system.zeta = -1.0;
  CHECK_THROWS_AS(validate_scene(s), SceneError);
}

TEST_CASE("app: a slip motion too stiff for any run to reach t_end is refused at check, naming the cause",
          "[app][scene]") {
  // The fuzzer's cases that ran for minutes where the estimate said ~0 s (tests/fuzz/corpus/).
  // The rate 2 zeta + F max|mu'| of the Stribeck law is 2 zeta + 1.5 F (mu_s - mu_m) / v_m at zero
  // slip; an explicit step needs h <= 3.3 / rate, so t_end = 300 needs t_end * rate / 3.3 steps.
  TempDir dir;
  const auto scene = [](const std::string& system, const std::string& friction) {
    return "[system]\n" + system + "\n[friction]\nlaw = \"stribeck\"\n" + friction +
           "\n[simulate]\nt_end = 300.0\nv0 = 0.05\neffects = [\"damping\", \"friction\"]\n";
  };
  // zeta = 5e7: 2 zeta = 1e8 outweighs the friction's 0.825
  std::string msg = scene_parse_error(dir, scene("zeta = 5e7", ""));
  CHECK_THAT(msg, Catch::Contains("key 'system.zeta'") && Catch::Contains("2 zeta = 100000000,"));
  CHECK_THAT(msg, Catch::Contains("more than max_steps = 200000000"));
  // mu_s = 4e9: F max|mu'| = 1.5 (4e9 - 0.29) / 0.2 = 29999999997.825
  msg = scene_parse_error(dir, scene("zeta = 0.005", "mu_s = 4e9"));
  CHECK_THAT(msg, Catch::Contains("key 'friction'") && Catch::Contains("F max|mu'| = 29999999997.8 "));
  // v_m = 5e-324: a slope without bound
  msg = scene_parse_error(dir, scene("zeta = 0.005", "v_m = 5e-324"));
  CHECK_THAT(msg, Catch::Contains("key 'friction'") && Catch::Contains("velocity scale"));
  // v0 = 5e8 (the scene's v0 = 0.05 replaced): the cubic's slope at that slip speed,
  // 1.5 (mu_s - mu_m) / v_m ((v0 / v_m)^2 - 1) = 0.825 (6.25e18 - 1) = 5.15625e18
  std::string fast = scene("zeta = 0.005", "");
  fast.replace(fast.find("v0 = 0.05"), 9, "v0 = 5e8");
  msg = scene_parse_error(dir, fast);
  CHECK_THAT(msg, Catch::Contains("key 'simulate.v0'") && Catch::Contains("F max|mu'| = 5.15625e+18"));
  CHECK_THAT(msg, Catch::Contains("slip speeds up to 500000000"));
  // the paper's system: rate 0.835, 76 steps at least; accepted
  CHECK_NOTHROW(parse_scene_string(scene("zeta = 0.005", ""), "paper.toml"));
}
