// The run's time is a compensated sum of its steps (simulate.cpp, RunTime): a long run ends at
// t_end itself, not at t_end plus the random walk of one rounding per step.
#include <catch2/catch.hpp>

#include <cmath>

#include "paper_params.hpp"
#include "tolerances.hpp"
#include "quench/simulate/simulate.hpp"
#include "sim_cases.hpp"

using namespace quench;

namespace {

SimState final_state(const SimState& start, IntegrationMethod method, double rel_tol) {
  IntegratorOptions o;
  o.method = method;
  o.rel_tol = rel_tol;
  o.abs_tol = 1e-2 * rel_tol;
  const auto s = simulate(test::fig11_model(), start, 2000.0, o);
  REQUIRE(s.termination == SimTermination::completed);
  REQUIRE(s.stick_events > 100);  // the run passes through many events
  return s.final_state;
}

}  // namespace

TEST_CASE("a long run's final state does not depend on its step sequence", "[simulate][time]") {
  // The motion forgets its start (its state-transition matrix over the run is ~1e-48), so a start
  // moved by 1e-12 and another method must end where the reference ends, to the integrators'
  // accuracy. Both change every step; the uncompensated time made their final states differ by
  // 2.7e-10 and 6.5e-10.
  const SimState reference = final_state({}, IntegrationMethod::dop853, 1e-13);
  SimState moved;
  moved.x = 1e-12;
  const SimState from_moved = final_state(moved, IntegrationMethod::dop853, 1e-13);
  const SimState by_dopri5 = final_state({}, IntegrationMethod::dopri5, 1e-11);
  CHECK(from_moved.t == 2000.0);
  CHECK(std::abs(from_moved.x - reference.x) <= test::long_run_final_abs);
  CHECK(std::abs(from_moved.y - reference.y) <= test::long_run_final_abs);
  CHECK(std::abs(by_dopri5.x - reference.x) <= test::long_run_final_abs);
  CHECK(std::abs(by_dopri5.y - reference.y) <= test::long_run_final_abs);
}
