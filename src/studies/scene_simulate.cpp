// [simulate]: value checks, waveform labels, the D_T range, library option checks.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "quench/studies/jobs.hpp"
#include "quench/studies/scene.hpp"
#include "scene_checks.hpp"

namespace quench::studies {

namespace {

using namespace scene_checks;

constexpr int max_D_T_points = 10000;
constexpr double max_samples = 5e7;  ///< series / Poincaré points per run

void check_label(const Scene& s, const std::string& key, const std::string& label) { check_waveform_label(s, key, label); }

}  // namespace

void check_waveform_label(const Scene& s, const std::string& key, const std::string& label) {
  std::vector<std::string> labels;
  for (const auto& w : s.waveforms) labels.push_back(w.label);
  if (std::find(labels.begin(), labels.end(), label) == labels.end()) {
    if (labels.empty()) fail(s, key, "no [[waveform]] labelled '" + label + "': the scene has no [[waveform]] blocks");
    fail(s, key, unknown_name_message("waveform label", label, labels));
  }
}

void validate_long_run(const Scene& s, const std::string& section, const LongRunOptions& options) {
  try {
    options.validate();
  } catch (const InputError& e) {
    rethrow_in_scene(s, section, e);  // the library names the option, which is the scene key
  }
}

std::vector<double> resolved_range(const Scene& s, const std::string& range_key, const std::string& points_key,
                                   const Range& r, int points, int max_points) {
  if (!(std::isfinite(r[0]) && std::isfinite(r[1]) && r[0] < r[1]))
    fail(s, range_key, "range needs lo < hi, got [" + num(r[0]) + ", " + num(r[1]) + "]");
  if (points < 2 || points > max_points)
    fail(s, points_key, "must be between 2 and " + std::to_string(max_points) + ", got " + std::to_string(points));
  return linspace(r[0], r[1], points);
}

bool SimulateSpec::has(SimEffect e) const { return std::find(effects.begin(), effects.end(), e) != effects.end(); }

namespace {

void check_effects(const Scene& s, const SimulateSpec& spec) {
  if (!spec.has(SimEffect::friction))
    fail(s, "simulate.effects", "friction is required (the model is a mass on a moving belt): add \"friction\"");
  const bool tangential = spec.has(SimEffect::tangential_dither);
  const bool normal = spec.has(SimEffect::normal_dither);
  if (tangential && !spec.tangential)
    fail(s, "simulate.effects", "tangential_dither needs a [simulate.tangential] table (waveform, D_T, R_T)");
  if (normal && !spec.normal)
    fail(s, "simulate.effects", "normal_dither needs a [simulate.normal] table (waveform, a_N, R_N)");
  if (!tangential && spec.tangential)
    fail(s, "simulate.tangential", "given, but \"tangential_dither\" is not in simulate.effects");
  if (!normal && spec.normal) fail(s, "simulate.normal", "given, but \"normal_dither\" is not in simulate.effects");
}

/// [simulate.tangential]: labels, the D_T list (resolved from D_T_range), R_T.
void resolve_tangential(Scene& s, SimTangentialSpec& t) {
  if (t.waveforms.empty()) fail(s, "simulate.tangential.waveform", "needs at least one waveform label");
  for (const auto& w : t.waveforms) check_label(s, "simulate.tangential.waveform", w);
  if (t.D_T_from_range)
    t.D_T = resolved_range(s, "simulate.tangential.D_T_range", "simulate.tangential.D_T_points", t.D_T_range, t.D_T_points,
                           max_D_T_points);
  const std::string key = t.D_T_from_range ? "simulate.tangential.D_T_range" : "simulate.tangential.D_T";
  if (t.D_T.empty()) fail(s, key, "needs at least one amplitude");
  for (double d : t.D_T)
    if (d < 0.0) fail(s, key, "dither amplitude D_T must be >= 0, got " + num(d));
  check_positive(s, "simulate.tangential.R_T", t.R_T);
}

/// [simulate.verdict], [simulate.integrator] and [simulate.floquet], which take the integrator.
void validate_solvers(Scene& s, SimulateSpec& spec) {
  const SimVerdictSpec& v = spec.verdict;
  validate_long_run(s, "simulate.verdict", v.long_run);
  try {
    v.growth.validate();  // perturbation, duration, skip, by the library's rules
  } catch (const InputError& e) {
    rethrow_in_scene(s, "simulate.verdict", e);
  }
  if (!(v.bisection_tol >= 0.0)) fail(s, "simulate.verdict.bisection_tol", "must be >= 0, got " + num(v.bisection_tol));
  try {
    spec.integrator.validate();
  } catch (const InputError& e) {
    rethrow_in_scene(s, "simulate.integrator", e);
  }
  spec.verdict.growth.integrator = spec.integrator;
  if (spec.outputs.floquet && !spec.tangential)
    fail(s, "simulate.outputs.floquet", "needs tangential dither: the Floquet map samples once per dither period");
  spec.floquet.options.integrator = spec.integrator;
  spec.floquet.options.integrator.energy_balance = false;
  try {
    spec.floquet.options.validate();
  } catch (const InputError& e) {
    rethrow_in_scene(s, "simulate.floquet", e);
  }
  if (!(spec.floquet.bisection_tol >= 0.0))
    fail(s, "simulate.floquet.bisection_tol", "must be >= 0, got " + num(spec.floquet.bisection_tol));
}

/// The library's own model checks, once per belt speed (law, amplitudes, frequencies).
void validate_models(const Scene& s, const SimulateSpec& spec) {
  try {
    const auto law = make_friction_law(s.friction.law, s.friction.parameter_map());
    for (double v0 : spec.v0) {
      SimulationModel m;
      m.law = law.get();
      m.zeta = spec.has(SimEffect::damping) ? s.system.zeta : 0.0;
      m.F = s.system.F;
      m.v0 = v0;
      if (spec.normal) {
        for (const auto& w : s.waveforms)
          if (w.label == spec.normal->waveform) m.normal = NormalDither{build_waveform(w), spec.normal->a_N, spec.normal->R_N};
      }
      m.validate();
    }
  } catch (const InputError& e) {
    const std::string k = e.key();
    std::string problem = e.what();
    if (!k.empty() && problem.rfind(k + ": ", 0) == 0) problem.erase(0, k.size() + 2);
    const std::string key = k.find("amplitude") != std::string::npos || k.find("a_N") != std::string::npos
                                ? "simulate.normal.a_N"
                                : (k.find("v0") != std::string::npos ? "simulate.v0" : "simulate");
    fail(s, key, problem);
  }
}

}  // namespace

void validate_simulate(Scene& s) {
  if (!s.simulate) return;
  SimulateSpec& spec = *s.simulate;
  check_effects(s, spec);
  check_positive(s, "simulate.t_end", spec.t_end);
  if (spec.v0.empty()) fail(s, "simulate.v0", "needs at least one belt speed");
  if (spec.tangential) resolve_tangential(s, *spec.tangential);
  if (spec.normal) {
    check_label(s, "simulate.normal.waveform", spec.normal->waveform);
    check_positive(s, "simulate.normal.R_N", spec.normal->R_N);
  }
  if (spec.tangential) check_dither_run(s, "simulate.tangential.R_T", spec.tangential->R_T, spec.t_end, spec.integrator);
  double fastest = 0.0;
  for (double v0 : spec.v0) fastest = std::max(fastest, std::abs(v0));
  check_stiffness(s, "simulate.t_end", spec.t_end, "simulate.v0", fastest, spec.integrator);
  const SimOutputsSpec& o = spec.outputs;  // no output at all is allowed: the run summary is always reported
  check_positive(s, "simulate.outputs.series_interval", o.series_interval);
  if (o.series && (spec.t_end - std::max(0.0, o.series_from)) / o.series_interval > max_samples)
    fail(s, "simulate.outputs.series_interval", "would record more than " + num(max_samples) + " samples per run");
  validate_solvers(s, spec);
  validate_models(s, spec);
}

}  // namespace quench::studies
