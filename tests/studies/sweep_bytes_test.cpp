// The sweeps' other work items cross MPI ranks as bytes (sweep_bytes.hpp): every field comes
// back bit for bit, and a record cut short or run on is refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "sweep_bytes.hpp"
#include "quench/core/error.hpp"
#include "compare.hpp"

using namespace quench;
using namespace quench::studies;

namespace {

// Every decoder must reject the record with its last byte cut off and with one byte added.
template <class Decode>
void check_refuses_damaged(const std::string& bytes, Decode decode) {
  CHECK_THROWS_AS(decode(bytes.substr(0, bytes.size() - 1)), InputError);
  CHECK_THROWS_AS(decode(bytes + "x"), InputError);
}

FloquetResult some_floquet_result() {
  FloquetResult f;
  f.termination = FloquetTermination::converged;
  f.message = "converged in 4 iterations";
  f.period = 2 * M_PI / 10;
  f.t0 = 0.125;
  f.orbit = {0.3, -1.0 / 3.0};
  f.monodromy = {0.1, 0.2, -0.3, 0.4};
  f.multipliers = {std::complex<double>(0.5, 0.25), std::complex<double>(0.5, -0.25)};
  f.spectral_radius = std::abs(f.multipliers[0]);
  f.growth_rate = std::log(f.spectral_radius) / f.period;
  f.stable = true;
  f.kind = OrbitKind::sticking;
  f.sticks = 1;
  f.reversals = 2;
  f.unsticks = 3;
  f.min_slip = 1e-300;  // subnormal-adjacent values survive too
  f.det = 0.3125;
  f.liouville = 0.3125000000000001;
  f.iterations = 4;
  f.residual = 3e-14;
  return f;
}

}  // namespace

TEST_CASE("app: a bisection outcome survives its bytes, with and without a stopped run", "[app][distributed]") {
  BisectionOutcome a;
  a.D_T = 12.7 + 1e-15;
  a.evaluations = 7;
  const BisectionOutcome plain = decode_bisection_outcome(encode_bisection_outcome(a));
  CHECK(quench::test::same_bits(plain.D_T, a.D_T));
  CHECK(plain.evaluations == 7);
  CHECK_FALSE(plain.stopped);
  a.stopped = StoppedRun{12.7, true, true, SimTermination::max_steps, "max_steps reached at t = 41.5", {12.6, 12.8}};
  const std::string bytes = encode_bisection_outcome(a);
  const BisectionOutcome b = decode_bisection_outcome(bytes);
  REQUIRE(b.stopped);
  CHECK(quench::test::same_bits(b.stopped->D_T, 12.7));
  CHECK((b.stopped->growth && b.stopped->bisection));
  CHECK(b.stopped->termination == SimTermination::max_steps);
  CHECK(b.stopped->message == a.stopped->message);
  CHECK((quench::test::same_bits(b.stopped->bracket.lo, 12.6) && quench::test::same_bits(b.stopped->bracket.hi, 12.8)));
  check_refuses_damaged(bytes, decode_bisection_outcome);
}

TEST_CASE("app: a Floquet run and a Floquet edge survive their bytes", "[app][distributed]") {
  FloquetRun run;
  run.run = 17;
  run.result = some_floquet_result();
  run.averaging_rate = -0.0123;
  run.fit_rate = -0.0121;
  run.fit_valid = true;
  const std::string bytes = encode_floquet_run(run);
  const FloquetRun back = decode_floquet_run(bytes);
  const FloquetResult &f = back.result, &g = run.result;
  CHECK(back.run == 17);
  CHECK((f.termination == g.termination && f.message == g.message && f.kind == g.kind && f.stable == g.stable));
  CHECK((quench::test::same_bits(f.period, g.period) && quench::test::same_bits(f.t0, g.t0) && quench::test::same_bits(f.residual, g.residual)));
  for (int i = 0; i < 2; ++i) CHECK(quench::test::same_bits(f.orbit[i], g.orbit[i]));
  for (int i = 0; i < 4; ++i) CHECK(quench::test::same_bits(f.monodromy[i], g.monodromy[i]));
  for (int i = 0; i < 2; ++i)
    CHECK((quench::test::same_bits(f.multipliers[i].real(), g.multipliers[i].real()) && quench::test::same_bits(f.multipliers[i].imag(), g.multipliers[i].imag())));
  REQUIRE(f.growth_rate);
  CHECK(quench::test::same_bits(*f.growth_rate, *g.growth_rate));
  CHECK((f.sticks == 1 && f.reversals == 2 && f.unsticks == 3 && f.iterations == 4));
  CHECK((quench::test::same_bits(f.min_slip, g.min_slip) && quench::test::same_bits(f.det, g.det) && quench::test::same_bits(f.liouville, g.liouville)));
  CHECK((quench::test::same_bits(back.averaging_rate, run.averaging_rate) && quench::test::same_bits(back.fit_rate, run.fit_rate) && back.fit_valid));
  check_refuses_damaged(bytes, decode_floquet_run);

  FloquetEdge e;
  e.kind = FloquetEdge::Kind::grazing;
  e.D_T = 12.6018;
  e.bracket = 6.1e-5;
  e.stable_below = true;
  e.evaluations = 11;
  e.undecided_at = 12.65;
  e.undecided_termination = FloquetTermination::no_convergence;
  const std::string edge_bytes = encode_floquet_edge(e);
  const FloquetEdge d = decode_floquet_edge(edge_bytes);
  CHECK((d.kind == e.kind && d.stable_below && d.evaluations == 11 && d.undecided_termination == e.undecided_termination));
  CHECK((quench::test::same_bits(d.D_T, e.D_T) && quench::test::same_bits(d.bracket, e.bracket)));
  REQUIRE(d.undecided_at);
  CHECK(quench::test::same_bits(*d.undecided_at, 12.65));
  check_refuses_damaged(edge_bytes, decode_floquet_edge);
}

TEST_CASE("app: a boundary search of [verify] survives its bytes into a point", "[app][distributed]") {
  ConvergencePoint p;
  p.simulated = {{0.31, 0.52}, {0.9, 1.25}};
  p.uncertainty = {{1e-4, std::nan("")}, {2e-4, 3e-4}};  // NaN marks an invalid fit: it must survive
  p.stopped_a_T = {0.77};
  p.seconds = 0.042;
  const std::string bytes = encode_convergence_search(p);
  ConvergencePoint q;
  q.waveform = "square";  // the fields the search does not fill stay as they were
  q.R_T = 20.0;
  decode_convergence_search(bytes, q);
  REQUIRE(q.simulated.size() == 2);
  CHECK((quench::test::same_bits(q.simulated[1].hi, 1.25) && quench::test::same_bits(q.simulated[0].lo, 0.31)));
  REQUIRE(q.uncertainty.size() == 2);
  CHECK(std::isnan(q.uncertainty[0].hi));
  CHECK(quench::test::same_bits(q.uncertainty[1].lo, 2e-4));
  CHECK(q.stopped_a_T == std::vector<double>{0.77});
  CHECK(quench::test::same_bits(q.seconds, 0.042));
  CHECK((q.waveform == "square" && q.R_T == 20.0));
  ConvergencePoint r;
  CHECK_THROWS_AS(decode_convergence_search(bytes.substr(0, bytes.size() - 1), r), InputError);
  CHECK_THROWS_AS(decode_convergence_search(bytes + "x", r), InputError);
}
