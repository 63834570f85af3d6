#pragma once
// Helpers for the tests of the accuracy studies: a study by name, a series from loose to tight,
// the series of a study.
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "quench/studies/accuracy.hpp"

namespace quench::studies::test {

inline const AccuracyStudy& find_study(const std::vector<AccuracyStudy>& all, const std::string& name) {
  for (const auto& s : all)
    if (s.name == name) return s;
  FAIL("no study named " << name);
  throw std::logic_error("unreachable");
}
/// Points of one series ordered from the loosest setting to the tightest.
inline std::vector<AccuracyPoint> loose_to_tight(const AccuracyStudy& s, const std::string& series) {
  std::vector<AccuracyPoint> out;
  for (const auto& p : s.points)
    if (p.series == series) out.push_back(p);
  std::sort(out.begin(), out.end(), [&](const AccuracyPoint& a, const AccuracyPoint& b) {
    return s.tighter > 0 ? a.setting < b.setting : a.setting > b.setting;
  });
  return out;
}
/// Series names in order of first appearance.
inline std::vector<std::string> series_of(const AccuracyStudy& s) {
  std::vector<std::string> out;
  for (const auto& p : s.points)
    if (std::find(out.begin(), out.end(), p.series) == out.end()) out.push_back(p.series);
  return out;
}

}  // namespace quench::studies::test
