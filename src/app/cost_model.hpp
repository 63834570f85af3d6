#pragma once
// The constants and step counts behind a scene's cost estimate (cost_estimate.hpp), shared by the
// sections' estimates. Measured on the development machine (Release build; docs/guide/scenes.md,
// "Long runs"); rough by design (a factor of a few).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/cost_estimate.hpp"
#include "app/scene_parse.hpp"

namespace quench::app::cost_model {

inline constexpr double seconds_per_map_cell = 1.2e-6;    // D at one (a_T, v0), closed-form kernels
inline constexpr double seconds_per_boundary = 1.0e-4;    // unstable_v0 at one a_T
inline constexpr double seconds_per_harmonic2 = 1.4e-7;   // a K-harmonic waveform's moments (time ∝ K²)
inline constexpr double seconds_per_step = 2.0e-6;        // one integrator step with its observers
inline constexpr double seconds_per_bare_step = 0.4e-6;   // one step of a run that only reports its end
inline constexpr double seconds_per_basin_step = 0.5e-6;  // basin runs carry only the long-run observer
inline constexpr double steps_per_time_dithered = 5.5;    // per unit time and unit R_T (steps follow the dither)
inline constexpr double steps_per_time_undithered = 5.5;  // per unit time
inline constexpr double bytes_per_number = 13.0;          // shortest round-trip text and its comma
inline constexpr double bytes_per_label = 10.0;
inline constexpr double bytes_per_reduced_number = 9.0;  // plot_digits and its sign, point and comma

// One local solve of a moment objective (NLopt SLSQP or Ipopt on one exchange round's cuts) at
// K = 64; its time grows like K^2.5 between K = 16 and 128 (dense cut rows × coefficients,
// factorised per iteration, and fewer iterations than that suggests), plus a fixed set-up. Ipopt takes longer for a nonlinear objective (limited-memory Hessian).
inline constexpr double seconds_per_nlopt_solve_64 = 0.9;
inline constexpr double seconds_per_ipopt_linear_solve_64 = 1.5;
inline constexpr double seconds_per_ipopt_solve_64 = 6.0;
inline constexpr double seconds_per_solve_setup = 0.002;
inline constexpr double random_start_factor = 1.5;  // a solve from a random start takes more iterations
// A numerical objective's evaluation (required_strength, window_area): its boundary searches.
// The Stribeck law's D is closed-form; other laws' take quadrature, about five times as long.
inline constexpr double seconds_per_strength_search = 3e-4;  // required_strength, one belt speed
inline constexpr double seconds_per_window_node = 3e-5;      // window_area, one quadrature node
inline constexpr double quadrature_law_factor = 5.0;
inline constexpr double evaluations_per_solve = 40.0;        // a numerical objective's evaluations per solve:
inline constexpr double evaluations_per_harmonic = 12.0;     //   a fixed part and one ∝ K
// The averaging kernel by adaptive quadrature, one (a_T, v0) cell: at tolerances it can reach,
// and where it cannot (below ~1e-14 relative) it subdivides to its limit, ~7 times as long.
inline constexpr double seconds_per_quadrature_cell = 2.5e-6;
inline constexpr double quadrature_limit_factor = 7.0;
// One Floquet orbit search of a [simulate] run (Newton on the stroboscopic map with the
// variational equations), and the bisection of every stability edge it brackets.
inline constexpr double seconds_per_floquet_search = 0.5e-3;

inline std::string count_text(double n) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f", n);
  return buf;
}

// Steps per unit time at the integrator's tolerance, relative to DOP853 at its default 1e-10
// (the figures above): h ∝ rel_tol^(1/(q+1)) with q the error estimate's order (5 for DOP853,
// 4 for DOPRI5, which takes 1.6 times DOP853's steps at 1e-10 on the Fig. 11 run).
// The Taylor method's steps hardly depend on the tolerance (its order grows with it): 41k on the
// Fig. 11 run at rel_tol 1e-10 against DOP853's 114k, at about the same time a step.
inline double tolerance_factor(const IntegratorOptions& o) {
  const double ratio = 1e-10 / o.rel_tol;
  switch (o.method) {
    case IntegrationMethod::dopri5: return 1.6 * std::pow(ratio, 0.2);
    case IntegrationMethod::taylor: return 0.36 * std::pow(ratio, 0.04);
    case IntegrationMethod::dop853: break;
  }
  return std::pow(ratio, 1.0 / 6.0);
}

inline double steps_per_time(double R_T, const IntegratorOptions& o) {
  return (R_T > 0.0 ? steps_per_time_dithered * R_T : steps_per_time_undithered) * tolerance_factor(o);
}

/// Steps of one simulated run of length t (R_T = 0: undithered). Not capped by max_steps: a run
/// that needs more than its default is refused before it starts (studies/scene.cpp), and one that
/// a lowered max_steps cuts short is estimated at the length it was asked for.
inline double run_steps(double t, double R_T, const IntegratorOptions& integrator) {
  return t * steps_per_time(R_T, integrator);
}

/// A simulated-boundary study ([verify], [optimize.verify]): per (waveform, v0, R_T) the scan
/// nodes, then about log2(range / tol) bisection runs per end.
inline void convergence_cost(const std::string& name, const ConvergenceSpec& c, double waveforms, unsigned threads,
                             CostEstimate& out) {
  const double searches = waveforms * static_cast<double>(c.v0.size());
  const double bisection = 2.0 * std::log2(std::max(2.0, (c.a_T_range[1] - c.a_T_range[0]) / c.a_T_tol));
  double steps = 0.0;
  for (double R_T : c.R_T) steps += searches * (c.scan_points + bisection) * run_steps(c.growth.duration, R_T, c.growth.integrator);
  out.parts.push_back({name + ": " + count_text(searches * static_cast<double>(c.R_T.size())) + " boundary searches",
                       steps * seconds_per_step / threads, 0.0, ""});
}

/// The built-in laws' D has closed-form or structured kernels; any other law's is quadrature.
inline bool structured_law(const Scene& scene) { return scene.friction.law == "stribeck" || scene.friction.law == "decreasing"; }
/// Boundary searches cost this much more under a law whose D is not closed-form (all but Stribeck's).
inline double boundary_law_factor(const Scene& scene) { return scene.friction.law == "stribeck" ? 1.0 : quadrature_law_factor; }

/// Wall time of one local solve at K for an objective; numerical objectives add their evaluations.
inline double solve_seconds(const OptimizerOptions& o, int K, double evaluation_seconds) {
  const double growth = std::pow(K / 64.0, 2.5);
  double per_64 = seconds_per_nlopt_solve_64;
  if (o.solver == SolverKind::ipopt)
    per_64 = o.objective == ObjectiveKind::gmax ? seconds_per_ipopt_linear_solve_64 : seconds_per_ipopt_solve_64;
  return seconds_per_solve_setup + per_64 * growth + (evaluations_per_solve + evaluations_per_harmonic * K) * evaluation_seconds;
}

/// Wall time of one optimisation (optimize_waveform) at K: its multistart's starts in the first
/// exchange round, then the later rounds' warm-started refinements, about a third of a solve.
inline double optimisation_seconds(const OptimizerOptions& o, int K, double evaluation_seconds) {
  const double starts = o.solver == SolverKind::nlopt && o.algorithm == NloptAlgorithm::multistart ? o.starts : 1.0;
  return (starts + 0.3) * solve_seconds(o, K, evaluation_seconds);
}

/// Averaging's cost per map cell by the quadrature kernel at relative tolerance rel_tol.
inline double quadrature_cell_seconds(double rel_tol) {
  const double beyond = std::clamp(std::log10(1e-13 / rel_tol) / 2.0, 0.0, 1.0);  // 0 at 1e-13, 1 from 1e-15
  return seconds_per_quadrature_cell * std::pow(quadrature_limit_factor, beyond);
}

}  // namespace quench::app::cost_model
