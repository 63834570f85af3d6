#pragma once
// Report writers: they format a SceneResults, never recompute. Each format is one file:
// report_json.cpp, report_csv.cpp, report_plot.cpp, report_console.cpp; write_results.cpp puts
// them together into one atomic results directory.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/run_scene.hpp"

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
/// optimize.csv, coefficients.csv, waveforms.csv, comparison.csv, optimize_verify.csv, the
/// [simulate] files and verify.csv (only those whose section was computed).
std::vector<OutputFile> csv_files(const SceneResults& results);

// ---- gnuplot ----
struct PlotScript {
  std::string script_name;  ///< "map.gp"
  std::string image_name;   ///< "map.png" (the script writes it, relative to its directory)
  std::string content;
};
/// friction_curves.gp, map.gp, optimum_g.gp, optimize_convergence.gp, optimize_verify.gp, the
/// [simulate] scripts and verify.gp when those sections were computed; they read the CSVs above.
std::vector<PlotScript> plot_scripts(const SceneResults& results);
/// Full path of an executable named `name` on PATH, or "" when there is none.
std::filesystem::path find_on_path(const std::string& name);
/// Runs `gnuplot SCRIPT` in `directory`; returns "" on success, else what went wrong in one line
/// (gnuplot's first error line); `log`, when given, receives all gnuplot printed. On an interrupt
/// it stops gnuplot and throws Interrupted.
std::string run_gnuplot(const std::filesystem::path& gnuplot, const std::filesystem::path& directory,
                        const std::string& script_name, std::string* log = nullptr);
/// run_gnuplot, then checks that IMAGE exists and is not empty; on any failure removes whatever
/// image was written (a broken plot is never kept) and returns the one-line reason; else shrink_png.
std::string make_plot(const std::filesystem::path& gnuplot, const std::filesystem::path& directory,
                      const std::string& script_name, const std::string& image_name, std::string* log = nullptr);

/// Re-encodes IMAGE (in `directory`) with pngquant's 256-colour palette when pngquant is on PATH;
/// leaves it untouched otherwise or when that fails.
void shrink_png(const std::filesystem::path& directory, const std::string& image_name);

// ---- console ----
/// A short human-readable summary of what was computed and the key numbers.
std::string console_summary(const SceneResults& results);
/// The warnings and incomplete parts, one line each (empty when there are none).
std::string notices_console(const Notices& notices);
/// The friction curves as plain columns v, mu_bar, slope (for `quench friction`).
std::string friction_table(const SceneResults& results);

// ---- [simulate] pieces (report_simulate_*.cpp), used by the writers above ----
nlohmann::json simulate_inputs_json(const SimulateSpec& spec);
nlohmann::json simulate_json(const SceneResults& results);
void simulate_csv_files(const SceneResults& results, std::vector<OutputFile>& files);
void simulate_plot_scripts(const SceneResults& results, std::vector<PlotScript>& scripts);
std::string simulate_console(const SceneResults& results);
/// [simulate.outputs] floquet pieces (report_floquet.cpp), called by the [simulate] ones.
void floquet_csv_files(const SceneResults& results, std::vector<OutputFile>& files);
nlohmann::json floquet_json(const SceneResults& results);
void floquet_plot_scripts(const SceneResults& results, std::vector<PlotScript>& scripts);
std::string floquet_console(const SceneResults& results);
/// "sine", or "none" for an undithered run.
std::string run_waveform(const SimRun& run);

// ---- [verify] and [optimize.verify] pieces (report_verify.cpp): one convergence study, two places ----
/// The resolved section; `top_level` = [verify] (waveform labels) else [optimize.verify] (references).
nlohmann::json convergence_inputs_json(const ConvergenceSpec& spec, bool top_level);
/// Points, ends with their errors and observed orders, and the name of the CSV file.
nlohmann::json convergence_json(const ConvergenceOutput& out, const std::string& csv_name);
/// waveform,v0,R_T,interval,sim_lo,sim_hi,avg_lo,avg_hi,error_lo,error_hi,sim_lo_uncertainty,
/// sim_hi_uncertainty,seconds: a row per averaging interval (with its matched simulated one), a
/// row per unmatched simulated interval, one empty row for a point with neither.
OutputFile convergence_csv(const ConvergenceOutput& out, const std::string& csv_name);
/// `stem`.gp drawing |simulated − averaging| against R_T (log-log) from `stem`.csv, with a
/// reference slope −2; nothing when no end has a nonzero error.
void convergence_plot(const SceneResults& r, const ConvergenceOutput& out, const std::string& stem,
                      const std::string& title, std::vector<PlotScript>& scripts);
/// Console lines: each point's intervals, then each end's errors and order.
std::string convergence_console(const ConvergenceOutput& out, const std::string& heading);
/// Marks the searches with growth-rate runs stopped early (`section`: "verify" or "optimize.verify").
void convergence_incomplete(const ConvergenceOutput& out, const std::string& section, Notices& notices);
/// The integrator options as result.json shows them (also [simulate]'s).
nlohmann::json integrator_json(const IntegratorOptions& options);
/// A long-run verdict (long_run.hpp) with what it saw, and the classifier's options, as
/// result.json shows them ([simulate] and [basin]).
nlohmann::json long_run_json(const LongRun& verdict);
nlohmann::json long_run_options_json(const LongRunOptions& options);

/// The first lines of every gnuplot script: what it draws, the scene, the data it reads, PNG output.
std::string gnuplot_header(const SceneResults& r, const std::string& what, const std::string& data, const std::string& image,
                           int width, int height);

// ---- [basin] pieces (report_basin.cpp) ----
nlohmann::json basin_inputs_json(const BasinSpec& spec);
nlohmann::json basin_json(const SceneResults& results);
/// basin.csv (one row per initial condition) and basin_sweep.csv (one row per swept value).
void basin_csv_files(const SceneResults& results, std::vector<OutputFile>& files);
/// basin.gp (initial conditions coloured by long-run state) and basin_sweep.gp (fraction reached
/// against the swept parameter, with standard-error bars).
void basin_plot_scripts(const SceneResults& results, std::vector<PlotScript>& scripts);
std::string basin_console(const SceneResults& results);

// ---- [optimize.robust] pieces (report_robust.cpp) ----
nlohmann::json robust_inputs_json(const RobustSpec& spec);
nlohmann::json robust_json(const OptimizeOutput& output);
/// robust.csv: every scenario's objective at the nominal and the robust optimum, per K.
void robust_csv_file(const OptimizeOutput& output, std::vector<OutputFile>& files);
/// robust.gp: both optima across the scenarios at the largest K (needs output.robust non-empty).
PlotScript robust_plot_script(const SceneResults& results);
std::string robust_console(const OptimizeOutput& output);

// ---- [pareto] pieces (report_pareto.cpp) ----
nlohmann::json pareto_inputs_json(const ParetoSpec& spec);
nlohmann::json pareto_json(const ParetoOutput& output);
/// pareto.csv (one row per front point), pareto_coefficients.csv (each point's b), pareto_marks.csv
/// (shapes, optima, limits) and pareto_limit.csv (the K -> infinity front, when it exists).
/// `digits`: data_digits(scene) for pareto_coefficients.csv (the front points stay exact in pareto.csv).
void pareto_csv_files(const ParetoOutput& output, int digits, std::vector<OutputFile>& files);
/// pareto_front.gp, pareto_tradeoff.gp and (with optima and limits) pareto_approach.gp.
void pareto_plot_scripts(const SceneResults& results, std::vector<PlotScript>& scripts);
std::string pareto_console(const SceneResults& results);

// ---- everything, atomically ----
struct WriteOptions {
  bool plots = true;  ///< run gnuplot (the .gp scripts are written either way)
};
struct WriteReport {
  std::filesystem::path directory;
  std::vector<std::string> files;  ///< names written
  std::vector<std::string> notes;  ///< e.g. "gnuplot not found: wrote data and .gp scripts, no images"
  Notices notices;                 ///< plots that failed (incomplete, keyed by image name); also in result.json
};
/// Writes result.json, the CSVs, the .gp scripts and (if gnuplot is available) the PNGs into
/// `directory`, all or nothing; replaces only the files quench wrote there before
/// (results_folder.hpp), removes stale staging folders of killed runs of this scene, and refuses
/// (std::runtime_error) when `directory` exists and is not a folder; `progress` draws bars for
/// writing the files (by bytes) and for running gnuplot (by plot).
WriteReport write_results(const SceneResults& results, const std::filesystem::path& directory,
                          const WriteOptions& options = {}, const ProgressFactory& progress = {});

/// Finite numbers as JSON numbers, anything else as null (result.json never holds NaN/Inf).
nlohmann::json json_number(double x);
/// A list of numbers, and a list of intervals as [lo, hi] pairs, through json_number.
nlohmann::json json_numbers(const std::vector<double>& v);
nlohmann::json json_intervals(const std::vector<Interval>& v);
/// Console text: %.{precision}g, "-" for a non-finite value.
std::string text_number(double x, int precision);
/// `s` left-aligned in `width` columns (at least one space after it).
std::string pad(const std::string& s, std::size_t width);
/// "[lo, hi] U [lo, hi]" with text_number(·, precision), or "none".
std::string intervals_text(const std::vector<Interval>& v, int precision);
/// Shortest round-trip text of a double for CSV files ("" for a non-finite value); with
/// `digits` > 0, rounded to that many significant digits instead.
std::string csv_number(double x, int digits = 0);
/// Console number texts: printf's %.{p}f, %.{p}g and %.{p}e (the last "-" when not finite).
std::string fixed_text(int precision, double x);
std::string general_text(int precision, double x);
std::string sci_text(int precision, double x);
/// Column width of the waveform labels in the console summary.
std::size_t label_width(const SceneResults& results);
/// [lo, hi] and a waveform's moments as result.json shows them.
nlohmann::json json_range(const Range& r);
nlohmann::json moments_json(const WaveformMoments& m);
/// A failed (32) check: holds = false, the least D and where (a_T, v0, g(tau1)).
nlohmann::json condition_32_json(const StribeckBandCheck& c);
/// A value or its absence: key = number, or key = null with key_reason.
void put_maybe(nlohmann::json& j, const std::string& key, const MaybeValue& m);
/// The scene's title, or its name when it has none (plot titles).
std::string scene_title(const SceneResults& r);
/// A gnuplot single-quoted string literal ('' escapes a quote, newlines become spaces).
std::string gnuplot_quote(const std::string& s);

}  // namespace quench::app
