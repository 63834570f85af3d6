#pragma once
// Progress of long loops on stderr: a one-line bar redrawn in place when stderr is a terminal,
// otherwise one line at each quarter (keeps CI logs short), both with done/total, rate and ETA.
// Loops that finish quickly print nothing: the bar appears after 0.3 s on a terminal, quarter
// lines after 1 s otherwise. Under MPI only rank 0 draws, counting the items of all ranks.
#include <chrono>
#include <cstddef>
#include <string>

#include "app/run_scene.hpp"

namespace quench::app {

/// "12/40 (30.0%), 2.5/s, ETA 11 s": done/total, items per second so far and the time left at
/// that rate ("ETA --" before the first item, "done in 16 s" at the end).
std::string progress_text(std::size_t done, std::size_t total, double elapsed_seconds);
/// Seconds as "42 s", "3 min 20 s", "2 h 05 min".
std::string duration_text(double seconds);

class ProgressBar {
 public:
  ProgressBar(std::string label, bool tty);
  void update(std::size_t done, std::size_t total);

 private:
  std::string label_;
  bool tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  int last_permille_ = -1;
  int last_quarter_ = 0;
  bool drawn_ = false;
};

/// Whether stderr is a terminal.
bool stderr_is_tty();
/// A factory for run_scene that draws bars on stderr (nothing when `enabled` is false).
ProgressFactory stderr_progress(bool enabled = true);

}  // namespace quench::app
