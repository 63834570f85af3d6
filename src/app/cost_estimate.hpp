#pragma once
// What a scene will cost before it runs: computing time and bytes written, from the sizes the
// scene asks for (map cells, simulated time, harmonics, series points) and constants measured on
// the development machine (docs/guide/scenes.md, "Long runs"). Rough by design (a factor of a few): enough to
// warn before minutes of silence or a file of hundreds of megabytes.
#include <string>
#include <vector>

#include "app/scene_parse.hpp"

namespace quench::app {

/// Above either, `quench run` (and the other scene commands) refuse without --yes. Five minutes:
/// the committed scenes (the basin map is the longest, ~2 min on 2 cores) run as they are, while
/// a mistyped t_end, K or grid (hours, GB) is stopped before it starts.
constexpr double cost_seconds_threshold = 300.0;
constexpr double cost_bytes_threshold = 200e6;

struct CostThresholds {
  double seconds = cost_seconds_threshold;
  double bytes = cost_bytes_threshold;
};
/// The thresholds, overridden by the environment variables QUENCH_MAX_SECONDS and QUENCH_MAX_MB
/// (a slower machine, a script's own limit); a value that is not a positive finite number throws
/// InputError naming the variable.
CostThresholds cost_thresholds();

struct CostPart {
  std::string what;      ///< "map: 1 waveform x 16000000 cells"
  double seconds = 0.0;  ///< estimated wall time
  double bytes = 0.0;    ///< estimated bytes written
  std::string file;      ///< the file those bytes go to ("" when none)
};
struct CostEstimate {
  std::vector<CostPart> parts;
  double seconds() const;
  double bytes() const;
  bool above(const CostThresholds& t) const { return seconds() > t.seconds || bytes() > t.bytes; }
};

/// The estimate of a validated scene (threads: the worker threads parallel parts run on, 0 = all cores).
CostEstimate estimate_cost(const Scene& scene, unsigned threads = 0);
/// "~12 s, ~773 MB written (map.csv ~773 MB)": the totals and the parts above a tenth of a threshold.
std::string cost_text(const CostEstimate& cost, const CostThresholds& thresholds = {});

}  // namespace quench::app
