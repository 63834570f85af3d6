// IntegratorOptions::checkpoint: how a caller abandons a long run (the CLI on Ctrl-C) without
// the integrator knowing why, and without changing any result when it does not.
#include <catch2/catch.hpp>

#include "paper_params.hpp"
#include "sim_cases.hpp"
#include "quench/simulate/simulate.hpp"

using namespace quench;

namespace {
SimulationModel dithered() { return test::fig11_model(4.0); }

struct Stop {};
long calls = 0;
void stop_at_third() {
  if (++calls == 3) throw Stop{};
}
void count() { ++calls; }
}  // namespace

TEST_CASE("simulate: a checkpoint that throws abandons the run; one that does not changes nothing", "[simulate]") {
  IntegratorOptions o;
  calls = 0;
  o.checkpoint = &stop_at_third;
  CHECK_THROWS_AS(simulate(dithered(), {}, 1e9, o), Stop);  // t_end = 1e9 would take hours
  CHECK(calls == 3);

  IntegratorOptions watched;
  calls = 0;
  watched.checkpoint = &count;
  const SimulationSummary with = simulate(dithered(), {}, 200.0, watched);
  const SimulationSummary without = simulate(dithered(), {}, 200.0);
  const long seen = calls;
  // every 1024 iterations: h_max is a quarter dither period (0.157), so t = 200 takes > 1273 steps
  CHECK(seen >= 1);
  CHECK(with.final_state.x == without.final_state.x);
  CHECK(with.final_state.y == without.final_state.y);
  CHECK(with.steps == without.steps);
}
