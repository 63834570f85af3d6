#pragma once
// How much of the computed data the default results write. Long series and maps are written at
// the resolution their plot needs and with plot_digits significant digits, which keeps results/
// small (tests/results_size.sh); [scene] full_data = true or `run --full-data` writes every row
// in shortest round-trip form. Summaries (result.json, runs, intervals, thresholds, boundaries)
// are always complete.
#include <cstddef>

#include "app/scene_parse.hpp"

namespace quench::app {

/// Significant digits of the reduced files: a plot resolves ~1e-3 of its axis, and no quantity in
/// them is read back at more than 6 digits (tests and the guides' numbers read the summaries).
constexpr int plot_digits = 6;
/// Rows per run of the reduced time_series.csv: a min and a max per pixel column of a ~500-px
/// panel (fewer visibly thin out the solid band a fast oscillation draws); only the runs drawn as
/// panels are written.
constexpr std::size_t series_rows_per_run = 1000;
/// Points per curve of the reduced friction_curves.csv (the panels are ~360 px wide).
constexpr std::size_t curve_points = 201;
/// Cells per axis of the reduced map.csv (the plot draws the traced boundaries, not the cells).
constexpr std::size_t map_cells_per_axis = 20;

/// Digits for Csv: 0 = shortest round-trip (full data), else plot_digits.
inline int data_digits(const Scene& scene) { return scene.full_data ? 0 : plot_digits; }

/// The stride that keeps at most `max_count` of `count` grid points (1 when they fit).
inline std::size_t grid_stride(std::size_t count, std::size_t max_count) {
  return count <= max_count ? 1 : (count + max_count - 1) / max_count;
}

/// Whether point `i` of `count` is written at `stride`: every stride-th and the last (a curve's end).
inline bool keep_point(std::size_t i, std::size_t count, std::size_t stride) { return i % stride == 0 || i + 1 == count; }

}  // namespace quench::app
