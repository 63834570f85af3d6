#include "quench/studies/run_context.hpp"

namespace quench::studies {

StopToken StopSource::token() const noexcept {
  StopToken t;
  t.flag_ = &requested_;
  return t;
}

StopToken StopToken::polling(void (*poll)()) noexcept {
  StopToken t;
  t.poll_ = poll;
  return t;
}

void StopToken::throw_if_stopped(std::string_view where) const {
  if (poll_) poll_();
  if (stop_requested()) throw Interrupted{std::string(where)};
}

void RunStats::record(std::string name, double seconds) {
  const std::lock_guard<std::mutex> lock(mutex_);
  timings_.push_back({std::move(name), seconds});
}

std::vector<WallTime> RunStats::timings() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return timings_;
}

ScopedTiming::~ScopedTiming() {
  try {
    stats_.record(std::move(name_), seconds_since(start_));
  } catch (...) {  // out of memory for one timing: the run itself is not worth ending for it
  }
}

RunContext::RunContext() = default;

ProgressCallback RunContext::progress_for(const std::string& label) const {
  ProgressCallback bar = progress ? progress(label) : ProgressCallback{};
  return [bar = std::move(bar), label, stop = stop](std::size_t done, std::size_t total) {
    stop.throw_if_stopped(label);
    if (bar) bar(done, total);
  };
}

namespace {
void check_in_simulation(const void* token) { static_cast<const StopToken*>(token)->throw_if_stopped("simulation"); }
void check_in_optimisation(const void* token) { static_cast<const StopToken*>(token)->throw_if_stopped("optimisation"); }
}  // namespace

IntegratorOptions RunContext::checked(IntegratorOptions o) const {
  o.checkpoint = Checkpoint(&check_in_simulation, &stop);
  return o;
}

OptimizerOptions RunContext::checked(OptimizerOptions o) const {
  o.checkpoint = Checkpoint(&check_in_optimisation, &stop);
  return o;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace quench::studies
