// The runs of [simulate] cross MPI ranks as bytes (sim_run_bytes.hpp): every field comes back.
#include <catch2/catch.hpp>

#include <cstring>

#include "app/run_scene.hpp"
#include "app/scene_parse.hpp"
#include "sim_run_bytes.hpp"

using namespace quench;
using namespace quench::app;
using namespace quench::studies;

namespace {
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_points(const std::vector<SimPoint>& a, const std::vector<SimPoint>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bits(a[i].t, b[i].t) || !same_bits(a[i].x, b[i].x) || !same_bits(a[i].y, b[i].y)) return false;
  return true;
}
}  // namespace

TEST_CASE("app: a SimRun with every output survives its bytes; a cut record throws", "[app][distributed]") {
  const Scene scene = parse_scene_string(R"([scene]
name = "bytes"
[friction]
law = "decreasing"
[[waveform]]
shape = "triangle"
[simulate]
effects = ["damping", "friction", "tangential_dither"]
t_end = 60.0
v0 = 1.0
[simulate.tangential]
waveform = "triangle"
D_T = [6.0]
R_T = 10.0
[simulate.outputs]
series = true
poincare = true
stick_fraction = true
frequency = true
dither_power = true
energy = true
verdict = true
)", "bytes.toml");
  const SceneResults results = run_scene(scene);
  REQUIRE(results.simulate);
  REQUIRE(!results.simulate->runs.empty());
  for (const SimRun& a : results.simulate->runs) {
    REQUIRE(a.verdict);
    REQUIRE(!a.series.empty());
    const std::string bytes = encode_sim_run(a);
    const SimRun b = decode_sim_run(bytes);
    CHECK(b.waveform == a.waveform);
    CHECK((same_bits(b.v0, a.v0) && same_bits(b.D_T, a.D_T) && same_bits(b.a_T, a.a_T)));
    CHECK((same_bits(b.initial.x, a.initial.x) && b.initial.phase == a.initial.phase));
    CHECK((b.summary.termination == a.summary.termination && b.summary.message == a.summary.message));
    CHECK((b.summary.steps == a.summary.steps && b.summary.stick_events == a.summary.stick_events));
    CHECK(same_bits(b.summary.final_state.y, a.summary.final_state.y));
    REQUIRE(b.summary.energy.has_value() == a.summary.energy.has_value());
    if (a.summary.energy) CHECK(same_bits(b.summary.energy->friction, a.summary.energy->friction));
    CHECK(same_points(b.series, a.series));
    CHECK(same_points(b.poincare, a.poincare));
    CHECK(same_points(b.envelope, a.envelope));
    CHECK(b.stick_fraction == a.stick_fraction);
    CHECK(b.dither_power == a.dither_power);
    REQUIRE(b.frequency.has_value() == a.frequency.has_value());
    if (a.frequency) CHECK((b.frequency->value == a.frequency->value && b.frequency->reason == a.frequency->reason));
    REQUIRE(b.verdict);
    CHECK((same_bits(b.verdict->growth.rate, a.verdict->growth.rate) && b.verdict->growth.message == a.verdict->growth.message));
    CHECK((b.verdict->long_run.state == a.verdict->long_run.state && b.verdict->long_run.message == a.verdict->long_run.message));
    CHECK(same_bits(b.verdict->averaging_rate, a.verdict->averaging_rate));
    CHECK_THROWS_AS(decode_sim_run(bytes.substr(0, bytes.size() - 3)), InputError);
  }
}
