#include "quench/core/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

namespace quench {

void parallel_for(std::size_t n, const std::function<void(std::size_t)>& task, const ParallelOptions& options,
                  const std::function<void(std::size_t, std::size_t)>& progress) {
  if (n == 0) return;
  unsigned threads = options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, n));
  std::atomic<std::size_t> next{0}, done{0};
  std::exception_ptr failure;
  std::mutex m;
  std::condition_variable cv;
  auto fail = [&] {
    std::lock_guard<std::mutex> lock(m);
    if (!failure) failure = std::current_exception();
    next.store(n);  // stop handing out work
  };
  // With progress to report and one thread, the caller is the only worker and reports after
  // each task itself (so a progress callback that throws, e.g. to cancel, stops it promptly).
  auto worker = [&](bool reports) {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n) break;
      try {
        task(i);
      } catch (...) {
        fail();
      }
      const std::size_t d = done.fetch_add(1) + 1;
      cv.notify_one();
      if (reports && d < n) {
        try {
          progress(d, n);
        } catch (...) {
          fail();
        }
      }
    }
  };
  // With progress to report, the caller only waits and reports (it sleeps on the condition
  // variable), so all `threads` workers are pool threads; otherwise the caller is one of them.
  const bool report = threads > 1 && progress;
  std::vector<std::thread> pool;
  for (unsigned t = report ? 0 : 1; t < threads; ++t) pool.emplace_back(worker, false);
  if (!report) {
    worker(threads == 1 && static_cast<bool>(progress));
  } else {
    // The caller reports progress while the pool works.
    std::size_t reported = 0;
    std::unique_lock<std::mutex> lock(m);
    while (done.load() < n && !failure) {
      cv.wait_for(lock, std::chrono::milliseconds(200));
      const std::size_t d = done.load();
      if (d != reported) {
        reported = d;
        lock.unlock();
        try {
          progress(d, n);
        } catch (...) {
          fail();  // a throwing progress callback cancels: workers stop, it is rethrown below
        }
        lock.lock();
      }
      if (next.load() >= n && done.load() >= std::min(next.load(), n)) break;
    }
  }
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
  if (progress) progress(done.load(), n);  // the final count, once every worker has stopped
}

}  // namespace quench
