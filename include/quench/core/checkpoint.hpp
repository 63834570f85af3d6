#pragma once
// The hook through which a caller stops a long library computation (an integration, an
// optimisation) without the library knowing why: the library calls it at points of its own
// choosing and lets what it throws unwind.

namespace quench {

/// A hook a long computation calls at regular points (an integrator every 1024 iterations, an
/// optimiser between solves and from its callbacks); it may throw to abandon the work (the CLI's
/// does on Ctrl-C). It only reads: results are the same with or without it. A function pointer and a
/// pointer to the state it reads (a studies RunContext's stop token), so that a caller can stop one
/// run without a global, and the options holding it stay trivially copyable.
struct Checkpoint {
  Checkpoint() = default;
  Checkpoint(void (*check)(const void* state), const void* state) : with_state_(check), state_(state) {}
  /// A check without state (Python's signal check, tests). Implicit, as the hook was a plain
  /// function pointer before it had state.
  Checkpoint(void (*check)()) : plain_(check) {}
  explicit operator bool() const { return plain_ != nullptr || with_state_ != nullptr; }
  void operator()() const {
    if (with_state_) with_state_(state_);
    if (plain_) plain_();
  }

 private:
  void (*plain_)() = nullptr;
  void (*with_state_)(const void*) = nullptr;
  const void* state_ = nullptr;
};

}  // namespace quench
