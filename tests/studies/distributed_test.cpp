// Sweeps through a Distributor (parallel.hpp): results cross as bytes and must come back bit for
// bit. A stand-in distributor runs the items in this process in reverse order, as another
// process would run them in any order.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

#include "paper_system.hpp"
#include "quench/simulate/basin.hpp"
#include "quench/studies/simulated_map.hpp"
#include "compare.hpp"

using namespace quench;

namespace {

struct Reversed {
  std::size_t* calls;
  std::vector<std::string> operator()(std::size_t n, const std::function<std::string(std::size_t)>& task, unsigned,
                                      const std::function<void(std::size_t, std::size_t)>& progress) const {
    ++*calls;
    std::vector<std::string> out(n);
    for (std::size_t k = n; k-- > 0;) out[k] = task(k);
    if (progress) progress(n, n);
    return out;
  }
};

bool same(const LongRun& a, const LongRun& b) {
  return a.state == b.state && a.termination == b.termination && a.message == b.message &&
         a.run_termination == b.run_termination && quench::test::same_bits(a.period, b.period) &&
         quench::test::same_bits(a.t_tail, b.t_tail) && quench::test::same_bits(a.t_end, b.t_end) && a.section_points == b.section_points &&
         quench::test::same_bits(a.spread, b.spread) && quench::test::same_bits(a.spread_first, b.spread_first) &&
         quench::test::same_bits(a.spread_second, b.spread_second) && quench::test::same_bits(a.envelope_first, b.envelope_first) &&
         quench::test::same_bits(a.envelope_second, b.envelope_second) && quench::test::same_bits(a.size, b.size) &&
         quench::test::same_bits(a.threshold, b.threshold) && a.tail_sticks == b.tail_sticks &&
         quench::test::same_bits(a.tail_stick_time, b.tail_stick_time) && quench::test::same_bits(a.sticks_per_period, b.sticks_per_period);
}

}  // namespace

TEST_CASE("distributed: a LongRun survives its bytes, NaN and all; a short record throws", "[distributed]") {
  LongRun r;
  r.state = LongRunState::stick_slip_oscillation;
  r.termination = LongRunTermination::decided;
  r.message = "spread 0.3 > threshold 1e-6, with a \0 byte";
  r.run_termination = SimTermination::max_steps;
  r.period = 2.0 * M_PI / 10.0, r.t_tail = 800.0, r.t_end = 1000.0, r.section_points = 318;
  r.spread = std::nan(""), r.spread_first = -0.0, r.spread_second = std::numeric_limits<double>::infinity();
  r.envelope_first = 1e-300, r.envelope_second = 0.1, r.size = 3.5, r.threshold = 1e-6;
  r.tail_sticks = 318, r.tail_stick_time = 12.25, r.sticks_per_period = 1.0;
  const std::string bytes = encode_long_run(r);
  CHECK(same(decode_long_run(bytes), r));
  CHECK_THROWS_AS(decode_long_run(bytes.substr(0, bytes.size() - 1)), InputError);
  CHECK_THROWS_AS(decode_long_run(bytes + "x"), InputError);
}

TEST_CASE("distributed: a basin sweep through a distributor equals the one in this process", "[distributed][basin]") {
  const DecreasingLaw law(1.0, 0.5, 0.5);
  const auto model = [&](double v0) {
    SimulationModel m;
    m.law = &law;
    m.zeta = 0.05;
    m.v0 = v0;
    return m;
  };
  BasinOptions o;
  o.region = {-2.0, 2.0, 0.0, 2.0};
  o.points = 8;
  o.t_end = 200.0;
  const std::vector<double> speeds{1.2, 1.9};
  std::size_t calls = 0;
  ParallelOptions far;
  far.distribute = Reversed{&calls};
  const auto here = basin_sweep(model, speeds, o, true);
  const auto there = basin_sweep(model, speeds, o, true, far);
  CHECK(calls == 1);
  REQUIRE(there.size() == here.size());
  for (std::size_t k = 0; k < here.size(); ++k) {
    REQUIRE(there[k].outcomes.size() == here[k].outcomes.size());
    for (std::size_t i = 0; i < here[k].outcomes.size(); ++i) CHECK(same(there[k].outcomes[i], here[k].outcomes[i]));
    CHECK(there[k].reached.count == here[k].reached.count);
  }
}

TEST_CASE("distributed: a simulated map through a distributor equals the one in this process",
          "[distributed][simulate]") {
  SimulatedMapOptions o;
  o.R_T = 20.0;
  o.growth.duration = 60.0;
  const Window win{0.2, 1.2, 0.6, 1.4};
  const SimulatedMap here = simulated_stability_map(quench::test::decreasing, Waveform::triangle(), quench::test::paper, win, 2, 3, o);
  std::size_t calls = 0;
  o.parallel.distribute = Reversed{&calls};
  const SimulatedMap there = simulated_stability_map(quench::test::decreasing, Waveform::triangle(), quench::test::paper, win, 2, 3, o);
  CHECK(calls == 1);
  REQUIRE(there.rate.size() == 6);
  for (std::size_t c = 0; c < 6; ++c) {
    CHECK(quench::test::same_bits(there.rate[c], here.rate[c]));
    CHECK(quench::test::same_bits(there.averaging_rate[c], here.averaging_rate[c]));
    CHECK(there.valid[c] == here.valid[c]);
  }
  CHECK(there.agreement == here.agreement);
}
