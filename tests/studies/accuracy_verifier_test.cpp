// The verifier's accuracy studies in their quick form: the Floquet multipliers against
// the step and event tolerances, the basin fraction against N. No timing assertions.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "accuracy_test_util.hpp"
#include "quench/studies/accuracy.hpp"

using namespace quench;
using namespace quench::studies;

using test::loose_to_tight;
using test::series_of;

namespace {
const AccuracyStudy& verifier_study(const std::string& name) { return test::quick_study<AccuracyLayer::verifier>(name); }
}  // namespace

TEST_CASE("verifier accuracy studies: every point is a finite error with a positive time", "[accuracy][verifier]") {
  const auto& studies = test::quick_studies<AccuracyLayer::verifier>();
  REQUIRE(studies.size() == 3);
  // the quick settings leave some defaults out (a tolerance between two of them)
  test::check_well_formed(studies, AccuracyLayer::verifier, test::DefaultPoint::optional);
  for (const auto& s : studies) CHECK(s.tighter != 0);
}

TEST_CASE("verifier accuracy studies: Floquet multipliers converge with rel_tol and do not depend on event_tol",
          "[accuracy][verifier]") {
  // Tightening rel_tol from 1e-7 to the default 1e-10 must shrink the error of max |lambda| on
  // both orbits (sliding and sticking); at the default it is far below the stability margins
  // (|1 - max |lambda|| >= 3.8e-3 on these orbits). Event times are refined to rounding whatever
  // event_tol is (hard cases), so every event tolerance gives the reference's multipliers closely.
  const AccuracyStudy& r = verifier_study("verifier_floquet_rel_tol");
  REQUIRE(series_of(r).size() == 2);
  for (const auto& series : series_of(r)) {
    const auto pts = loose_to_tight(r, series);
    INFO(series);
    REQUIRE(pts.size() == 2);
    CHECK(pts.back().error < pts.front().error);
    CHECK(pts.back().error < 1e-10);  // measured 1.3e-15 and 2.7e-13
  }
  const AccuracyStudy& e = verifier_study("verifier_floquet_event_tol");
  REQUIRE(series_of(e).size() == 2);
  for (const auto& p : e.points) {
    INFO(p.series << " at " << p.setting);
    CHECK(p.error < 1e-10);
  }
}

TEST_CASE("verifier accuracy studies: the basin fraction's error follows the binomial 1/sqrt(N) law",
          "[accuracy][verifier]") {
  // rms over 4 seeds of the fraction's deviation from a 2000-point reference: at each N within
  // a factor 3 of the binomial expectation sqrt(p(1-p)/N + p(1-p)/2000) (4 deterministic seeds:
  // the rms²/expectation² ratio is a chi-square with 4 degrees of freedom over 4), and smaller at
  // the larger N.
  const AccuracyStudy& s = verifier_study("verifier_basin_sample_size");
  const auto pts = loose_to_tight(s, "random");
  REQUIRE(pts.size() == 2);
  for (const auto& p : pts) {
    const double q = p.value * (1.0 - p.value);
    const double expected = std::sqrt(q / p.setting + q / 2000.0);
    INFO("N = " << p.setting << ": rms " << p.error << ", expected " << expected);
    CHECK(p.error < 3.0 * expected);
    CHECK(p.error > expected / 3.0);
  }
  CHECK(pts.back().error < pts.front().error);
}
