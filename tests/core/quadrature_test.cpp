// integrate and integrate_pieces report how QAG ended: converged within the tolerance, or not,
// with GSL's reason and the numbers that decided it.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "quench/core/quadrature.hpp"

using namespace quench;

TEST_CASE("quadrature: a smooth integral converges and says so", "[quadrature][summary]") {
  const QuadratureResult r = integrate([](double x) { return x * x; }, 0.0, 1.0);
  CHECK(r.termination == QuadratureTermination::converged);
  CHECK(r.value == Approx(1.0 / 3.0).epsilon(1e-14));
  CHECK(r.message.empty());  // nothing to add on success (hot loops)
  CHECK_THAT(r.brief_report(), Catch::StartsWith("quadrature: converged — error estimate ") &&
                                   Catch::EndsWith(" after 21 evaluations"));
}

TEST_CASE("quadrature: a tolerance out of reach is reported with the limit that stopped it", "[quadrature][summary]") {
  // 50 oscillations cannot be resolved by one 21-point rule: with one subinterval allowed QAG
  // must stop short of 1e-13
  QuadratureOptions o;
  o.max_subintervals = 1;
  const QuadratureResult r = integrate([](double x) { return std::sin(100.0 * x); }, 0.0, 3.0, o);
  CHECK(r.termination == QuadratureTermination::tolerance_not_reached);
  CHECK(r.abs_error > o.rel_tol * std::abs(r.value));
  CHECK_THAT(r.message, Catch::Contains("max_subintervals 1") && Catch::Contains("error estimate"));
  CHECK_THAT(r.brief_report(), Catch::StartsWith("quadrature: tolerance_not_reached — GSL QAG stopped ("));

  // over pieces, the failing piece is named
  const std::vector<double> points{0.0, 0.25, 3.0};
  const QuadratureResult p = integrate_pieces([](double x) { return x < 0.25 ? 1.0 : std::sin(100.0 * x); }, points, o);
  CHECK(p.termination == QuadratureTermination::tolerance_not_reached);
  CHECK_THAT(p.message, Catch::StartsWith("on [0.25, 3]: GSL QAG stopped"));
}
