// InputError and the require helpers: the message names the parameter, the key is kept apart for
// callers that map it to a scene key, and format_number prints numbers that read back exactly.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "quench/core/error.hpp"

using namespace quench;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

TEST_CASE("InputError carries its key apart from its message", "[error]") {
  const InputError e("zeta", "must be >= 0, got -1");
  CHECK(e.key() == "zeta");
  CHECK(std::string(e.what()) == "zeta: must be >= 0, got -1");
  const InputError no_key("", "the grid is empty");
  CHECK(no_key.key().empty());
  CHECK(std::string(no_key.what()) == "the grid is empty");
  CHECK_THROWS_AS(throw e, std::invalid_argument);  // callers may catch the standard base
}

TEST_CASE("require throws only when its condition fails, with the key it was given", "[error]") {
  CHECK_NOTHROW(require(true, "x", "never seen"));
  try {
    require(false, std::string("a_T"), std::string("must be finite"));
    FAIL("require(false) did not throw");
  } catch (const InputError& e) {
    CHECK(e.key() == "a_T");
    CHECK_THAT(e.what(), Contains("must be finite"));
  }
  CHECK_THROWS_AS(require(false, "literal", "text"), InputError);
}

TEST_CASE("the range checks refuse exactly the values they name", "[error]") {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = HUGE_VAL;
  CHECK_NOTHROW(require_finite(-1e300, "v0"));
  CHECK_THROWS_AS(require_finite(nan, "v0"), InputError);
  CHECK_THROWS_AS(require_finite(inf, "v0"), InputError);
  CHECK_NOTHROW(require_positive(1e-300, "F"));
  CHECK_THROWS_AS(require_positive(0.0, "F"), InputError);
  CHECK_THROWS_AS(require_positive(nan, "F"), InputError);
  CHECK_NOTHROW(require_nonnegative(0.0, "zeta"));
  CHECK_THROWS_AS(require_nonnegative(-1e-300, "zeta"), InputError);
  try {
    require_positive(-2.5, "R_T");
  } catch (const InputError& e) {
    CHECK(e.key() == "R_T");
    CHECK_THAT(e.what(), StartsWith("R_T: "));
  }
}

TEST_CASE("format_number: the shortest text that reads back, or the digits asked for", "[error]") {
  for (double x : {0.1, 1.0 / 3.0, 6.02214076e23, -2.5e-310, 1e-5, 123456789.0}) {
    const std::string text = format_number(x);
    INFO(text);
    CHECK(std::strtod(text.c_str(), nullptr) == x);  // round trip, digit for digit (strtod reads subnormals)
  }
  CHECK(format_number(0.1) == "0.1");  // shortest: not 0.10000000000000001
  CHECK(format_number(std::acos(-1.0), 3) == "3.14");
}
