#pragma once
// Comparisons of doubles that tests of more than one file make.
#include <algorithm>
#include <cmath>
#include <cstring>

namespace quench::test {

/// a and b agree to `rel` of the larger of their magnitudes.
inline bool close_rel(double a, double b, double rel) { return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)); }

/// a and b are the same double bit for bit (so -0.0 differs from 0.0, and a NaN equals itself).
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace quench::test
