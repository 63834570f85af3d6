#pragma once
// run_scene: the one place that runs a scene. It computes exactly the output sections the scene has
// through the studies layer's jobs (quench/studies/jobs.hpp) and returns everything the report
// writers need (they never recompute).
#include <any>
#include <string>
#include <utility>
#include <vector>

#include "app/scene_parse.hpp"
#include "quench/studies/jobs.hpp"

namespace quench::app {

struct SceneResults {
  Scene scene;
  std::vector<WaveformInfo> waveforms;
  std::optional<TableOutput> table;
  std::optional<FrictionCurvesOutput> friction_curves;
  std::optional<ThresholdsOutput> thresholds;
  std::optional<IntervalsOutput> intervals;
  std::optional<PointsOutput> points;
  std::optional<MapOutput> map;
  std::optional<OptimizeOutput> optimize;
  std::optional<ParetoOutput> pareto;
  std::optional<SimulateOutput> simulate;
  std::optional<ConvergenceOutput> verify;
  std::optional<BasinOutput> basin;
  /// The registered sections' outputs (scene_sections.hpp), in the order of scene.registered.
  std::vector<std::pair<std::string, std::any>> registered;
  Notices notices;       ///< warnings and incomplete parts, collected by run_scene from the outputs
  double seconds = 0.0;  ///< wall time of run_scene (the console's; files get it from timings)
  /// Everything the run's RunStats sink holds at its end: each section's wall time under its
  /// name ("map", "optimize", ...), the jobs' own (per K, per run, per search), and "scene".
  /// Written to timings.json only, never into result.json or a CSV.
  std::vector<WallTime> timings;
};

/// Computes every output section of a validated scene in `ctx` (one context per run: the
/// timings are everything its sink holds). Library InputErrors are re-thrown as SceneErrors
/// pointing at the section (and key) of the scene they came from.
SceneResults run_scene(const Scene& scene, const RunContext& ctx = {});

}  // namespace quench::app
