#pragma once
// The unit-rms front of (G_max, ⟨G²⟩): which pairs (u, m) = (Σ b_k/k, ½Σ(b_k/k)²) a K-harmonic
// waveform of unit rms (½Σ b_k² = 1) can reach, and the one-parameter family that attains the
// best of them. Derivation (docs/certificates.md):
//
// Every moment objective (gmax, g2, stribeck_area, full_quench) gets better when u or m grows
// (for u > 0), so its optimum lies on the upper-right (Pareto) boundary of the reachable set.
// Maximising u + μ m (μ ≥ 0) on the sphere is a trust-region subproblem: stationarity
// c + μ D² b = λ b (c_k = 1/k, D = diag(1/k)) gives b_k ∝ k/(k² − s) with s = μ/λ, and the
// global maximiser is the one with λ ≥ μ·max D² = μ, i.e. s ∈ [0, 1]. Written with ε = 1 − s,
//   b_1 ∝ 1,   b_k ∝ ε k/(k² − s)  (k = 3, 5, …),
// it runs from the truncated square series (s = 0, the largest u) to the sine (s = 1, the largest
// m); u falls and m rises along it, and every Pareto point is on it, so the front is concave
// and has no gaps. The positivity constraint (assumption 5) is not part of this relaxation: the
// family's members are checked against it (tests/optimize/moment_front_test.cpp finds every member
// positive for K ≤ 128), so the relaxation's optimum is the constrained one.
//
// K → ∞: with T(s) = Σ_{k odd} 1/(k² − s) = π tan(π√s/2)/(4√s), the sums are
//   Σ_{k≥3} b̃_k/k = ε R,  Σ_{k≥3} (b̃_k/k)² = ε² R',  Σ_{k≥3} b̃_k² = ε² (R + s R'),
// with R = T − 1/ε; so the front's limit is closed-form (from the square wave's (π/2, π²/12)
// at s = 0 to the sine's (√2, 1) at s = 1).
#include <vector>

namespace quench {

/// A point of the (G_max, ⟨G²⟩) plane.
struct MomentPair {
  double G_max = 0.0;
  double mean_G2 = 0.0;
};

/// The front member at s ∈ [0, 1] with K harmonics (b_1, b_3, …), unit rms. Throws InputError
/// for s outside [0, 1] or K outside 1…10⁶.
std::vector<double> rms_front_coefficients(int K, double s);

/// Its moments, exactly the sums above (for K = 10⁶ in O(K)).
MomentPair rms_front_moments(int K, double s);

/// The K → ∞ limit of rms_front_moments, from T(s) (its Taylor series for s ≤ ½, its closed form
/// above); accurate to ~1e-15 relative for every s ∈ [0, 1] (tests/optimize/moment_front_test.cpp).
MomentPair rms_front_limit(double s);

}  // namespace quench
