#include "quench/optimize/moment_front.hpp"

#include <cmath>
#include <numbers>

#include <gsl/gsl_sf_zeta.h>

#include "quench/core/error.hpp"

namespace quench {

namespace {

using std::numbers::pi;

void check_s(double s) { require(s >= 0.0 && s <= 1.0 && std::isfinite(s), "s", "must be in [0, 1]"); }

// R(s) = Σ_{k≥3 odd} 1/(k² − s) and R'(s) = Σ 1/(k² − s)², from T(s) = Σ_{k odd} 1/(k² − s)
// minus the k = 1 term. For s > ½ the closed form T = π tan(π z/2)/(4z), z = √s, is used: its
// terms are of the size of the result there. T − 1/(1 − s) cancels near s = 1, but R enters only
// multiplied by ε = 1 − s (and R' by ε²), so the absolute error stays ~1e-16. For s ≤ ½ the
// closed form's derivative cancels (like 1/z² near 0), so the Taylor series
// T = Σ_j s^j λ(2j+2), λ(n) = Σ_{k odd} k^{-n} = (1 − 2^{-n}) ζ(n) (GSL's zeta), is summed instead:
// it converges like (s/1)^j, 64 terms reach 1e-19.
struct Tail {
  double R, dR;
};
Tail tail_sums(double s) {
  const double eps = 1.0 - s;  // exact for s in [½, 1] (Sterbenz)
  if (eps == 0.0) return {0.25, 0.0};  // only ε R and ε² R' are used, both 0 here
  double T = 0.0, dT = 0.0;
  if (s <= 0.5) {
    double sj = 1.0, sj1 = 0.0;  // s^j and s^(j−1)
    for (int j = 0; j < 64; ++j) {
      const int n = 2 * j + 2;
      const double lambda = (1.0 - std::ldexp(1.0, -n)) * gsl_sf_zeta_int(n);
      T += sj * lambda;
      if (j > 0) dT += j * sj1 * lambda;
      sj1 = sj;
      sj *= s;
    }
  } else {
    // tan(π z/2) near its pole at z = 1 from the complement's cot, with 1 − z = ε/(1 + z) exact
    // to rounding (tan of the rounded π z/2 would be off by 1e-16 relative to 1 − z there)
    const double z = std::sqrt(s), tn = 1.0 / std::tan(0.5 * pi * eps / (1.0 + z)), sec2 = 1.0 + tn * tn;
    T = pi * tn / (4 * z);
    // dT/ds = (dT/dz)/(2z), dT/dz = (π/4)[(π/2) sec²(a)/z − tan(a)/z²]
    dT = (0.25 * pi * (0.5 * pi * sec2 / z - tn / (z * z))) / (2 * z);
  }
  return {T - 1.0 / eps, dT - 1.0 / (eps * eps)};
}

}  // namespace

std::vector<double> rms_front_coefficients(int K, double s) {
  check_s(s);
  require(K >= 1 && K <= 1000000, "harmonics", "must be in 1..1000000");
  std::vector<double> b(static_cast<std::size_t>(K));
  const double eps = 1.0 - s;
  double sum_sq = 0.0;
  for (int j = 0; j < K; ++j) {
    const double k = 2.0 * j + 1.0;
    b[static_cast<std::size_t>(j)] = j == 0 ? 1.0 : eps * k / (k * k - s);
    sum_sq += b[static_cast<std::size_t>(j)] * b[static_cast<std::size_t>(j)];
  }
  const double scale = std::sqrt(2.0 / sum_sq);  // ½Σb² = 1
  for (double& x : b) x *= scale;
  return b;
}

MomentPair rms_front_moments(int K, double s) {
  const std::vector<double> b = rms_front_coefficients(K, s);
  MomentPair out;
  for (std::size_t j = b.size(); j-- > 0;) {  // smallest terms first: a long tail is not lost to rounding
    const double r = b[j] / (2.0 * static_cast<double>(j) + 1.0);
    out.G_max += r;
    out.mean_G2 += 0.5 * r * r;
  }
  return out;
}

MomentPair rms_front_limit(double s) {
  check_s(s);
  const double eps = 1.0 - s;
  const Tail t = tail_sums(s);
  const double alpha2 = 2.0 / (1.0 + eps * eps * (t.R + s * t.dR));
  return {std::sqrt(alpha2) * (1.0 + eps * t.R), 0.5 * alpha2 * (1.0 + eps * eps * t.dR)};
}

}  // namespace quench
