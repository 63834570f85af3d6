#pragma once
// Lossless bytes of the results of the sweeps' other work items (quench/core/bytes.hpp), so that they
// can be computed on other MPI ranks (distributed.hpp) and come back bit for bit: the Floquet
// orbits of [simulate.floquet] and their bisections, the long-run/growth-rate bisections of a
// [simulate] sweep, and the simulated boundary searches of [verify]. Each decoder throws
// InputError for a record that is not exactly one encoded value.
#include <optional>
#include <string>

#include "quench/studies/jobs.hpp"

namespace quench::studies {

/// What a bisection along a [simulate] D_T sweep finds: the change's D_T (the final bracket's
/// middle), the runs it took, and the step that met a run stopped early, if one did.
struct BisectionOutcome {
  double D_T = 0.0;
  int evaluations = 0;
  std::optional<StoppedRun> stopped;
};
std::string encode_bisection_outcome(const BisectionOutcome& b);
BisectionOutcome decode_bisection_outcome(const std::string& bytes);

std::string encode_floquet_run(const FloquetRun& run);
FloquetRun decode_floquet_run(const std::string& bytes);

std::string encode_floquet_edge(const FloquetEdge& edge);
FloquetEdge decode_floquet_edge(const std::string& bytes);

/// The fields of a ConvergencePoint that its simulated search fills in (simulated, uncertainty,
/// stopped_a_T, seconds); decode_convergence_search writes them into `point`, the rest of which
/// every rank already has.
std::string encode_convergence_search(const ConvergencePoint& point);
void decode_convergence_search(const std::string& bytes, ConvergencePoint& point);

}  // namespace quench::studies
