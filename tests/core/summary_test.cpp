// The one line every solver result's brief_report() starts with (summary.hpp).
#include <catch2/catch.hpp>

#include "quench/core/quadrature.hpp"
#include "quench/core/summary.hpp"

using namespace quench;

TEST_CASE("summary: brief_line is solver, termination and message in one line", "[summary]") {
  CHECK(brief_line("brent", "converged", "root 1") == "brent: converged — root 1");
  // an enum is written by its vocabulary name, the name results and scenes use
  CHECK(brief_line("quadrature", QuadratureTermination::tolerance_not_reached, "why") ==
        "quadrature: tolerance_not_reached — why");
  CHECK(brief_line("x", "y", "").find('\n') == std::string::npos);
}
