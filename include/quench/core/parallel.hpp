#pragma once
// Sweeps on all cores: run n independent tasks on a pool of std::threads. Each task writes only
// its own result slot and tasks share no state, so results are bit-identical whatever the thread
// count (tests/core/parallel_test.cpp checks it). Progress is reported from the calling thread only.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace quench {

/// Runs n work items across processes (the app's MPI layer; the library knows no MPI): task(i)
/// returns item i's result as bytes, and every calling process gets all n results in order.
/// `threads` is the caller's ParallelOptions::threads, for the items a process runs itself.
using Distributor = std::function<std::vector<std::string>(
    std::size_t n, const std::function<std::string(std::size_t)>& task, unsigned threads,
    const std::function<void(std::size_t, std::size_t)>& progress)>;

struct ParallelOptions {
  unsigned threads = 0;  ///< 0 = std::thread::hardware_concurrency()
  Distributor distribute{};  ///< empty (default): every item runs in this process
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

/// results[i] = f(i) like parallel_map, but through options.distribute when one is set: results
/// travel as encode(T) -> bytes -> decode, which must be lossless so that the results are
/// bit-identical to the single-process ones. Without a distributor nothing is encoded.
template <class T, class F, class Encode, class Decode>
std::vector<T> distributed_map(std::size_t n, F f, Encode encode, Decode decode, const ParallelOptions& options = {},
                               const std::function<void(std::size_t, std::size_t)>& progress = {}) {
  if (!options.distribute) return parallel_map<T>(n, f, options, progress);
  const std::vector<std::string> bytes =
      options.distribute(n, [&](std::size_t i) { return encode(f(i)); }, options.threads, progress);
  std::vector<T> out;
  out.reserve(n);
  for (const std::string& b : bytes) out.push_back(decode(b));
  return out;
}

}  // namespace quench
