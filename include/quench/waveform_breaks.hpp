#pragma once
// Where a waveform's forcing is not smooth: the phases in [0, 2π) at which g jumps or has a kink
// (0 and π when g_half(0) ≠ 0, and the shape's inner breakpoints in each half period). The
// integrators make these exact step boundaries.
#include <vector>

#include "quench/waveform.hpp"

namespace quench {

/// Sorted break phases in [0, 2π); empty for a smooth waveform.
std::vector<double> phase_breaks(const Waveform& w);

/// The next time after t at which R·t reaches a break phase, at least a rounding gap
/// (1e-11·max(1, |t|)) after t so a step that has just landed on a break does not see it again;
/// HUGE_VAL when there are no breaks.
double next_break(const std::vector<double>& breaks, double R, double t);

}  // namespace quench
