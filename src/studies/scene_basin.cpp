// [basin]: value checks, the dither's waveform label, the sweep values, library option checks.
#include <cmath>

#include "quench/studies/jobs.hpp"
#include "quench/studies/scene.hpp"
#include "scene_checks.hpp"

namespace quench::studies {

namespace {

using namespace scene_checks;

constexpr int max_sweep_values = 1000;
constexpr double max_runs = 1e8;  ///< initial conditions × sweep values

void validate_sweep(Scene& s, BasinSpec& spec) {
  BasinSweepSpec& sw = *spec.sweep;
  if (sw.parameter == BasinParameter::D_T && !spec.waveform)
    fail(s, "basin.sweep.parameter", "D_T needs a [basin.tangential] table (waveform, D_T, R_T)");
  if (sw.from_range)
    sw.values = resolved_range(s, "basin.sweep.range", "basin.sweep.range_points", sw.range, sw.range_points,
                               max_sweep_values);
  const std::string key = sw.from_range ? "basin.sweep.range" : "basin.sweep.values";
  if (sw.values.empty()) fail(s, key, "needs at least one value");
  if (sw.values.size() > static_cast<std::size_t>(max_sweep_values))
    fail(s, key, "at most " + std::to_string(max_sweep_values) + " values, got " + std::to_string(sw.values.size()));
  for (double x : sw.values) {
    check_finite(s, key, x);
    if (sw.parameter == BasinParameter::D_T && x < 0.0) fail(s, key, "dither amplitude D_T must be >= 0, got " + num(x));
  }
  if (static_cast<double>(spec.options.count()) * static_cast<double>(sw.values.size()) > max_runs)
    fail(s, key, "initial conditions x values would be more than " + num(max_runs) + " runs");
}

void validate_map(Scene& s, BasinSpec& spec) {
  BasinMapSpec& m = *spec.map;
  if (!spec.waveform) fail(s, "basin.map", "a (D_T, v0) map needs a [basin.tangential] table (waveform, R_T)");
  m.D_T = resolved_range(s, "basin.map.D_T_range", "basin.map.D_T_points", m.D_T_range, m.D_T_points, max_sweep_values);
  m.v0 = resolved_range(s, "basin.map.v0_range", "basin.map.v0_points", m.v0_range, m.v0_points, max_sweep_values);
  if (m.D_T.front() < 0.0) fail(s, "basin.map.D_T_range", "dither amplitude D_T must be >= 0, got " + num(m.D_T.front()));
  const double runs = static_cast<double>(spec.options.count()) * static_cast<double>(m.D_T.size() * m.v0.size());
  if (runs > max_runs) fail(s, "basin.map", "initial conditions x cells would be more than " + num(max_runs) + " runs");
}

}  // namespace

void validate_basin(Scene& s) {
  if (!s.basin) return;
  BasinSpec& spec = *s.basin;
  check_finite(s, "basin.v0", spec.v0);
  if (spec.waveform) {
    check_waveform_label(s, "basin.tangential.waveform", *spec.waveform);
    check_finite(s, "basin.tangential.D_T", spec.D_T);
    if (spec.D_T < 0.0) fail(s, "basin.tangential.D_T", "dither amplitude D_T must be >= 0, got " + num(spec.D_T));
    if (!(std::isfinite(spec.R_T) && spec.R_T > 0.0)) fail(s, "basin.tangential.R_T", "must be > 0, got " + num(spec.R_T));
  }
  validate_long_run(s, "basin.verdict", spec.options.long_run);
  try {
    spec.options.integrator.validate();
  } catch (const InputError& e) {
    rethrow_in_scene(s, "basin.integrator", e);
  }
  try {
    spec.options.validate();  // region, points or cells, t_end, reached: the library names the scene key
  } catch (const InputError& e) {
    rethrow_in_scene(s, "basin", e);
  }
  if (spec.waveform) check_dither_run(s, "basin.tangential.R_T", spec.R_T, spec.options.t_end, spec.options.integrator);
  // a run starts at slip speed v0 - x'(0), x'(0) anywhere in the region's v range
  const BasinRegion& region = spec.options.region;
  const double fastest = std::max(std::abs(spec.v0 - region.v_lo), std::abs(spec.v0 - region.v_hi));
  check_stiffness(s, "basin.t_end", spec.options.t_end, "basin.v0", fastest, spec.options.integrator);
  if (spec.sweep) validate_sweep(s, spec);
  if (spec.map) validate_map(s, spec);
}

}  // namespace quench::studies
