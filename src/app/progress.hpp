#pragma once
// Progress of long loops on stderr: a one-line bar redrawn in place when stderr is a terminal,
// otherwise one line at each quarter (keeps CI logs short). Loops that finish quickly print
// nothing: the bar appears after 0.3 s on a terminal, quarter lines after 2 s otherwise.
#include <chrono>
#include <cstddef>
#include <string>

#include "app/jobs.hpp"

namespace quench::app {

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
