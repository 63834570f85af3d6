// Notices and exit codes: a run is complete until a part is marked incomplete, warnings never make
// it incomplete, and the exit codes a script reads are distinct.
#include <catch2/catch.hpp>

#include <set>

#include "quench/studies/notices.hpp"

using namespace quench::studies;

TEST_CASE("a warning leaves a run complete, an incomplete part does not", "[notices]") {
  Notices n;
  CHECK(n.complete());
  n.warn("waveform[1].samples", "symmetrised");
  CHECK(n.complete());
  n.mark_incomplete("simulate.integrator.max_steps", "stopped at t = 12");
  CHECK_FALSE(n.complete());
  REQUIRE(n.incomplete.size() == 1);
  CHECK(n.incomplete[0].key == "simulate.integrator.max_steps");
  CHECK(n.warnings.size() == 1);
}

TEST_CASE("exit codes are distinct, and success is 0", "[notices]") {
  CHECK(exit_code::ok == 0);
  const std::set<int> codes{exit_code::ok, exit_code::bad_input, exit_code::incomplete, exit_code::interrupted};
  CHECK(codes.size() == 4);
  CHECK(exit_code::interrupted == 128 + 2);  // the shell's code for a process ended by SIGINT
}
