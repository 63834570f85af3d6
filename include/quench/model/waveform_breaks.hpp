#pragma once
// Where a waveform's forcing is not smooth, and how the integrators evaluate it one smooth piece
// at a time.
//
// phase_breaks: the phases in [0, 2π) at which g jumps or has a kink (0 and π when g_half(0) ≠ 0,
// and the shape's inner breakpoints in each half period).
//
// PiecewiseWave: g(R·t) as the integrators see it. It carries the dither phase itself, reduced
// to [0, 2π) and advanced by R·Δt with every accepted step, and is evaluated at offsets τ from
// the current time, φ + R·τ. Two reasons:
//   * at large t the rounding of an absolute stage time t + c·h (ulp(t) ≈ 1.5e-11 at t = 1e5)
//     made g(R·t) noisy at the 1e-10 level from stage to stage; the error control of a tight
//     tolerance mistook that noise for truncation error and shrank the steps as t grew. Offsets
//     from the step start carry no such noise, and the phase stays accurate to rounding of 2π.
//   * a waveform with jumps or kinks is evaluated one smooth piece at a time (the phase interval
//     between two consecutive breaks): the integrator ends its steps on the piece's end, and
//     inside a step every value comes from that piece's formula with the phase clamped into it.
//     So which side of a jump a stage sees is decided in phase space, exactly — no time offsets.
#include <algorithm>
#include <cmath>
#include <vector>

#include "quench/model/waveform.hpp"

namespace quench {

/// Sorted break phases in [0, 2π); empty for a smooth waveform.
std::vector<double> phase_breaks(const Waveform& w);

class PiecewiseWave {
 public:
  PiecewiseWave() = default;  ///< no waveform: value() is 0, no breaks
  PiecewiseWave(const Waveform& w, double R);

  /// Places the phase at R·t, reduced to [0, 2π), and selects the piece just after it (a phase
  /// within a few ulps below a break is on the break). Once per run; later moves use advance().
  void start(double t);
  /// Time from now to the end of the current piece, > 0; HUGE_VAL for a smooth waveform.
  double to_piece_end() const { return breaks_.empty() ? HUGE_VAL : (hi_ - phase_) / R_; }
  /// Time from now to the next break across which a linear-pieces waveform is not one line (a
  /// kink or a jump), ≥ to_piece_end(): the triangle is one line through phases 0 and π, so its
  /// Taylor series holds over two pieces. HUGE_VAL for a smooth waveform.
  double to_kink() const;
  /// g at time offset τ ≥ 0 from now: the current piece's formula at the phase φ + R·τ clamped
  /// into the piece (for a smooth waveform: anywhere).
  [[gnu::always_inline]] double value(double tau) const {
    if (!waveform_) return 0.0;
    double r = phase_ + R_ * tau;
    if (breaks_.empty()) return smooth_value(r);
    r = std::clamp(r, lo_, hi_);
    return first_half_ ? g_half(r) : -g_half(std::clamp(r - kPi, 0.0, kPi));
  }
  /// Moves now on by dt ≥ 0. `onto_end`: the move ends exactly on the current piece's end (dt is
  /// to_piece_end()); the phase is set to the break and the next piece is selected. The phase
  /// is a running sum, so it drifts from R·t by rounding (use move_to where that matters).
  void advance(double dt, bool onto_end);
  /// Moves now on to the time t + t_lo (a compensated time, |t_lo| ≤ ulp(t)), not before now and
  /// not past the next kink (pieces it passes over are left behind): the phase is R·(t + t_lo) − 2πn reduced exactly for the
  /// current period n, so it cannot drift from the run's time however many steps it takes.
  /// `onto_end`: the move ends on the current piece's end (as in advance).
  void move_to(double t, double t_lo, bool onto_end);
  /// The phase now, in [0, 2π].
  double phase() const { return phase_; }
  /// A bound on |d²/dτ² g(φ + R·τ)| inside any piece: R² times the shape's curvature bound.
  double curvature_bound() const { return waveform_ ? R_ * R_ * waveform_->curvature_bound() : 0.0; }
  double frequency() const { return R_; }
  bool smooth() const { return breaks_.empty(); }
  /// Whether taylor() applies: the built-in shapes, whose pieces are linear (triangle, square,
  /// sampled data) or a finite odd sine series (sine, Fourier).
  bool has_taylor() const { return taylor_kind_ != TaylorKind::none; }
  /// The Taylor coefficients in τ of g(φ + R·τ) on the current piece, orders 0 … order: value
  /// and slope on a linear piece; R^k n^k b_n sin(nφ + kπ/2)/k! summed over the harmonics of a
  /// sine series. Writes out[0 … n−1] and returns n, the number that may be nonzero (2 on a
  /// linear piece, order + 1 for a sine series); the higher ones are zero. Requires has_taylor().
  std::size_t taylor(std::size_t order, double* out) const;

 private:
  static constexpr double kPi = 3.14159265358979323846;
  double smooth_value(double r) const {
    constexpr double two_pi = 2 * kPi;
    if (r >= two_pi) r -= two_pi * std::floor(r / two_pi);
    if (r == 0.0 || r == kPi) return 0.0;
    return r < kPi ? g_half(r) : -g_half(r - kPi);
  }
  // The built-in shapes' formulas inlined (the same expressions as waveform_shapes.cpp, so the
  // values are bit-identical): the integrators evaluate g at every stage, and a virtual call
  // there cost more than the formula. Other shapes go through the virtual call.
  enum class Shape { other, sine, triangle, square };
  double g_half(double r) const {
    switch (shape_) {
      case Shape::sine: return scale_ * std::sin(r);
      case Shape::triangle: return scale_ * (r <= 0.5 * kPi ? 2.0 * r / kPi : 2.0 * (kPi - r) / kPi);
      case Shape::square: return scale_ * 1.0;
      case Shape::other: break;
    }
    return waveform_->g_half(r);
  }
  void select_piece();  // the piece holding phase_ (forward side at a break)
  void next_piece();    // the piece after the current one, phase on its start
  // R·(t + t_lo) − 2π·n, to a few ulps of 2π: R·t split exactly by an fma, 2π in two parts
  double reduced_phase(double t, double t_lo, double n) const;
  double cycle_ = 0.0;  // n: the phase is R·t − 2πn
  std::vector<char> one_line_at_;  // per break: the pieces either side are one line (linear pieces)
  void find_one_line_breaks();
  void set_piece_slope();  // dg/dφ on the current piece, for a piecewise-linear waveform
  enum class TaylorKind { none, linear_pieces, sine_series };
  TaylorKind taylor_kind_ = TaylorKind::none;
  std::vector<double> sine_series_;  // scale·b_j of the harmonics 2j+1, for TaylorKind::sine_series
  double piece_slope_ = 0.0;          // dg/dφ on the current piece, for TaylorKind::linear_pieces
  const Waveform* waveform_ = nullptr;
  Shape shape_ = Shape::other;
  double scale_ = 1.0;  // the waveform's scale, for the inlined shapes
  double R_ = 1.0;
  std::vector<double> breaks_;
  std::size_t piece_ = 0;
  double phase_ = 0.0;                 // in [0, 2π)
  double lo_ = 0.0, hi_ = 2 * kPi;     // the current piece
  bool first_half_ = true;             // the piece lies in [0, π] (else in [π, 2π])
};

}  // namespace quench
