#pragma once
// The built-in waveform shapes (see waveform.hpp for the common interface and conventions).
#include <vector>

#include "quench/model/waveform.hpp"

namespace quench {

/// g = sin t, G = −cos t.
class SineShape final : public WaveformShape {
 public:
  WaveformKind kind() const override { return WaveformKind::sine; }
  double g_half(double t) const override;
  double H(double tau) const override;  ///< 2 sin²(τ/2): no cancellation near τ = 0
  double solve_H(double h) const override;
  WaveformMoments moments() const override;
  std::vector<double> sine_coefficients() const override { return {1.0}; }
  double curvature_bound() const override { return 1.0; }
};

/// Exact triangle (7)–(9): g = 2t/π on [0, π/2], 2 − 2t/π on [π/2, π]; kink at π/2.
class TriangleShape final : public WaveformShape {
 public:
  WaveformKind kind() const override { return WaveformKind::triangle; }
  double g_half(double t) const override;
  double H(double tau) const override;
  std::vector<double> breakpoints() const override;
  double solve_H(double h) const override;
  WaveformMoments moments() const override;
  double curvature_bound() const override { return 0.0; }  ///< linear between kinks
};

/// Exact square wave: g = 1 on (0, π); jumps at 0 and π.
class SquareShape final : public WaveformShape {
 public:
  WaveformKind kind() const override { return WaveformKind::square; }
  double g_half(double) const override { return 1.0; }
  double H(double tau) const override { return tau; }
  double solve_H(double h) const override { return h; }
  WaveformMoments moments() const override;
  double curvature_bound() const override { return 0.0; }
};

/// Odd-harmonic sine series g = Σ_j b_j sin((2j+1)t). Evaluated by the three-term recurrence
/// sin((k+2)x) = 2cos(2x) sin(kx) − sin((k−2)x): relative error ≈ K²·eps (1e-12 at K = 128),
/// and it scales with x near x = 0, so H stays accurate to relative rounding there.
class FourierShape final : public WaveformShape {
 public:
  explicit FourierShape(std::vector<double> b);
  WaveformKind kind() const override { return WaveformKind::fourier; }
  double g_half(double t) const override;
  double H(double tau) const override;  ///< Σ (2 b_k / k) sin²(kτ/2)
  double dg(double t) const;            ///< g'(t) = Σ k b_k cos(kt)
  /// τ with H(τ) = h: bracket from a 129-node table of H on [0, π/2], then safeguarded Newton
  /// on one joint recurrence for H and g (2–3 steps to |Δτ| ≤ 4 eps).
  double solve_H(double h) const override;
  WaveformMoments moments() const override;
  std::vector<double> sine_coefficients() const override { return b_; }
  double curvature_bound() const override;  ///< Σ k² |b_k| (|g''| ≤ Σ k² |b_k sin kt|)

 private:
  std::pair<double, double> H_and_g(double tau) const;
  std::vector<double> b_;
  std::vector<double> table_H_, table_g_;  // H and g at τ_i = i (π/2)/128
};

/// Samples y_i = g(iπ/(n−1)) over [0, π], linear interpolation; H exact (piecewise quadratic).
class SampledShape final : public WaveformShape {
 public:
  explicit SampledShape(std::vector<double> y);
  WaveformKind kind() const override { return WaveformKind::sampled; }
  double g_half(double t) const override;
  double H(double tau) const override;
  std::vector<double> breakpoints() const override;  ///< the interior sample times (kinks)
  double solve_H(double h) const override;
  WaveformMoments moments() const override;
  std::vector<double> samples() const override { return y_; }
  double curvature_bound() const override { return 0.0; }  ///< linear between samples

 private:
  std::size_t segment(double t) const;
  std::vector<double> y_;
  std::vector<double> prefix_;  // H at the sample times
  double step_;
};

}  // namespace quench
