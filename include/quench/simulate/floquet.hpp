#pragma once
// Linear stability of the periodic orbit that a T-periodic dither forces, without fitting.
//
// With tangential dither of frequency R_T the forcing has period T = 2π/R_T. The stroboscopic map
// P: (x, x')(t0) ↦ (x, x')(t0 + T) has the forced periodic orbit as a fixed point; "steady sliding"
// of averaging is that orbit. It is found by damped Newton on P(z) − z = 0, started from
// averaging's equilibrium (Z̄ = F μ̄(v0), x' = a_T G(R_T t0)), with the Jacobian M − I, where the
// monodromy matrix M = ∂P/∂z comes from the variational equations integrated with the trajectory
// and the saltation matrices of its events (simulate.hpp, VariationalSummary). The eigenvalues of
// M are the Floquet multipliers: the orbit is linearly stable when both lie inside the unit
// circle. This holds for perturbations of any size down to zero, on orbits that stick or reverse
// as well as on sliding ones, and needs no growth-rate fit.
//
// Checks (tests/simulate/floquet_test.cpp): M against central differences of P; a linear law against the
// matrix exponential; on sliding orbits det M against Liouville's formula exp(∫ tr J dt) with
// tr J = −(2ζ + F μ'(v_r)); ln|λ|/T → −D/2 of averaging as R_T grows.
//
// Grazing: as a sliding orbit's smallest slip velocity falls to zero, the orbit touches v_r = 0
// once per period and the saltation matrix of the next event is unbounded; past it the orbit
// sticks (or reverses) every period. `min_slip` reports how far a sliding orbit is from grazing.
#include <array>
#include <complex>
#include <string>

#include "quench/simulate/simulate.hpp"
#include "quench/core/vocabulary.hpp"

namespace quench {

enum class OrbitKind {
  sliding,    ///< v_r keeps one sign all period (steady sliding in the slow sense)
  reversing,  ///< v_r changes sign, never sticks
  sticking,   ///< sticks at least once per period (a dither-locked stick-slip orbit)
};
template <>
struct EnumNames<OrbitKind> {
  static constexpr std::array<std::pair<OrbitKind, std::string_view>, 3> table{
      {{OrbitKind::sliding, "sliding"}, {OrbitKind::reversing, "reversing"}, {OrbitKind::sticking, "sticking"}}};
};

/// How the Newton search for the periodic orbit ended (FloquetResult::termination).
enum class FloquetTermination {
  converged,           ///< |P(z) − z| ≤ tolerance·(1 + |z|)
  no_convergence,      ///< Newton's iteration bound hit, M − I singular, or no damped step reduced the residual
  integration_failed,  ///< a run of the map failed (its message says why, e.g. a grazing reversal)
};
template <>
struct EnumNames<FloquetTermination> {
  static constexpr std::array<std::pair<FloquetTermination, std::string_view>, 3> table{
      {{FloquetTermination::converged, "converged"},
       {FloquetTermination::no_convergence, "no_convergence"},
       {FloquetTermination::integration_failed, "integration_failed"}}};
};

struct FloquetOptions {
  /// Dither phase of the section, R_T t0 in [0, 2π): where the stroboscopic map samples the orbit.
  double section_phase = 0.0;
  int max_iterations = 40;   ///< Newton iterations, 1 … 1000
  double tolerance = 1e-11;  ///< fixed point: |P(z) − z|∞ ≤ tolerance·(1 + |z|∞), in (0, 1e-3]
  /// Integrator of the map (variational forced on, energy_balance off). Its rel_tol bounds the
  /// multipliers' accuracy: ~10·rel_tol relative for sliding orbits (accuracy study).
  IntegratorOptions integrator{};
  void validate() const;  ///< throws InputError
};

/// The stroboscopic map once: the state after one period from z at t0, with Φ = ∂P/∂z.
struct MapStep {
  SimulationSummary summary;  ///< its variational member holds M
  std::array<double, 2> z1{};
};

/// The periodic orbit, its multipliers and how the search ended (the Summary contract of
/// quench/core/summary.hpp).
struct FloquetResult {
  FloquetTermination termination = FloquetTermination::no_convergence;
  std::string message;  ///< what happened: the residual reached, or why Newton stopped
  double period = 0.0;                  ///< T = 2π/R_T
  double t0 = 0.0;                      ///< section time
  std::array<double, 2> orbit{};        ///< (x, x') on the section
  std::array<double, 4> monodromy{1, 0, 0, 1};  ///< M, row-major
  std::array<std::complex<double>, 2> multipliers{};  ///< eigenvalues of M, |λ0| ≥ |λ1|
  double spectral_radius = 0.0;         ///< max |λ|
  /// ln(max |λ|)/T, the growth rate to compare with averaging's −D/2; absent when max |λ| = 0.
  std::optional<double> growth_rate;
  bool stable = false;                  ///< max |λ| < 1
  OrbitKind kind = OrbitKind::sliding;
  long sticks = 0, reversals = 0, unsticks = 0;  ///< events per period on the orbit
  /// Smallest |v_r| over the period (sliding orbits; 0 otherwise), sampled at 9 points of every
  /// dense-output step: the distance to grazing.
  double min_slip = 0.0;
  double det = 0.0;                     ///< det M
  double liouville = 0.0;               ///< exp(∫ tr J dt): equals det M on a sliding orbit
  int iterations = 0;
  double residual = 0.0;                ///< |P(z) − z|∞ at the answer
  bool converged() const { return termination == FloquetTermination::converged; }
  /// "floquet: <termination> — <message>; iterations, residual".
  std::string brief_report() const;
};

/// P once from z = (x, x') at t0 (the model needs tangential dither: its frequency sets T; its
/// amplitude may be 0). Normal dither must share the period (R_N an integer multiple of R_T).
/// `observer`, when given, sees the period's segments and events.
MapStep stroboscopic_map(const SimulationModel& model, double t0, const std::array<double, 2>& z,
                         const IntegratorOptions& options, SimObserver* observer = nullptr);

/// The forced periodic orbit and its Floquet multipliers, Newton started from averaging's
/// equilibrium `slow_equilibrium` = Z̄ = F μ̄(v0) (or from `start` when given).
FloquetResult floquet_stability(const SimulationModel& model, double slow_equilibrium,
                                const FloquetOptions& options = {},
                                const std::optional<std::array<double, 2>>& start = std::nullopt);

}  // namespace quench
