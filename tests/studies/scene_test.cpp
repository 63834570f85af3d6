// A scene built in code (the studies layer's plain structs) is checked as a parsed one is:
// errors are SceneErrors at the key, positioned by the lines the parser recorded, and the
// waveform specs build the library's waveforms.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "quench/studies/scene.hpp"
#include "quench/studies/scene_errors.hpp"

using namespace quench;
using namespace quench::studies;
using Catch::Matchers::Contains;

namespace {
Scene one_sine_scene() {
  Scene s = default_scene("in_code");
  WaveformSpec w;
  w.label = "sine";
  s.waveforms.push_back(w);
  return s;
}
}  // namespace

TEST_CASE("a default scene with one waveform passes the input checks, which keep it as it is", "[scene]") {
  Scene s = one_sine_scene();
  REQUIRE_NOTHROW(validate_scene_inputs(s));
  CHECK(s.friction.law == "stribeck");
  CHECK((!s.table && !s.map && !s.optimize && !s.simulate && s.registered.empty()));  // no outputs asked for
}

TEST_CASE("a bad value is a SceneError at its key, on the line the parser recorded", "[scene]") {
  Scene s = one_sine_scene();
  s.file = "problems/x.toml";
  s.lines["system"] = 3;
  s.lines["system.zeta"] = 5;
  s.system.zeta = -0.1;
  try {
    validate_scene_inputs(s);
    FAIL("a negative zeta was accepted");
  } catch (const SceneError& e) {
    CHECK(e.key() == "system.zeta");
    CHECK(e.file() == "problems/x.toml");
    CHECK(e.line() == 5);
  }
}

TEST_CASE("where: a key's own line, else its section's, else the file alone", "[scene]") {
  Scene s;
  s.file = "a.toml";
  s.lines = {{"simulate", 10}, {"simulate.verdict", 14}, {"simulate.verdict.skip", 16}};
  CHECK(s.where("simulate.verdict.skip").line == 16);
  CHECK(s.where("simulate.verdict.duration").line == 14);  // not written: its table's line
  CHECK(s.where("simulate.t_end").line == 10);
  CHECK(s.where("basin.v0").line == 0);
  CHECK(s.where("basin.v0").file == "a.toml");
}

TEST_CASE("resolved_range: n equal steps from lo to hi, refused when lo >= hi or n out of range", "[scene]") {
  Scene s = one_sine_scene();
  const auto v = resolved_range(s, "map.v0_range", "map.v0_points", {0.5, 1.5}, 5, 100);
  REQUIRE(v.size() == 5);
  for (std::size_t i = 0; i < v.size(); ++i) CHECK(v[i] == Approx(0.5 + 0.25 * static_cast<double>(i)).epsilon(1e-15));
  CHECK_THROWS_AS(resolved_range(s, "map.v0_range", "map.v0_points", {1.0, 1.0}, 5, 100), SceneError);
  CHECK_THROWS_AS(resolved_range(s, "map.v0_range", "map.v0_points", {0.0, 1.0}, 1, 100), SceneError);
  CHECK_THROWS_AS(resolved_range(s, "map.v0_range", "map.v0_points", {0.0, 1.0}, 101, 100), SceneError);
}

TEST_CASE("check_waveform_label accepts the scene's labels only, naming the valid ones", "[scene]") {
  const Scene s = one_sine_scene();
  CHECK_NOTHROW(check_waveform_label(s, "simulate.tangential.waveform", "sine"));
  try {
    check_waveform_label(s, "simulate.tangential.waveform", "sin");
    FAIL("an unknown label was accepted");
  } catch (const SceneError& e) {
    CHECK(e.key() == "simulate.tangential.waveform");
    CHECK_THAT(e.problem(), Contains("sine"));
  }
}

TEST_CASE("waveform specs build the library's waveforms, normalised", "[scene]") {
  using std::numbers::pi;
  WaveformSpec square;
  square.shape = ShapeKeyword::square;
  CHECK(build_waveform(square).G_max() == Approx(pi / 2).epsilon(1e-15));  // Table 2: unit peak square
  WaveformSpec rms_triangle;
  rms_triangle.shape = ShapeKeyword::triangle;
  rms_triangle.normalisation = Normalisation::unit_rms;
  CHECK(build_waveform(rms_triangle).G_max() == Approx(pi * std::sqrt(3.0) / 4).epsilon(1e-14));  // Table 2
  WaveformSpec series;
  series.shape = ShapeKeyword::square_series;
  series.harmonics = 8;
  CHECK(default_label(series) == "square_series K=8");
}

TEST_CASE("scene_number prints 12 significant digits", "[scene]") {
  CHECK(scene_number(0.1) == "0.1");
  CHECK(scene_number(1.0 / 3.0) == "0.333333333333");
  CHECK(scene_number(2e-12) == "2e-12");
}
