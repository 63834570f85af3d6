#pragma once
// The Taylor-series stepper of the slip phases (IntegratorOptions::method = taylor): at the start
// of every step the solution's Taylor series in the offset τ is computed to order p by automatic
// differentiation of the right-hand side,
//   x_{k+1} = y_k / (k+1),   y_{k+1} = (g_k − x_k − 2ζ y_k + (L·f)_k) / (k+1),
// with f's series from the law's jet (law_kernel.hpp), the forcing's from its waveform's piece
// (PiecewiseWave::taylor) and L = F(t)/F's from the normal dither's; the variational equations
// Φ' = JΦ and the work integrals follow from the same series by Cauchy products.
//
// Order and step come from the coefficients (Jorba & Zou, Experiment. Math. 14 (2005) 99–117, in
// the form heyoka uses): p = ⌈−ln ε / 2 + 1⌉ for ε = rel_tol, and h = ρ·ε^{1/(p−1)}·e^{−0.7/(p−1)}
// with ρ = min over k ∈ {p−1, p} of (δ / ‖c_k‖∞)^{1/k}, δ = abs_tol/rel_tol + ‖c_0‖∞ (the mixed
// absolute/relative scale of the Runge–Kutta error norm). A step is never rejected: its size is
// the estimate of where the series stops being accurate to ε. Between two breaks of the forcing
// the right-hand side is analytic, so a step ends on a break exactly and the next one starts a new
// series there; the polynomial itself is the dense output on which events are searched.
//
// Written here: heyoka (LLVM-compiled Taylor integrators) is the general tool, but it is not
// packaged for Debian 12 and building it from source against LLVM takes over half an hour; for
// this 2-state system a specialised kernel is also faster (docs/guide/verifying-by-simulation.md,
// bench/integrator_bench.cpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>

#include "law_kernel.hpp"

namespace quench::detail {

inline constexpr std::size_t kMaxTaylorOrder = SlipFriction::kJetSize - 2;

/// The order for a relative tolerance: ⌈−ln ε / 2 + 1⌉, at least 4, at most kMaxTaylorOrder.
inline std::size_t taylor_order(double rel_tol) {
  const double p = std::ceil(-std::log(rel_tol) / 2.0 + 1.0);
  return static_cast<std::size_t>(std::clamp(p, 4.0, static_cast<double>(kMaxTaylorOrder)));
}

/// R: the right-hand side (simulate.cpp's Rhs), for its constants, friction and forcing.
template <class R>
class TaylorStepper {
 public:
  static constexpr std::size_t N = R::N;
  static constexpr std::size_t kSize = kMaxTaylorOrder + 1;
  using Vec = std::array<double, N>;
  using Series = std::array<double, kSize>;

  TaylorStepper(double rel_tol, double abs_tol)
      : order_(taylor_order(rel_tol)),
        rel_tol_(rel_tol),
        abs_scale_(abs_tol / rel_tol),
        safety_(std::exp(std::log(rel_tol) / static_cast<double>(order_ - 1) - 0.7 / static_cast<double>(order_ - 1))) {}

  /// Computes the series at state s (offset 0 = the run's current time) with the slip direction's
  /// friction; returns the step the tolerance allows (HUGE_VAL if the series is a polynomial of
  /// lower degree; NaN if a coefficient is not finite).
  double expand(const R& rhs, const Vec& s, const SlipFriction& friction) {
    using K = SlipFriction::Kind;
    if (friction.kind() == K::decreasing) return expand<K::decreasing>(rhs, s, friction);
    if (friction.kind() == K::stribeck) return expand<K::stribeck>(rhs, s, friction);
    return std::numeric_limits<double>::quiet_NaN();  // no kernel: the caller checks has_jet()
  }

  /// The state at offset τ from the expansion point (Horner).
  Vec at(double tau) const {
    Vec out;
    for (std::size_t i = 0; i < N; ++i) out[i] = value(i, tau);
    return out;
  }
  /// Component i at offset τ.
  double value(std::size_t i, double tau) const {
    double v = c_[i][order_];
    for (std::size_t k = order_; k-- > 0;) v = v * tau + c_[i][k];
    return v;
  }
  /// d/dτ of component i at offset τ.
  double derivative(std::size_t i, double tau) const {
    double v = static_cast<double>(order_) * c_[i][order_];
    for (std::size_t k = order_; k-- > 1;) v = v * tau + static_cast<double>(k) * c_[i][k];
    return v;
  }
  const Series& series(std::size_t i) const { return c_[i]; }
  std::size_t order() const { return order_; }

 private:
  // order k of the product of two series
  static double cauchy(const Series& a, const Series& b, std::size_t k) {
    return SlipFriction::dot_reversed(a.data(), b.data(), k + 1);
  }

  template <SlipFriction::Kind Law>
  double expand(const R& rhs, const Vec& s, const SlipFriction& friction) {
    const std::size_t forcing_terms = load_series(rhs);
    auto& x = c_[0];
    auto& y = c_[1];
    for (std::size_t i = 0; i < N; ++i) c_[i][0] = s[i];
    SlipFriction::JetWork work;
    for (std::size_t k = 0; k < order_; ++k) {
      double fk, slope_k;
      friction.jet<Law>(k, y.data(), accel_.data(), work, fk, slope_k);
      double lf = fk;
      if constexpr (R::kNormal) {
        f_[k] = fk;
        lf = cauchy(load_, f_, k);
      }
      if constexpr (R::Var) slope_[k] = slope_k;
      if constexpr (R::Work) lf_[k] = lf;
      double accel = (k < forcing_terms ? g_[k] : 0.0) - x[k] + lf;
      if constexpr (R::kDamping) accel -= 2.0 * rhs.zeta * y[k];
      accel_[k] = accel;  // the series of y' = x''
      const double inv = SlipFriction::reciprocal(k + 1);
      x[k + 1] = y[k] * inv;
      y[k + 1] = accel * inv;
      if constexpr (R::Var) variational_order(rhs, k, inv);
    }
    if constexpr (R::Work) work_series(rhs, forcing_terms);
    return step_size();
  }

  // The forcing's series on the current piece, D_T g and L = 1 + a_N g_N; returns how many
  // leading coefficients of D_T g may be nonzero (the rest are taken as zero, not stored).
  std::size_t load_series(const R& rhs) {
    std::size_t terms = 0;
    if constexpr (R::kTangential) {
      terms = rhs.forcing.tangential.taylor(order_, g_.data());
      for (std::size_t k = 0; k < terms; ++k) g_[k] *= rhs.forcing.D;
    }
    if constexpr (R::kNormal) {
      const std::size_t n = rhs.forcing.normal.taylor(order_, load_.data());
      for (std::size_t k = 0; k < n; ++k) load_[k] *= rhs.forcing.aN;
      std::fill(load_.begin() + static_cast<std::ptrdiff_t>(n), load_.end(), 0.0);
      load_[0] += 1.0;
    }
    return terms;
  }

  // Φ' = JΦ with J = [[0, 1], [−1, c]], c = L·df/dy − 2ζ; components Φ00, Φ01, Φ10, Φ11, ∫ tr J
  void variational_order(const R& rhs, std::size_t k, double inv) {
    double ck = R::kNormal ? cauchy(load_, slope_, k) : slope_[k];
    if constexpr (R::kDamping) {
      if (k == 0) ck -= 2.0 * rhs.zeta;
    }
    jacobian_[k] = ck;
    c_[2][k + 1] = c_[4][k] * inv;
    c_[3][k + 1] = c_[5][k] * inv;
    c_[4][k + 1] = (-c_[2][k] + cauchy(jacobian_, c_[4], k)) * inv;
    c_[5][k + 1] = (-c_[3][k] + cauchy(jacobian_, c_[5], k)) * inv;
    c_[6][k + 1] = ck * inv;
  }

  // W_damping' = −2ζ y², W_friction' = (L f) y, W_dither' = (D_T g) y
  void work_series(const R& rhs, std::size_t forcing_terms) {
    const auto& y = c_[1];
    std::fill(g_.begin() + static_cast<std::ptrdiff_t>(forcing_terms), g_.end(), 0.0);
    for (std::size_t k = 0; k < order_; ++k) {
      const double inv = SlipFriction::reciprocal(k + 1);
      c_[2][k + 1] = R::kDamping ? -2.0 * rhs.zeta * cauchy(y, y, k) * inv : 0.0;
      c_[3][k + 1] = cauchy(lf_, y, k) * inv;
      c_[4][k + 1] = cauchy(g_, y, k) * inv;
    }
  }

  // The controlled components: x and x', Φ under the variational equations and the work
  // integrals with the energy balance (both outputs whose accuracy is the point: a work series is
  // a product of series and needs shorter steps than x and x' alone, 1.1e-7 of the work instead
  // of 1e-7 over 6000 time units when it was left out).
  static constexpr std::size_t kControlled = R::Var ? 6 : (R::Work ? 5 : 2);
  double norm(std::size_t k) const {
    double m = 0.0;
    for (std::size_t i = 0; i < kControlled; ++i) m = std::max(m, std::abs(c_[i][k]));
    return m;
  }

  double step_size() const {
    const double scale = abs_scale_ + norm(0);
    double log_rho = HUGE_VAL;  // ln ρ = min_k ln(scale/‖c_k‖)/k
    for (std::size_t k : {order_ - 1, order_}) {
      const double nk = norm(k);
      if (!std::isfinite(nk)) return std::numeric_limits<double>::quiet_NaN();
      if (nk > 0.0) log_rho = std::min(log_rho, rough_log(scale / nk) * SlipFriction::reciprocal(k));
    }
    return log_rho == HUGE_VAL ? HUGE_VAL : safety_ * rough_exp(log_rho);
  }

  // ln x and e^x to ~1e-6 relative, for the step size only (a step 1e-6 shorter or longer is as
  // good): libm's pow, one per step, was a tenth of a Taylor run. x = m·2^e with m ∈ [1, 2),
  // ln m = 2 atanh((m−1)/(m+1)) by its series to s^9; e^x = 2^n e^r, |r| ≤ ln2/2, to r^7.
  static double rough_log(double x) {
    const auto bits = std::bit_cast<std::uint64_t>(x);  // x > 0, finite, normal or not
    int e = static_cast<int>((bits >> 52) & 0x7ff) - 1023;
    double m = std::bit_cast<double>((bits & 0x000fffffffffffffull) | 0x3ff0000000000000ull);  // [1, 2)
    if (e == -1023) return std::log(x);  // subnormal: rare, exact path
    const double t = (m - 1.0) / (m + 1.0), t2 = t * t;
    const double ln_m = 2.0 * t * (1.0 + t2 * (1.0 / 3 + t2 * (1.0 / 5 + t2 * (1.0 / 7 + t2 / 9))));
    return ln_m + static_cast<double>(e) * std::numbers::ln2;
  }
  static double rough_exp(double x) {
    if (x > 700.0) return HUGE_VAL;
    if (x < -700.0) return 0.0;
    const double n = std::nearbyint(x * (1.0 / std::numbers::ln2)), r = x - n * std::numbers::ln2;
    const double p = 1.0 + r * (1.0 + r * (0.5 + r * (1.0 / 6 + r * (1.0 / 24 + r * (1.0 / 120 + r * (1.0 / 720 + r / 5040))))));
    const auto scale = std::bit_cast<double>(static_cast<std::uint64_t>(static_cast<std::int64_t>(n) + 1023) << 52);
    return p * scale;  // 2^n, |n| ≤ 1010
  }

  std::size_t order_;
  double rel_tol_, abs_scale_, safety_;
  std::array<Series, N> c_{};
  Series g_{}, load_{}, f_{}, slope_{}, lf_{}, jacobian_{}, accel_{};
};

}  // namespace quench::detail
