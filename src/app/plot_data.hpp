#pragma once
// What the [simulate] plots draw, kept small so gnuplot's time stays bounded however long the run:
// the runs shown as panels, a min/max decimation of long histories, and the Poincaré section's
// tail (the transient skipped, as the long-run classifier skips it). With full data
// (output_detail.hpp) time_series.csv and poincare.csv hold every point and the plots read
// *_plot.csv copies when those are larger; by default time_series.csv is itself bounded.
#include <cstddef>
#include <string>
#include <vector>

#include "app/reports.hpp"

namespace quench::app {

/// Points per run beyond which a plot reads a reduced copy of the data.
constexpr std::size_t plot_points_per_run = 4000;

/// The runs drawn as panels (at most six, evenly spread over the list), with a series and/or
/// Poincaré points as asked.
std::vector<std::size_t> simulate_panel_runs(const SimulateOutput& out, bool need_series, bool need_poincare);
/// At most `max_points` of `points` (max_points >= 2) in time order that draw the same line: in
/// each of max_points/2 equal runs of points, its lowest and highest x, plus the first and last.
std::vector<SimPoint> decimate_min_max(const std::vector<SimPoint>& points, std::size_t max_points);
/// The time the Poincaré plot starts: the long-run classifier's tail, (1 - late_fraction) t_end.
double poincare_plot_from(const SimulateSpec& spec);
/// The points of `points` with t >= t_from, at most `max_points` of them, evenly strided.
std::vector<SimPoint> tail_points(const std::vector<SimPoint>& points, double t_from, std::size_t max_points);
/// The files the displacement and Poincaré plots read ("time_series.csv" or "time_series_plot.csv",
/// "poincare.csv" or "poincare_plot.csv").
std::string series_plot_file(const SceneResults& r);
std::string poincare_plot_file(const SceneResults& r);
/// time_series_plot.csv and poincare_plot.csv when the plots read them (same columns as the full files).
void simulate_plot_data_files(const SceneResults& r, std::vector<OutputFile>& files);

}  // namespace quench::app
