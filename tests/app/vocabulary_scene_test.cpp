// The app's scene vocabulary (scene.hpp) round-trips through its names like the library's.
#include <catch2/catch.hpp>

#include "app/scene_parse.hpp"
#include "quench/studies/accuracy.hpp"
#include "vocabulary_check.hpp"

using namespace quench::app;
using namespace quench::studies;
using quench::test::check_round_trip;

TEST_CASE("app vocabulary: every scene enum round-trips through its names", "[app][vocabulary]") {
  check_round_trip<BasinParameter>("BasinParameter");
  check_round_trip<SampleSpan>("SampleSpan");
  check_round_trip<ShapeKeyword>("ShapeKeyword");
  check_round_trip<SimEffect>("SimEffect");
  check_round_trip<SimInitial>("SimInitial");
  check_round_trip<AccuracyLayer>("AccuracyLayer");
}
