#pragma once
// Every tolerance the tests use, named once, with where it comes from.
namespace quench::test {

/// Closed forms and structured kernels vs the general adaptive quadrature: the evaluator's stated accuracy.
inline constexpr double closed_form_rel = 1e-10;
/// Exact identities evaluated in floating point (a few ulps of accumulated rounding).
inline constexpr double exact_rel = 1e-13;
/// Central finite difference of μ̄ with step h ~ 1e-5·v_m: truncation O(h²) + rounding eps/h.
inline constexpr double finite_difference_rel = 1e-7;
/// Stability boundaries located by Brent (x tolerance 1e-13 relative) vs closed forms.
inline constexpr double boundary_rel = 1e-9;
/// Area by adaptive quadrature of unstable lengths (area_rel_tol = 1e-7) vs closed form.
inline constexpr double area_rel = 1e-6;
/// Table 2 printed to 4 decimals: compare to 5e-5.
inline constexpr double table_abs = 5e-5;
/// Monodromy entries vs central differences of the stroboscopic map (h = 1e-6, map at rel_tol
/// 1e-13): truncation h²·|P'''| ~ 1e-12 plus rounding 1e-13/h = 1e-7 of the O(1) entries.
inline constexpr double floquet_fd = 1e-6;
/// A limit-cycle amplitude from first-order averaging (a Rayleigh oscillator) vs simulation: the
/// neglected terms are O(|D|) relative, |D| = 0.07 at the Stribeck point used.
inline constexpr double averaging_amplitude_rel = 0.1;
/// The envelope ratio of two windows of a decaying oscillation vs exp(−σ Δt): the extremes that
/// set a window's range sit up to half a cycle apart, an O(σπ) = 1% effect at σ = 0.003; twice that.
inline constexpr double envelope_ratio_rel = 0.02;
/// Final states of one long stick-slip run (Fig. 11, t = 2000, ~10⁵ steps) that must agree: the
/// motion contracts (|Φ| ~ 1e-48 over the run), so only the integrators' own errors separate them;
/// ten times the 1e-12 spread the compensated run time leaves (the uncompensated t drifted 3e-10).
inline constexpr double long_run_final_abs = 2e-11;

/// The reference integrator (reference.hpp) in long double against itself in __float128: the
/// final state and every event time (the bound the brief set; measured ≤ 1e-16 on every run tested).
inline constexpr double reference_self_abs = 1e-14;
/// The reference's final state against a closed form evaluated in long double: ten units of double
/// rounding (the reference reports doubles) of max(1, |value|).
inline constexpr double reference_closed_form_abs = 10 * 2.220446049250313e-16;
/// A stick's end by the reference against its closed form: its time (a double-double) and x, far
/// below one ulp of a double at t ≈ 8 (1.8e-15), so the reference's time is resolved beyond double.
inline constexpr double reference_stick_abs = 1e-16;

/// simulate() (DOP853 and Taylor, rel_tol 1e-13) against the reference on the Fig. 11 run at
/// t = 2000 (measured 9e-16 and 7e-15; 1.4e-11 when the forcing's phase drifted from the clock).
inline constexpr double fig11_vs_reference_abs = 5e-14;
/// Its event times against the reference: one ulp of t at t ≈ 2000 (2.3e-13; quench's times are
/// doubles), measured 1.2e-13 worst (5e-12 with the drift).
inline constexpr double fig11_event_vs_reference_abs = 2.3e-13;
/// simulate() (rel_tol 1e-13) against the reference on runs of 60–400 time units (measured
/// 1e-15 … 1e-14): ten times the largest.
inline constexpr double short_run_vs_reference_abs = 1e-13;

/// The integrators' inlined friction forces against FrictionLaw's expressions: 32 units of
/// double rounding (2^-52) of the law's scale; folding a direction's constants into the exponent
/// moves exp's argument by a few ulps, which exp multiplies by |argument| (≤ 21 in the test).
inline constexpr double inlined_law_rel = 32 * 2.220446049250313e-16;
/// Runs with the inlined laws against the virtual path, 60 time units: rounding-level changes of
/// the force, carried along the run (measured 1e-15 … 1e-14).
inline constexpr double inlined_run_rel = 1e-12;

}  // namespace quench::test
