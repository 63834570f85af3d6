// The Taylor method's kernels and runs. References, none of which shares the jets' recurrences:
//   * the laws' formulas (docs/model.md section 2) evaluated in complex arithmetic on a circle
//     τ = r e^{iθ}: the Cauchy integral f_k = (1/2π r^k) ∫ f(y(τ)) e^{−ikθ} dθ, by the trapezoid
//     rule (exact to rounding for a polynomial of degree < M, geometrically accurate otherwise);
//   * finite differences of the pointwise right-hand side (SlipFriction::force) along the
//     stepper's own polynomial: the ODE says k! (k+1) y_{k+1} = d^k/dτ^k x''(τ);
//   * runs of DOP853, a Runge–Kutta pair with its own error control and event location.
#include <catch2/catch.hpp>

#include <cmath>
#include <array>
#include <complex>
#include <functional>
#include <memory>
#include <numbers>
#include <vector>

#include "law_kernel.hpp"
#include "slip_rhs.hpp"
#include "test_laws.hpp"
#include "taylor_stepper.hpp"
#include "quench/model/friction.hpp"
#include "quench/model/waveform_shapes.hpp"
#include "quench/simulate/simulate.hpp"

using namespace quench;
using cplx = std::complex<double>;

namespace {

// μ₊(w) of the two built-in laws, continued past w = 0 as the kernel continues it, in complex
// arithmetic: decreasing μ_m + (μ_s − μ_m) e^{−w/v_m}; Stribeck μ_s − (3/2)(μ_s − μ_m)(u − u³/3),
// u = w / v_m.
cplx mu_decreasing(cplx w) { return 0.29 + (0.4 - 0.29) * std::exp(-w / 0.2); }
cplx mu_stribeck(cplx w) {
  const cplx u = w / 0.3;
  return 0.4 - 1.5 * (0.4 - 0.29) * (u - u * u * u / 3.0);
}

// Taylor coefficients 0 … n−1 of h(τ) at 0 by the Cauchy integral on |τ| = r.
std::vector<double> cauchy_coefficients(const std::function<cplx(cplx)>& h, double r, std::size_t n) {
  const std::size_t M = 256;
  std::vector<double> out(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    cplx sum = 0.0;
    for (std::size_t m = 0; m < M; ++m) {
      const double theta = 2.0 * std::numbers::pi * static_cast<double>(m) / M;
      sum += h(r * std::polar(1.0, theta)) * std::polar(1.0, -static_cast<double>(k) * theta);
    }
    out[k] = (sum / static_cast<double>(M)).real() / std::pow(r, static_cast<double>(k));
  }
  return out;
}

}  // namespace

// dμ₊/dw of the two laws: −(μ_s − μ_m)/v_m e^{−w/v_m}; −(3/2)(μ_s − μ_m)(1 − u²)/v_m.
cplx dmu_decreasing(cplx w) { return -(0.4 - 0.29) / 0.2 * std::exp(-w / 0.2); }
cplx dmu_stribeck(cplx w) {
  const cplx u = w / 0.3;
  return -1.5 * (0.4 - 0.29) * (1.0 - u * u) / 0.3;
}

double max_on_circle(const std::function<cplx(cplx)>& h, double r) {
  double m = 0.0;
  for (int i = 0; i < 256; ++i) m = std::max(m, std::abs(h(r * std::polar(1.0, 2.0 * std::numbers::pi * i / 256))));
  return m;
}

TEST_CASE("taylor jets: each law's series of f(y(τ)) and df/dy match the Cauchy integral of its formula") {
  const DecreasingLaw decreasing(0.4, 0.29, 0.2);
  const StribeckLaw stribeck(0.4, 0.29, 0.3);
  // an arbitrary smooth velocity y(τ) (cubic), so every order of the jet is exercised
  const std::vector<double> y{0.7, -1.3, 2.1, -0.9};
  const auto y_at = [&](cplx tau) { return y[0] + tau * (y[1] + tau * (y[2] + tau * y[3])); };
  const std::size_t n = SlipFriction::kJetSize;
  std::vector<double> y_series(n, 0.0), dy_series(n, 0.0);  // y and y' = Σ (j+1) y_{j+1} τ^j
  std::copy(y.begin(), y.end(), y_series.begin());
  for (std::size_t j = 0; j + 1 < y.size(); ++j) dy_series[j] = static_cast<double>(j + 1) * y[j + 1];
  const double r = 0.5, v0 = 0.4, F = 1.3;
  for (double sign : {1.0, -1.0}) {
    for (int which = 0; which < 2; ++which) {
      const FrictionLaw& law = which == 0 ? static_cast<const FrictionLaw&>(decreasing) : stribeck;
      const auto mu = which == 0 ? mu_decreasing : mu_stribeck;
      const auto dmu = which == 0 ? dmu_decreasing : dmu_stribeck;
      const SlipFriction kernel(law, sign, v0, F);
      REQUIRE(kernel.has_jet());
      // f = s F μ₊(s(v0 − y)), df/dy = −F μ₊'(s(v0 − y))
      const std::function<cplx(cplx)> force = [&](cplx tau) { return sign * F * mu(sign * (v0 - y_at(tau))); };
      const std::function<cplx(cplx)> slope = [&](cplx tau) { return -F * dmu(sign * (v0 - y_at(tau))); };
      const auto want_f = cauchy_coefficients(force, r, n), want_slope = cauchy_coefficients(slope, r, n);
      // Cauchy's estimate |h_k| ≤ max|h| / r^k bounds every coefficient; both the jet and the
      // trapezoid rule are asked for 1e-12 of it
      const double bound_f = max_on_circle(force, r), bound_slope = max_on_circle(slope, r);
      SlipFriction::JetWork work;
      for (std::size_t k = 0; k < n; ++k) {
        double f = 0.0, s = 0.0;
        kernel.jet(k, y_series.data(), dy_series.data(), work, f, s);
        INFO(law.name() << " sign " << sign << " order " << k << ": " << f << " vs " << want_f[k]);
        const double rk = std::pow(r, static_cast<double>(k));
        CHECK(std::abs(f - want_f[k]) <= 1e-12 * bound_f / rk);
        CHECK(std::abs(s - want_slope[k]) <= 1e-12 * bound_slope / rk);
      }
    }
  }
}

namespace {

using Vec7 = std::array<double, 7>;
const DecreasingLaw kDecreasing(0.4, 0.29, 0.2);
const StribeckLaw kStribeck(0.4, 0.29, 0.3);

std::vector<std::pair<std::string, Waveform>> all_waveforms() {
  return {{"sine", Waveform::sine()},
          {"triangle", Waveform::triangle()},
          {"square", Waveform::square()},
          {"fourier", Waveform::fourier({1.0, 0.3, -0.1})},
          {"sampled", Waveform::sampled({0.0, 0.8, 1.0, 0.8, 0.0})}};
}

SimulationModel dithered(const FrictionLaw& law, const Waveform& w, bool normal) {
  SimulationModel m;
  m.law = &law;
  m.v0 = 0.3;
  m.tangential = TangentialDither{w, 3.0, 10.0};
  if (normal) m.normal = NormalDither{Waveform::sine(), 0.4, 7.0};
  return m;
}

// The residual of the ODE along the stepper's own series, P'(τ) − f(τ, P(τ)), with f the pointwise
// right-hand side the Runge–Kutta steppers use; it is O(τ^p), so at half the chosen step it is
// at the tolerance's level.
template <detail::Extra X, bool Normal>
double worst_residual(const SimulationModel& m, double start_time, const Vec7& state) {
  using R = detail::Rhs<true, true, Normal, X>;
  R rhs(m);
  rhs.forcing.start(start_time);
  detail::TaylorStepper<R> stepper(1e-12, 1e-14);
  typename R::Vec s{};
  for (std::size_t i = 0; i < R::N; ++i) s[i] = state[i];
  double worst = 0.0;
  for (double sign : {1.0, -1.0}) {
    const double h = std::min(stepper.expand(rhs, s, rhs.friction(sign)), rhs.forcing.to_break());
    REQUIRE(h > 0.0);
    for (double tau : {0.0, 0.1 * h, 0.5 * h}) {
      typename R::Vec f;
      rhs(tau, stepper.at(tau), sign, f);
      for (std::size_t i = 0; i < R::N; ++i)
        worst = std::max(worst, std::abs(stepper.derivative(i, tau) - f[i]) / (1.0 + std::abs(f[i])));
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("taylor stepper: its series satisfies the pointwise right-hand side for every law, waveform and extra") {
  const Vec7 state{0.2, -0.4, 1.0, 0.0, 0.0, 1.0, 0.0};  // (x, x'), then Φ = I or the works
  for (const FrictionLaw* law : {static_cast<const FrictionLaw*>(&kDecreasing), static_cast<const FrictionLaw*>(&kStribeck)}) {
    for (const auto& [name, w] : all_waveforms()) {
      for (bool normal : {false, true}) {
        INFO(law->name() << " × " << name << (normal ? " with normal dither" : ""));
        const SimulationModel m = dithered(*law, w, normal);
        // mid-piece start: t = 0.013 is inside a smooth piece of every waveform above at R = 10
        const double t = 0.013;
        // 1e-12 asked: the series' own truncation at h/2 is ~2^-p of that
        if (normal) {
          CHECK(worst_residual<detail::Extra::none, true>(m, t, state) < 1e-11);
          CHECK(worst_residual<detail::Extra::variational, true>(m, t, state) < 1e-11);
          CHECK(worst_residual<detail::Extra::work, true>(m, t, {0.2, -0.4, 0.0, 0.0, 0.0, 0.0, 0.0}) < 1e-11);
        } else {
          CHECK(worst_residual<detail::Extra::none, false>(m, t, state) < 1e-11);
          CHECK(worst_residual<detail::Extra::variational, false>(m, t, state) < 1e-11);
          CHECK(worst_residual<detail::Extra::work, false>(m, t, {0.2, -0.4, 0.0, 0.0, 0.0, 0.0, 0.0}) < 1e-11);
        }
      }
    }
  }
}

namespace {

// The fused fixed-order kernel of the decreasing law (taylor_exponential.hpp) against the generic
// loop (expand, at_end, abs_tail), a separate implementation whose sums run in another order:
// each coefficient's contribution at the step's end, |Δc_k| h^k, and the end state agree to
// rounding, and the steps to a few ulps of the step rule.
template <bool Tangential>
void check_fused_against_generic(const SimulationModel& m, double tol) {
  using R = detail::Rhs<true, Tangential, false, detail::Extra::none>;  // damping on
  R rhs(m);
  rhs.forcing.start(0.013);
  for (double sign : {1.0, -1.0}) {
    detail::TaylorStepper<R> fused(tol, tol * 1e-2), generic(tol, tol * 1e-2);
    const typename R::Vec s{0.2, -0.4};
    const double limit = Tangential ? rhs.forcing.to_kink() : 1.0;
    const auto step = fused.step(rhs, s, rhs.friction(sign), limit);
    const double allowed = generic.expand(rhs, s, rhs.friction(sign));
    REQUIRE(allowed > 0.0);
    const double h = std::min(allowed, limit);
    const auto end = generic.at_end(h);
    CHECK(step.allowed == Approx(allowed).epsilon(1e-12));
    CHECK(step.h == Approx(h).epsilon(1e-12));
    CHECK(step.y_tail == Approx(generic.abs_tail(1)).epsilon(1e-12));
    for (std::size_t i = 0; i < 2; ++i) {
      CHECK(std::abs(step.end[i] - end[i]) <= 1e-14 * (1.0 + std::abs(end[i])));
      double worst = 0.0, power = 1.0;
      for (std::size_t k = 0; k <= generic.order(); ++k, power *= h)
        worst = std::max(worst, std::abs(fused.series(i)[k] - generic.series(i)[k]) * power);
      CHECK(worst <= 1e-14 * (1.0 + std::abs(s[i])));
    }
  }
}

}  // namespace

TEST_CASE("taylor stepper: the decreasing law's fused kernel agrees with the generic loop at every order") {
  SimulationModel m = dithered(kDecreasing, Waveform::sine(), false);
  m.zeta = 0.05;
  // 1e-4 … 1e-16: orders from the least to past 20; 1e-300 gives the largest, kMaxTaylorOrder
  for (double tol : {1e-4, 1e-6, 1e-8, 1e-10, 1e-11, 1e-12, 1e-14, 1e-16, 1e-300}) {
    INFO("rel_tol " << tol << ", order " << detail::taylor_order(tol));
    for (const auto& [name, w] : all_waveforms()) {
      INFO(name);
      m.tangential = TangentialDither{w, 3.0, 10.0};
      check_fused_against_generic<true>(m, tol);
    }
    m.tangential.reset();
    check_fused_against_generic<false>(m, tol);
  }
  CHECK(detail::taylor_order(1e-300) == detail::kMaxTaylorOrder);
}

TEST_CASE("taylor stepper: low orders equal finite differences of the right-hand side") {
  // k! (k+1) y_{k+1} = d^k/dτ^k x''(τ) along the solution; the solution itself comes from
  // DOP853 at 1e-13 over [0, 4δ], and the derivatives from central differences of its x''.
  const SimulationModel m = dithered(kDecreasing, Waveform::sine(), false);
  using R = detail::Rhs<true, true, false, detail::Extra::none>;
  R rhs(m);
  rhs.forcing.start(0.0);
  detail::TaylorStepper<R> stepper(1e-12, 1e-14);
  const R::Vec s{0.2, -0.4};
  stepper.expand(rhs, s, rhs.friction(1.0));
  const auto& y = stepper.series(1);
  // x'' on the exact solution through s, from DOP853 (an independent integrator) at nodes jδ
  const double delta = 1e-4;
  IntegratorOptions o;
  o.method = IntegrationMethod::dop853;
  o.rel_tol = 1e-13;
  o.abs_tol = 1e-15;
  std::vector<double> accel;
  for (int j = 0; j <= 4; ++j) {
    const SimulationSummary run = simulate(m, {0.0, s[0], s[1]}, j * delta, o);
    R::Vec f;
    R at_j(m);
    at_j.forcing.start(j * delta);
    at_j(0.0, {run.final_state.x, run.final_state.y}, 1.0, f);
    accel.push_back(f[1]);
  }
  // one-sided differences of orders 1 and 2 at τ = 0, both O(δ²): truncation δ²/3·|x⁽⁴⁾| and
  // (11/12)δ²|x⁽⁵⁾| with |x⁽ᵏ⁾| ≲ D_T R_T^(k−2) = 3·10^(k−2), rounding 1e-13/δ and 1e-13·12/δ²
  const double d1 = (-3 * accel[0] + 4 * accel[1] - accel[2]) / (2 * delta);
  const double d2 = (2 * accel[0] - 5 * accel[1] + 4 * accel[2] - accel[3]) / (delta * delta);
  CHECK(accel[0] == Approx(1.0 * y[1]).epsilon(1e-12));
  CHECK(std::abs(d1 - 2.0 * y[2]) < 1e-4);
  CHECK(std::abs(d2 - 6.0 * y[3]) < 1e-3);
}

TEST_CASE("taylor runs agree with DOP853 on every built-in law × waveform pair") {
  for (const FrictionLaw* law : {static_cast<const FrictionLaw*>(&kDecreasing), static_cast<const FrictionLaw*>(&kStribeck)}) {
    for (const auto& [name, w] : all_waveforms()) {
      for (bool normal : {false, true}) {
        INFO(law->name() << " × " << name << (normal ? " with normal dither" : ""));
        const SimulationModel m = dithered(*law, w, normal);
        IntegratorOptions o;
        o.rel_tol = 1e-12;
        o.abs_tol = 1e-14;
        o.method = IntegrationMethod::dop853;
        const SimulationSummary rk = simulate(m, {}, 50.0, o);
        o.method = IntegrationMethod::taylor;
        const SimulationSummary ts = simulate(m, {}, 50.0, o);
        REQUIRE(ts.method == IntegrationMethod::taylor);
        REQUIRE(ts.termination == SimTermination::completed);
        CHECK(ts.rejected == 0);
        CHECK(ts.stick_events == rk.stick_events);
        CHECK(ts.reversal_events == rk.reversal_events);
        CHECK(ts.unstick_events == rk.unstick_events);
        // both at 1e-12 per step over ~10^3 steps and events
        CHECK(std::abs(ts.final_state.x - rk.final_state.x) < 1e-9);
        CHECK(std::abs(ts.final_state.y - rk.final_state.y) < 1e-9);
      }
    }
  }
}

TEST_CASE("taylor runs: variational equations and energy balance agree with DOP853") {
  const SimulationModel m = dithered(kStribeck, Waveform::triangle(), true);
  IntegratorOptions o;
  o.rel_tol = 1e-12;
  o.abs_tol = 1e-14;
  o.variational = true;
  o.method = IntegrationMethod::dop853;
  const SimulationSummary rk = simulate(m, {0.0, 0.1, 0.0}, 30.0, o);
  o.method = IntegrationMethod::taylor;
  const SimulationSummary ts = simulate(m, {0.0, 0.1, 0.0}, 30.0, o);
  REQUIRE(ts.variational);
  for (int i = 0; i < 4; ++i) CHECK(std::abs(ts.variational->phi[i] - rk.variational->phi[i]) < 1e-8);
  CHECK(std::abs(ts.variational->trace_integral - rk.variational->trace_integral) < 1e-8);
  o.variational = false;
  o.energy_balance = true;
  const SimulationSummary e = simulate(m, {0.0, 0.1, 0.0}, 30.0, o);
  REQUIRE(e.energy);
  // ΔE = W_damping + W_friction + W_dither closes to the tolerance
  CHECK(std::abs(e.energy->residual()) < 1e-9 * e.energy->scale());
}

TEST_CASE("taylor falls back to DOP853 for a law or waveform without a Taylor kernel, and says so") {
  // a law the kernel does not know: a wrapper, which is not a DecreasingLaw
  const test::OpaqueLaw wrapped(kDecreasing);
  SimulationModel m = dithered(wrapped, Waveform::sine(), false);
  IntegratorOptions o;
  o.method = IntegrationMethod::taylor;
  const SimulationSummary s = simulate(m, {}, 5.0, o);
  CHECK(s.method == IntegrationMethod::dop853);
  CHECK_THAT(s.method_note, Catch::Contains("friction law 'decreasing'"));
  CHECK_THAT(s.brief_report(), Catch::Contains("dop853 (taylor has no kernel"));
  m.law = &kDecreasing;
  CHECK(simulate(m, {}, 5.0, o).method == IntegrationMethod::taylor);
  CHECK(simulate(m, {}, 5.0, o).method_note.empty());
}

TEST_CASE("taylor runs: the energy balance closes over a long run at the default tolerance") {
  // The hard case of tests/studies/hard_cases_test.cpp (decreasing law, v0 = 1, sine dither
  // a_T = 0.3 at R_T = 10, pure slip) to t ≈ 6000: E(t) − E(0) against the works of damping,
  // friction and dither to 1e-7 of their sum. The work integrals are products of series; with
  // only x and x' under the step control the Taylor steps left them at 1.1e-7.
  SimulationModel m;
  m.law = &kDecreasing;
  m.v0 = 1.0;
  m.tangential = TangentialDither{Waveform::sine(), 3.0, 10.0};
  IntegratorOptions o;
  o.method = IntegrationMethod::taylor;
  o.energy_balance = true;
  const SimulationSummary s = simulate(m, {0.0, 0.3, 0.0}, 2 * std::numbers::pi / 10.0 * 9549, o);
  REQUIRE(s.termination == SimTermination::completed);
  REQUIRE(s.method == IntegrationMethod::taylor);
  REQUIRE(s.energy);
  CHECK(std::abs(s.energy->residual()) <= 1e-7 * s.energy->scale());
}
