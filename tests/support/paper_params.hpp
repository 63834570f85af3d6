#pragma once
// The paper's friction parameters (section 1 of docs/model.md), shared by the tests of every layer
// from model up; the paper's system (ζ, F) is in paper_system.hpp, for averaging and above.
#include "quench/model/friction.hpp"

namespace quench::test {
inline const StribeckLaw stribeck(0.4, 0.29, 0.2);
inline const DecreasingLaw decreasing(0.4, 0.29, 0.2);
}  // namespace quench::test
