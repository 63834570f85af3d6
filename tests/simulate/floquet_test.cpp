// Floquet stability of forced periodic orbits: the monodromy matrix from variational equations
// and saltation matrices, checked against independent references (central differences of the
// stroboscopic map, the matrix exponential, Liouville's formula, averaging's limit).
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <numbers>

#include "paper_params.hpp"
#include "test_laws.hpp"
#include "tolerances.hpp"
#include "quench/averaging/averaging.hpp"
#include "quench/core/error.hpp"
#include "quench/simulate/floquet.hpp"

using namespace quench;
using std::numbers::pi;

namespace {

// Fig. 11 system: decreasing law, ζ = 0.005, F = 1, v0 = 1, triangle dither at R_T = 10.
SimulationModel fig11(double D_T, const Waveform& w = Waveform::triangle(), double R = 10.0) {
  SimulationModel m;
  m.law = &test::decreasing;
  m.zeta = 0.005;
  m.F = 1.0;
  m.v0 = 1.0;
  m.tangential = TangentialDither{w, D_T, R};
  return m;
}

double slow_equilibrium(const SimulationModel& m) {
  const auto& d = *m.tangential;
  return m.F * EffectiveFriction(*m.law, d.waveform, d.amplitude / d.frequency).value(m.v0);
}

// Central differences of the stroboscopic map at z, step h in each coordinate.
Eigen::Matrix2d map_differences(const SimulationModel& m, double t0, const std::array<double, 2>& z, double h,
                                const IntegratorOptions& o) {
  Eigen::Matrix2d J;
  for (int j = 0; j < 2; ++j) {
    auto zp = z, zm = z;
    zp[static_cast<std::size_t>(j)] += h;
    zm[static_cast<std::size_t>(j)] -= h;
    const auto p = stroboscopic_map(m, t0, zp, o), q = stroboscopic_map(m, t0, zm, o);
    REQUIRE(p.summary.termination == SimTermination::completed);
    REQUIRE(q.summary.termination == SimTermination::completed);
    J(0, j) = (p.z1[0] - q.z1[0]) / (2 * h);
    J(1, j) = (p.z1[1] - q.z1[1]) / (2 * h);
  }
  return J;
}

}  // namespace

TEST_CASE("the monodromy matrix equals central differences of the stroboscopic map on every orbit kind",
          "[floquet]") {
  // Sliding (D_T = 8), sticking once per period (12.65) and reversing (13) orbits of Fig. 11:
  // the variational equations with saltation matrices against an independent derivative, the map
  // itself differenced with h = 1e-6 at rel_tol 1e-13 (difference error ~ h² P''' + 1e-13/h).
  IntegratorOptions tight;
  tight.rel_tol = 1e-13;
  tight.abs_tol = 1e-15;
  FloquetOptions fo;
  fo.integrator = tight;
  for (double D : {8.0, 12.65, 13.0}) {
    const SimulationModel m = fig11(D);
    const FloquetResult r = floquet_stability(m, slow_equilibrium(m), fo);
    INFO("D_T = " << D << ": " << r.message);
    REQUIRE(r.converged());
    const Eigen::Matrix2d fd = map_differences(m, r.t0, r.orbit, 1e-6, tight);
    for (int i = 0; i < 4; ++i)
      CHECK(r.monodromy[static_cast<std::size_t>(i)] == Approx(fd(i / 2, i % 2)).margin(test::floquet_fd));
  }
  const SimulationModel sliding = fig11(8.0), sticking = fig11(12.65), reversing = fig11(13.0);
  CHECK(floquet_stability(sliding, slow_equilibrium(sliding)).kind == OrbitKind::sliding);
  CHECK(floquet_stability(sticking, slow_equilibrium(sticking)).kind == OrbitKind::sticking);
  CHECK(floquet_stability(reversing, slow_equilibrium(reversing)).kind == OrbitKind::reversing);
}

TEST_CASE("a linear friction law gives the matrix exponential as monodromy", "[floquet]") {
  // μ₊(w) = μ0 + c w: in pure slip J = [[0, 1], [−1, −2ζ − F c]] is constant, so M = exp(J T)
  // exactly, whatever the dither (it enters only the inhomogeneous term).
  const test::LinearLaw law(0.3, -0.05);
  SimulationModel m;
  m.law = &law;
  m.zeta = 0.01;
  m.v0 = 2.0;
  m.tangential = TangentialDither{Waveform::square(), 3.0, 10.0};  // jumps: saltation S = I
  const FloquetResult r = floquet_stability(m, m.F * 0.4);
  REQUIRE(r.converged());
  REQUIRE(r.kind == OrbitKind::sliding);
  Eigen::Matrix2d J;
  J << 0, 1, -1, -2 * m.zeta - m.F * (-0.05);
  const Eigen::Matrix2d E = (J * r.period).exp();
  for (int i = 0; i < 4; ++i) CHECK(r.monodromy[static_cast<std::size_t>(i)] == Approx(E(i / 2, i % 2)).margin(1e-11));
}

TEST_CASE("det M obeys Liouville's formula on sliding orbits and the multipliers approach averaging", "[floquet]") {
  // det M = exp(∫ tr J dt) with tr J = −(2ζ + F μ'(v_r)) (Liouville; no events on a sliding
  // orbit). As R_T grows at fixed a_T the Floquet exponent ln|λ|/T tends to averaging's −D/2,
  // D = 2ζ + F μ̄'(v0), with an error ~ 1/R_T² (the averaging error).
  const Waveform sine = Waveform::sine();
  const double a_T = 0.3;
  const double D = 2 * 0.005 + EffectiveFriction(test::decreasing, sine, a_T).slope(1.0);
  double previous = HUGE_VAL;
  for (double R : {10.0, 20.0, 40.0}) {
    const SimulationModel m = fig11(a_T * R, sine, R);
    const FloquetResult r = floquet_stability(m, slow_equilibrium(m));
    INFO("R_T = " << R);
    REQUIRE(r.converged());
    REQUIRE(r.kind == OrbitKind::sliding);
    CHECK(r.det == Approx(r.liouville).epsilon(1e-9));
    const double error = std::abs(*r.growth_rate + 0.5 * D);
    if (std::isfinite(previous)) {
      CHECK(error < previous / 3.0);  // 1/R² would give 4; measured 3.9–4.0
      CHECK(error > previous / 5.0);
    }
    previous = error;
  }
}

TEST_CASE("the Fig. 11 orbit: unstable sliding between the edges, stable once it sticks past grazing", "[floquet]") {
  // Averaging (a_T = D_T/10): unstable for 5.544 < D_T < 12.732, the upper end where the sliding
  // orbit grazes (a_T G_max = v0). At R_T = 10: stable sliding at 5.4, unstable at 5.6 and 12.5,
  // and past grazing (the orbit sticks or reverses every period) stable again at 12.65.
  CHECK(floquet_stability(fig11(5.4), slow_equilibrium(fig11(5.4))).stable);
  CHECK_FALSE(floquet_stability(fig11(5.6), slow_equilibrium(fig11(5.6))).stable);
  const FloquetResult near = floquet_stability(fig11(12.5), slow_equilibrium(fig11(12.5)));
  CHECK_FALSE(near.stable);
  CHECK(near.kind == OrbitKind::sliding);
  CHECK(near.min_slip < 0.01);
  const FloquetResult past = floquet_stability(fig11(12.65), slow_equilibrium(fig11(12.65)));
  CHECK(past.stable);
  CHECK(past.sticks == 1);
}

TEST_CASE("Floquet options and models are checked", "[floquet]") {
  FloquetOptions o;
  o.tolerance = 0.0;
  CHECK_THROWS_AS(o.validate(), InputError);
  o = {};
  o.section_phase = 7.0;
  CHECK_THROWS_AS(o.validate(), InputError);
  SimulationModel m = fig11(3.0);
  m.tangential.reset();
  CHECK_THROWS_AS(floquet_stability(m, 0.3), InputError);
  m = fig11(3.0);
  m.normal = NormalDither{Waveform::sine(), 0.1, 15.0};  // R_N / R_T = 1.5: no common period
  CHECK_THROWS_AS(floquet_stability(m, 0.3), InputError);
}

TEST_CASE("Floquet says how Newton ended: converged, out of iterations, or a failed map", "[floquet][summary]") {
  // Fig. 11 at D_T = 3, a sliding orbit of a nonlinear law: Newton from averaging's equilibrium
  // (off the orbit by O(1/R_T²)) needs more than one step, and a map that cannot finish its period fails
  const SimulationModel m = fig11(3.0);
  const double Z = slow_equilibrium(m);
  const FloquetResult ok = floquet_stability(m, Z);
  REQUIRE(ok.termination == FloquetTermination::converged);
  CHECK_THAT(ok.brief_report(), Catch::StartsWith("floquet: converged — converged in ") &&
                                    Catch::Contains(std::to_string(ok.iterations) + " Newton iterations, residual "));
  REQUIRE(ok.iterations > 1);

  FloquetOptions one;
  one.max_iterations = 1;
  const FloquetResult short_of = floquet_stability(m, Z, one);
  CHECK(short_of.termination == FloquetTermination::no_convergence);
  CHECK_FALSE(short_of.converged());
  CHECK_THAT(short_of.message, Catch::StartsWith("Newton did not converge in 1 iterations (residual "));

  FloquetOptions few;
  few.integrator.max_steps = 5;
  const FloquetResult failed = floquet_stability(m, Z, few);
  CHECK(failed.termination == FloquetTermination::integration_failed);
  CHECK_THAT(failed.message, Catch::StartsWith("the stroboscopic map failed at iteration 0: max_steps reached"));
  CHECK_THAT(failed.brief_report(), Catch::StartsWith("floquet: integration_failed — "));
}
