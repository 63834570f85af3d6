#pragma once
// Sweeps across processes: when quench runs under mpirun/srun (and was built with MPI,
// QUENCH_WITH_MPI), the work items of a distributed sweep are handed out dynamically by rank 0
// (every rank, rank 0 included, runs items on its threads) and every rank gets all results,
// so all ranks go on through the same code with the same numbers; only rank 0 prints and
// writes. Without MPI, or as a single process, everything runs in this process and nothing is
// encoded: the results are the single-process ones bit for bit either way.
#include "quench/core/parallel.hpp"

namespace quench::app::distributed {

/// MPI_Init when built with MPI and started by an MPI launcher (mpirun, srun), else nothing:
/// a plain `quench ...` is one rank and needs no MPI runtime. Call first thing in main(); a run's
/// RunContext then takes parallel_options() as its sweeps' options.
void init(int& argc, char**& argv);
/// MPI_Finalize when init started MPI.
void finalize();
int rank();  ///< 0 without MPI
int size();  ///< 1 without MPI
inline bool root() { return rank() == 0; }
/// Ends every rank with `code` (MPI_Abort); a single process just exits. For errors that only
/// some ranks saw, where waiting for the others could deadlock.
[[noreturn]] void abort(int code);
/// Rank 0's exit code, on every rank (all ranks end with the same status).
int agree(int code);

/// The distributor over all ranks (empty with one rank, so nothing changes there).
Distributor distributor();
/// ParallelOptions for a sweep: distributor() and, under MPI, the node's cores shared among
/// the ranks on it (OMPI_COMM_WORLD_LOCAL_SIZE) instead of every rank starting one thread per core.
ParallelOptions parallel_options();

}  // namespace quench::app::distributed
