#include <catch2/catch.hpp>

#include <cmath>

#include "paper_params.hpp"
#include "quench/averaging/averaging.hpp"
#include "quench/simulate/basin.hpp"

using namespace quench;

namespace {

// The friction oscillator of the bSTAB toolbox (Stender & Hoffmann 2022): ζ = 0.05, decreasing
// law μ_s = 1, μ_m = 0.5, v_m = 0.5, F = 1, no dither.
const DecreasingLaw bstab_law(1.0, 0.5, 0.5);
SimulationModel bstab(double v0) {
  SimulationModel m;
  m.law = &bstab_law;
  m.zeta = 0.05;
  m.v0 = v0;
  return m;
}

}  // namespace

TEST_CASE("basin: random initial conditions are reproducible, inside the region and uniform", "[basin]") {
  BasinOptions o;
  o.region = {-2.0, 2.0, 0.0, 2.0};
  o.points = 20000;
  o.seed = 7;
  const auto a = basin_initial_conditions(o), b = basin_initial_conditions(o);
  REQUIRE(a.size() == 20000);
  bool same = true, inside = true;
  double mean_x = 0.0, mean_v = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    same = same && a[i].x == b[i].x && a[i].v == b[i].v;
    inside = inside && a[i].x >= -2.0 && a[i].x < 2.0 && a[i].v >= 0.0 && a[i].v < 2.0;
    mean_x += a[i].x / 20000.0;
    mean_v += a[i].v / 20000.0;
  }
  CHECK(same);
  CHECK(inside);
  // uniform: each mean within 4 standard errors (width / sqrt(12 N)) of the centre
  CHECK(std::abs(mean_x - 0.0) < 4 * 4.0 / std::sqrt(12.0 * 20000));
  CHECK(std::abs(mean_v - 1.0) < 4 * 2.0 / std::sqrt(12.0 * 20000));
  // a prefix of a larger set is the smaller set (point i depends on the seed and i only)
  o.points = 100;
  const auto c = basin_initial_conditions(o);
  CHECK(c[99].x == a[99].x);
  o.seed = 8;
  CHECK(basin_initial_conditions(o)[0].x != a[0].x);
}

TEST_CASE("basin: a grid places the cell centres, x-major", "[basin]") {
  BasinOptions o;
  o.sampling = BasinSampling::grid;
  o.region = {0.0, 1.0, -1.0, 1.0};
  o.nx = 4;
  o.ny = 2;
  const auto p = basin_initial_conditions(o);
  REQUIRE(p.size() == 8);
  CHECK(p[0].x == 0.125);
  CHECK(p[0].v == -0.5);
  CHECK(p[1].v == 0.5);
  CHECK(p[7].x == 0.875);
}

TEST_CASE("basin: the binomial standard error", "[basin]") {
  const BasinFraction f = basin_fraction(30, 100);
  CHECK(f.count == 30);
  CHECK(f.fraction == 0.3);
  CHECK(f.standard_error == Approx(std::sqrt(0.3 * 0.7 / 100)).epsilon(1e-15));
  CHECK(basin_fraction(0, 10).standard_error == 0.0);
  CHECK(basin_fraction(10, 10).standard_error == 0.0);
  CHECK_THROWS_AS(basin_fraction(11, 10), InputError);
}

TEST_CASE("basin: near a linearly stable steady sliding everything slides; results do not depend on the thread count",
          "[basin]") {
  // bSTAB's oscillator at v0 = 1.5: D = 2ζ + F μ'(1.5) = 0.1 − e^{-3} = 0.050 > 0, so steady
  // sliding x* = μ(1.5), x' = 0 is linearly stable; a 0.05 neighbourhood decays like
  // exp(−0.025 t), to 1e-7 by the tail (t = 640) of a 800-long run: all steady.
  const SimulationModel m = bstab(1.5);
  REQUIRE(2 * m.zeta + bstab_law.dmu_plus(1.5) > 0.0);
  const double xs = bstab_law.mu_plus(1.5);
  BasinOptions o;
  o.sampling = BasinSampling::grid;
  o.region = {xs - 0.05, xs + 0.05, -0.05, 0.05};
  o.nx = o.ny = 3;
  o.t_end = 800.0;
  const BasinStability one = basin_stability(m, o, ParallelOptions{1});
  const BasinStability two = basin_stability(m, o, ParallelOptions{2});
  CHECK(one.reached.fraction == 1.0);
  CHECK(one.states[0].count == 9);  // steady_sliding, the first state
  REQUIRE(one.outcomes.size() == two.outcomes.size());
  bool identical = true;
  for (std::size_t i = 0; i < one.outcomes.size(); ++i)
    identical = identical && one.outcomes[i].state == two.outcomes[i].state &&
                one.outcomes[i].spread == two.outcomes[i].spread && one.outcomes[i].size == two.outcomes[i].size;
  CHECK(identical);
}

TEST_CASE("basin: stable steady sliding coexists with a stick-slip oscillation at D_T = 4.5 (Fig. 11)",
          "[basin][verify]") {
  // Decreasing law, v0 = 1, triangle, R_T = 10: at D_T = 4.5 steady sliding is linearly stable
  // (growth rate −0.0013 < 0, simulate_test) yet the run from rest ends on stick-slip: a small
  // region around the slow equilibrium spirals into steady sliding (at that rate still decaying at
  // t = 1500), and rest is not in it.
  SimulationModel m;
  m.law = &test::decreasing;
  m.v0 = 1.0;
  m.tangential = TangentialDither{Waveform::triangle(), 4.5, 10.0};
  const EffectiveFriction ef(test::decreasing, Waveform::triangle(), 0.45);
  const double Z = ef.value(1.0), y_fast = 0.45 * Waveform::triangle().G(0.0);
  BasinOptions o;
  o.sampling = BasinSampling::grid;
  o.region = {Z - 0.01, Z + 0.01, y_fast - 0.01, y_fast + 0.01};
  o.nx = o.ny = 2;
  o.t_end = 1500.0;
  o.reached = {LongRunState::steady_sliding, LongRunState::decaying};
  const BasinStability b = basin_stability(m, o);
  CHECK(b.reached.fraction > 0.0);
  CHECK(classify_long_run(m, {}, 1500.0).state == LongRunState::stick_slip_oscillation);
}

TEST_CASE("basin: a sweep runs the same initial conditions at every value", "[basin]") {
  BasinOptions o;
  o.region = {-2.0, 2.0, 0.0, 2.0};
  o.points = 6;
  o.t_end = 300.0;
  o.reached = {LongRunState::steady_sliding, LongRunState::decaying};
  const std::vector<double> speeds{1.0, 1.9};
  const auto sweep = basin_sweep(bstab, speeds, o, true);
  REQUIRE(sweep.size() == 2);
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    const BasinStability alone = basin_stability(bstab(speeds[k]), o);
    REQUIRE(sweep[k].outcomes.size() == alone.outcomes.size());
    for (std::size_t i = 0; i < alone.outcomes.size(); ++i) {
      CHECK(sweep[k].initial[i].x == alone.initial[i].x);
      CHECK(sweep[k].outcomes[i].spread == alone.outcomes[i].spread);
    }
    CHECK(sweep[k].reached.count == alone.reached.count);
  }
  CHECK(basin_sweep(bstab, speeds, o, false)[0].outcomes.empty());
}

TEST_CASE("basin: bad options throw", "[basin]") {
  BasinOptions o;
  o.points = 0;
  CHECK_THROWS_AS(o.validate(), InputError);
  o = {};
  o.region.x_hi = o.region.x_lo;
  CHECK_THROWS_AS(o.validate(), InputError);
  o = {};
  o.reached.clear();
  CHECK_THROWS_AS(o.validate(), InputError);
  o = {};
  o.sampling = BasinSampling::grid;
  o.nx = 0;
  CHECK_THROWS_AS(o.validate(), InputError);
}

TEST_CASE("basin: a map cell is the single basin drawn with the cell's seed; any thread count gives the same map",
          "[basin]") {
  BasinOptions o;
  o.region = {-2.0, 2.0, 0.0, 2.0};
  o.points = 5;
  o.seed = 3;
  o.t_end = 300.0;
  o.reached = {LongRunState::steady_sliding, LongRunState::decaying};
  const std::vector<SimulationModel> cells{bstab(1.0), bstab(1.5), bstab(1.9)};
  const auto one = basin_map(cells, o, ParallelOptions{1});
  const auto two = basin_map(cells, o, ParallelOptions{2});
  REQUIRE(one.size() == 3);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    INFO("cell " << c);
    BasinOptions alone_options = o;
    alone_options.seed = basin_cell_seed(o.seed, c);
    const BasinStability alone = basin_stability(cells[c], alone_options);  // independent path: the single basin
    for (std::size_t s = 0; s < alone.states.size(); ++s) {
      CHECK(one[c].states[s].count == alone.states[s].count);
      CHECK(two[c].states[s].count == alone.states[s].count);
    }
    CHECK(one[c].reached.count == alone.reached.count);
    CHECK(one[c].reached.standard_error == alone.reached.standard_error);
    CHECK(one[c].stopped == alone.stopped);
    CHECK(one[c].outcomes.empty());
  }
  // every cell draws its own points: the seeds differ
  CHECK(basin_cell_seed(3, 0) != basin_cell_seed(3, 1));
  CHECK(basin_cell_seed(3, 0) != basin_cell_seed(4, 0));
  CHECK(basin_cell_seed(3, 0) < (std::uint64_t{1} << 63));
}

TEST_CASE("basin: map runs stopped early are counted apart, neither reached nor not", "[basin]") {
  BasinOptions o;
  o.region = {-2.0, 2.0, 0.0, 2.0};
  o.points = 4;
  o.t_end = 300.0;
  o.integrator.max_steps = 50;  // far fewer than 300 time units need: every run stops
  const auto map = basin_map({bstab(1.5)}, o, ParallelOptions{2});
  CHECK(map[0].stopped == 4);
  CHECK(map[0].reached.count == 0);
  CHECK_THROWS_AS(basin_map({}, o), InputError);
}

TEST_CASE("basin: the basin runs' looser default tolerance classifies as simulate's default does", "[basin]") {
  // bSTAB's friction oscillator at belt speed 1.5, 400 random initial conditions over the scene's
  // region to t = 1000: every long-run state at basin_integrator_defaults() (rel_tol 1e-8) equals
  // the state at IntegratorOptions' default (1e-10). (The committed scene: all 5000 agree.)
  BasinOptions o;
  o.region = {-2.0, 2.0, 0.0, 2.0};
  o.t_end = 1000.0;
  o.points = 400;
  o.reached = {LongRunState::steady_sliding};
  REQUIRE(o.integrator.rel_tol == 1e-8);
  const BasinStability loose = basin_stability(bstab(1.5), o);
  o.integrator = IntegratorOptions{};
  const BasinStability tight = basin_stability(bstab(1.5), o);
  REQUIRE(loose.outcomes.size() == tight.outcomes.size());
  int sliding = 0;
  for (std::size_t i = 0; i < loose.outcomes.size(); ++i) {
    INFO("initial condition " << i);
    CHECK(loose.outcomes[i].state == tight.outcomes[i].state);
    sliding += loose.outcomes[i].state == LongRunState::steady_sliding;
  }
  CHECK(loose.stopped == 0);
  CHECK((sliding > 50 && sliding < 350));  // both attractors are represented in the sample
}
