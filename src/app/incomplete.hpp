#pragma once
// The parts of a scene's results that are not a complete answer (a run that stopped before its
// end time, a verdict or range built on one, a solver that did not converge), as notices for the
// console, result.json and the CLI's exit code, and as the short texts the reports print.
#include <string>

#include "app/run_scene.hpp"

namespace quench::app {

/// "4", "4, 4.5, 5" or "0 … 16" (more than four values: the first and the last), 5 digits.
std::string value_list_text(const std::vector<double>& values);

/// "33 of 33 runs stopped early (max_steps) at D_T = 0 … 16" for the sweep's grid points whose
/// run (growth = false) or growth-rate perturbation run (growth = true) stopped early; "" if none.
std::string stopped_grid_text(const SimSweep& sweep, bool growth);
/// One line per bisection that ended on a run stopped early: where, why, the bracket left.
std::vector<std::string> stopped_bisection_texts(const SimSweep& sweep);

/// The incomplete parts of [simulate] (runs stopped early, sweeps undecided there) and of its
/// Floquet outputs (orbits not found), and of [basin] (runs stopped before t_end).
void simulate_notices(const SceneResults& results, Notices& notices);
void floquet_notices(const SimulateOutput& output, Notices& notices);
void basin_notices(const SceneResults& results, Notices& notices);

}  // namespace quench::app
