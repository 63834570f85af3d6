#pragma once
// The Taylor-series stepper of the slip phases (IntegratorOptions::method = taylor): at the start
// of every step the solution's Taylor series in the offset τ is computed to order p by automatic
// differentiation of the right-hand side,
//   x_{k+1} = y_k / (k+1),   y_{k+1} = (g_k − x_k − 2ζ y_k + (L·f)_k) / (k+1),
// with f's series from the law's jet (law_kernel.hpp), the forcing's from its waveform's piece
// (PiecewiseWave::taylor) and L = F(t)/F's from the normal dither's; the variational equations
// Φ' = JΦ and the work integrals follow from the same series by Cauchy products.
//
// The step comes from the coefficients (Jorba & Zou, Experiment. Math. 14 (2005) 99–117, in the
// form heyoka uses): h = ρ·ε^{1/(p−1)}·e^{−0.7/(p−1)} for ε = rel_tol,
// with ρ = min over k ∈ {p−1, p} of (δ / ‖c_k‖∞)^{1/k}, δ = abs_tol/rel_tol + ‖c_0‖∞ (the mixed
// absolute/relative scale of the Runge–Kutta error norm). A step is never rejected: its size is
// the estimate of where the series stops being accurate to ε. Between two breaks of the forcing
// the right-hand side is analytic, so a step ends on a break exactly and the next one starts a new
// series there; the polynomial itself is the dense output on which events are searched. The
// order is the one of least work per unit time (taylor_order). The decreasing law's plain runs
// take a fused kernel of fixed order (taylor_exponential.hpp), everything else the loop here.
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
#include "taylor_exponential.hpp"
#include "taylor_step_size.hpp"

namespace quench::detail {

inline constexpr std::size_t kMaxTaylorOrder = SlipFriction::kJetSize - 2;
inline constexpr std::size_t kMinTaylorOrder = 4;
using ExponentialKernelTable = ExponentialKernels<kMinTaylorOrder, kMaxTaylorOrder>;

/// The order for a relative tolerance ε: the p ∈ [kMinTaylorOrder, kMaxTaylorOrder] of least
/// work per unit time. A step of order p covers ρ·ε^{1/(p−1)}·e^{−0.7/(p−1)} (the step rule
/// below) and costs ~p² for its series plus a fixed part (the forcing, the clock, the event
/// check), measured at ~50 p²-units on the Fig. 11 run (callgrind instruction counts of orders 14
/// to 20 at 1e-11). Jorba and Zou's ⌈−ln ε/2 + 1⌉ minimises the series' work alone, so it takes
/// more steps than pay: at 1e-11 it gives 14, this 17, and the run 9 % fewer instructions.
inline std::size_t taylor_order(double rel_tol) {
  constexpr double kFixedPart = 50.0;
  const double log_inv = -std::log(rel_tol) + 0.7;
  std::size_t best = kMinTaylorOrder;
  double best_cost = HUGE_VAL;
  for (std::size_t p = kMinTaylorOrder; p <= kMaxTaylorOrder; ++p) {
    const double q = static_cast<double>(p);
    const double cost = (kFixedPart + q * q) * std::exp(log_inv / (q - 1.0));
    if (cost < best_cost) {
      best_cost = cost;
      best = p;
    }
  }
  return best;
}

/// R: the right-hand side (simulate.cpp's Rhs), for its constants, friction and forcing.
template <class R>
class TaylorStepper {
 public:
  static constexpr std::size_t N = R::N;
  static constexpr std::size_t kSize = kMaxTaylorOrder + 1;
  using Vec = std::array<double, N>;
  using Series = std::array<double, kSize>;

  /// The series are held to kTolScale·rel_tol per step (and abs_tol in the same ratio), so that a
  /// rel_tol means about the same global error for this method as for DOP853: DOP853's error
  /// estimate is of a lower order than its solution and overstates its error, so at a given
  /// rel_tol its runs are more accurate than the tolerance says. On the Fig. 11 run at rel_tol
  /// 1e-10 DOP853 ends 8.4e-13 from the independent reference; a Taylor series held to 1e-10 per
  /// step ended 1.2e-11 from it, held to 1e-12 it ends 3e-13 (bench/integrator_bench.cpp).
  static constexpr double kTolScale = 1e-2;
  TaylorStepper(double rel_tol, double abs_tol)
      : order_(taylor_order(kTolScale * rel_tol)),
        rel_tol_(kTolScale * rel_tol),
        abs_scale_(abs_tol / rel_tol),
        safety_(std::exp(std::log(rel_tol_) / static_cast<double>(order_ - 1) - 0.7 / static_cast<double>(order_ - 1))),
        exponential_kernel_(ExponentialKernelTable::get(order_)) {}

  /// Computes the series at state s (offset 0 = the run's current time) with the slip direction's
  /// friction; returns the step the tolerance allows (HUGE_VAL if the series is a polynomial of
  /// lower degree; NaN if a coefficient is not finite).
  double expand(const R& rhs, const Vec& s, const SlipFriction& friction) {
    using K = SlipFriction::Kind;
    if (friction.kind() == K::decreasing) return expand<K::decreasing>(rhs, s, friction);
    if (friction.kind() == K::stribeck) return expand<K::stribeck>(rhs, s, friction);
    return std::numeric_limits<double>::quiet_NaN();  // no kernel: the caller checks has_jet()
  }

  /// One step from state s: the series (as expand()), the step h = min(allowed, limit) where
  /// `allowed` is the step the tolerance allows (not > 0: the series failed, as expand()), the
  /// state at h, and y_tail = Σ_{k≥1} |y_k| h^k, a bound on how far x' moves within the step.
  /// The decreasing law's x and x' alone take a fused kernel of fixed order
  /// (taylor_exponential.hpp); everything else expands here and evaluates at_end().
  struct Step {
    double allowed = 0.0, h = 0.0;
    Vec end{};
    double y_tail = 0.0;
  };
  Step step(const R& rhs, const Vec& s, const SlipFriction& friction, double limit) {
    Step out;
    if constexpr (!R::kNormal && !R::Var && !R::Work) {
      if (friction.kind() == SlipFriction::Kind::decreasing) {
        const std::size_t terms = load_series(rhs);
        std::fill(g_.begin() + static_cast<std::ptrdiff_t>(terms), g_.begin() + static_cast<std::ptrdiff_t>(order_ + 1), 0.0);
        const auto law = friction.exponential_form();
        const ExponentialStepInput in{g_.data(), R::kDamping ? 2.0 * rhs.zeta : 0.0, {law.c0, law.c1, law.base, law.span},
                                      s[0], s[1], abs_scale_, safety_, limit};
        const ExponentialStepResult r = exponential_kernel_(in, c_[0].data(), c_[1].data());
        out.allowed = r.allowed;
        out.h = r.h;
        out.end = {r.x_end, r.y_end};
        out.y_tail = r.y_tail;
        return out;
      }
    }
    out.allowed = expand(rhs, s, friction);
    if (!(out.allowed > 0.0)) return out;
    out.h = std::min(out.allowed, limit);
    out.end = at_end(out.h);
    out.y_tail = abs_tail(1);
    return out;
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
  /// The state at offset h, the end of a step, with the powers of h kept for abs_tail(). Horner's rule would be a chain of p dependent multiply-adds on the run's critical
  /// path; here the powers come by squaring (a chain of ⌈log₂ p⌉ products) and the terms are
  /// independent. Terms of order ≥ 1 are summed first, c_0 last.
  Vec at_end(double h) {
    power_[0] = 1.0;
    power_[1] = h;
    for (std::size_t k = 2; k <= order_; ++k) power_[k] = power_[k / 2] * power_[k - k / 2];
    Vec out;
    for (std::size_t i = 0; i < N; ++i) out[i] = c_[i][0] + dot_from_one(c_[i].data(), order_);
    return out;
  }
  /// Σ_{k≥1} |c_ik| h^k for the h of the last at_end(): a bound on how far component i moves in it.
  double abs_tail(std::size_t i) const {
    double s0 = 0.0, s1 = 0.0;
    std::size_t k = 1;
    for (; k + 1 <= order_; k += 2) {
      s0 += std::abs(c_[i][k]) * power_[k];
      s1 += std::abs(c_[i][k + 1]) * power_[k + 1];
    }
    if (k == order_) s0 += std::abs(c_[i][k]) * power_[k];
    return s0 + s1;
  }
  const Series& series(std::size_t i) const { return c_[i]; }
  std::size_t order() const { return order_; }

 private:
  // Σ_{1≤k≤p} c_k h^k with the kept powers, in four partial sums
  double dot_from_one(const double* c, std::size_t p) const {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    std::size_t k = 1;
    for (; k + 3 <= p; k += 4) {
      s0 += c[k] * power_[k];
      s1 += c[k + 1] * power_[k + 1];
      s2 += c[k + 2] * power_[k + 2];
      s3 += c[k + 3] * power_[k + 3];
    }
    for (; k <= p; ++k) s0 += c[k] * power_[k];
    return (s0 + s1) + (s2 + s3);
  }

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
    return taylor_step_size(abs_scale_ + norm(0), norm(order_ - 1), norm(order_), SlipFriction::reciprocal(order_ - 1),
                            SlipFriction::reciprocal(order_), safety_);
  }

  std::size_t order_;
  double rel_tol_, abs_scale_, safety_;
  ExponentialKernelTable::Kernel exponential_kernel_;
  std::array<Series, N> c_{};
  Series g_{}, load_{}, f_{}, slope_{}, lf_{}, jacobian_{}, accel_{}, power_{};
};

}  // namespace quench::detail
