#pragma once
// Report writers: they format a SceneResults, never recompute. Each format is one file:
// report_json.cpp, report_csv.cpp, report_plot.cpp, report_console.cpp; write_results.cpp puts
// them together into one atomic results directory.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/jobs.hpp"

namespace quench::app {

struct OutputFile {
  std::string name;     ///< file name inside the results directory
  std::string content;
};

// ---- JSON ----
/// The resolved scene, every default filled in (waveforms with moments when `infos` is given).
nlohmann::json inputs_json(const Scene& scene, const std::vector<WaveformInfo>& infos);
/// The whole result.json document: quench_version, scene_file, inputs, outputs.
nlohmann::json results_json(const SceneResults& results);

// ---- CSV ----
/// friction_curves.csv, map.csv, boundaries.csv, table.csv, series.csv, intervals.csv, points.csv,
/// optimize.csv, coefficients.csv, waveforms.csv, comparison.csv (only those whose section was computed).
std::vector<OutputFile> csv_files(const SceneResults& results);

// ---- gnuplot ----
struct PlotScript {
  std::string script_name;  ///< "map.gp"
  std::string image_name;   ///< "map.png" (the script writes it, relative to its directory)
  std::string content;
};
/// friction_curves.gp, map.gp, optimum_g.gp and optimize_convergence.gp when those sections were
/// computed; they read the CSVs above.
std::vector<PlotScript> plot_scripts(const SceneResults& results);
/// Full path of an executable named `name` on PATH, or "" when there is none.
std::filesystem::path find_on_path(const std::string& name);
/// Runs `gnuplot SCRIPT` in `directory`; returns "" on success, else what went wrong.
std::string run_gnuplot(const std::filesystem::path& gnuplot, const std::filesystem::path& directory,
                        const std::string& script_name);

// ---- console ----
/// A short human-readable summary of what was computed and the key numbers.
std::string console_summary(const SceneResults& results);
/// The friction curves as plain columns v, mu_bar, slope (for `quench friction`).
std::string friction_table(const SceneResults& results);

// ---- [simulate] pieces (report_simulate_*.cpp), used by the writers above ----
nlohmann::json simulate_inputs_json(const SimulateSpec& spec);
nlohmann::json simulate_json(const SceneResults& results);
void simulate_csv_files(const SceneResults& results, std::vector<OutputFile>& files);
void simulate_plot_scripts(const SceneResults& results, std::vector<PlotScript>& scripts);
std::string simulate_console(const SceneResults& results);
/// Names of the library's simulation enums (the library has no EnumNames for them).
std::string sim_status_name(SimStatus s);
std::string sim_phase_name(Phase p);
/// "sine", or "none" for an undithered run.
std::string run_waveform(const SimRun& run);

// ---- everything, atomically ----
struct WriteOptions {
  bool plots = true;  ///< run gnuplot (the .gp scripts are written either way)
};
struct WriteReport {
  std::filesystem::path directory;
  std::vector<std::string> files;  ///< names written
  std::vector<std::string> notes;  ///< e.g. "gnuplot not found: wrote data and .gp scripts, no images"
};
/// Writes result.json, the CSVs, the .gp scripts and (if gnuplot is available) the PNGs into
/// `directory`, all or nothing.
WriteReport write_results(const SceneResults& results, const std::filesystem::path& directory,
                          const WriteOptions& options = {});

/// Finite numbers as JSON numbers, anything else as null (result.json never holds NaN/Inf).
nlohmann::json json_number(double x);
/// Shortest round-trip text of a double for CSV files ("" for a non-finite value).
std::string csv_number(double x);
/// A gnuplot single-quoted string literal ('' escapes a quote, newlines become spaces).
std::string gnuplot_quote(const std::string& s);

}  // namespace quench::app
