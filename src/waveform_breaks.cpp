#include "quench/waveform_breaks.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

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

double next_break(const std::vector<double>& breaks, double R, double t) {
  if (breaks.empty()) return HUGE_VAL;
  const double gap = 1e-11 * std::max(1.0, std::abs(t));
  const double phase = R * (t + gap);
  const double cycles = std::floor(phase / (2 * pi));
  const double local = phase - 2 * pi * cycles;
  for (double b : breaks)
    if (b > local) return (2 * pi * cycles + b) / R;
  return (2 * pi * (cycles + 1) + breaks.front()) / R;
}

}  // namespace quench
