#pragma once
// The paper's system and friction parameters (section 1 of docs/model.md), shared by the tests.
#include "quench/friction.hpp"
#include "quench/stability.hpp"

namespace quench::test {
inline const SystemParams paper{0.005, 1.0};
inline const StribeckLaw stribeck(0.4, 0.29, 0.2);
inline const DecreasingLaw decreasing(0.4, 0.29, 0.2);
}  // namespace quench::test
