#include "app/plot_data.hpp"

#include <algorithm>

#include "app/csv_builder.hpp"
#include "app/output_detail.hpp"

namespace quench::app {

namespace {

constexpr std::size_t max_panels = 6;
static_assert(series_rows_per_run < plot_points_per_run, "the reduced series needs no plot copy");

bool series_too_long(const SceneResults& r) {
  // The reduced time_series.csv is already bounded (series_rows_per_run < plot_points_per_run).
  if (!r.scene.simulate->outputs.series || !r.scene.full_data) return false;
  for (std::size_t i : simulate_panel_runs(*r.simulate, true, false))
    if (r.simulate->runs[i].series.size() > plot_points_per_run) return true;
  return false;
}

bool poincare_too_long(const SceneResults& r) {
  // The reduced poincare.csv is already the bounded tail.
  if (!r.scene.simulate->outputs.poincare || !r.scene.full_data) return false;
  for (std::size_t i : simulate_panel_runs(*r.simulate, false, true))
    if (r.simulate->runs[i].poincare.size() > plot_points_per_run) return true;
  return false;
}

OutputFile plot_points_csv(const SceneResults& r, const std::string& name, bool series) {
  const double from = poincare_plot_from(*r.scene.simulate);
  Csv c("run,v0,waveform,D_T,t,x,v", data_digits(r.scene));
  for (std::size_t i : simulate_panel_runs(*r.simulate, series, !series)) {
    const SimRun& run = r.simulate->runs[i];
    const auto points = series ? decimate_min_max(run.series, plot_points_per_run)
                               : tail_points(run.poincare, from, plot_points_per_run);
    for (const auto& p : points)
      c.integer(static_cast<long long>(i)).num(run.v0).field(run_waveform(run)).num(run.D_T).num(p.t).num(p.x).num(p.y).end();
  }
  return {name, c.take()};
}

}  // namespace

std::vector<std::size_t> simulate_panel_runs(const SimulateOutput& out, bool need_series, bool need_poincare) {
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < out.runs.size(); ++i)
    if ((!need_series || !out.runs[i].series.empty()) && (!need_poincare || !out.runs[i].poincare.empty()))
      candidates.push_back(i);
  if (candidates.size() <= max_panels) return candidates;
  std::vector<std::size_t> pick;
  for (std::size_t k = 0; k < max_panels; ++k) pick.push_back(candidates[k * (candidates.size() - 1) / (max_panels - 1)]);
  return pick;
}

std::vector<SimPoint> decimate_min_max(const std::vector<SimPoint>& points, std::size_t max_points) {
  if (points.size() <= max_points) return points;
  const std::size_t buckets = std::max<std::size_t>(1, (max_points - 2) / 2);
  std::vector<std::size_t> keep{0, points.size() - 1};
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t lo = b * points.size() / buckets, hi = (b + 1) * points.size() / buckets;
    if (lo >= hi) continue;
    const auto [mn, mx] = std::minmax_element(points.begin() + static_cast<std::ptrdiff_t>(lo),
                                              points.begin() + static_cast<std::ptrdiff_t>(hi),
                                              [](const SimPoint& p, const SimPoint& q) { return p.x < q.x; });
    keep.push_back(static_cast<std::size_t>(mn - points.begin()));
    keep.push_back(static_cast<std::size_t>(mx - points.begin()));
  }
  std::sort(keep.begin(), keep.end());
  keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
  std::vector<SimPoint> out;
  out.reserve(keep.size());
  for (std::size_t k : keep) out.push_back(points[k]);
  return out;
}

double poincare_plot_from(const SimulateSpec& spec) { return (1.0 - spec.verdict.long_run.late_fraction) * spec.t_end; }

std::vector<SimPoint> tail_points(const std::vector<SimPoint>& points, double t_from, std::size_t max_points) {
  std::vector<SimPoint> tail;
  for (const auto& p : points)
    if (p.t >= t_from) tail.push_back(p);
  if (tail.size() <= max_points) return tail;
  std::vector<SimPoint> out;
  out.reserve(max_points);
  // Evenly strided, the last point kept (the state the run ended in).
  for (std::size_t k = 0; k < max_points; ++k) out.push_back(tail[tail.size() - 1 - k * (tail.size() - 1) / (max_points - 1)]);
  std::reverse(out.begin(), out.end());
  return out;
}

std::string series_plot_file(const SceneResults& r) { return series_too_long(r) ? "time_series_plot.csv" : "time_series.csv"; }
std::string poincare_plot_file(const SceneResults& r) { return poincare_too_long(r) ? "poincare_plot.csv" : "poincare.csv"; }

void simulate_plot_data_files(const SceneResults& r, std::vector<OutputFile>& files) {
  if (series_too_long(r)) files.push_back(plot_points_csv(r, "time_series_plot.csv", true));
  if (poincare_too_long(r)) files.push_back(plot_points_csv(r, "poincare_plot.csv", false));
}

}  // namespace quench::app
