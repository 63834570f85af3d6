// The accuracy studies' shared verdict machinery on synthetic curves whose answers are known by
// construction: error = C·tol^p gives slope p, a curve that flattens at a floor bends where it
// first comes within the factor of that floor, and series are read loose to tight.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "quench/studies/accuracy_common.hpp"

using namespace quench::studies;

namespace {
// error = max(3 tol^2, floor) for tol = 1e-1 … 1e-8, a tolerance knob (smaller is tighter)
AccuracyStudy synthetic(double floor) {
  AccuracyStudy s;
  s.name = "synthetic";
  s.tighter = -1;
  s.default_setting = 1e-6;
  for (int k = 8; k >= 1; --k) {  // given tight to loose: the trend must sort them
    const double tol = std::pow(10.0, -k);
    s.points.push_back({tol, std::max(3.0 * tol * tol, floor), 1e-3, 0.0, "rk", "", ""});
  }
  return s;
}
}  // namespace

TEST_CASE("log_log_slope recovers the exponent of a power law", "[accuracy_common]") {
  const AccuracyStudy s = synthetic(0.0);
  CHECK(log_log_slope(s, "rk", 0.0) == Approx(2.0).epsilon(1e-12));
  CHECK(std::isnan(log_log_slope(s, "rk", 0.5)));      // no point with setting >= 0.5
  CHECK(std::isnan(log_log_slope(s, "other", 0.0)));   // no such series
}

TEST_CASE("series_trend orders loose to tight, finds the floor, the bend and the default", "[accuracy_common]") {
  const double floor = 3e-10;  // reached at tol = 1e-5 (3e-10), flat below
  const AccuracyStudy s = synthetic(floor);
  const SeriesTrend t = series_trend(s, "rk", 10.0);
  REQUIRE(t.points.size() == 8);
  CHECK(t.points.front()->setting == Approx(1e-1));
  CHECK(t.points.back()->setting == Approx(1e-8));
  CHECK(t.floor == floor);
  // first point within 10x the floor: tol = 1e-5 (3e-10); tol = 1e-4 gives 3e-8, 100x
  REQUIRE(t.bend != nullptr);
  CHECK(t.bend->setting == Approx(1e-5));
  REQUIRE(t.default_point != nullptr);
  CHECK(t.default_point->setting == 1e-6);
  CHECK(t.default_index > t.bend_index);  // the default sits past the bend, at the floor
}

TEST_CASE("a noise level counts smaller errors as the floor", "[accuracy_common]") {
  const AccuracyStudy s = synthetic(0.0);  // errors fall to 3e-16 at tol = 1e-8
  const SeriesTrend t = series_trend(s, "rk", 10.0, 3e-12);
  REQUIRE(t.bend != nullptr);
  CHECK(t.bend->setting == Approx(1e-6));  // 3e-12: the first error within 10 x 3e-12
  CHECK(t.level == 3e-12);
}

TEST_CASE("short_number gives the digits asked for; a point is labelled by its label or setting", "[accuracy_common]") {
  CHECK(short_number(0.000123456) == "0.00012");
  CHECK(short_number(1234.5, 3) == "1.23e+03");
  CHECK(short_number(HUGE_VAL) == "-");  // a point without a finite value
  AccuracyPoint p;
  p.setting = 1e-10;
  CHECK(point_label(p) == "1e-10");
  p.label = "K=8";
  CHECK(point_label(p) == "K=8");
}
