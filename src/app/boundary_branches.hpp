#pragma once
// The traced unstable v0 intervals of a map, grouped into branches: one band of the plot each.
// A column's interval continues a branch of the previous column when the two overlap one to one;
// otherwise it starts a new branch (so two bands at one a_T are never joined into a zigzag).
#include <vector>

#include "app/run_scene.hpp"

namespace quench::app {

/// For each column of `columns` and each of its intervals, the branch it belongs to (0, 1, ...,
/// numbered in order of appearance).
std::vector<std::vector<int>> boundary_branches(const std::vector<BoundaryColumn>& columns);
/// The number of branches boundary_branches finds (0 for no intervals).
int branch_count(const std::vector<std::vector<int>>& branches);

}  // namespace quench::app
