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
}

void PiecewiseWave::start(double t) {
  constexpr double two_pi = 2 * pi;
  const double p = R_ * t;
  phase_ = p - two_pi * std::floor(p / two_pi);
  if (!(phase_ < two_pi)) phase_ = 0.0;
  if (breaks_.empty()) return;
  // R·t carries a rounding error of a few ulps of |R·t|: a phase that close below a break is on it
  const double slack = 8.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(p));
  const auto next = std::upper_bound(breaks_.begin(), breaks_.end(), phase_);
  const double upper = next == breaks_.end() ? two_pi : *next;
  if (upper - phase_ <= slack) phase_ = upper == two_pi ? 0.0 : upper;
  select_piece();
}

void PiecewiseWave::select_piece() {
  // breaks_[0] = 0 ≤ phase_, so the index is ≥ 0
  piece_ = static_cast<std::size_t>(std::upper_bound(breaks_.begin(), breaks_.end(), phase_) - breaks_.begin()) - 1;
  lo_ = breaks_[piece_];
  hi_ = piece_ + 1 < breaks_.size() ? breaks_[piece_ + 1] : 2 * pi;
  first_half_ = hi_ <= pi;
}

void PiecewiseWave::advance(double dt, bool onto_end) {
  if (!waveform_) return;
  if (breaks_.empty()) {
    phase_ += R_ * dt;
    if (phase_ >= 2 * pi) phase_ -= 2 * pi * std::floor(phase_ / (2 * pi));
    return;
  }
  // a move that ends within rounding of the piece's end lands on it: the next piece follows
  if (!onto_end && phase_ + R_ * dt >= hi_ - 16.0 * std::numeric_limits<double>::epsilon() * 2 * pi) onto_end = true;
  if (onto_end) {
    piece_ = piece_ + 1 < breaks_.size() ? piece_ + 1 : 0;
    phase_ = breaks_[piece_];
    lo_ = phase_;
    hi_ = piece_ + 1 < breaks_.size() ? breaks_[piece_ + 1] : 2 * pi;
    first_half_ = hi_ <= pi;
    return;
  }
  phase_ += R_ * dt;
}

}  // namespace quench
