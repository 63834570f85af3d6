#include "app/boundary_branches.hpp"

#include <algorithm>

namespace quench::app {

namespace {

bool overlap(const Interval& a, const Interval& b) { return a.lo <= b.hi && b.lo <= a.hi; }

int overlaps(const Interval& x, const std::vector<Interval>& others) {
  return static_cast<int>(std::count_if(others.begin(), others.end(), [&](const Interval& o) { return overlap(x, o); }));
}

}  // namespace

std::vector<std::vector<int>> boundary_branches(const std::vector<BoundaryColumn>& columns) {
  std::vector<std::vector<int>> out(columns.size());
  int next = 0;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const auto& here = columns[c].unstable_v0;
    for (const auto& x : here) {
      int branch = -1;
      if (c > 0) {
        const auto& before = columns[c - 1].unstable_v0;
        for (std::size_t k = 0; k < before.size(); ++k)
          if (overlap(x, before[k]) && overlaps(x, before) == 1 && overlaps(before[k], here) == 1) branch = out[c - 1][k];
      }
      out[c].push_back(branch >= 0 ? branch : next++);
    }
  }
  return out;
}

int branch_count(const std::vector<std::vector<int>>& branches) {
  int n = 0;
  for (const auto& col : branches)
    for (int b : col) n = std::max(n, b + 1);
  return n;
}

}  // namespace quench::app
