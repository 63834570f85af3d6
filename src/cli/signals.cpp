#include "signals.hpp"

#include <csignal>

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
}  // namespace

void install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocking wait returns EINTR and looks at the flag
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace quench::cli
