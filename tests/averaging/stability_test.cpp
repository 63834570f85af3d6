#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "quench/core/error.hpp"
#include "quench/core/roots.hpp"
#include "quench/averaging/thresholds.hpp"
#include "paper_system.hpp"
#include "tolerances.hpp"

using namespace quench;
using std::numbers::pi;

namespace {
using test::paper;
using test::stribeck;
using test::decreasing;

std::vector<Waveform> named(Normalisation n) {
  return {Waveform::sine().normalised(n), Waveform::triangle().normalised(n), Waveform::square().normalised(n)};
}

// Exact area of the Stribeck unstable region {a G_max < v0 < √(v2² − a²⟨G²⟩)} (from (35)–(37)):
//   ∫_0^{aL} √(v2² − m a²) da − G_max aL²/2 = v2²/(2√m) (θ + sin θ cos θ) − G_max aL²/2,
// with m = ⟨G²⟩, sin θ = aL √m / v2. Derived by the substitution a = (v2/√m) sin θ.
double stribeck_area_exact(const Waveform& w) {
  const StribeckThresholds t = stribeck_thresholds(stribeck, w, paper);
  const double m = w.mean_G2();
  const double theta = std::asin(t.aL * std::sqrt(m) / t.v2);
  return t.v2 * t.v2 / (2 * std::sqrt(m)) * (theta + std::sin(theta) * std::cos(theta)) - 0.5 * w.G_max() * t.aL * t.aL;
}
}  // namespace

TEST_CASE("Stribeck unstable band matches (35) at every a_T", "[stability]") {
  for (Normalisation n : {Normalisation::unit_peak, Normalisation::unit_rms})
    for (const Waveform& w : named(n)) {
      const StabilityProblem problem(stribeck, w, paper);
      const double aL = stribeck_thresholds(stribeck, w, paper).aL;
      for (double f : {0.0, 0.2, 0.5, 0.9, 0.99}) {
        const double a = f * aL;
        const auto iv = problem.unstable_v0(a, 0.0, 0.4);
        INFO(to_string(w.kind()) << " " << to_string(n) << " a_T " << a);
        REQUIRE(iv.size() == 1);
        const double upper = *stribeck_upper_boundary(stribeck, w, paper, a);
        CHECK(iv[0].lo == Approx(a * w.G_max()).epsilon(test::boundary_rel).margin(1e-12));
        CHECK(iv[0].hi == Approx(upper).epsilon(test::boundary_rel));
      }
      CHECK(problem.unstable_v0(1.01 * aL, 0.0, 0.4).empty());
    }
}

TEST_CASE("Fig. 10 point (Stribeck, a_T = 0.04, v0 = 0.05): unstable for triangle and sine, stable for square",
          "[stability][paper]") {
  // Paper, section 5: the point is inside the unit-amplitude unstable region for triangle and
  // (just) sine, outside for square.
  const auto ws = named(Normalisation::unit_peak);
  CHECK(StabilityProblem(stribeck, ws[0], paper).damping(0.04, 0.05) < 0.0);
  CHECK(StabilityProblem(stribeck, ws[1], paper).damping(0.04, 0.05) < 0.0);
  CHECK(StabilityProblem(stribeck, ws[2], paper).damping(0.04, 0.05) > 0.0);
}

TEST_CASE("decreasing law at v0 = 1: triangle's unstable a_T interval (paper's Fig. 9a: 0.54 to 1.27)",
          "[stability][paper]") {
  const Waveform tri = Waveform::triangle();
  const StabilityProblem problem(decreasing, tri, paper);
  const auto iv = problem.unstable_a_T(1.0, 0.0, 2.0);
  REQUIRE(iv.size() == 1);
  // Lower end: where the upper boundary (41) reaches v0 = 1, found by Brent on the closed form.
  const double lower = find_root([&](double a) { return *decreasing_upper_boundary(decreasing, tri, paper, a) - 1.0; },
                                 0.3, 1.0).root;
  CHECK(iv[0].lo == Approx(lower).epsilon(test::boundary_rel));
  // Upper end: the lower boundary a_T G_max = v0, i.e. a_T = 4/π (band below it is stable).
  CHECK(iv[0].hi == Approx(4.0 / pi).epsilon(test::boundary_rel));
  // The paper's reading of the figure, to its two decimals.
  // (Our 0.5544 is confirmed by an independent midpoint rule for I(a_T); the paper's 0.54 is read
  // off its plot, so the margin is the plot's reading precision.)
  CHECK(iv[0].lo == Approx(0.54).margin(0.02));
  CHECK(iv[0].hi == Approx(1.27).margin(0.01));
}

TEST_CASE("decreasing-law upper boundaries match (41) for every named waveform", "[stability]") {
  for (Normalisation n : {Normalisation::unit_peak, Normalisation::unit_rms})
    for (const Waveform& w : named(n)) {
      const StabilityProblem problem(decreasing, w, paper);
      for (double a : {0.0, 0.1, 0.4, 0.8}) {
        const auto iv = problem.unstable_v0(a, 0.0, 4.0);
        const auto up = decreasing_upper_boundary(decreasing, w, paper, a);
        INFO(to_string(w.kind()) << " " << to_string(n) << " a_T " << a);
        REQUIRE(up.has_value());
        REQUIRE(!iv.empty());
        CHECK(iv.back().hi == Approx(*up).epsilon(test::boundary_rel));
      }
    }
}

TEST_CASE("unstable area by quadrature matches the exact Stribeck area", "[stability]") {
  for (const Waveform& w : named(Normalisation::unit_peak)) {
    StabilityOptions o;
    o.area_rel_tol = 1e-8;
    const StabilityProblem problem(stribeck, w, paper, o);
    const AreaResult r = problem.unstable_area({0.0, 0.3, 0.0, 0.3});
    INFO(to_string(w.kind()));
    CHECK(r.termination == QuadratureTermination::converged);
    CHECK(r.area == Approx(stribeck_area_exact(w)).epsilon(test::area_rel));
  }
}

TEST_CASE("map cell counts converge to the area (first order in the cell size)", "[stability]") {
  const Waveform w = Waveform::sine();
  const StabilityProblem problem(stribeck, w, paper);
  const Window win{0.0, 0.3, 0.0, 0.3};
  const double exact = stribeck_area_exact(w);
  // Only cells cut by the boundary can be misclassified: error ≤ perimeter × cell side, and the
  // region's perimeter is < 0.7 (two sides ≤ 0.2 and the lower edge ≤ 0.3).
  double previous_error = 1.0;
  for (int n : {50, 200}) {
    const StabilityMap m = problem.map(win, n, n);
    const double error = std::abs(m.unstable_fraction * 0.09 - exact);
    CHECK(error <= 0.7 * 0.3 / n);
    CHECK(error < previous_error);
    previous_error = error;
    CHECK(m.D.size() == static_cast<std::size_t>(n * n));
    for (double d : m.D) REQUIRE(std::isfinite(d));
  }
}

TEST_CASE("bad stability input throws InputError", "[stability]") {
  CHECK_THROWS_AS(StabilityProblem(stribeck, Waveform::sine(), SystemParams{-0.1, 1.0}), InputError);
  CHECK_THROWS_AS(StabilityProblem(stribeck, Waveform::sine(), SystemParams{0.005, 0.0}), InputError);
  CHECK_THROWS_AS(StabilityProblem(stribeck, Waveform::sine(), SystemParams{std::nan(""), 1.0}), InputError);
  const StabilityProblem p(stribeck, Waveform::sine(), paper);
  CHECK_THROWS_AS(p.unstable_v0(0.1, 0.5, 0.2), InputError);
  CHECK_THROWS_AS(p.map({0.0, 0.0, 0.0, 1.0}, 10, 10), InputError);
}

TEST_CASE("hard case: zeta = 0, v0 = 0 and negative v0 in the stability problem", "[stability][hard]") {
  const StabilityProblem p(stribeck, Waveform::sine(), SystemParams{0.0, 1.0});
  // ζ = 0: undithered Stribeck sliding is unstable exactly for 0 < |v0| < v_m (μ' < 0 there).
  const auto iv = p.unstable_v0(0.0, -0.5, 0.5);
  REQUIRE(iv.size() == 2);
  CHECK(iv[0].lo == Approx(-0.2).epsilon(1e-12));
  CHECK(iv[1].hi == Approx(0.2).epsilon(1e-12));
  // D is even in v0
  CHECK(p.damping(0.05, -0.07) == p.damping(0.05, 0.07));
  CHECK(std::isfinite(p.damping(0.05, 0.0)));
}
