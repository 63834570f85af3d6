#pragma once
// Stopping on SIGINT/SIGTERM without leaving half-written output. The CLI's signal handler only
// sets a flag (request_interrupt, async-signal-safe); long loops check it through their progress
// callbacks (interruptible) and the writers between files, chunks and while gnuplot runs, and
// unwind with Interrupted, so AtomicOutput's destructor removes the staging directory before
// main() exits with exit_code::interrupted. The library knows nothing of this: to it, a
// progress callback that throws is just a callback that throws.
#include <string>

#include "app/run_scene.hpp"

namespace quench::app {

/// Thrown when an interrupt was requested. Deliberately not a std::exception, so that no
/// catch (const std::exception&) on the way up can mistake it for a failure and carry on.
struct Interrupted {
  std::string where;  ///< the phase that noticed it, e.g. "map sine"
};

void request_interrupt() noexcept;  ///< async-signal-safe: only stores to a lock-free atomic
bool interrupt_requested() noexcept;
void clear_interrupt() noexcept;  ///< for tests
/// Throws Interrupted{where} if an interrupt was requested.
void throw_if_interrupted(const std::string& where);

/// Wraps a progress factory so that every callback it makes first checks for an interrupt (and
/// still exists when `inner` is empty, so loops stay interruptible without progress bars).
ProgressFactory interruptible(ProgressFactory inner);
/// The scene with every integrator it configures checking for an interrupt (IntegratorOptions::
/// checkpoint), so that one long simulation, which has no progress callback, stops too.
Scene interruptible_scene(Scene scene);

}  // namespace quench::app
