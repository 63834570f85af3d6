#include "app/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include <unistd.h>

namespace quench::app {

bool stderr_is_tty() { return isatty(fileno(stderr)) != 0; }

std::string duration_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[48];
  if (s < 60) std::snprintf(buf, sizeof buf, "%ld s", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
  return buf;
}

std::string progress_text(std::size_t done, std::size_t total, double elapsed) {
  const double fraction = total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
  char buf[96];
  std::snprintf(buf, sizeof buf, "%zu/%zu (%.1f%%)", done, total, fraction * 100.0);
  std::string out = buf;
  if (done == 0 || !(elapsed > 0.0)) return out + ", ETA --";
  const double rate = static_cast<double>(done) / elapsed;
  std::snprintf(buf, sizeof buf, rate >= 10.0 ? ", %.0f/s" : ", %.2g/s", rate);
  out += buf;
  if (done >= total) return out + ", done in " + duration_text(elapsed);
  return out + ", ETA " + duration_text(static_cast<double>(total - done) / rate);
}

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
    // Padded so a shorter line overwrites the end of a longer one.
    std::fprintf(stderr, "\r%-24s [%s] %-48s", label_.c_str(), bar.c_str(), progress_text(done, total, elapsed).c_str());
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
  } else {
    const int quarter = static_cast<int>(fraction * 4.0);
    if (quarter <= last_quarter_ || elapsed < 1.0) return;
    last_quarter_ = quarter;
    std::fprintf(stderr, "%s: %s\n", label_.c_str(), progress_text(done, total, elapsed).c_str());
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
