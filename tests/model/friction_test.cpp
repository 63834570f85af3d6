#include <catch2/catch.hpp>

#include <cmath>

#include "quench/core/error.hpp"
#include "quench/model/friction.hpp"
#include "tolerances.hpp"

using namespace quench;
using Catch::Matchers::Contains;

TEST_CASE("Stribeck law (3): static level, minimum at v_m, oddness", "[friction]") {
  const StribeckLaw law(0.4, 0.29, 0.2);
  CHECK(law.static_level() == 0.4);
  CHECK(law.mu(0.2) == Approx(0.29).epsilon(1e-14));  // minimum μ_m at v_m
  CHECK(std::abs(law.dmu(0.2)) <= 1e-15);
  CHECK(law.dmu_plus(0.0) == Approx(-1.5 * 0.11 / 0.2).epsilon(1e-14));  // initial slope
  for (double v : {0.01, 0.1, 0.3, 1.0}) {
    CHECK(law.mu(-v) == -law.mu(v));
    const double h = 1e-6;
    CHECK(law.dmu(v) == Approx((law.mu(v + h) - law.mu(v - h)) / (2 * h)).epsilon(test::finite_difference_rel));
  }
}

TEST_CASE("decreasing law (4): mu_s at zero slip, mu_m at large slip", "[friction]") {
  const DecreasingLaw law(0.4, 0.29, 0.2);
  CHECK(law.static_level() == 0.4);
  CHECK(law.mu(50.0) == Approx(0.29).epsilon(1e-14));
  CHECK(law.dmu_plus(0.0) == Approx(-0.11 / 0.2).epsilon(1e-14));
  for (double v : {0.01, 0.1, 0.3, 1.0}) {
    CHECK(law.mu(-v) == -law.mu(v));
    const double h = 1e-6;
    CHECK(law.dmu(v) == Approx((law.mu(v + h) - law.mu(v - h)) / (2 * h)).epsilon(test::finite_difference_rel));
  }
}

TEST_CASE("friction registry: names, defaults and clear errors", "[friction]") {
  REQUIRE(friction_laws().size() >= 2);
  const auto law = make_friction_law("decreasing", {{"v_m", 0.5}});
  CHECK(law->name() == "decreasing");
  CHECK(law->velocity_scale() == 0.5);
  CHECK(law->static_level() == 0.4);  // default μ_s
  CHECK_THROWS_WITH(make_friction_law("coulomb", {}), Contains("stribeck") && Contains("decreasing"));
  CHECK_THROWS_WITH(make_friction_law("stribeck", {{"vm", 0.2}}), Contains("vm"));
  try {
    make_friction_law("stribeck", {{"v_m", -0.2}});
    FAIL("no throw");
  } catch (const InputError& e) {
    CHECK(e.key() == "v_m");
  }
  CHECK_THROWS_AS(StribeckLaw(0.3, 0.4, 0.2), InputError);  // μ_m > μ_s
  CHECK_THROWS_AS(DecreasingLaw(0.4, 0.29, std::nan("")), InputError);
}
