#pragma once
// The ParallelOptions every sweep of the studies layer runs with (threads and, under MPI, the
// distributor). The layer knows no MPI: a program that distributes work across processes (the
// CLI under mpirun, app/distributed.hpp) installs its distributor once at start, before any study
// runs; everyone else gets all cores of this process and no distributor.
#include "quench/core/parallel.hpp"

namespace quench::studies {

/// The options the jobs and accuracy studies pass to parallel_for / distributed_map.
ParallelOptions sweep_parallel_options();
/// Sets them for every later sweep. Call before any study runs (not synchronised with running sweeps).
void set_sweep_parallel_options(const ParallelOptions& options);

}  // namespace quench::studies
