#pragma once
// Helpers for the tests of the accuracy studies: the quick studies of a layer, a study by name,
// the well-formedness every study owes its report, a series from loose to tight, the series of a
// study.
#include <algorithm>
#include <cmath>
#include <set>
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

/// The quick studies of one layer, run once per test binary.
template <AccuracyLayer Layer>
const std::vector<AccuracyStudy>& quick_studies() {
  static const std::vector<AccuracyStudy> studies = accuracy_studies(Layer, true, RunContext{});
  return studies;
}
template <AccuracyLayer Layer>
const AccuracyStudy& quick_study(const std::string& name) {
  return find_study(quick_studies<Layer>(), name);
}

/// Whether every study's quick run must include the point at its default setting.
enum class DefaultPoint { required, optional };

/// Every point finite, error >= 0, time > 0; the texts filled in; names unique and prefixed by
/// the layer (they are file stems); a direction for every ordered knob.
inline void check_well_formed(const std::vector<AccuracyStudy>& all, AccuracyLayer layer, DefaultPoint default_point) {
  REQUIRE(!all.empty());
  std::set<std::string> names;
  for (const auto& s : all) {
    INFO(s.name);
    CHECK(names.insert(s.name).second);
    CHECK(s.name.rfind(std::string(to_string(layer)) + "_", 0) == 0);
    CHECK(!s.title.empty());
    CHECK(!s.knob.empty());
    CHECK(!s.quantity.empty());
    CHECK(!s.reference.empty());
    CHECK(!s.verdict.empty());
    REQUIRE(!s.points.empty());
    bool has_default = false;
    for (const auto& p : s.points) {
      INFO(p.series << " at " << p.setting << ": " << p.note);
      CHECK(std::isfinite(p.setting));
      CHECK(std::isfinite(p.value));
      CHECK(std::isfinite(p.error));
      CHECK(p.error >= 0.0);
      CHECK(std::isfinite(p.seconds));
      CHECK(p.seconds > 0.0);
      CHECK(!p.series.empty());
      has_default = has_default || p.setting == s.default_setting;
    }
    if (default_point == DefaultPoint::required) CHECK(has_default);
  }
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
