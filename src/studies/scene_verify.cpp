// [verify] and [optimize.verify]: value checks of the convergence study (one function for both).
#include <algorithm>
#include <cmath>

#include "quench/studies/scene.hpp"
#include "scene_checks.hpp"

namespace quench::studies {

namespace {

using namespace scene_checks;

constexpr int max_scan_points = 10000;  ///< simulated_unstable_a_T's bound
constexpr double max_R_T = 10000.0;     ///< the cost of a run grows like R_T

void check_distinct(const Scene& s, const std::string& key, const std::vector<double>& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (v[i] == v[j]) fail(s, key, "value " + num(v[i]) + " listed twice");
}

}  // namespace

void validate_convergence(Scene& s, ConvergenceSpec& spec, const std::string& section) {
  const auto key = [&](const char* k) { return section + "." + k; };
  const bool top_level = section == "verify";
  if (top_level) {
    if (spec.waveforms.empty())
      for (const auto& w : s.waveforms) spec.waveforms.push_back(w.label);
    if (spec.waveforms.empty())
      fail(s, key("waveform"), "needs at least one waveform: the scene has no [[waveform]] blocks");
    for (std::size_t i = 0; i < spec.waveforms.size(); ++i) {
      check_waveform_label(s, key("waveform"), spec.waveforms[i]);
      if (std::find(spec.waveforms.begin(), spec.waveforms.begin() + static_cast<std::ptrdiff_t>(i), spec.waveforms[i]) !=
          spec.waveforms.begin() + static_cast<std::ptrdiff_t>(i))
        fail(s, key("waveform"), "waveform '" + spec.waveforms[i] + "' listed twice");
    }
  }
  if (spec.v0.empty()) fail(s, key("v0"), "needs at least one belt speed");
  for (double v : spec.v0) check_positive(s, key("v0"), v);
  check_distinct(s, key("v0"), spec.v0);
  if (spec.R_T.empty()) fail(s, key("R_T"), "needs at least one dither frequency ratio");
  for (double R : spec.R_T) {
    check_positive(s, key("R_T"), R);
    if (R > max_R_T) fail(s, key("R_T"), "must be <= " + num(max_R_T) + " (a run costs in proportion to R_T), got " + num(R));
  }
  check_distinct(s, key("R_T"), spec.R_T);
  const Range& r = spec.a_T_range;
  if (!(std::isfinite(r[0]) && std::isfinite(r[1]) && r[0] < r[1]))
    fail(s, key("a_T_range"), "range needs lo < hi, got [" + num(r[0]) + ", " + num(r[1]) + "]");
  if (r[0] < 0.0) fail(s, key("a_T_range"), "dither strength a_T must be >= 0, got lo = " + num(r[0]));
  if (spec.scan_points < 2 || spec.scan_points > max_scan_points)
    fail(s, key("scan_points"), "must be between 2 and " + std::to_string(max_scan_points) + ", got " +
                                    std::to_string(spec.scan_points));
  check_positive(s, key("a_T_tol"), spec.a_T_tol);
  if (!(spec.a_T_tol < r[1] - r[0]))
    fail(s, key("a_T_tol"), "must be smaller than the a_T_range width " + num(r[1] - r[0]) + ", got " + num(spec.a_T_tol));
  try {
    spec.growth.validate();  // perturbation, duration, skip and the integrator, by the library's rules
  } catch (const InputError& e) {
    rethrow_in_scene(s, section, e);
  }
}

}  // namespace quench::studies
