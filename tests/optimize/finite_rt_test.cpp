// The finite-R_T evaluator: its edges against a bisection written here on floquet_stability
// alone, its R_T → ∞ limit against averaging, its gradients against differences of the objective.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "paper_params.hpp"
#include "quench/averaging/averaging.hpp"
#include "quench/averaging/stability.hpp"
#include "quench/core/error.hpp"
#include "quench/optimize/finite_rt.hpp"

using namespace quench;

namespace {

/// The Fig. 11 system (decreasing law, ζ = 0.005, F = 1) at v0 = 1, D_T scanned up to D_T_max.
FiniteRtContext fig11_context(double R_T, double D_T_max, int scan_points = 32) {
  FiniteRtContext c;
  c.law = &test::decreasing;
  c.system = {0.005, 1.0};
  c.R_T = R_T;
  c.belt_speeds = {1.0};
  c.D_T_max = D_T_max;
  c.scan_points = scan_points;
  return c;
}

/// Reference: plain bisection on floquet_stability from averaging's equilibrium at every probe
/// (no continuation, no shared scan), `stable_lo` the flag at lo.
double bisected_edge(const Waveform& w, const FiniteRtContext& c, double lo, double hi) {
  const auto stable = [&](double D) {
    SimulationModel m;
    m.law = c.law;
    m.zeta = c.system.zeta;
    m.v0 = 1.0;
    m.tangential = TangentialDither{w, D, c.R_T};
    const FloquetResult r = floquet_stability(m, EffectiveFriction(*c.law, w, D / c.R_T).value(1.0), c.floquet);
    REQUIRE(r.converged());
    return r.stable;
  };
  const bool stable_lo = stable(lo);
  REQUIRE(stable(hi) != stable_lo);
  while (hi - lo > 1e-8) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) == stable_lo ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// Averaging's unstable a_T set at v0 = 1 (the R_T → ∞ limit).
std::vector<Interval> averaging_unstable(const Waveform& w, double a_T_max) {
  return StabilityProblem(test::decreasing, w, SystemParams{0.005, 1.0}).unstable_a_T(1.0, 0.0, a_T_max);
}

}  // namespace

TEST_CASE("finite R_T: the triangle's Floquet edges at v0 = 1, R_T = 10 agree with a direct bisection", "[optimize][finite_rt]") {
  const Waveform tri = Waveform::triangle();
  const FiniteRtContext c = fig11_context(10.0, 16.0);
  const FiniteRtPicture p = finite_rt_picture(tri, 1.0, c);
  INFO("orbit solves " << p.orbit_solves << ", unfound " << p.unfound);
  REQUIRE(p.unstable_D_T.size() == 1);
  REQUIRE(p.edges.size() == 2);
  CHECK(p.unfound == 0);
  CHECK(p.stable_at_top);
  // Lower end: a complex pair leaves the unit circle; upper end: the orbit grazes and sticks.
  CHECK(p.edges[0].kind == FiniteRtEdge::Kind::stability);
  CHECK(p.edges[0].stable_below);
  CHECK(p.edges[1].kind == FiniteRtEdge::Kind::grazing);
  CHECK_FALSE(p.edges[1].stable_below);
  // The grid spacing is 0.5; the reference bisects each grid bracket independently to 1e-8.
  const double lo = bisected_edge(tri, c, 5.0, 5.5), hi = bisected_edge(tri, c, 12.5, 13.0);
  CHECK(std::abs(p.unstable_D_T[0].lo - lo) < 2 * c.edge_tol);
  CHECK(std::abs(p.unstable_D_T[0].hi - hi) < 2 * c.edge_tol);
  CHECK(p.required_D_T() == p.unstable_D_T[0].hi);
  // The grazing edge is where the sliding orbit's least slip velocity reaches zero: just below it
  // the orbit slides with a slip margin, just above it the orbit sticks.
  const double top = p.required_D_T();
  SimulationModel m;
  m.law = c.law;
  m.zeta = 0.005;
  m.v0 = 1.0;
  m.tangential = TangentialDither{tri, top - 1e-4, 10.0};
  const FloquetResult below = floquet_stability(m, EffectiveFriction(*c.law, tri, (top - 1e-4) / 10).value(1.0), c.floquet);
  m.tangential->amplitude = top + 1e-6;
  const FloquetResult above = floquet_stability(m, EffectiveFriction(*c.law, tri, (top + 1e-6) / 10).value(1.0), c.floquet);
  CHECK(below.kind == OrbitKind::sliding);
  CHECK(below.min_slip > 0.0);
  CHECK(above.kind == OrbitKind::sticking);
  // The figures the [simulate.floquet] scene reports for Fig. 11 (results/fig11_floquet): 5.48801, 12.6018.
  CHECK(lo == Approx(5.48801).margin(1e-4));
  CHECK(hi == Approx(12.6018).margin(1e-4));
}

TEST_CASE("finite R_T: the edges approach averaging's as O(1/R_T^2)", "[optimize][finite_rt]") {
  // Averaging (R_T → ∞) at v0 = 1 for the triangle: unstable for a_T in [a_lo, 4/π], the upper
  // end the cut a_T G_max = v0 with G_max = π/4.
  const Waveform tri = Waveform::triangle();
  const auto avg = averaging_unstable(tri, 2.0);
  REQUIRE(avg.size() == 1);
  CHECK(avg[0].hi == Approx(4 / std::numbers::pi).epsilon(1e-9));
  std::vector<std::array<double, 2>> gaps;
  for (double R : {10.0, 20.0, 40.0}) {
    const FiniteRtPicture p = finite_rt_picture(tri, 1.0, fig11_context(R, 1.6 * R));
    REQUIRE(p.unstable_D_T.size() == 1);
    gaps.push_back({p.unstable_D_T[0].lo / R - avg[0].lo, p.unstable_D_T[0].hi / R - avg[0].hi});
  }
  // The objectives' values are the same ends, in units of a_T.
  FiniteRtContext c40 = fig11_context(40.0, 64.0);
  CHECK(make_finite_rt_objective(ObjectiveKind::required_strength, c40)->reported_for(tri) ==
        Approx(avg[0].hi + gaps[2][1]).epsilon(1e-9));
  CHECK(make_finite_rt_objective(ObjectiveKind::unstable_width, c40)->reported_for(tri) ==
        Approx(avg[0].length() + gaps[2][1] - gaps[2][0]).epsilon(1e-9));
  for (int end = 0; end < 2; ++end) {
    INFO("end " << end << ": gaps " << gaps[0][end] << ", " << gaps[1][end] << ", " << gaps[2][end]);
    // Each doubling of R_T divides the gap by 4 (the averaging error is O(1/R_T²); the next term,
    // relative O(1/R_T²) = 1 % at R_T = 10, bounds how far from 4 the ratio may be).
    CHECK(gaps[0][end] / gaps[1][end] == Approx(4.0).epsilon(0.01));
    CHECK(gaps[1][end] / gaps[2][end] == Approx(4.0).epsilon(0.01));
  }
}

TEST_CASE("finite R_T: the objectives' gradients match differences of the bisected objective at K = 4",
          "[optimize][finite_rt]") {
  // A unit-peak-ish K = 4 series between the sine and the square.
  const std::vector<double> b{1.0, 0.2, 0.06, 0.01};
  FiniteRtContext c = fig11_context(10.0, 16.0);
  c.edge_tol = 1e-11;  // so that the differences below carry ~1e-11/1e-4 = 1e-7 of bisection noise
  for (ObjectiveKind kind : {ObjectiveKind::required_strength, ObjectiveKind::unstable_width}) {
    INFO(to_string(kind));
    const auto objective = make_finite_rt_objective(kind, c);
    std::vector<double> grad(b.size());
    const double value = objective->evaluate(b, grad);
    REQUIRE(value > 0.0);
    std::vector<double> bp = b;
    double norm = 0.0;
    for (double g : grad) norm = std::max(norm, std::abs(g));
    REQUIRE(norm > 0.0);
    for (std::size_t j = 0; j < b.size(); ++j) {
      const double h = 1e-4;
      bp[j] = b[j] + h;
      const double up = objective->evaluate(bp, {});
      bp[j] = b[j] - h;
      const double down = objective->evaluate(bp, {});
      bp[j] = b[j];
      INFO("b_" << 2 * j + 1 << ": implicit " << grad[j] << ", differences " << (up - down) / (2 * h));
      // Both carry O(h²) = 1e-8 from their differences and ~1e-7 from bisection noise; the grazing
      // edge's extrapolation to the edge leaves O((10 difference steps)²) = 1e-6 relative.
      CHECK(std::abs(grad[j] - (up - down) / (2 * h)) < 1e-5 * norm);
    }
  }
}

TEST_CASE("finite R_T: bad input is refused with the field's name, and a range that stops short says so",
          "[optimize][finite_rt]") {
  FiniteRtContext c = fig11_context(10.0, 16.0);
  c.R_T = 0.0;
  CHECK_THROWS_WITH(finite_rt_picture(Waveform::triangle(), 1.0, c), Catch::Contains("R_T"));
  c = fig11_context(10.0, 16.0);
  c.D_T_max = -1.0;
  CHECK_THROWS_WITH(make_finite_rt_objective(ObjectiveKind::required_strength, c), Catch::Contains("D_T_max"));
  c = fig11_context(10.0, 16.0);
  c.belt_speeds = {0.5, 1.0};
  CHECK_THROWS_WITH(make_finite_rt_objective(ObjectiveKind::unstable_width, c), Catch::Contains("belt_speeds"));
  CHECK_THROWS_WITH(make_finite_rt_objective(ObjectiveKind::gmax, fig11_context(10.0, 16.0)), Catch::Contains("objective"));
  // D_T_max = 8 lies inside the unstable set [5.488, 12.60]: the top is unstable, and the value
  // is the range's end, not an edge.
  const FiniteRtPicture p = finite_rt_picture(Waveform::triangle(), 1.0, fig11_context(10.0, 8.0, 16));
  CHECK_FALSE(p.stable_at_top);
  CHECK(p.required_D_T() == 8.0);
}
