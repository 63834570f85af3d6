// A simulated stability map (growth rate per cell, R_T = 10) of the decreasing law with
// the triangle, on all cores, timed against the same map on one thread in this process.
//   build/bench/simulated_map_bench [cells = 200]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "quench/core/gsl_errors.hpp"
#include "quench/studies/simulated_map.hpp"

using namespace quench;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  quench::use_gsl_status_codes();
  const int n = argc > 1 ? std::atoi(argv[1]) : 200;
  const DecreasingLaw law(0.4, 0.29, 0.2);
  const Window win{0.05, 1.5, 0.2, 2.5};
  SimulatedMapOptions o;
  o.growth.duration = 150.0;
  auto timed = [&](unsigned threads, int cells) {
    o.parallel.threads = threads;
    const auto t0 = Clock::now();
    const SimulatedMap m = simulated_stability_map(law, Waveform::triangle(), {}, win, cells, cells, o,
                                                   [](std::size_t d, std::size_t t) {
                                                     std::fprintf(stderr, "\r%zu / %zu cells", d, t);
                                                   });
    std::fprintf(stderr, "\n");
    return std::pair{std::chrono::duration<double>(Clock::now() - t0).count(), m.agreement};
  };
  const int base = std::max(4, n / 10);
  const auto [t1, a1] = timed(1, base);
  const auto [tn, an] = timed(0, n);
  std::printf("simulated map, decreasing law, triangle, R_T = 10, growth over t = 150 per cell\n");
  std::printf("%d x %d cells on one thread: %.2f s (%.2f ms per cell)\n", base, base, t1, 1e3 * t1 / (base * base));
  std::printf("%d x %d cells on all cores: %.1f s (%.2f ms per cell; %.2fx the one-thread rate)\n", n, n, tn,
              1e3 * tn / (n * n), (t1 / (base * base)) / (tn / (n * n)));
  std::printf("verdicts agreeing with averaging: %.1f%% of valid cells\n", 100 * an);
  return 0;
}
