#pragma once
// What a scene run has to tell its reader besides numbers: warnings (the run did something other
// than what the scene literally asked, e.g. symmetrised a waveform) and incomplete parts (a run
// stopped before t_end, a solver did not converge, a plot failed). Both are printed at the end of
// the console summary and written to result.json; any incomplete part makes the CLI exit with
// exit_code::incomplete, so a script never mistakes a partial result for an answer.
#include <string>
#include <vector>

namespace quench::studies {

struct Notice {
  std::string key;      ///< the scene key (or output file) it concerns, e.g. "simulate.integrator.max_steps"
  std::string message;  ///< what happened, with the numbers (where, how many)
};

struct Notices {
  std::vector<Notice> warnings;
  std::vector<Notice> incomplete;
  void warn(std::string key, std::string message) { warnings.push_back({std::move(key), std::move(message)}); }
  void mark_incomplete(std::string key, std::string message) {
    incomplete.push_back({std::move(key), std::move(message)});
  }
  bool complete() const { return incomplete.empty(); }
};

/// Process exit codes of the CLI (also in docs/guide/errors.md, "Exit codes").
namespace exit_code {
inline constexpr int ok = 0;
inline constexpr int bad_input = 2;    ///< the scene or command line was refused; nothing written
inline constexpr int incomplete = 3;   ///< results written, but some part is not a complete answer
inline constexpr int interrupted = 130;  ///< SIGINT/SIGTERM: stopped, nothing half-written left behind
}  // namespace exit_code

}  // namespace quench::studies
