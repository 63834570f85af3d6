// The embedded pairs of runge_kutta.hpp: their tableaus satisfy the order conditions (so no
// coefficient is mistyped), and they converge at their orders on problems with known solutions.
#include <catch2/catch.hpp>

#include <cmath>

#include "quench/simulate/runge_kutta.hpp"

using namespace quench;

namespace {
using T853 = rk::Dop853Tableau;
using D5 = rk::Dopri5<2>;
using T5 = rk::Dopri5Tableau;

double pow_int(double x, int k) { return std::pow(x, k); }

// y' = −2 t y, y(0) = 1: y = exp(−t²); the second component is the linear oscillator.
struct Gauss {
  void operator()(double t, const std::array<double, 2>& y, std::array<double, 2>& dy) const {
    dy[0] = -2.0 * t * y[0];
    dy[1] = -2.0 * t * y[1];
  }
};

template <class Stepper>
double global_error(int n) {
  Stepper st;
  std::array<double, 2> y{1.0, 2.0}, y1{};
  const double h = 2.0 / n;
  auto first = rk::FirstStage::evaluate;
  for (int i = 0; i < n; ++i) {
    st.step(Gauss{}, i * h, y, h, 1e-10, 1e-12, first, y1);
    y = y1;
    first = rk::FirstStage::from_last;
  }
  return std::abs(y[0] - std::exp(-4.0));
}

// Largest error of the dense output over one step from t = 0.3 against the exact solution.
template <class Stepper>
double dense_error(double h) {
  Stepper st;
  const double t0 = 0.3;
  std::array<double, 2> y{std::exp(-t0 * t0), 0.0}, y1{};
  st.step(Gauss{}, t0, y, h, 1e-10, 1e-12, rk::FirstStage::evaluate, y1);
  const auto d = st.dense(Gauss{});
  double worst = 0.0;
  for (int i = 1; i < 20; ++i) {
    const double th = i / 20.0, t = t0 + th * h;
    worst = std::max(worst, std::abs(d.component(0, th) - std::exp(-t * t)));
  }
  return worst;
}
}  // namespace

TEST_CASE("DOP853 tableau satisfies the order conditions (Hairer, Norsett, Wanner)", "[runge_kutta]") {
  // row sums: Σ_j a_sj = c_s for every stage, the dense-output stages included
  for (int s = 1; s < 16; ++s) {
    double sum = 0.0;
    for (int j = 0; j < s; ++j) sum += T853::a[s][j];
    INFO("stage " << s);
    CHECK(sum == Approx(T853::c[s]).margin(1e-14));
  }
  // quadrature conditions Σ b_i c_i^k = 1/(k+1), k < 8, and Σ b_i a_ij c_j^k = 1/((k+1)(k+2)), k < 7
  for (int k = 0; k < 8; ++k) {
    double q = 0.0;
    for (int i = 0; i < 12; ++i) q += T853::a[12][i] * pow_int(T853::c[i], k);
    INFO("k = " << k);
    CHECK(q == Approx(1.0 / (k + 1)).margin(1e-14));
  }
  for (int k = 0; k < 7; ++k) {
    double q = 0.0;
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < i; ++j) q += T853::a[12][i] * T853::a[i][j] * pow_int(T853::c[j], k);
    INFO("k = " << k);
    CHECK(q == Approx(1.0 / ((k + 1) * (k + 2))).margin(1e-13));
  }
  // the 5th-order estimator is b − b̂ with b̂ of order 5: its weights annihilate c^k, k ≤ 4
  for (int k = 0; k < 5; ++k) {
    double q = 0.0;
    for (int i = 0; i < 12; ++i) q += T853::e[i] * pow_int(T853::c[i], k);
    CHECK(q == Approx(0.0).margin(1e-14));
  }
  // the dense output reproduces y' = const: each correction row sums to zero
  for (int r = 0; r < 4; ++r) {
    double q = 0.0;
    for (double d : T853::d[r]) q += d;
    CHECK(q == Approx(0.0).margin(1e-12));
  }
}

TEST_CASE("DOPRI5 tableau satisfies the order conditions", "[runge_kutta]") {
  for (int k = 0; k < 5; ++k) {
    double q = 0.0, e = 0.0;
    for (int i = 0; i < 7; ++i) {
      q += T5::a[6][i] * pow_int(T5::c[i], k);
      e += T5::e[i] * pow_int(T5::c[i], k);
    }
    INFO("k = " << k);
    CHECK(q == Approx(1.0 / (k + 1)).margin(1e-15));
    if (k < 4) CHECK(e == Approx(0.0).margin(1e-15));  // b − b̂, b̂ of order 4
  }
  double d = 0.0;
  for (double x : T5::d[0]) d += x;
  CHECK(d == Approx(0.0).margin(1e-14));
}

TEST_CASE("fixed-step global errors converge at orders 5 and 8", "[runge_kutta]") {
  // observed order log2(e(n)/e(2n)) on y = exp(−t²) over [0, 2]
  const double p5 = std::log2(global_error<D5>(64) / global_error<D5>(128));
  const double p8 = std::log2(global_error<rk::Dop853<2>>(8) / global_error<rk::Dop853<2>>(16));
  CHECK(p5 == Approx(5.0).margin(0.3));
  CHECK(p8 == Approx(8.0).margin(0.5));
}

TEST_CASE("dense outputs are of orders 4 and 7 (local errors h^5, h^8)", "[runge_kutta]") {
  const double q5 = std::log2(dense_error<D5>(0.2) / dense_error<D5>(0.1));
  const double q8 = std::log2(dense_error<rk::Dop853<2>>(0.4) / dense_error<rk::Dop853<2>>(0.2));
  CHECK(q5 == Approx(5.0).margin(0.5));
  CHECK(q8 == Approx(8.0).margin(0.7));
  // and the dense output interpolates the step: θ = 0 and 1 give its ends exactly
  rk::Dop853<2> st;
  std::array<double, 2> y{1.0, 0.5}, y1{};
  st.step(Gauss{}, 0.0, y, 0.3, 1e-10, 1e-12, rk::FirstStage::evaluate, y1);
  const auto d = st.dense(Gauss{});
  CHECK(d.component(0, 0.0) == y[0]);
  CHECK(d.component(1, 1.0) == Approx(y1[1]).epsilon(1e-15));
  const auto p = d.power_coefficients(0);
  for (double th : {0.0, 0.25, 0.8, 1.0}) {
    double v = 0.0;
    for (std::size_t k = p.size(); k-- > 0;) v = v * th + p[k];
    CHECK(v == Approx(d.component(0, th)).epsilon(1e-14));
  }
}

TEST_CASE("first-same-as-last reuse gives bit-identical steps", "[runge_kutta]") {
  rk::Dop853<2> a, b;
  std::array<double, 2> ya{1.0, 0.0}, yb{1.0, 0.0}, out{};
  for (int i = 0; i < 5; ++i) {
    a.step(Gauss{}, 0.1 * i, ya, 0.1, 1e-10, 1e-12, i ? rk::FirstStage::from_last : rk::FirstStage::evaluate, out);
    ya = out;
    b.step(Gauss{}, 0.1 * i, yb, 0.1, 1e-10, 1e-12, rk::FirstStage::evaluate, out);
    yb = out;
  }
  CHECK(ya[0] == yb[0]);
}
