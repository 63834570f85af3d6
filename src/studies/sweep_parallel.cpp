#include "quench/studies/sweep_parallel.hpp"

namespace quench::studies {

namespace {
ParallelOptions& current() {
  static ParallelOptions options;
  return options;
}
}  // namespace

ParallelOptions sweep_parallel_options() { return current(); }
void set_sweep_parallel_options(const ParallelOptions& options) { current() = options; }

}  // namespace quench::studies
