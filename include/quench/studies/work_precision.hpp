#pragma once
// Work-precision data of the time integrator: final-state error against the independent
// reference (quench/simulate/reference.hpp) and run time, for each method and tolerance on three
// runs that bracket what the verifier meets (a dithered stick-slip run with short sticks, an
// undithered stick-slip cycle with long sticks, a square-wave run with jumps). Shared by
// `quench accuracy --only integrator` (the study integrator_work_precision) and
// bench/integrator_bench.cpp (its ratios at equal accuracy).
#include <string>
#include <vector>

#include "quench/simulate/simulate.hpp"

namespace quench::studies {

/// One run of the diagram: the model (its laws are static), the span and what it shows.
struct WorkPrecisionCase {
  std::string name;         ///< "fig11", "stribeck", "square"
  std::string description;  ///< one line for tables and plots
  SimulationModel model;
  double t_end = 0.0;
};
/// fig11: decreasing law, v0 = 1, triangle D_T = 8, R_T = 10, t ≤ 2000 (Fig. 11 of the paper);
/// stribeck: Stribeck law (v_m = 0.2), v0 = 0.05, no dither, t ≤ 400; square: the same with a
/// square wave D_T = 0.4, R_T = 10, t ≤ 200. All from rest, ζ = 0.005, F = 1.
std::vector<WorkPrecisionCase> work_precision_cases();

/// The baseline the integrator is compared with: GSL's rk8pd (Prince–Dormand 8(9)) with GSL's
/// standard error control at rel_tol, abs_tol = rel_tol/100, on the fig11 case only; a switch is
/// located by backing up to the step's start and bisecting the step size with single steps (the
/// way the paper's era did it), stick phases exact, their end by a scan and Brent.
struct BaselineRun {
  bool completed = true;  ///< false: GSL failed; `message` says where, final_state is where it stopped
  std::string message;
  SimState final_state;
  long steps = 0;  ///< evolve steps and bisection steps
};
BaselineRun gsl_rk8pd_fig11(double rel_tol, double t_end = 2000.0);

}  // namespace quench::studies
