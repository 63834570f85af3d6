#pragma once
// The integrator's work-precision study (accuracy_work_precision.cpp), one of the integrator
// layer's accuracy studies (accuracy_integrator.cpp calls it).
#include <vector>

#include "quench/studies/accuracy.hpp"

namespace quench::studies {

/// Appends integrator_work_precision to `out`; `quick`: two tolerances on runs 20x shorter.
void work_precision_study(bool quick, const RunContext& ctx, std::vector<AccuracyStudy>& out);

}  // namespace quench::studies
