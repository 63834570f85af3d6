// The general kernel: any law, any waveform, by adaptive quadrature split at τ1 and at the
// waveform's breakpoints. It is the oracle the closed forms and structured kernels are tested on.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "averaging_kernels.hpp"

namespace quench::detail {

namespace {

using std::numbers::pi;

class QuadratureKernel final : public AveragingKernel {
 public:
  QuadratureKernel(const FrictionLaw& law, const Waveform& w, double a_T, const AveragingOptions& o)
      : law_(law), w_(w), a_(a_T), q_value_(o.quadrature), q_slope_(o.quadrature) {
    const auto b = w.shape().breakpoints();
    // Many kinks (a long sampled waveform) are left to the adaptive bisection: the integrand is
    // C¹ there, and splitting at each would multiply the cost by their number.
    if (b.size() <= 64) breaks_ = b;
    // A series of K harmonics puts up to 2K−1 oscillations into the integrand; one GK21 rule
    // across many of them can agree with its own Kronrod estimate and still be wrong (seen: 8e-5
    // relative on a piece spanning 13 periods). Pieces of length π/K hold two periods at most.
    const std::size_t K = w.sine_coefficients().size();
    for (std::size_t i = 1; K > 1 && i < K; ++i) breaks_.push_back(pi * static_cast<double>(i) / static_cast<double>(K));
    std::sort(breaks_.begin(), breaks_.end());
    // Absolute floors at the relative tolerance of each integrand's own scale: a piece whose
    // integral cancels to ~0 cannot meet a purely relative tolerance.
    q_value_.abs_tol = std::max(q_value_.abs_tol, q_value_.rel_tol * std::abs(law.mu_plus(0.0)));
    q_slope_.abs_tol = std::max(q_slope_.abs_tol, q_slope_.rel_tol * std::abs(law.dmu_plus(0.0)));
  }

  EffectiveFrictionPoint evaluate_nonnegative(double v) const override {
    EffectiveFrictionPoint p;
    const double d = a_ * w_.G_max() - v;  // u(τ) = a_T H(τ) − d
    auto u = [&](double t) { return a_ * w_.H(t) - d; };
    if (d <= 0.0) {
      const auto pts = points(0.0, pi, layers(-d, +1.0, d));
      const QuadratureResult val = integrate_pieces([&](double t) { return law_.mu_plus(std::max(u(t), 0.0)); }, pts, q_value_);
      const QuadratureResult slo = integrate_pieces([&](double t) { return law_.dmu_plus(std::max(u(t), 0.0)); }, pts, q_slope_);
      p.value = val.value / pi;
      p.slope = slo.value / pi;
      p.abs_error = slo.abs_error / pi;
      p.termination = worst(val.termination, slo.termination);
      return p;
    }
    p.sign_change = true;
    p.tau1 = sign_change_time(w_, a_, v);
    const auto left = points(0.0, p.tau1, layers(0.0, -1.0, d)), right = points(p.tau1, pi, layers(0.0, +1.0, d));
    // Left of τ1, u < 0: μ(u) = −μ₊(|u|), μ'(u) = μ₊'(|u|).
    auto mag_left = [&](double t) { return std::max(-u(t), 0.0); };
    auto mag_right = [&](double t) { return std::max(u(t), 0.0); };
    const QuadratureResult vl = integrate_pieces([&](double t) { return law_.mu_plus(mag_left(t)); }, left, q_value_);
    const QuadratureResult vr = integrate_pieces([&](double t) { return law_.mu_plus(mag_right(t)); }, right, q_value_);
    const QuadratureResult sl = integrate_pieces([&](double t) { return law_.dmu_plus(mag_left(t)); }, left, q_slope_);
    const QuadratureResult sr = integrate_pieces([&](double t) { return law_.dmu_plus(mag_right(t)); }, right, q_slope_);
    p.jump_term = jump_term(law_.static_level(), a_, w_.g_half(p.tau1));
    p.value = (vr.value - vl.value) / pi;
    p.slope = (sl.value + sr.value) / pi + p.jump_term;
    p.abs_error = (sl.abs_error + sr.abs_error) / pi;
    p.termination = worst(worst(vl.termination, vr.termination), worst(sl.termination, sr.termination));
    return p;
  }
  const char* name() const override { return "quadrature"; }

 private:
  static QuadratureTermination worst(QuadratureTermination a, QuadratureTermination b) {
    return a == QuadratureTermination::converged ? b : a;
  }
  std::vector<double> points(double lo, double hi, const std::vector<double>& extra) const {
    std::vector<double> pts{lo};
    for (double b : breaks_)
      if (b > lo && b < hi) pts.push_back(b);
    for (double b : extra)
      if (b > lo && b < hi) pts.push_back(b);
    pts.push_back(hi);
    std::sort(pts.begin(), pts.end());
    return pts;
  }
  // τ in [0, π] with H(τ) = h (H increasing; the second half by H(π − s) = 2 G_max − H(s)).
  double tau_of_H(double h) const {
    const double unit = h / w_.scale(), top = 2.0 * w_.shape().H(0.5 * pi);
    if (unit <= 0.5 * top) return w_.shape().solve_H(std::max(unit, 0.0));
    return pi - w_.shape().solve_H(std::max(top - unit, 0.0));
  }
  // Boundary layers: where a_T/v_m is large the integrand decays like exp(−|u|/v_m) away from
  // its peak at |u| = u0. Breakpoints where |u| = u0 + 4^m v_m (m = 0…8) on the given side let
  // the adaptive rule see a layer far thinner than the interval.
  std::vector<double> layers(double u0, double side, double d) const {
    std::vector<double> out;
    const double vs = law_.velocity_scale();
    for (double m = 1.0; m <= 65536.0; m *= 4.0) {
      const double h = (d + side * (u0 + m * vs)) / a_;  // a H − d = side·(u0 + m v_s)
      if (h <= 0.0 || h >= 2.0 * w_.G_max()) break;
      out.push_back(tau_of_H(h));
    }
    return out;
  }

  const FrictionLaw& law_;
  Waveform w_;
  double a_;
  QuadratureOptions q_value_, q_slope_;
  std::vector<double> breaks_;
};

}  // namespace

std::unique_ptr<AveragingKernel> make_quadrature_kernel(const FrictionLaw& law, const Waveform& w, double a_T,
                                                        const AveragingOptions& options) {
  return std::make_unique<QuadratureKernel>(law, w, a_T, options);
}

}  // namespace quench::detail
