#pragma once
// Shared machinery of the accuracy studies (accuracy.hpp): wall-time measurement and verdicts
// computed from a study's own points (where each curve reaches its floor, where the default sits).
#include <functional>
#include <string>
#include <vector>

#include "quench/studies/accuracy.hpp"

namespace quench::studies {

/// Best-of-repeats wall time of one call of `f` (std::chrono::steady_clock). Calls that take less
/// than `min_batch` seconds are repeated in batches of that length at least, and the time of a
/// batch is divided by its calls; the best of `repeats` batches is kept. A call slower than 0.3 s
/// is measured twice, one slower than 2 s once (the first call counts as a measurement).
struct Timing {
  double seconds = 0.0;  ///< per call, > 0
  int calls = 1;         ///< calls per batch
  int repeats = 1;       ///< batches measured
  std::string text() const;  ///< "best of 3 x 120 calls"
};
Timing time_best(const std::function<void()>& f, int repeats = 3, double min_batch = 2e-3);

/// Short number text for verdicts and tables: `digits` significant digits.
std::string short_number(double x, int digits = 2);
/// The label of a point: its own label, or its setting as a short number.
std::string point_label(const AccuracyPoint& p);

/// One series of a study ordered from loosest to tightest setting (by `study.tighter`; in the
/// order given when 0), with its floor, its bend and its default.
struct SeriesTrend {
  std::string series;
  std::vector<const AccuracyPoint*> points;  ///< loose → tight
  double floor = 0.0;                        ///< smallest error of the series
  double level = 0.0;                        ///< max(floor, noise, 1e-17): what "at the floor" is measured against
  const AccuracyPoint* bend = nullptr;       ///< first point within `factor` × level
  const AccuracyPoint* default_point = nullptr;  ///< the point at study.default_setting, if any
  std::size_t bend_index = 0, default_index = 0;
};
/// `noise`: errors below it count as the floor (e.g. the reference's own accuracy or rounding).
SeriesTrend series_trend(const AccuracyStudy& study, const std::string& series, double factor = 10.0, double noise = 0.0);
/// Series names in order of first appearance.
std::vector<std::string> study_series(const AccuracyStudy& study);

/// A sentence on one series computed from its points: from where the error falls, the floor and
/// where the curve reaches it (within 10×), and the default's place and cost relative to the bend.
/// `floor_meaning`, when given, says what the floor is (e.g. "the reference's own accuracy, 3e-16");
/// errors below `noise` count as being at the floor.
std::string trend_sentence(const AccuracyStudy& study, const std::string& series, const std::string& floor_meaning = "",
                           double noise = 0.0);

/// Least-squares slope of log(error) against log(setting) over the points of `series` with
/// setting ≥ `from` and error > 0 (NaN with fewer than two such points).
double log_log_slope(const AccuracyStudy& study, const std::string& series, double from);

/// A study of the same knob, settings and direction as `base` that measures another quantity:
/// its own name, title, quantity and reference (an empty reference keeps base's). No points.
AccuracyStudy retitled(const AccuracyStudy& base, std::string name, std::string title, std::string quantity,
                       std::string reference = "");

/// The verdict of a study: a trend sentence per series (trend_sentence) and then `extra`.
void finish_study(AccuracyStudy& study, const std::vector<std::string>& extra, const std::string& floor_meaning = "");

/// What one work item of a study computes: its points, and remarks for the study's verdict
/// (e.g. which runs stopped early).
struct StudyItem {
  std::vector<AccuracyPoint> points;
  std::vector<std::string> remarks;
};
/// Items 0 … n−1 of a study, item i from f(i), returned in item order: spread over the MPI ranks
/// when quench runs under mpirun (distributed.hpp), else in this process; one item at a time per
/// process either way, since the items time themselves. Progress bar `study` as they finish.
std::vector<StudyItem> study_items(std::size_t n, const std::function<StudyItem(std::size_t)>& f,
                                   const RunContext& ctx, const std::string& study);

/// Appends every item's points to `study` and returns the items' remarks, in item order.
std::vector<std::string> collect_items(const std::vector<StudyItem>& items, AccuracyStudy& study);

/// Reports (done, total) of `study` to ctx's progress, after checking ctx's stop.
inline void report_progress(const RunContext& ctx, const std::string& study, std::size_t done, std::size_t total) {
  ctx.progress_for(study)(done, total);
}

}  // namespace quench::studies
