#pragma once
// Sweeps on all cores: run n independent tasks on a pool of std::threads. Each task writes only
// its own result slot and tasks share no state, so results are bit-identical whatever the thread
// count (tests/parallel_test.cpp checks it). Progress is reported from the calling thread only.
#include <cstddef>
#include <functional>
#include <vector>

namespace quench {

struct ParallelOptions {
  unsigned threads = 0;  ///< 0 = std::thread::hardware_concurrency()
};

/// Calls task(i) for i in [0, n) on worker threads; progress(done, n) is called on the caller's
/// thread as tasks finish (may be empty). The first exception thrown by a task or by progress is
/// rethrown after all workers have stopped; no new task starts after it, so a progress callback
/// that throws is how a caller cancels a sweep.
void parallel_for(std::size_t n, const std::function<void(std::size_t)>& task, const ParallelOptions& options = {},
                  const std::function<void(std::size_t, std::size_t)>& progress = {});

/// results[i] = f(i), computed by parallel_for.
template <class T, class F>
std::vector<T> parallel_map(std::size_t n, F f, const ParallelOptions& options = {},
                            const std::function<void(std::size_t, std::size_t)>& progress = {}) {
  std::vector<T> out(n);
  parallel_for(n, [&](std::size_t i) { out[i] = f(i); }, options, progress);
  return out;
}

}  // namespace quench
