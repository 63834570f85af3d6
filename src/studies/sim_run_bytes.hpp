#pragma once
// Lossless bytes of a SimRun and back (quench/core/bytes.hpp), so that the runs of [simulate] can
// be computed on other MPI ranks (distributed.hpp) and come back bit for bit.
#include <string>

#include "quench/studies/jobs.hpp"

namespace quench::studies {

std::string encode_sim_run(const SimRun& run);
/// Throws InputError for a record that is not exactly one encoded SimRun.
SimRun decode_sim_run(const std::string& bytes);

}  // namespace quench::studies
