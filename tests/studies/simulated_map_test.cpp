// Parallel sweeps of simulations and simulated stability maps: bit-identical for any thread count,
// and converging to averaging as R_T grows.
#include <catch2/catch.hpp>

#include "paper_system.hpp"
#include "quench/core/parallel.hpp"
#include "quench/simulate/sim_observers.hpp"
#include "quench/simulate/simulate.hpp"
#include "quench/studies/simulated_map.hpp"

using namespace quench;

TEST_CASE("a simulated D_T sweep is bit-identical for 1, 2 and 4 threads", "[parallel][simulate]") {
  auto final_x = [](std::size_t i) {
    SimulationModel m;
    m.law = &quench::test::decreasing;
    m.v0 = 1.0;
    m.tangential = TangentialDither{Waveform::triangle(), 1.0 + static_cast<double>(i), 10.0};
    return simulate(m, {}, 50.0).final_state.x;
  };
  const auto one = parallel_map<double>(8, final_x, {1});
  const auto two = parallel_map<double>(8, final_x, {2});
  const auto four = parallel_map<double>(8, final_x, {4});
  CHECK(one == two);
  CHECK(one == four);
}

TEST_CASE("a simulated stability map agrees with averaging and does not depend on the thread count",
          "[parallel][simulate][verify]") {
  SimulatedMapOptions o;
  o.R_T = 20.0;
  o.growth.duration = 120.0;
  const Window win{0.2, 1.2, 0.6, 1.4};  // decreasing law around v_2^D, triangle
  o.parallel.threads = 1;
  const SimulatedMap one = simulated_stability_map(quench::test::decreasing, Waveform::triangle(), quench::test::paper, win, 4, 4, o);
  o.parallel.threads = 2;
  const SimulatedMap two = simulated_stability_map(quench::test::decreasing, Waveform::triangle(), quench::test::paper, win, 4, 4, o);
  CHECK(one.rate == two.rate);
  CHECK(one.agreement >= 0.9);
}

TEST_CASE("the simulated unstable a_T interval converges to averaging's as R_T grows", "[simulate][verify]") {
  // Decreasing law, v0 = 1, sine: averaging's lower end (upper boundary (41) reaching v0 = 1).
  const StabilityProblem avg(quench::test::decreasing, Waveform::sine(), quench::test::paper);
  const auto ref = avg.unstable_a_T(1.0, 0.2, 0.9);
  REQUIRE(ref.size() == 1);
  double previous = HUGE_VAL;
  for (double R : {10.0, 40.0}) {
    SimulatedMapOptions o;
    o.R_T = R;
    o.growth.duration = 150.0;
    const auto sim = simulated_unstable_a_T(quench::test::decreasing, Waveform::sine(), quench::test::paper, 1.0, 0.2, 0.9, o, 8, 1e-4);
    INFO("R_T " << R);
    REQUIRE(!sim.empty());
    const double error = std::abs(sim.front().lo - ref.front().lo);
    CHECK(error < previous);
    previous = error;
  }
  CHECK(previous <= 0.01);
}
