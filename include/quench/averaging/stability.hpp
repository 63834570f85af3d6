#pragma once
// Stability of steady sliding under averaging (section 3 of docs/model.md):
//   D(v0, a_T) = 2ζ + F μ̄'(v0)   (18);  steady sliding is unstable where D < 0.
// The unstable set is found by robust bracketing: a scan on `scan_points` nodes per continuous
// piece (pieces split where D can jump: v0 = 0 and |v0| = a_T G_max), then Brent on each sign
// change. No shape is assumed. Intervals narrower than the scan spacing can be missed; the scan
// spacing is reported with every result.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "quench/averaging/averaging.hpp"
#include "quench/core/roots.hpp"

namespace quench {

/// The linear part of equation (1): ζ ≥ 0 damping ratio, F > 0 scaled normal force.
struct SystemParams {
  double zeta = 0.005;
  double F = 1.0;
  void validate() const;  ///< throws InputError for ζ < 0, F ≤ 0 or non-finite values
};

struct StabilityOptions {
  int scan_points = 200;  ///< scan nodes per continuous piece, ≥ 8
  RootOptions roots{};    ///< boundary refinement
  AveragingOptions averaging{};
  double area_rel_tol = 1e-7;  ///< relative tolerance of the area quadrature over a_T, in (0, 1)
  /// InputError naming the field: scan_points < 8, area_rel_tol outside (0, 1), or a root or
  /// averaging option their own validate() rejects.
  void validate() const;
};

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  double length() const { return hi - lo; }
};

/// The rectangle a_lo ≤ a_T ≤ a_hi, v_lo ≤ v0 ≤ v_hi.
struct Window {
  double a_lo = 0.0, a_hi = 0.0, v_lo = 0.0, v_hi = 0.0;
  void validate() const;
};

struct AreaResult {
  double area = 0.0;
  double abs_error = 0.0;  ///< estimate of the outer quadrature's error
  int evaluations = 0;     ///< unstable-length evaluations (each one interval scan)
  /// Of the outer quadrature (the Summary contract of summary.hpp); the message is empty when
  /// converged, else the quadrature's.
  QuadratureTermination termination = QuadratureTermination::converged;
  std::string message;
  /// "unstable area: <termination> — <message, or the error estimate>".
  std::string brief_report() const;
};

/// D on a cell-centred grid (cells never sit on a_T = 0 or v0 = 0 edges).
struct StabilityMap {
  std::vector<double> a_T;  ///< cell centres
  std::vector<double> v0;   ///< cell centres
  std::vector<double> D;    ///< D[i * v0.size() + j] at (a_T[i], v0[j])
  double unstable_fraction = 0.0;  ///< fraction of cells with D < 0
  double cell_area() const;
};

/// Cell centres of n equal cells spanning [lo, hi].
std::vector<double> cell_centres(double lo, double hi, int n);

using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

/// One friction law, one waveform, one system: the questions asked of steady sliding.
class StabilityProblem {
 public:
  StabilityProblem(const FrictionLaw& law, const Waveform& waveform, const SystemParams& system,
                   const StabilityOptions& options = {});

  double damping(double a_T, double v0) const;  ///< D(v0, a_T)
  /// Unstable belt speeds in [v_lo, v_hi] at fixed a_T.
  std::vector<Interval> unstable_v0(double a_T, double v_lo, double v_hi) const;
  /// Unstable dither strengths in [a_lo, a_hi] at fixed v0.
  std::vector<Interval> unstable_a_T(double v0, double a_lo, double a_hi) const;
  /// Area of {D < 0} inside the window: ∫ (unstable length in v0) da_T by adaptive quadrature.
  AreaResult unstable_area(const Window& window) const;
  /// D on an n_a × n_v cell-centred grid; progress is reported once per a_T column.
  StabilityMap map(const Window& window, int n_a, int n_v, const ProgressCallback& progress = {}) const;

  const FrictionLaw& law() const { return *law_; }
  const Waveform& waveform() const { return waveform_; }
  const SystemParams& system() const { return system_; }
  const StabilityOptions& options() const { return options_; }

 private:
  // {D < 0} over the pieces between sorted cuts; inner cuts are evaluated just beside them, and
  // intervals touching at a cut are merged — except at `separate_at` (v0 = 0 without dither,
  // which is not sliding), which is only ever evaluated beside, even as a range end.
  std::vector<Interval> negative_intervals(const std::function<double(double)>& D, std::vector<double> cuts,
                                           std::optional<double> separate_at) const;
  const FrictionLaw* law_;
  Waveform waveform_;
  SystemParams system_;
  StabilityOptions options_;
};

}  // namespace quench
