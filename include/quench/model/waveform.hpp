#pragma once
// Dither waveforms g satisfying the paper's assumptions 1–5:
//   (1) zero mean, (2) period 2π, (3) g(t ± π) = −g(t), (4) g(−t) = −g(t), (5) g > 0 on (0, π).
// Assumptions 2–4 let a waveform be described by its half period (0, π); everything else follows
// by symmetry. Time t is the fast, dimensionless dither phase R_T·t of the model (radians).
//
// A waveform is a shape (the half-period description, a WaveformShape) times a scale factor, so
// normalising is exact and cheap. Shapes:
//   sine, triangle, square — exact piecewise forms (7)–(9), no truncated series, no Gibbs;
//   fourier — odd-harmonic sine series Σ b_k sin(kt), k = 1, 3, …, 2K−1;
//   sampled — values on a uniform grid over [0, π], linearly interpolated.
// Derived quantities (all exact for sine/triangle/square/fourier; for sampled, exact for the
// piecewise-linear interpolant):
//   H(τ) = ∫_0^τ g,  G(τ) = H(τ) − G_max (zero-mean antiderivative, (6)),
//   G_max = H(π)/2 (38),  ⟨G²⟩ = (1/2π)∫ G² (39),  peak = max|g|,  rms = ((1/2π)∫ g²)^½.
#include <memory>
#include <string>
#include <vector>

#include "quench/core/vocabulary.hpp"

namespace quench {

enum class WaveformKind { sine, triangle, square, fourier, sampled };
template <>
struct EnumNames<WaveformKind> {
  static constexpr std::array<std::pair<WaveformKind, std::string_view>, 5> table{
      {{WaveformKind::sine, "sine"},
       {WaveformKind::triangle, "triangle"},
       {WaveformKind::square, "square"},
       {WaveformKind::fourier, "fourier"},
       {WaveformKind::sampled, "sampled"}}};
};

enum class Normalisation {
  as_given,   ///< keep the coefficients / samples as they are
  unit_peak,  ///< max |g| = 1 ("unit amplitude" in the paper)
  unit_rms,   ///< (1/2π)∫ g² = 1, i.e. ½ Σ b_k² = 1 (40)
};
template <>
struct EnumNames<Normalisation> {
  static constexpr std::array<std::pair<Normalisation, std::string_view>, 3> table{
      {{Normalisation::as_given, "as_given"},
       {Normalisation::unit_peak, "unit_peak"},
       {Normalisation::unit_rms, "unit_rms"}}};
};

/// Moments of a waveform (unit: g is dimensionless, t in radians).
struct WaveformMoments {
  double G_max = 0.0;    ///< max G = G(π)
  double mean_G2 = 0.0;  ///< ⟨G²⟩
  double peak = 0.0;     ///< max |g| over a period
  double rms = 0.0;      ///< rms of g
};

/// The half-period description a waveform source implements (extension point: a new waveform
/// source is a subclass of this plus a scene keyword).
class WaveformShape {
 public:
  virtual ~WaveformShape() = default;
  virtual WaveformKind kind() const = 0;
  /// g(t) for t in [0, π]; at t = 0 and t = π it returns the one-sided limits g(0+) and g(π−).
  virtual double g_half(double t) const = 0;
  /// H(τ) = ∫_0^τ g for τ in [0, π]; must be accurate to relative rounding near τ = 0.
  virtual double H(double tau) const = 0;
  /// Points in (0, π) where g has a kink or a jump (quadratures split there). Sorted.
  virtual std::vector<double> breakpoints() const { return {}; }
  /// A guaranteed bound on |g''| over the smooth pieces of (0, π) (between breakpoints); 0 for a
  /// piecewise-linear shape. The integrator's stick-end search relies on it being a true bound
  /// (it proves that no unstick is skipped), so an estimate will not do.
  virtual double curvature_bound() const = 0;
  /// τ in [0, π/2] with H(τ) = h, for h in [0, H(π)/2]. Default: safeguarded Newton on H with g
  /// as derivative, to |Δτ| ≤ 4 eps. Shapes with a closed-form inverse override it.
  virtual double solve_H(double h) const;
  /// Moments; default computes them numerically (GSL quadrature to 1e-13, peak by scan +
  /// golden-section). Shapes with closed forms override.
  virtual WaveformMoments moments() const;
  /// Sine coefficients b_1, b_3, … if the shape is a finite odd-harmonic series (else empty).
  virtual std::vector<double> sine_coefficients() const { return {}; }
  /// Samples over [0, π] if the shape is sampled (else empty).
  virtual std::vector<double> samples() const { return {}; }

 protected:
  /// max |g| on [0, π] by a 4097-node scan refined by Brent (relative accuracy ~1e-13).
  double numerical_peak() const;
};

/// A violation of one of the assumptions 1–5, with where it happens.
struct AssumptionViolation {
  int assumption = 0;  ///< 1 … 5
  double t = 0.0;      ///< where (radians in [0, 2π)), or the sample time
  std::string message;
};

/// A dither waveform: a shape times a scale (value type, cheap to copy; the shape is shared).
class Waveform {
 public:
  Waveform(std::shared_ptr<const WaveformShape> shape, double scale = 1.0);

  // --- named constructors -------------------------------------------------------------------
  static Waveform sine();      ///< g = sin t
  static Waveform triangle();  ///< exact triangle (7)–(9), peak 1
  static Waveform square();    ///< exact square wave, ±1
  /// Σ b[j] sin((2j+1) t). Throws InputError for an empty or non-finite list.
  static Waveform fourier(std::vector<double> b);
  /// The K-harmonic truncated square-wave series b_k = 4/(πk) (overshoots 1: Gibbs).
  static Waveform square_series(int K);
  /// Samples g(t_i), t_i = iπ/(n−1), i = 0…n−1, n ≥ 2, over one half period; the end samples
  /// are g(0+) and g(π−) (0 for a continuous waveform, 1 for a square wave). Extended by
  /// assumptions 3–4, which together also demand g(π − t) = g(t): the samples must be symmetric
  /// (y_i = y_{n−1−i} to 1e-9·peak, else InputError naming assumptions 3–4 and the sample), or
  /// `symmetrize` averages each pair first. Linear interpolation: error O(h²) for a C² waveform,
  /// exact for a piecewise-linear waveform whose kinks lie on the grid.
  static Waveform sampled(std::vector<double> half_period_samples, bool symmetrize = false);
  /// Samples over one full period, t_i = 2πi/n, i = 0…n−1, n even ≥ 4. Either checks
  /// assumptions 1, 3, 4 to `tolerance`·peak and throws InputError naming the first that fails
  /// and where, or (symmetrize = true) projects onto the odd, antiperiodic part first. Then
  /// keeps the half period.
  static Waveform sampled_period(const std::vector<double>& period_samples, bool symmetrize,
                                 double tolerance = 1e-9);
  /// The half-period samples `sampled(y, true)` uses: each pair y_i, y_{n−1−i} averaged.
  static std::vector<double> symmetrized_half(std::vector<double> half_period_samples);
  /// The odd, antiperiodic part of full-period samples, the period `sampled_period(y, true)` keeps.
  static std::vector<double> odd_antiperiodic_part(const std::vector<double>& period_samples);

  /// The waveform scaled to the given normalisation (as_given returns *this).
  Waveform normalised(Normalisation n) const;
  Waveform scaled(double factor) const { return Waveform(shape_, scale_ * factor); }

  // --- values (any real t) -----------------------------------------------------------------
  double g(double t) const;  ///< g(t); 0 at the jump points t = nπ (odd function)
  double G(double t) const;  ///< zero-mean antiderivative, even, 2π-periodic
  double H(double tau) const { return scale_ * shape_->H(tau); }  ///< ∫_0^τ g, τ ∈ [0, π]
  double g_half(double t) const { return scale_ * shape_->g_half(t); }
  /// Bound on |g''| between breaks (WaveformShape::curvature_bound, scaled).
  double curvature_bound() const { return std::abs(scale_) * shape_->curvature_bound(); }

  // --- moments (scaled) ----------------------------------------------------------------------
  double G_max() const { return scale_ * unit_.G_max; }
  double mean_G2() const { return scale_ * scale_ * unit_.mean_G2; }
  double peak() const { return scale_ * unit_.peak; }
  double rms() const { return scale_ * unit_.rms; }
  WaveformMoments moments() const { return {G_max(), mean_G2(), peak(), rms()}; }

  double scale() const { return scale_; }
  const WaveformShape& shape() const { return *shape_; }
  WaveformKind kind() const { return shape_->kind(); }
  /// Sine coefficients of the scaled waveform, if it is a finite series (else empty).
  std::vector<double> sine_coefficients() const;

  /// Checks assumption 5 (1–4 hold by construction of every shape) and finiteness; empty when
  /// all hold. For a series, positivity is checked on q(t) = g(t)/sin t (a polynomial in cos t)
  /// so a wrong sign of g'(0) is caught too.
  std::vector<AssumptionViolation> check_assumptions() const;
  /// Throws InputError(key, …) naming the first violated assumption and where.
  void require_assumptions(const std::string& key) const;

 private:
  std::shared_ptr<const WaveformShape> shape_;
  double scale_ = 1.0;
  WaveformMoments unit_;  // moments of the unscaled shape, computed once
};

}  // namespace quench
