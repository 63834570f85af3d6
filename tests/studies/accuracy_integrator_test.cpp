// The integrator's accuracy studies in their quick form: every point is a finite,
// non-negative error with a positive time, tightening the knob helps, and the smoothed-friction
// error falls with eps until it saturates. No timing assertions.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "accuracy_test_util.hpp"
#include "quench/studies/accuracy.hpp"
#include "quench/studies/accuracy_common.hpp"
#include "quench/simulate/simulate.hpp"
#include "quench/simulate/smoothed_friction.hpp"

using namespace quench;
using namespace quench::studies;

using test::loose_to_tight;
using test::series_of;

namespace {
const AccuracyStudy& integrator_study(const std::string& name) { return test::quick_study<AccuracyLayer::integrator>(name); }
}  // namespace

TEST_CASE("integrator accuracy studies: every point is a finite error with a positive time", "[accuracy][integrator]") {
  const auto& studies = test::quick_studies<AccuracyLayer::integrator>();
  REQUIRE(studies.size() == 8);
  // the quick settings leave some defaults out (a tolerance between two of them)
  test::check_well_formed(studies, AccuracyLayer::integrator, test::DefaultPoint::optional);
  for (const auto& s : studies) CHECK(s.tighter != 0);
}

TEST_CASE("integrator accuracy studies: the defaults are the library's", "[accuracy][integrator]") {
  const IntegratorOptions defaults;
  CHECK(integrator_study("integrator_rel_tol_switching").default_setting == defaults.rel_tol);
  CHECK(integrator_study("integrator_rel_tol_amplitude").default_setting == defaults.rel_tol);
  CHECK(integrator_study("integrator_rel_tol_threshold").default_setting == defaults.rel_tol);
  CHECK(integrator_study("integrator_event_tol").default_setting == defaults.event_tol);
  CHECK(integrator_study("integrator_dither_frequency").default_setting == TangentialDither{}.frequency);
  CHECK(integrator_study("integrator_smoothed_friction").default_setting == FrictionSmoothing{}.epsilon);
  CHECK(integrator_study("integrator_work_precision").default_setting == defaults.rel_tol);
}

TEST_CASE("integrator accuracy studies: the work-precision diagram has every run x method, errors against the reference",
          "[accuracy][integrator]") {
  const AccuracyStudy& s = integrator_study("integrator_work_precision");
  std::vector<std::string> want;
  for (const char* run : {"fig11", "stribeck", "square"})
    for (const char* method : {"taylor", "dop853", "dopri5"}) want.push_back(std::string(run) + "_" + method);
  want.emplace_back("fig11_gsl_rk8pd");
  CHECK(series_of(s) == want);
  CHECK_THAT(s.reference, Catch::Matchers::Contains("independent reference"));
  for (const auto& series : series_of(s)) {
    if (series == "fig11_gsl_rk8pd") continue;  // one tolerance in the quick study
    const auto pts = loose_to_tight(s, series);
    INFO(series);
    REQUIRE(pts.size() == 2);
    // rel_tol 1e-6 → 1e-10: every method gains at least two decades against the independent
    // reference, which agrees with its own __float128 run far below these errors
    CHECK(pts.back().error < 1e-2 * pts.front().error);
    CHECK(pts.back().error < 1e-9);
  }
}

TEST_CASE("integrator accuracy studies: the tightest step tolerance beats the loosest", "[accuracy][integrator]") {
  for (const char* name : {"integrator_rel_tol_switching", "integrator_rel_tol_amplitude", "integrator_rel_tol_threshold"}) {
    const AccuracyStudy& s = integrator_study(name);
    CHECK(series_of(s) == std::vector<std::string>{"dopri5", "dop853", "taylor"});
    for (const auto& series : series_of(s)) {
      const auto pts = loose_to_tight(s, series);
      INFO(name << " " << series);
      REQUIRE(pts.size() >= 2);
      CHECK(pts.back().error < pts.front().error);
      CHECK(pts.back().error < 1e-8);  // rel_tol 1e-11: measured 1e-12 … 6e-10
    }
  }
  // The event tolerance is not the limit at the default rel_tol: every point within 10x.
  const auto ev = loose_to_tight(integrator_study("integrator_event_tol"), "dop853_rel_tol_" + studies::short_number(IntegratorOptions{}.rel_tol, 2));
  REQUIRE(ev.size() >= 2);
  for (const auto& p : ev) CHECK(p.error <= 10.0 * ev.back().error);
}

TEST_CASE("integrator accuracy studies: the slow motion approaches averaging as R_T grows", "[accuracy][integrator]") {
  const AccuracyStudy& s = integrator_study("integrator_dither_frequency");
  for (const auto& series : series_of(s)) {
    const auto pts = loose_to_tight(s, series);
    REQUIRE(pts.size() >= 2);
    for (std::size_t i = 1; i < pts.size(); ++i) {
      // error ~ c/R_T²: a tenfold R_T cuts it by ~100 (measured 99.6)
      const double ratio = pts[i - 1].error / pts[i].error, expected = std::pow(pts[i].setting / pts[i - 1].setting, 2);
      CHECK(ratio > 0.5 * expected);
      CHECK(ratio < 2.0 * expected);
    }
  }
}

TEST_CASE("integrator accuracy studies: smoothed-friction error falls with eps until it saturates", "[accuracy][integrator]") {
  for (const char* name : {"integrator_smoothed_friction", "integrator_smoothed_friction_dithered"}) {
    const AccuracyStudy& s = integrator_study(name);
    for (const char* series : {"amplitude", "stick_fraction"}) {
      const auto pts = loose_to_tight(s, series);
      INFO(name << " " << series);
      REQUIRE(pts.size() >= 3);
      double floor = HUGE_VAL;
      for (const auto& p : pts) floor = std::min(floor, p.error);
      // strictly decreasing while the error is more than 10x its floor
      for (std::size_t i = 1; i < pts.size() && pts[i - 1].error > 10.0 * floor; ++i) {
        INFO("eps " << pts[i - 1].setting << " -> " << pts[i].setting);
        CHECK(pts[i].error < pts[i - 1].error);
      }
      CHECK(pts.back().error < pts.front().error);
    }
  }
}
