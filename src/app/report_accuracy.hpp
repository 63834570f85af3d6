#pragma once
// Report of the accuracy-vs-time studies (accuracy.hpp): for each study <name>.csv, <name>.gp and
// <name>.png (log-log error against wall time, one curve per series, every point labelled with its
// setting, the default marked), and summary.md (a section per layer with a table per study).
// Files are staged and then renamed into the directory one by one, so each is complete or absent;
// files of other layers already there are kept, and summary.md keeps their sections.
#include <filesystem>
#include <string>
#include <vector>

#include "app/studies_names.hpp"

namespace quench::app {

/// Errors below this are drawn at it in the plots (log axes have no zero); the CSV keeps them.
inline constexpr double kAccuracyPlotFloor = 1e-17;

/// "evaluator" for "evaluator_panel_nodes": the layer a study belongs to (its name up to '_').
std::string accuracy_layer(const AccuracyStudy& study);
/// setting,series,value,error,seconds,note,label — one row per point (label: the setting as shown).
std::string accuracy_csv(const AccuracyStudy& study);
/// The gnuplot script drawing <name>.png from <name>.csv.
std::string accuracy_plot_script(const AccuracyStudy& study);
/// The Markdown section of one layer: per study its plot, knob, quantity, reference, default, a
/// table of every point (the default's rows marked) and the verdict.
/// `images` names the plots that exist (linked from the section).
std::string accuracy_layer_markdown(const std::string& layer, const std::vector<const AccuracyStudy*>& studies,
                                    const std::vector<std::string>& images);
/// summary.md: `existing` (may be empty) with the given layers' sections replaced or added.
std::string merge_accuracy_summary(const std::string& existing,
                                   const std::vector<std::pair<std::string, std::string>>& layer_sections);

struct AccuracyWriteOptions {
  bool plots = true;  ///< run gnuplot (the .gp scripts are written either way)
};
struct AccuracyWriteReport {
  std::filesystem::path directory;
  std::vector<std::string> files;  ///< names written
  std::vector<std::string> notes;  ///< e.g. "gnuplot not found: ..."
};
/// Writes every study's files and merges summary.md into `directory`.
AccuracyWriteReport write_accuracy_report(const std::vector<AccuracyStudy>& studies, const std::filesystem::path& directory,
                                          const AccuracyWriteOptions& options = {});

}  // namespace quench::app
