#pragma once
// The step a Taylor series allows (Jorba & Zou, Experiment. Math. 14 (2005) 99–117, in the form
// heyoka uses), shared by the generic stepper and the fixed-order kernels.
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>

namespace quench::detail {

// ln x and e^x to ~1e-6 relative, for the step size only (a step 1e-6 shorter or longer is as
// good): libm's pow, one per step, was a tenth of a Taylor run. x = m·2^e with m ∈ [1, 2),
// ln m = 2 atanh((m−1)/(m+1)) by its series to s^9; e^x = 2^n e^r, |r| ≤ ln2/2, to r^7.
[[gnu::always_inline]] inline double rough_log(double x) {
  const auto bits = std::bit_cast<std::uint64_t>(x);  // x > 0, finite, normal or not
  int e = static_cast<int>((bits >> 52) & 0x7ff) - 1023;
  double m = std::bit_cast<double>((bits & 0x000fffffffffffffull) | 0x3ff0000000000000ull);  // [1, 2)
  if (e == -1023) return std::log(x);  // subnormal: rare, exact path
  const double t = (m - 1.0) / (m + 1.0), t2 = t * t;
  const double ln_m = 2.0 * t * (1.0 + t2 * (1.0 / 3 + t2 * (1.0 / 5 + t2 * (1.0 / 7 + t2 * (1.0 / 9)))));
  return ln_m + static_cast<double>(e) * std::numbers::ln2;
}
[[gnu::always_inline]] inline double rough_exp(double x) {
  if (x > 700.0) return HUGE_VAL;
  if (x < -700.0) return 0.0;
  // x/ln2 rounded to the nearest integer by adding and removing 1.5·2^52 (nearbyint is a
  // libm call on the baseline x86-64 target)
  constexpr double kRound = 0x1.8p52;
  const double n = (x * (1.0 / std::numbers::ln2) + kRound) - kRound, r = x - n * std::numbers::ln2;
  const double p = 1.0 + r * (1.0 + r * (0.5 + r * (1.0 / 6 + r * (1.0 / 24 + r * (1.0 / 120 + r * (1.0 / 720 + r * (1.0 / 5040)))))));
  const auto scale = std::bit_cast<double>(static_cast<std::uint64_t>(static_cast<std::int64_t>(n) + 1023) << 52);
  return p * scale;  // 2^n, |n| ≤ 1010
}

/// h = safety·ρ, ρ = min over k ∈ {p−1, p} of (scale/‖c_k‖)^{1/k}, from the two norms and the
/// reciprocals 1/(p−1), 1/p: HUGE_VAL if both norms are zero (a polynomial of lower degree), NaN
/// if one is not finite.
[[gnu::always_inline]] inline double taylor_step_size(double scale, double norm_before_last, double norm_last,
                                                      double inv_before_last, double inv_last, double safety) {
  if (!std::isfinite(norm_before_last) || !std::isfinite(norm_last)) return std::numeric_limits<double>::quiet_NaN();
  double log_rho = HUGE_VAL;  // ln ρ = min_k ln(scale/‖c_k‖)/k
  if (norm_before_last > 0.0) log_rho = rough_log(scale / norm_before_last) * inv_before_last;
  if (norm_last > 0.0) log_rho = std::min(log_rho, rough_log(scale / norm_last) * inv_last);
  return log_rho == HUGE_VAL ? HUGE_VAL : safety * rough_exp(log_rho);
}

}  // namespace quench::detail
