#pragma once
// The report of [optimize] (optimize_report.cpp): what sections/optimize.cpp writes.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/reports.hpp"

namespace quench::app {

nlohmann::json optimize_inputs(const OptimizeSpec& spec);
nlohmann::json optimize_outputs(const OptimizeOutput& output);
/// optimize.csv, coefficients.csv, waveforms.csv, comparison.csv, robust.csv, optimize_verify.csv.
void optimize_csv(const OptimizeOutput& output, const SceneResults& results, std::vector<OutputFile>& files);
/// optimum_g.gp, optimize_convergence.gp, robust.gp, optimize_verify.gp.
void optimize_plots(const OptimizeOutput& output, const SceneResults& results, std::vector<PlotScript>& scripts);
std::string optimize_console(const OptimizeOutput& output, const SceneResults& results);

}  // namespace quench::app
