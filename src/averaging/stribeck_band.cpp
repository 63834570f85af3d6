// The check of (32) behind the Stribeck closed forms: least D over the sign-changing region.
#include "quench/averaging/stribeck_band.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quench/core/error.hpp"
#include "quench/core/quadrature.hpp"

namespace quench {

namespace {

using std::numbers::pi;

/// D(a_T, τ) minimised over a_T in [lo, hi] at one τ: convex in a_T, so the clipped stationary
/// point a_T³ = c/(2b) is the minimiser.
struct BandPoint {
  double D = HUGE_VAL;
  double a_T = 0.0;
  double g = 0.0;
  double G = 0.0;
};

class BandDamping {
 public:
  BandDamping(const StribeckLaw& law, const Waveform& w, const SystemParams& s, double lo, double hi)
      : law_(law), w_(w), s_(s), lo_(lo), hi_(hi) {}

  BandPoint at(double tau) const {
    ++evaluations;
    BandPoint p;
    p.g = w_.g_half(tau);
    p.G = w_.H(tau) - w_.G_max();
    if (std::abs(p.G) <= 1e-14 * w_.G_max()) p.G = 0.0;  // rounding of H at τ = π/2, where G = 0 by symmetry
    const double c = 2.0 * law_.mu_s() / (pi * p.g);
    p.a_T = hi_;
    if (!(p.g > 0.0) || !std::isfinite(c)) return p;  // the jump term is unbounded: no instability here
    const double b = 3.0 * law_.a3() * (w_.mean_G2() + p.G * p.G);
    // b = 0 only for a flat law (μ_s = μ_m, so a1 = 0 too): D falls towards 2ζ as a_T grows.
    if (b > 0.0) p.a_T = std::clamp(std::cbrt(c / (2.0 * b)), lo_, hi_);
    const double jump = std::isinf(p.a_T) ? 0.0 : c / p.a_T;
    const double cubic = b > 0.0 ? b * p.a_T * p.a_T : 0.0;
    p.D = 2.0 * s_.zeta + s_.F * (jump + law_.a1() + cubic);
    return p;
  }
  mutable int evaluations = 0;

 private:
  const StribeckLaw& law_;
  const Waveform& w_;
  const SystemParams& s_;
  double lo_, hi_;
};

/// The smooth pieces of [0, π/2]: split at the waveform's breakpoints there.
std::vector<double> piece_ends(const Waveform& w) {
  std::vector<double> ends{0.0};
  for (double b : w.shape().breakpoints())
    if (b > 0.0 && b < 0.5 * pi) ends.push_back(b);
  ends.push_back(0.5 * pi);
  return ends;
}

}  // namespace

StribeckBandCheck stribeck_condition_32(const StribeckLaw& law, const Waveform& w, const SystemParams& s, double a_T_lo,
                                        double a_T_hi) {
  s.validate();
  require(std::isfinite(a_T_lo) && a_T_lo >= 0.0, "a_T_lo", "must be finite and >= 0");
  require(!std::isnan(a_T_hi) && a_T_hi > 0.0 && a_T_hi >= a_T_lo, "a_T_hi", "must be > 0 and >= a_T_lo (may be infinite)");
  const BandDamping damping(law, w, s, a_T_lo, a_T_hi);
  const std::vector<double> ends = piece_ends(w);
  // Scan budget: enough nodes per harmonic (K) for the fastest variation of g and G.
  const int harmonics = static_cast<int>(w.sine_coefficients().size());
  const double total = std::max(2048.0, 32.0 * harmonics);
  StribeckBandCheck out;
  out.a_T_lo = a_T_lo;
  out.a_T_hi = a_T_hi;
  Extremum best{0.5 * pi, HUGE_VAL};
  for (std::size_t i = 0; i + 1 < ends.size(); ++i) {
    const double len = ends[i + 1] - ends[i];
    if (!(len > 0.0)) continue;
    const int nodes = std::max(5, static_cast<int>(std::ceil(total * len / (0.5 * pi))) + 1);
    const Extremum e = find_extremum([&](double t) { return damping.at(t).D; }, ends[i], ends[i + 1], false, nodes);
    if (e.value < best.value) best = e;
  }
  const BandPoint p = damping.at(best.t);
  out.min_D = p.D;
  out.tau = best.t;
  out.a_T = p.a_T;
  out.g_tau = p.g;
  out.v = std::isinf(p.a_T) ? HUGE_VAL : std::max(0.0, -p.a_T * p.G);  // G ≤ 0 on [0, π/2]; no -0
  out.evaluations = damping.evaluations;
  return out;
}

std::string condition_32_failure_text(const StribeckBandCheck& c) {
  return "D = " + format_number(c.min_D, 4) + " < 0 at a_T = " + format_number(c.a_T, 4) + ", v0 = " + format_number(c.v, 4) +
         " (g(tau1) = " + format_number(c.g_tau, 4) + ")";
}

}  // namespace quench
