// Named figures of the paper: closed forms (35)–(37), (45), (41) and their numerical versions.
#include <cmath>
#include <numbers>

#include "quench/core/error.hpp"
#include "quench/averaging/thresholds.hpp"

namespace quench {

StribeckThresholds stribeck_thresholds(const StribeckLaw& law, const Waveform& w, const SystemParams& s) {
  s.validate();
  StribeckThresholds t;
  const double radicand = 1.0 - 4.0 * s.zeta * law.v_m() / (3.0 * (law.mu_s() - law.mu_m()) * s.F);
  t.v2 = radicand > 0.0 ? law.v_m() * std::sqrt(radicand) : 0.0;                          // (36)
  t.aL = t.v2 / std::sqrt(w.G_max() * w.G_max() + w.mean_G2());                          // (37)
  t.v1 = t.aL * w.G_max();
  t.condition_32 = stribeck_condition_32(law, w, s, t.aL, HUGE_VAL);
  return t;
}

std::optional<double> stribeck_upper_boundary(const StribeckLaw& law, const Waveform& w, const SystemParams& s,
                                              double a_T) {
  const double r = law.v_m() * law.v_m() - a_T * a_T * w.mean_G2() - 2.0 * s.zeta / (3.0 * law.a3() * s.F);  // (35)
  if (!(r >= 0.0)) return std::nullopt;
  return std::sqrt(r);
}

std::optional<double> decreasing_v2(const DecreasingLaw& law, const SystemParams& s) {
  s.validate();
  if (s.zeta == 0.0) return std::nullopt;
  const double arg = s.F * (law.mu_s() - law.mu_m()) / (2.0 * s.zeta * law.v_m());
  if (!(arg > 1.0)) return std::nullopt;
  return law.v_m() * std::log(arg);  // (45)
}

std::optional<double> decreasing_upper_boundary(const DecreasingLaw& law, const Waveform& w, const SystemParams& s,
                                                double a_T) {
  s.validate();
  if (s.zeta == 0.0 || law.mu_s() == law.mu_m()) return std::nullopt;
  const double log_arg = std::log(s.F * (law.mu_s() - law.mu_m()) / (2.0 * std::numbers::pi * s.zeta * law.v_m())) +
                         decreasing_log_integral(w, a_T / law.v_m());
  const double v_up = law.v_m() * log_arg;
  if (!(v_up >= a_T * w.G_max())) return std::nullopt;
  return v_up;
}

NumericalThresholds numerical_thresholds(const StabilityProblem& problem, double v_lo, double v_hi, double a_hi) {
  require(a_hi > 0.0, "a_T_max", "must be > 0");
  NumericalThresholds t;
  const auto at0 = problem.unstable_v0(0.0, v_lo, v_hi);
  if (!at0.empty()) t.v_upper_undithered = at0.back().hi;
  auto unstable_at = [&](double a) { return !problem.unstable_v0(a, v_lo, v_hi).empty(); };
  // Last unstable a_T on a coarse scan, then bisection on "some v0 is unstable".
  const int n = 64;
  double last_unstable = -1.0, first_stable_after = -1.0;
  for (int i = 0; i <= n; ++i) {
    const double a = a_hi * i / n;
    if (unstable_at(a)) {
      last_unstable = a;
      first_stable_after = -1.0;
    } else if (last_unstable >= 0.0 && first_stable_after < 0.0) {
      first_stable_after = a;
    }
  }
  if (last_unstable < 0.0) {
    t.note = "no unstable belt speed in the v0 range for a_T in [0, a_T_max]";
    return t;
  }
  if (first_stable_after < 0.0) {
    t.note = "still unstable at a_T_max";
    return t;
  }
  double lo = last_unstable, hi = first_stable_after;
  for (int it = 0; it < 100 && hi - lo > 1e-13 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (unstable_at(mid) ? lo : hi) = mid;
  }
  const auto last = problem.unstable_v0(lo, v_lo, v_hi);
  if (!last.empty() && last.back().hi >= v_hi) {
    t.note = "the unstable region leaves the v0 range at its upper end: not quenched, only out of range";
    return t;
  }
  t.a_full_quench = 0.5 * (lo + hi);
  if (!last.empty()) t.v_nose = 0.5 * (last.back().lo + last.back().hi);
  return t;
}

}  // namespace quench
