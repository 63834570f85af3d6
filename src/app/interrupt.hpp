#pragma once
// Stopping on SIGINT/SIGTERM without leaving half-written output. A run stops through its
// RunContext (quench/studies/run_context.hpp): jobs check the context's stop token in their
// progress callbacks and integrator checkpoints and unwind with Interrupted, so AtomicOutput's
// destructor removes the staging directory before main() exits with exit_code::interrupted.
//
// The one process-wide piece is the flag below. A signal handler can reach nothing but globals,
// so the CLI's handler stores to this flag (request_interrupt: a StopSource, one store to a
// lock-free atomic, async-signal-safe) and every run the CLI starts gets interrupt_token() as
// its context's stop token. The writers (AtomicOutput between chunks, plots while gnuplot runs)
// read it too. The library and studies layers know nothing of it.
#include <string>

#include "app/run_scene.hpp"

namespace quench::app {

void request_interrupt() noexcept;  ///< async-signal-safe: only stores to a lock-free atomic
bool interrupt_requested() noexcept;
void clear_interrupt() noexcept;  ///< for tests
/// A token reading the flag, for a RunContext.
StopToken interrupt_token() noexcept;
/// Throws Interrupted{where} if an interrupt was requested.
void throw_if_interrupted(const std::string& where);

/// Marks an output being staged for as long as it lives (AtomicOutput holds one): a process that
/// quits at once then would leave a staging folder behind. Process-wide for the same reason as
/// the flag: the CLI's interrupt watchdog (a thread of its own) is handed no context.
class OutputInProgress {
 public:
  OutputInProgress() noexcept;
  ~OutputInProgress();
  OutputInProgress(const OutputInProgress&) = delete;
  OutputInProgress& operator=(const OutputInProgress&) = delete;
};
/// True while any OutputInProgress exists.
bool output_in_progress() noexcept;

/// Wraps a progress factory so that every callback it makes first checks for an interrupt (and
/// still exists when `inner` is empty, so loops stay interruptible without progress bars): for
/// the writers, which run outside any RunContext.
ProgressFactory interruptible(ProgressFactory inner);

}  // namespace quench::app
