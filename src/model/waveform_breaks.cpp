#include "quench/model/waveform_breaks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "quench/model/waveform_shapes.hpp"

namespace quench {

using std::numbers::pi;

std::vector<double> phase_breaks(const Waveform& w) {
  std::vector<double> out;
  const bool jumps = w.g_half(0.0) != 0.0;
  const auto inner = w.shape().breakpoints();
  if (!jumps && inner.empty()) return out;
  out.push_back(0.0);
  for (double b : inner) out.push_back(b);
  out.push_back(pi);
  for (double b : inner) out.push_back(pi + b);
  std::sort(out.begin(), out.end());
  return out;
}

PiecewiseWave::PiecewiseWave(const Waveform& w, double R)
    : waveform_(&w), scale_(w.scale()), R_(R), breaks_(phase_breaks(w)) {
  const WaveformShape& shape = w.shape();
  if (dynamic_cast<const SineShape*>(&shape)) shape_ = Shape::sine;
  else if (dynamic_cast<const TriangleShape*>(&shape)) shape_ = Shape::triangle;
  else if (dynamic_cast<const SquareShape*>(&shape)) shape_ = Shape::square;
  // Taylor kernels: the shapes known to be linear between breaks or a finite sine series (a
  // shape defined elsewhere may be neither)
  if (shape_ == Shape::triangle || shape_ == Shape::square || dynamic_cast<const SampledShape*>(&shape)) {
    taylor_kind_ = TaylorKind::linear_pieces;
  } else if (shape_ == Shape::sine || dynamic_cast<const FourierShape*>(&shape)) {
    taylor_kind_ = TaylorKind::sine_series;
    sine_series_ = shape.sine_coefficients();
    for (double& b : sine_series_) b *= scale_;
  }
  find_one_line_breaks();
}

void PiecewiseWave::find_one_line_breaks() {
  one_line_at_.assign(breaks_.size(), 0);
  if (taylor_kind_ != TaylorKind::linear_pieces) return;
  const std::size_t n = breaks_.size();
  // g and dg/dφ at one end of piece i, from its formula (first or second half)
  const auto end_of = [&](std::size_t i, bool at_hi, double& value, double& slope) {
    const double lo = breaks_[i], hi = i + 1 < n ? breaks_[i + 1] : 2 * pi;
    const bool first = hi <= pi;
    const double a = first ? lo : lo - pi, b = first ? hi : hi - pi, sign = first ? 1.0 : -1.0;
    slope = sign * (g_half(b) - g_half(a)) / (b - a);
    value = sign * g_half(at_hi ? b : a);
  };
  for (std::size_t i = 0; i < n; ++i) {  // break i: the end of piece i − 1, the start of piece i
    double left_value, left_slope, right_value, right_slope;
    end_of(i == 0 ? n - 1 : i - 1, true, left_value, left_slope);
    end_of(i, false, right_value, right_slope);
    const double eps = 8.0 * std::numeric_limits<double>::epsilon();
    one_line_at_[i] = std::abs(left_value - right_value) <= eps * std::max(1.0, std::abs(left_value)) &&
                      std::abs(left_slope - right_slope) <= eps * std::max(1.0, std::abs(left_slope));
  }
}

double PiecewiseWave::to_kink() const {
  if (breaks_.empty()) return HUGE_VAL;
  const std::size_t n = breaks_.size();
  double span = hi_ - phase_;
  for (std::size_t k = 1, next = (piece_ + 1) % n; k < n && one_line_at_[next]; ++k, next = (next + 1) % n) {
    const double end = next + 1 < n ? breaks_[next + 1] : 2 * pi;
    span += end - breaks_[next];
  }
  return span / R_;
}

void PiecewiseWave::set_piece_slope() {
  if (taylor_kind_ != TaylorKind::linear_pieces) return;
  // g is linear on the piece: its slope from the piece's ends (one-sided limits of g_half)
  const double a = first_half_ ? lo_ : lo_ - pi, b = first_half_ ? hi_ : hi_ - pi;
  const double sign = first_half_ ? 1.0 : -1.0;
  piece_slope_ = sign * (g_half(b) - g_half(a)) / (b - a);
}

std::size_t PiecewiseWave::taylor(std::size_t order, double* out) const {
  if (!waveform_) return 0;
  if (taylor_kind_ == TaylorKind::linear_pieces) {
    out[0] = value(0.0);
    if (order == 0) return 1;
    out[1] = R_ * piece_slope_;
    return 2;
  }
  std::fill(out, out + order + 1, 0.0);
  // Σ_j β_j sin(n φ) with n = 2j + 1: d^k/dτ^k sin(n(φ + Rτ)) = (nR)^k sin(nφ + kπ/2). sin(nφ)
  // and cos(nφ) by the recurrence in n (step 2φ), relative error ~ K²·eps as in FourierShape.
  const double s1 = std::sin(phase_), c1 = std::cos(phase_);
  const double c2 = 2.0 * c1 * c1 - 1.0;
  double s_prev = -s1, c_prev = c1, s_n = s1, c_n = c1;  // harmonics n − 2 and n
  for (std::size_t j = 0; j < sine_series_.size(); ++j) {
    const double n = static_cast<double>(2 * j + 1), rate = n * R_;
    const double cycle[4] = {s_n, c_n, -s_n, -c_n};
    double coefficient = sine_series_[j];  // β (nR)^k / k!
    for (std::size_t k = 0; k <= order; ++k) {
      out[k] += coefficient * cycle[k & 3u];
      coefficient *= rate / static_cast<double>(k + 1);
    }
    const double s_next = 2.0 * c2 * s_n - s_prev, c_next = 2.0 * c2 * c_n - c_prev;
    s_prev = s_n;
    c_prev = c_n;
    s_n = s_next;
    c_n = c_next;
  }
  return order + 1;
}

namespace {
// 2π = kTwoPiHi + kTwoPiLo to ~1e-32
constexpr double kTwoPiHi = 6.283185307179586232, kTwoPiLo = 2.4492935982947064e-16;
}  // namespace

double PiecewiseWave::reduced_phase(double t, double t_lo, double n) const {
  const double p = R_ * t, p_err = std::fma(R_, t, -p);  // R·t = p + p_err exactly
  // p − 2πn is exact to one rounding of a number below 2π (Cody–Waite reduction)
  return std::fma(-n, kTwoPiHi, p) + (p_err + R_ * t_lo - n * kTwoPiLo);
}

void PiecewiseWave::start(double t) {
  constexpr double two_pi = 2 * pi;
  const double p = R_ * t;
  cycle_ = std::floor(p / two_pi);
  phase_ = reduced_phase(t, 0.0, cycle_);
  if (phase_ < 0.0) phase_ = reduced_phase(t, 0.0, --cycle_);
  if (!(phase_ < two_pi)) phase_ = reduced_phase(t, 0.0, ++cycle_);
  if (!(phase_ >= 0.0 && phase_ < two_pi)) phase_ = 0.0;
  if (breaks_.empty()) return;
  // R·t carries a rounding error of a few ulps of |R·t|: a phase that close below a break is on it
  const double slack = 8.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(p));
  const auto next = std::upper_bound(breaks_.begin(), breaks_.end(), phase_);
  const double upper = next == breaks_.end() ? two_pi : *next;
  if (upper - phase_ <= slack) {
    phase_ = upper == two_pi ? 0.0 : upper;
    if (upper == two_pi) ++cycle_;
  }
  select_piece();
}

void PiecewiseWave::select_piece() {
  // breaks_[0] = 0 ≤ phase_, so the index is ≥ 0
  piece_ = static_cast<std::size_t>(std::upper_bound(breaks_.begin(), breaks_.end(), phase_) - breaks_.begin()) - 1;
  lo_ = breaks_[piece_];
  hi_ = piece_ + 1 < breaks_.size() ? breaks_[piece_ + 1] : 2 * pi;
  first_half_ = hi_ <= pi;
  set_piece_slope();
}

void PiecewiseWave::next_piece() {
  if (piece_ + 1 < breaks_.size()) {
    ++piece_;
  } else {
    piece_ = 0;
    ++cycle_;
  }
  phase_ = breaks_[piece_];
  lo_ = phase_;
  hi_ = piece_ + 1 < breaks_.size() ? breaks_[piece_ + 1] : 2 * pi;
  first_half_ = hi_ <= pi;
  set_piece_slope();
}

namespace {
// a move that ends this close below the piece's end lands on it: the next piece follows
constexpr double kEndSlack = 16.0 * std::numeric_limits<double>::epsilon() * 2 * pi;
}  // namespace

void PiecewiseWave::advance(double dt, bool onto_end) {
  if (!waveform_) return;
  if (breaks_.empty()) {
    phase_ += R_ * dt;
    if (phase_ >= 2 * pi) {
      const double wraps = std::floor(phase_ / (2 * pi));
      phase_ -= 2 * pi * wraps;
      cycle_ += wraps;
    }
    return;
  }
  if (onto_end || phase_ + R_ * dt >= hi_ - kEndSlack) return next_piece();
  phase_ += R_ * dt;
}

void PiecewiseWave::move_to(double t, double t_lo, bool onto_end) {
  if (!waveform_) return;
  if (breaks_.empty()) {
    double phase = reduced_phase(t, t_lo, cycle_);
    if (phase >= 2 * pi) phase = reduced_phase(t, t_lo, ++cycle_);
    phase_ = std::max(phase, 0.0);
    return;
  }
  if (onto_end) return next_piece();
  double phase = reduced_phase(t, t_lo, cycle_);
  // onto a piece's end within rounding: on its break, as advance() lands; past it (a Taylor step
  // over a one-line break): on through the pieces it went over
  for (std::size_t k = 0; phase >= hi_ - kEndSlack && k < breaks_.size(); ++k) {
    const bool past = phase > hi_ + kEndSlack;
    next_piece();
    if (!past) return;
    phase = reduced_phase(t, t_lo, cycle_);
  }
  phase_ = std::max(phase, phase_);  // never back: a move of dt ≥ 0 rounded below now
}

}  // namespace quench
