#pragma once
// The first down-crossing of a polynomial on [0, 1]: where the event finder looks for the slip
// velocity of a dense-output step reaching zero.
//
// Written by hand: GSL's gsl_poly_complex_solve finds all complex roots of a polynomial (costly
// and not robust for nearly double roots), and the question here is narrower — the smallest
// θ ∈ (0, 1] at which p, positive just before, reaches ≤ 0. Bernstein coefficients give it with
// a guarantee: p lies in the convex hull of its Bernstein coefficients, so an interval whose
// coefficients are all positive has no root, and one with a single sign variation has exactly
// one (Descartes' rule for the Bernstein basis). Other intervals are halved (de Casteljau) until
// one of these holds or the interval is shorter than the isolation tolerance; the root in a
// single-root interval is then refined by Brent on p itself to theta_tol. Isolation and
// refinement are separate so that a coarse requested accuracy never merges two crossings: a
// return to zero just after a start at p(0) = 0 is found at any theta_tol. No root of the
// polynomial is missed, however close to another root or to a double root; only a touch of zero
// narrower than the isolation tolerance with p > 0 on both sides (a graze at rounding level) is
// not reported.
#include <optional>
#include <span>

namespace quench {

/// p(θ) = Σ_k coeffs[k] θ^k, degree ≤ 31. Returns the smallest θ ∈ (0, 1] such that p(θ) ≤ 0
/// and p > 0 on an interval just left of θ, located to theta_tol (in (0, 1)); nullopt if there is
/// none. Crossings are isolated down to min(isolation_tol, theta_tol) (0 = theta_tol).
/// If p(0) ≤ 0 the search starts where p first becomes positive.
std::optional<double> first_down_crossing(std::span<const double> coeffs, double theta_tol, double isolation_tol = 0.0);

/// The smallest Bernstein coefficient of p on [0, 1]: a lower bound of p there (convex hull).
double lower_bound_on_unit_interval(std::span<const double> coeffs);

/// p(θ) by Horner's rule.
double polynomial_value(std::span<const double> coeffs, double theta);

}  // namespace quench
