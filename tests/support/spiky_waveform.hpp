#pragma once
// A spiky waveform that satisfies assumptions 1–5 exactly: sin^p t for odd p, a finite odd-harmonic
// series positive on (0, π). At unit rms its peak g(π/2) grows like (πp)^{1/4} (4.0 at p = 81),
// which breaks the paper's (32) for the Stribeck law (tests/averaging/stribeck_band_test.cpp).
#include <cmath>
#include <vector>

namespace quench::test {

/// b_1, b_3, … of sin^p t, p odd: sin^p t = 2^{1−p} Σ_{k ≤ (p−1)/2} (−1)^{(p−1)/2−k} C(p,k) sin((p−2k)t).
inline std::vector<double> sine_power_coefficients(int p) {
  std::vector<double> b(static_cast<std::size_t>((p + 1) / 2), 0.0);
  double binom = 1.0;  // C(p, k)
  for (int k = 0; k <= (p - 1) / 2; ++k) {
    const double sign = (((p - 1) / 2 - k) % 2 == 0) ? 1.0 : -1.0;
    b[static_cast<std::size_t>((p - 2 * k - 1) / 2)] = sign * binom * std::pow(2.0, 1 - p);
    binom = binom * (p - k) / (k + 1);
  }
  return b;
}

}  // namespace quench::test
