#pragma once
// The paper's system ζ = 0.005, F = 1 (section 1 of docs/model.md) with its friction laws, for the
// tests of the averaging layer and above.
#include "paper_params.hpp"
#include "quench/averaging/stability.hpp"

namespace quench::test {
inline const SystemParams paper{0.005, 1.0};
}  // namespace quench::test
