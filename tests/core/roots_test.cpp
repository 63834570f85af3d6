// find_root and first_positive report how they ended: converged or found, or which bound ran out.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "quench/core/roots.hpp"

using namespace quench;

TEST_CASE("roots: Brent converges on a bracketed root", "[roots][summary]") {
  const RootResult r = find_root([](double x) { return x * x - 2.0; }, 0.0, 2.0);
  CHECK(r.termination == RootTermination::converged);
  CHECK(r.converged());
  CHECK(r.root == Approx(std::sqrt(2.0)).epsilon(1e-13));
  CHECK(r.message.empty());
  CHECK_THAT(r.brief_report(), Catch::StartsWith("brent: converged — root 1.41421356237"));
  // a zero at an end needs no iteration
  CHECK(find_root([](double x) { return x; }, 0.0, 1.0).termination == RootTermination::converged);
}

TEST_CASE("roots: an iteration bound that runs out is named with its value", "[roots][summary]") {
  RootOptions o;
  o.max_iterations = 2;
  const RootResult r = find_root([](double x) { return x * x - 2.0; }, 0.0, 2.0, o);
  CHECK(r.termination == RootTermination::max_iterations);
  CHECK_FALSE(r.converged());
  CHECK(r.iterations == 2);
  CHECK_THAT(r.message, Catch::StartsWith("max_iterations (2) reached with the bracket ["));
  CHECK_THAT(r.brief_report(), Catch::StartsWith("brent: max_iterations — max_iterations (2)"));
}

TEST_CASE("roots: a function that is not finite inside the bracket fails the Brent step", "[roots][summary]") {
  // finite at the ends only: GSL's Brent refuses the first interior value
  const auto f = [](double x) { return x == 0.0 || x == 1.0 ? x - 0.5 : std::numeric_limits<double>::quiet_NaN(); };
  const RootResult r = find_root(f, 0.0, 1.0);
  CHECK(r.termination == RootTermination::failed);
  CHECK(r.iterations == 1);
  CHECK_THAT(r.message, Catch::StartsWith("Brent step 1 failed ("));
}

TEST_CASE("roots: first_positive finds, proves none, or says its evaluation bound ran out", "[roots][summary]") {
  const FirstCrossing up = first_positive([](double t) { return t - 0.5; }, 0.0, 1.0, 0.0, 1e-12);
  CHECK(up.termination == CrossingTermination::found);
  REQUIRE(up.t);
  CHECK(*up.t == Approx(0.5).margin(1e-12));
  CHECK_THAT(up.brief_report(), Catch::StartsWith("first crossing: found — t = 0.5"));

  const FirstCrossing none = first_positive([](double) { return -1.0; }, 0.0, 1.0, 0.0, 1e-12);
  CHECK(none.termination == CrossingTermination::no_crossing);
  CHECK_FALSE(none.t);

  // f stays just below 0 near t = 0.5, where a (valid, loose) curvature bound 4 clears only steps
  // of ~1e-3: 5 evaluations are far too few
  const FirstCrossing cut = first_positive([](double t) { return -1e-6 - (t - 0.5) * (t - 0.5); }, 0.0, 1.0, 4.0, 1e-12,
                                           0.0, 5);
  CHECK(cut.termination == CrossingTermination::max_evaluations);
  CHECK_FALSE(cut.t);
  CHECK(cut.evaluations == 5);
  CHECK_THAT(cut.message, Catch::StartsWith("max_evaluations (5) reached with ["));
}
