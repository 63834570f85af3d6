#include "signals.hpp"

#include <chrono>
#include <csignal>
#include <optional>
#include <thread>

#include <pthread.h>
#include <unistd.h>

#include "app/interrupt.hpp"
#include "quench/studies/notices.hpp"

namespace quench::cli {

namespace {
void write_stderr(const char* text, std::size_t size) {
  // write(2) is async-signal-safe; a short or failed write of a courtesy line is not worth a retry.
  [[maybe_unused]] const auto written = ::write(STDERR_FILENO, text, size);
}

extern "C" void on_interrupt(int) {
  if (app::interrupt_requested()) {
    static const char now[] = "\nquench: interrupted again, quitting at once\n";
    write_stderr(now, sizeof(now) - 1);
    _exit(app::exit_code::interrupted);
  }
  app::request_interrupt();
  static const char once[] = "\nquench: interrupted, stopping (again to quit at once)\n";
  write_stderr(once, sizeof(once) - 1);
}

// A computation can go a while without a stopping point: one SLSQP subproblem of a K = 256
// unit-peak design takes seconds inside NLopt, which no callback can cut short. Nothing is
// written before the results are staged, so when the cooperative stop has not ended the process
// `grace` after the first signal and no output is being staged, the process quits itself.
[[noreturn]] void watch_for_stuck_interrupt(std::chrono::milliseconds grace) {
  using Clock = std::chrono::steady_clock;
  std::optional<Clock::time_point> since;
  for (;;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!app::interrupt_requested()) continue;
    if (!since) since = Clock::now();
    if (Clock::now() - *since < grace || app::output_in_progress()) continue;
    static const char text[] = "quench: interrupted during a computation with no stopping point for 0.5 s: quitting; "
                               "nothing written, earlier results left as they were\n";
    write_stderr(text, sizeof(text) - 1);
    _exit(app::exit_code::interrupted);
  }
}
}  // namespace

void install_interrupt_handlers() {
  // The watchdog must never take a signal itself: a blocking wait elsewhere (gnuplot's) learns
  // of one only when the signal interrupts that thread. It inherits this mask; ours is restored.
  sigset_t blocked, previous;
  sigemptyset(&blocked);
  sigaddset(&blocked, SIGINT);
  sigaddset(&blocked, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &blocked, &previous);
  std::thread(watch_for_stuck_interrupt, std::chrono::milliseconds(500)).detach();
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocking wait returns EINTR and looks at the flag
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace quench::cli
