#include "app/interrupt.hpp"

#include <atomic>

namespace quench::app {

namespace {
std::atomic<bool> requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");
}  // namespace

void request_interrupt() noexcept { requested.store(true, std::memory_order_relaxed); }
bool interrupt_requested() noexcept { return requested.load(std::memory_order_relaxed); }
void clear_interrupt() noexcept { requested.store(false, std::memory_order_relaxed); }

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

namespace {
void check_in_simulation() { throw_if_interrupted("simulation"); }
}  // namespace

Scene interruptible_scene(Scene scene) {
  void (*const check)() = &check_in_simulation;
  if (scene.simulate) scene.simulate->integrator.checkpoint = check;
  if (scene.verify) scene.verify->growth.integrator.checkpoint = check;
  if (scene.optimize && scene.optimize->verify) scene.optimize->verify->growth.integrator.checkpoint = check;
  if (scene.basin) scene.basin->options.integrator.checkpoint = check;
  return scene;
}

}  // namespace quench::app
