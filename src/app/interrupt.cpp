#include "app/interrupt.hpp"

#include <atomic>

namespace quench::app {

namespace {
// Namespace scope, not a function-local static: a signal handler must not run a guarded
// initialisation; constinit makes sure there is none, and the flag is lock-free.
constinit StopSource requested;
constinit std::atomic<int> outputs_in_progress{0};
}  // namespace

OutputInProgress::OutputInProgress() noexcept { outputs_in_progress.fetch_add(1); }
OutputInProgress::~OutputInProgress() { outputs_in_progress.fetch_sub(1); }
bool output_in_progress() noexcept { return outputs_in_progress.load() > 0; }

void request_interrupt() noexcept { requested.request_stop(); }
bool interrupt_requested() noexcept { return requested.stop_requested(); }
void clear_interrupt() noexcept { requested.reset(); }
StopToken interrupt_token() noexcept { return requested.token(); }

void throw_if_interrupted(const std::string& where) {
  if (interrupt_requested()) throw Interrupted{where};
}

ProgressFactory interruptible(ProgressFactory inner) {
  return [inner = std::move(inner)](const std::string& label) -> ProgressCallback {
    ProgressCallback bar = inner ? inner(label) : ProgressCallback{};
    return [bar, label](std::size_t done, std::size_t total) {
      throw_if_interrupted(label);
      if (bar) bar(done, total);
    };
  };
}

}  // namespace quench::app
