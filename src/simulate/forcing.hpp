#pragma once
// The forcing of a run, shared by the exact integrator (simulate.cpp) and the smoothed-friction one
// (smoothed_friction.cpp): the tangential dither D_T g(R_T t) and the normal-load modulation
// a_N g_N(R_N t), each as a carried phase on the smooth pieces of its waveform
// (waveform_breaks.hpp). Time is an offset τ from the run's current time, so neither the rounding
// of large absolute times nor the side of a jump can disturb a stage. Only the forcings present
// (the template flags) cost anything.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "quench/model/waveform_breaks.hpp"
#include "quench/simulate/simulate.hpp"

namespace quench::detail {

template <bool Tangential, bool Normal>
struct Forcing {
  double D = 0.0, aN = 0.0;
  PiecewiseWave tangential, normal;

  explicit Forcing(const SimulationModel& model) {
    if constexpr (Tangential) {
      D = model.tangential->amplitude;
      tangential = PiecewiseWave(model.tangential->waveform, model.tangential->frequency);
    }
    if constexpr (Normal) {
      aN = model.normal->amplitude;
      normal = PiecewiseWave(model.normal->waveform, model.normal->frequency);
    }
  }
  void start(double t) {
    if constexpr (Tangential) tangential.start(t);
    if constexpr (Normal) normal.start(t);
  }
  /// Time from now to the next break of either forcing (HUGE_VAL: none).
  double to_break() const { return std::min(tangential.to_piece_end(), normal.to_piece_end()); }
  /// Time from now to the next kink or jump of either forcing (HUGE_VAL: none): where a Taylor
  /// series of the forcing stops holding (PiecewiseWave::to_kink).
  double to_kink() const {
    double k = HUGE_VAL;
    if constexpr (Tangential) k = std::min(k, tangential.to_kink());
    if constexpr (Normal) k = std::min(k, normal.to_kink());
    return k;
  }
  /// Moves now on by dt; `limited`: dt is to_break(), so the forcing(s) whose break it is land on it.
  void advance(double dt, bool limited) {
    if constexpr (Tangential) tangential.advance(dt, limited && dt == tangential.to_piece_end());
    if constexpr (Normal) normal.advance(dt, limited && dt == normal.to_piece_end());
  }
  /// Moves now on by dt to the compensated time t + t_lo (the run's clock after the move), so
  /// that the phases follow the run's time exactly (PiecewiseWave::move_to); `limited` as in advance.
  void move_to(double t, double t_lo, double dt, bool limited) {
    if constexpr (Tangential) tangential.move_to(t, t_lo, limited && dt == tangential.to_piece_end());
    if constexpr (Normal) normal.move_to(t, t_lo, limited && dt == normal.to_piece_end());
  }
  /// D_T g at offset τ (0 without tangential dither).
  double dither(double tau) const {
    if constexpr (Tangential) return D * tangential.value(tau);
    else return 0.0;
  }
  /// a_N g_N at offset τ (0 without normal dither): F(t) = F (1 + load_modulation).
  double load_modulation(double tau) const {
    if constexpr (Normal) return aN * normal.value(tau);
    else return 0.0;
  }
  /// Bounds on |d²/dτ²| of the dither force and of the normal force F (1 + a_N g_N) inside a piece.
  double dither_curvature() const { return D * tangential.curvature_bound(); }
  double normal_curvature(double F) const { return F * aN * normal.curvature_bound(); }
  /// One period of the fastest forcing, or 2π without forcing: the stick search's longest chunk.
  double period() const {
    double R = 0.0;
    if constexpr (Tangential) R = std::max(R, tangential.frequency());
    if constexpr (Normal) R = std::max(R, normal.frequency());
    return R > 0.0 ? 2 * std::numbers::pi / R : 2 * std::numbers::pi;
  }
};

/// The largest step: IntegratorOptions::h_max, or a quarter period of the fastest forcing (0.5
/// without forcing), so that no step skips over a forcing period.
inline double largest_step(const SimulationModel& m, const IntegratorOptions& o) {
  double fastest = 0.0;
  if (m.tangential) fastest = std::max(fastest, m.tangential->frequency);
  if (m.normal) fastest = std::max(fastest, m.normal->frequency);
  return o.h_max > 0.0 ? o.h_max : (fastest > 0.0 ? 0.25 * 2 * std::numbers::pi / fastest : 0.5);
}

}  // namespace quench::detail
