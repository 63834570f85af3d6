// [optimize]: value checks, the objective context, and library errors mapped to scene keys.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "quench/studies/scene.hpp"
#include "scene_checks.hpp"
#include "quench/studies/jobs.hpp"

namespace quench::studies {

namespace {

using namespace scene_checks;

constexpr int max_belt_speed_points = 10000;

/// The scene key that set what the library calls `lib_key`.
std::string scene_key(const Scene& s, const std::string& lib_key) {
  const OptimizeSpec& spec = *s.optimize;
  if (lib_key == "friction.law" || lib_key == "system" || lib_key == "objective") return "optimize.objective";
  if (lib_key.rfind("a_T_range", 0) == 0) return "optimize.window_a_T";
  if (lib_key.rfind("v0_range", 0) == 0) return "optimize.window_v0";
  if (lib_key == "belt_speeds") return spec.belt_speeds_from_range ? "optimize.belt_speed_range" : "optimize.belt_speeds";
  if (lib_key.empty()) return "optimize";
  return "optimize." + lib_key;
}

/// The scenarios of [optimize.robust]: the product of its factors, each defaulting to the scene's
/// value; a law takes the scene's value of every parameter it shares with the scene's law.
void resolve_scenarios(Scene& s, RobustSpec& r) {
  const std::map<std::string, double> nominal = s.friction.parameter_map();
  const std::vector<std::string> laws = r.laws.empty() ? std::vector<std::string>{s.friction.law} : r.laws;
  const auto has = [&](const FrictionLawInfo& info, const std::string& key) {
    return std::any_of(info.defaults.begin(), info.defaults.end(), [&](const LawParameter& p) { return p.name == key; });
  };
  const std::vector<double> zetas = r.zeta.empty() ? std::vector<double>{s.system.zeta} : r.zeta;
  std::vector<Scenario> out;
  for (const std::string& law : laws) {
    const FrictionLawInfo* info = nullptr;
    try {
      info = &friction_law_info(law);
    } catch (const InputError& e) {
      fail(s, "optimize.robust.laws", e.what());
    }
    std::map<std::string, double> base;
    for (const LawParameter& p : info->defaults) base[p.name] = nominal.count(p.name) ? nominal.at(p.name) : p.value;
    if (!r.v_m.empty() && !has(*info, "v_m")) fail(s, "optimize.robust.v_m", "law '" + law + "' has no parameter v_m");
    if (!r.delta_mu.empty() && !(has(*info, "mu_s") && has(*info, "mu_m")))
      fail(s, "optimize.robust.delta_mu", "law '" + law + "' has no mu_s and mu_m");
    const std::vector<double> vms = r.v_m.empty() ? std::vector<double>{std::nan("")} : r.v_m;
    const std::vector<double> dmus = r.delta_mu.empty() ? std::vector<double>{std::nan("")} : r.delta_mu;
    for (double vm : vms)
      for (double dmu : dmus)
        for (double zeta : zetas) {
          Scenario sc{law, base, zeta};
          if (!std::isnan(vm)) sc.parameters["v_m"] = vm;
          if (!std::isnan(dmu)) sc.parameters["mu_s"] = sc.parameters["mu_m"] + dmu;
          out.push_back(std::move(sc));
        }
  }
  r.options.scenarios = std::move(out);
}

}  // namespace

[[noreturn]] void rethrow_in_optimize(const Scene& scene, const InputError& error) {
  const std::string key = scene_key(scene, error.key());
  std::string problem = error.what();
  if (!error.key().empty() && problem.rfind(error.key() + ": ", 0) == 0) problem.erase(0, error.key().size() + 2);
  throw SceneError(scene.where(key), key, problem);
}

ObjectiveContext objective_context(const Scene& scene, const OptimizeSpec& spec, const FrictionLaw& law) {
  ObjectiveContext c;
  c.law = &law;
  c.system = scene.system;
  c.stability = scene.stability;
  c.belt_speeds = spec.belt_speeds;
  c.a_T_max = spec.a_T_max;
  c.window = Window{spec.window_a_T[0], spec.window_a_T[1], spec.window_v0[0], spec.window_v0[1]};
  c.window_nodes = spec.window_nodes;
  return c;
}

void validate_optimize(Scene& s) {
  if (!s.optimize) return;
  OptimizeSpec& spec = *s.optimize;
  if (spec.harmonics.empty()) fail(s, "optimize.harmonics", "needs at least one K");
  if (spec.compare_max_harmonics < 0)
    fail(s, "optimize.compare_max_harmonics", "must be >= 0 (0 = compare at every K), got " +
                                                  std::to_string(spec.compare_max_harmonics));
  if (spec.belt_speeds_from_range) {
    const Range& r = spec.belt_speed_range;
    if (!(r[0] < r[1])) fail(s, "optimize.belt_speed_range", "range needs lo < hi, got [" + num(r[0]) + ", " + num(r[1]) + "]");
    if (spec.belt_speed_points < 2 || spec.belt_speed_points > max_belt_speed_points)
      fail(s, "optimize.belt_speed_points", "must be between 2 and " + std::to_string(max_belt_speed_points) + ", got " +
                                                std::to_string(spec.belt_speed_points));
    spec.belt_speeds = linspace(r[0], r[1], spec.belt_speed_points);
  }
  try {
    spec.options.constraints.validate();
    spec.certificate.validate();
    for (int K : spec.harmonics) {
      OptimizerOptions o = spec.options;
      o.harmonics = K;
      o.validate();
    }
    const auto law = make_friction_law(s.friction.law, s.friction.parameter_map());
    (void)make_objective(spec.options.objective, objective_context(s, spec, *law));
  } catch (const InputError& e) {
    rethrow_in_optimize(s, e);
  }
  if (spec.robust) {
    resolve_scenarios(s, *spec.robust);
    try {
      spec.robust->options.validate();
      const auto law = make_friction_law(s.friction.law, s.friction.parameter_map());
      (void)ScenarioSet(spec.options.objective, objective_context(s, spec, *law), spec.robust->options.scenarios);
    } catch (const InputError& e) {
      rethrow_in_scene(s, "optimize.robust", e);
    }
  }
  if (spec.verify) validate_convergence(s, *spec.verify, "optimize.verify");
}

}  // namespace quench::studies
