// RunContext: what a job receives instead of process-wide state. A stop request reaches progress
// callbacks and integrator checkpoints; the timings sink takes records from many threads; a job
// runs with the context's parallel options and records its parts.
#include <catch2/catch.hpp>

#include <set>

#include "paper_system.hpp"
#include "sim_cases.hpp"
#include "quench/core/parallel.hpp"
#include "quench/simulate/simulate.hpp"
#include "quench/studies/jobs.hpp"
#include "quench/studies/run_context.hpp"

using namespace quench;
using namespace quench::studies;

namespace {
SimulationModel dithered_model() { return quench::test::fig11_model(4.0); }

int polls = 0;
void count_poll() { ++polls; }
}  // namespace

TEST_CASE("run context: a stop source's token sees its request; a default token never stops", "[studies][context]") {
  StopSource source;
  const StopToken token = source.token();
  CHECK_FALSE(token.stop_requested());
  CHECK_NOTHROW(token.throw_if_stopped("anything"));
  source.request_stop();
  CHECK(token.stop_requested());
  try {
    token.throw_if_stopped("map sine");
    FAIL("no Interrupted thrown");
  } catch (const Interrupted& e) {
    CHECK(e.where == "map sine");
  }
  source.reset();
  CHECK_FALSE(token.stop_requested());
  CHECK_FALSE(StopToken{}.stop_requested());

  polls = 0;
  const StopToken polled = StopToken::polling(&count_poll);
  polled.throw_if_stopped("a");
  polled.throw_if_stopped("b");
  CHECK(polls == 2);  // the poll runs at every check (Python's signal check)
}

TEST_CASE("run context: progress callbacks exist without a progress sink, forward to it, and stop the loop",
          "[studies][context]") {
  StopSource source;
  RunContext ctx;
  ctx.stop = source.token();
  const ProgressCallback silent = ctx.progress_for("map sine");
  REQUIRE(silent);
  CHECK_NOTHROW(silent(1, 10));

  std::vector<std::pair<std::string, std::size_t>> seen;
  ctx.progress = [&](const std::string& label) -> ProgressCallback {
    return [&seen, label](std::size_t done, std::size_t) { seen.emplace_back(label, done); };
  };
  const ProgressCallback bar = ctx.progress_for("basin");
  bar(3, 10);
  REQUIRE(seen.size() == 1);
  CHECK(seen[0] == std::pair<std::string, std::size_t>{"basin", 3});

  // a stop requested mid-sweep ends parallel_for through the callback, naming the loop
  source.request_stop();
  try {
    parallel_for(100, [](std::size_t) {}, ctx.parallel, bar);
    FAIL("no Interrupted thrown");
  } catch (const Interrupted& e) {
    CHECK(e.where == "basin");
  }
  CHECK(seen.size() == 1);  // the bar was not drawn after the stop
}

TEST_CASE("run context: checked integrator options stop a run on request and change nothing otherwise",
          "[studies][context][simulate]") {
  StopSource source;
  RunContext ctx;
  ctx.stop = source.token();
  const IntegratorOptions checked = ctx.checked(IntegratorOptions{});
  REQUIRE(checked.checkpoint);
  const SimulationSummary plain = simulate(dithered_model(), {}, 200.0);
  const SimulationSummary watched = simulate(dithered_model(), {}, 200.0, checked);
  CHECK(watched.steps == plain.steps);
  CHECK(watched.final_state.x == plain.final_state.x);
  CHECK(watched.final_state.y == plain.final_state.y);

  source.request_stop();
  try {
    (void)simulate(dithered_model(), {}, 1e9, checked);  // hours of work without the checkpoint
    FAIL("no Interrupted thrown");
  } catch (const Interrupted& e) {
    CHECK(e.where == "simulation");
  }
}

TEST_CASE("run context: the timings sink keeps every record from many threads, in a copy's sink too",
          "[studies][context]") {
  RunContext ctx;
  ctx.parallel.threads = 4;
  const RunContext copy = ctx;  // a sub-study's context with the same sink
  parallel_for(200, [&](std::size_t i) { (i % 2 ? ctx : copy).record("item " + std::to_string(i), 0.5); }, ctx.parallel);
  { const ScopedTiming t(*ctx.stats, "scoped"); }
  const std::vector<WallTime> times = ctx.stats->timings();
  REQUIRE(times.size() == 201);
  std::set<std::string> names;
  for (const auto& t : times) names.insert(t.name);
  CHECK(names.size() == 201);
  CHECK(names.count("item 0") == 1);
  CHECK(names.count("item 199") == 1);
  CHECK(times.back().name == "scoped");
  CHECK(times.back().seconds >= 0.0);
}

TEST_CASE("run context: a job records its parts and honours a stop requested before it starts", "[studies][context]") {
  ConvergenceSpec spec;
  spec.v0 = {1.0};
  spec.R_T = {10.0, 20.0};
  spec.a_T_range = {0.3, 0.6};
  spec.scan_points = 3;
  spec.a_T_tol = 1e-2;
  spec.growth.duration = 40.0;
  const std::vector<LabelledWaveform> waveforms{{"sine", Waveform::sine()}};
  RunContext ctx;
  ctx.parallel.threads = 2;
  const ConvergenceOutput out = run_convergence(quench::test::paper, {}, spec, quench::test::decreasing, waveforms, ctx, "check");
  const std::vector<WallTime> times = ctx.stats->timings();
  REQUIRE(times.size() == out.points.size());
  CHECK(times[0].name == "check sine v0=1 R_T=10");
  CHECK(times[1].name == "check sine v0=1 R_T=20");
  for (std::size_t i = 0; i < times.size(); ++i) CHECK(times[i].seconds == out.points[i].seconds);

  StopSource source;
  source.request_stop();
  RunContext stopped;
  stopped.stop = source.token();
  CHECK_THROWS_AS(run_convergence(quench::test::paper, {}, spec, quench::test::decreasing, waveforms, stopped, "check"), Interrupted);
  CHECK(stopped.stats->timings().empty());
}
