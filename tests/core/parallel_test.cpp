// parallel_for: progress, exceptions and cancellation on a plain workload.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "quench/core/parallel.hpp"

using namespace quench;

TEST_CASE("parallel_for reports progress and rethrows a task's exception", "[parallel]") {
  std::size_t last = 0;
  parallel_for(20, [](std::size_t) {}, {2}, [&](std::size_t done, std::size_t n) {
    CHECK(n == 20u);
    CHECK(done >= last);
    last = done;
  });
  CHECK(last <= 20u);
  CHECK_THROWS_AS(parallel_for(10, [](std::size_t i) {
                    if (i == 3) throw std::runtime_error("task 3");
                  }, {2}),
                  std::runtime_error);
}

TEST_CASE("parallel_for: a progress callback that throws cancels the remaining tasks", "[parallel]") {
  struct Cancel {};
  for (unsigned threads : {1u, 2u}) {
    INFO("threads = " << threads);
    std::atomic<std::size_t> started{0};
    // Each task takes 2 ms, so 1000 tasks take >= 1 s on two threads; cancelling at the first
    // report must leave most of them unstarted.
    CHECK_THROWS_AS(parallel_for(1000, [&](std::size_t) {
                      ++started;
                      std::this_thread::sleep_for(std::chrono::milliseconds(2));
                    }, {threads}, [](std::size_t, std::size_t) { throw Cancel{}; }),
                    Cancel);
    CHECK(started.load() < 500u);
  }
}
