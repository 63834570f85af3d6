#include "app/progress.hpp"

#include <cstdio>
#include <memory>

#include <unistd.h>

namespace quench::app {

bool stderr_is_tty() { return isatty(fileno(stderr)) != 0; }

ProgressBar::ProgressBar(std::string label, bool tty) : label_(std::move(label)), tty_(tty) {}

void ProgressBar::update(std::size_t done, std::size_t total) {
  if (total == 0) return;
  const double fraction = static_cast<double>(done) / static_cast<double>(total);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (tty_) {
    if (!drawn_ && (elapsed < 0.3 || done == total)) return;
    drawn_ = true;
    const int permille = static_cast<int>(fraction * 1000.0);
    if (permille == last_permille_ && done != total) return;
    last_permille_ = permille;
    constexpr int width = 30;
    const int filled = static_cast<int>(fraction * width);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(width - filled), '.');
    std::fprintf(stderr, "\r%-24s [%s] %5.1f%% (%zu/%zu)", label_.c_str(), bar.c_str(), fraction * 100.0, done, total);
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
  } else {
    const int quarter = static_cast<int>(fraction * 4.0);
    if (quarter <= last_quarter_ || elapsed < 2.0) return;
    last_quarter_ = quarter;
    std::fprintf(stderr, "%s: %d%% (%zu/%zu)\n", label_.c_str(), quarter * 25, done, total);
  }
}

ProgressFactory stderr_progress(bool enabled) {
  if (!enabled) return {};
  const bool tty = stderr_is_tty();
  return [tty](const std::string& label) -> ProgressCallback {
    auto bar = std::make_shared<ProgressBar>(label, tty);
    return [bar](std::size_t done, std::size_t total) { bar->update(done, total); };
  };
}

}  // namespace quench::app
