#include "quench/studies/scene.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <sstream>

#include "scene_checks.hpp"

namespace quench::studies {

// ---- small pieces of the Scene API -----------------------------------------------------------

std::map<std::string, double> FrictionSpec::parameter_map() const {
  std::map<std::string, double> out;
  for (const auto& p : parameters) out[p.name] = p.value;
  return out;
}

double FrictionSpec::parameter(const std::string& name) const {
  for (const auto& p : parameters)
    if (p.name == name) return p.value;
  throw std::out_of_range("friction law '" + law + "' has no parameter '" + name + "'");
}

std::string default_label(const WaveformSpec& spec) {
  std::string out(to_string(spec.shape));
  if (spec.shape == ShapeKeyword::square_series) out += " K=" + std::to_string(spec.harmonics);
  return out;
}

Waveform build_waveform(const WaveformSpec& spec) {
  auto make = [&]() -> Waveform {
    switch (spec.shape) {
      case ShapeKeyword::sine: return Waveform::sine();
      case ShapeKeyword::triangle: return Waveform::triangle();
      case ShapeKeyword::square: return Waveform::square();
      case ShapeKeyword::fourier: return Waveform::fourier(spec.b);
      case ShapeKeyword::square_series: return Waveform::square_series(spec.harmonics);
      case ShapeKeyword::sampled:
        return spec.span == SampleSpan::half ? Waveform::sampled(spec.samples, spec.symmetrize)
                                             : Waveform::sampled_period(spec.samples, spec.symmetrize);
    }
    throw InputError("shape", "unhandled shape");
  };
  return make().normalised(spec.normalisation);
}

SourceRef Scene::where(const std::string& key) const {
  std::string k = key;
  while (true) {
    if (auto it = lines.find(k); it != lines.end()) return {file, it->second};
    const auto dot = k.rfind('.');
    if (dot == std::string::npos) break;
    k.resize(dot);
  }
  return {file, 0};
}

Scene default_scene(const std::string& name) {
  Scene scene;
  scene.name = name;
  scene.friction.law = "stribeck";
  scene.friction.parameters = friction_law_info("stribeck").defaults;
  scene.stability.averaging = scene.averaging;
  return scene;
}

[[noreturn]] void rethrow_in_scene(const Scene& scene, const std::string& section, const InputError& error) {
  std::string key = section;
  std::string problem = error.what();
  const std::string& lib_key = error.key();
  const auto strip = [&] {
    if (problem.rfind(lib_key + ": ", 0) == 0) problem.erase(0, lib_key.size() + 2);
  };
  if (!lib_key.empty()) {
    if (scene.lines.count(section + "." + lib_key) != 0) {
      key = section + "." + lib_key;
      strip();
    } else if (lib_key.rfind(section, 0) == 0) {
      key = lib_key;  // already a full scene key
      strip();
    }
  }
  throw SceneError(scene.where(key), key, problem);
}

// ---- validation (shared by parsed scenes and scenes built in code) ---------------------------

[[noreturn]] void scene_fail(const Scene& scene, const std::string& key, const std::string& problem) {
  throw SceneError(scene.where(key), key, problem);
}

std::string scene_number(double x) {
  std::ostringstream os;
  os.precision(12);
  os << x;
  return os.str();
}

void check_dither_run(const Scene& scene, const std::string& key, double R_T, double t_end, const IntegratorOptions& integrator) {
  if (!(std::isfinite(R_T) && R_T >= 1.0))
    scene_fail(scene, key,
               "R_T = " + scene_number(R_T) + " is below 1: a dither slower than the oscillator's own frequency is not "
               "the fast dither quench models (averaging needs R_T >> 1; the simulated verdicts are about R_T > 1)");
  const double h_max = integrator.h_max > 0.0 ? integrator.h_max : 0.25 * 2.0 * std::numbers::pi / R_T;
  // Against the larger of max_steps and its default: a lowered max_steps is the user's own bound
  // (its runs stop early and are reported undecided); past the default no run can be meant.
  const double least_steps = t_end / h_max;
  const long bound = std::max(integrator.max_steps, IntegratorOptions{}.max_steps);
  if (least_steps > static_cast<double>(bound))
    scene_fail(scene, key,
               "t_end = " + scene_number(t_end) + " at R_T = " + scene_number(R_T) + " is " +
                   scene_number(t_end * R_T / (2.0 * std::numbers::pi)) + " dither periods: at least " +
                   scene_number(least_steps) + " steps (h_max = " + scene_number(h_max) + "), more than max_steps = " +
                   std::to_string(bound) + " allows; shorten t_end or raise max_steps");
}

void check_stiffness(const Scene& scene, const std::string& key, double t_end, const std::string& speed_key,
                     double slip_speed, const IntegratorOptions& integrator) {
  std::unique_ptr<FrictionLaw> law;
  try {
    law = make_friction_law(scene.friction.law, scene.friction.parameter_map());
  } catch (const InputError&) {
    return;  // the friction section's own validation names what is wrong
  }
  // The steepest slope of the law over its velocity scale, where slip phases start and end, and
  // up to the slip speeds the run starts at (the Stribeck cubic steepens like v0²).
  const double scale = law->velocity_scale();
  const auto steepest = [&](double top) {
    double m = std::isfinite(scale) && scale > 0.0 && std::isfinite(top) ? 0.0 : HUGE_VAL;
    for (int i = 0; i <= 64 && std::isfinite(m); ++i) m = std::max(m, std::abs(law->dmu_plus(top * i / 64.0)));
    return m;
  };
  const double at_scale = steepest(scale), slope = std::max(at_scale, steepest(std::max(scale, std::abs(slip_speed))));
  // An explicit Runge-Kutta step is stable only for h * rate <= ~3.3 (DOP853 on the negative real
  // axis); in a slip phase the velocity relaxes at the rate 2 zeta + F |mu'|.
  const double damping = 2.0 * scene.system.zeta, friction = scene.system.F * slope;
  const double rate = damping + friction, least_steps = t_end * rate / 3.3;
  const long bound = std::max(integrator.max_steps, IntegratorOptions{}.max_steps);
  if (std::isfinite(least_steps) && least_steps <= static_cast<double>(bound)) return;
  scene_fail(scene, friction < damping ? "system.zeta" : slope > at_scale ? speed_key : "friction",
             "the slip motion relaxes at the rate 2 zeta + F max|mu'| = " + scene_number(rate) + " (2 zeta = " +
                 scene_number(damping) + ", F max|mu'| = " + scene_number(friction) + " for the law's velocity scale " +
                 scene_number(scale) + " and slip speeds up to " + scene_number(std::max(scale, std::abs(slip_speed))) +
                 "): an explicit step must stay below 3.3 / rate, so " + key + " = " +
                 scene_number(t_end) + " needs at least " + scene_number(least_steps) + " steps, more than max_steps = " +
                 std::to_string(bound) + " allows; these are not the scales of a brake or stick-slip oscillator");
}

namespace {

using namespace scene_checks;

constexpr int max_cells = 4000;
constexpr int max_points = 100000;
constexpr int max_harmonics = 100000;
constexpr std::size_t max_fourier_coefficients = 4096;
constexpr double max_curve_points = 1e7;  // [friction_curves] in all: 100 curves of max_points

void check_range(const Scene& s, const std::string& key, const Range& r, bool nonnegative) {
  check_finite(s, key, r[0]);
  check_finite(s, key, r[1]);
  if (!(r[0] < r[1])) fail(s, key, "range needs lo < hi, got [" + num(r[0]) + ", " + num(r[1]) + "]");
  if (nonnegative && r[0] < 0.0) fail(s, key, "dither strength a_T must be >= 0, got lo = " + num(r[0]));
}

void check_count(const Scene& s, const std::string& key, int n, int lo, int hi) {
  if (n < lo || n > hi)
    fail(s, key, "must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " + std::to_string(n));
}

void check_a_T(const Scene& s, const std::string& key, double a) {
  check_finite(s, key, a);
  if (a < 0.0) fail(s, key, "dither strength a_T must be >= 0, got " + num(a));
}

void validate_friction(Scene& s) {
  const FrictionLawInfo* info = nullptr;
  std::vector<std::string> names;
  for (const auto& l : friction_laws()) {
    names.push_back(l.name);
    if (l.name == s.friction.law) info = &l;
  }
  if (info == nullptr) fail(s, "friction.law", unknown_name_message("friction law", s.friction.law, names));
  // Fill defaults, keep registry order, reject parameters the law does not have.
  std::vector<LawParameter> full = info->defaults;
  std::vector<std::string> valid;
  for (const auto& d : full) valid.push_back(d.name);
  for (const auto& p : s.friction.parameters) {
    auto it = std::find_if(full.begin(), full.end(), [&](const LawParameter& d) { return d.name == p.name; });
    if (it == full.end()) fail(s, "friction." + p.name, unknown_name_message("parameter", p.name, valid));
    check_finite(s, "friction." + p.name, p.value);
    it->value = p.value;
  }
  s.friction.parameters = full;
  try {
    (void)info->make(s.friction.parameter_map());
  } catch (const InputError& e) {
    rethrow_in_scene(s, "friction", e);
  }
}

void validate_waveforms(Scene& s) {
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < s.waveforms.size(); ++i) {
    WaveformSpec& w = s.waveforms[i];
    const std::string section = "waveform[" + std::to_string(i + 1) + "]";
    if (w.label.empty()) w.label = default_label(w);
    if (w.label.find_first_of(",\"'\n\\") != std::string::npos)
      fail(s, section + ".label", "label must not contain commas, quotes, backslashes or newlines");
    if (auto [it, fresh] = seen.emplace(w.label, i + 1); !fresh)
      fail(s, section + ".label",
           "duplicate label '" + w.label + "' (also waveform[" + std::to_string(it->second) +
               "]); give each waveform a unique label");
    std::string value_key = section + ".shape";
    switch (w.shape) {
      case ShapeKeyword::fourier:
        value_key = section + ".b";
        if (w.b.empty()) fail(s, value_key, "a fourier waveform needs b = [b_1, b_3, ...] (at least one)");
        // building the waveform (its breakpoints and moments) costs ~n² before any cost estimate
        if (w.b.size() > max_fourier_coefficients)
          fail(s, value_key, "at most " + std::to_string(max_fourier_coefficients) + " coefficients, got " +
                                 std::to_string(w.b.size()) + " (every use costs ~n^2; a finer shape is shape = \"sampled\")");
        for (double b : w.b) check_finite(s, value_key, b);
        break;
      case ShapeKeyword::square_series:
        value_key = section + ".harmonics";
        check_count(s, value_key, w.harmonics, 1, max_harmonics);
        break;
      case ShapeKeyword::sampled:
        value_key = section + (w.file.empty() ? ".samples" : ".file");
        for (double x : w.samples) check_finite(s, value_key, x);
        if (w.span == SampleSpan::half && w.samples.size() < 2)
          fail(s, value_key, "a half-period sampled waveform needs at least 2 samples");
        if (w.span == SampleSpan::period && (w.samples.size() < 4 || w.samples.size() % 2 != 0))
          fail(s, value_key, "a full-period sampled waveform needs an even number >= 4 of samples, got " +
                                 std::to_string(w.samples.size()));
        break;
      default: break;
    }
    // A square series meets the assumptions for every K (its partial sums are odd, antiperiodic
    // and positive on (0, pi)) and building it costs minutes at K = 10^5: left to the run, after
    // its cost estimate (cost_estimate.hpp).
    if (w.shape == ShapeKeyword::square_series) continue;
    try {
      const Waveform wf = build_waveform(w);
      wf.require_assumptions(value_key);
      const WaveformMoments m = wf.moments();
      if (m.peak == 0.0) fail(s, value_key, "the waveform is identically zero (every coefficient or sample is 0)");
      if (!(std::isfinite(m.G_max) && std::isfinite(m.mean_G2) && m.G_max > 0.0))
        fail(s, value_key, "waveform has no finite positive G_max");
    } catch (const InputError& e) {
      std::string problem = e.what();
      if (!e.key().empty() && problem.rfind(e.key() + ": ", 0) == 0) problem.erase(0, e.key().size() + 2);
      fail(s, value_key, problem);
    }
  }
}

void validate_options(Scene& s) {
  // The rules are the library's (AveragingOptions/StabilityOptions::validate); the scene adds only
  // its cost guard on scan_points.
  try {
    s.averaging.validate();
  } catch (const InputError& e) {
    rethrow_in_scene(s, "averaging", e);
  }
  s.stability.averaging = s.averaging;
  try {
    s.stability.validate();
  } catch (const InputError& e) {
    rethrow_in_scene(s, "stability", e);
  }
  check_count(s, "stability.scan_points", s.stability.scan_points, 8, max_points);
}

void check_name(const Scene& s) {
  if (s.name.empty()) fail(s, "scene.name", "must not be empty");
  for (char c : s.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
      fail(s, "scene.name", "'" + s.name + "' is not a plain directory name (use letters, digits, - _ .)");
  if (s.name.front() == '.') fail(s, "scene.name", "must not start with '.'");
}

}  // namespace

void validate_scene_inputs(Scene& scene) {
  check_name(scene);
  try {
    scene.system.validate();
  } catch (const InputError& e) {
    rethrow_in_scene(scene, "system", e);
  }
  check_finite(scene, "system.zeta", scene.system.zeta);
  check_finite(scene, "system.F", scene.system.F);
  if (scene.system.zeta < 0.0) fail(scene, "system.zeta", "damping ratio must be >= 0, got " + num(scene.system.zeta));
  if (!(scene.system.F > 0.0)) fail(scene, "system.F", "normal force must be > 0, got " + num(scene.system.F));
  validate_friction(scene);
  validate_waveforms(scene);
  validate_options(scene);
}

void validate_table(Scene& s) {
  if (s.table)
    for (int K : s.table->series_harmonics) check_count(s, "table.series_harmonics", K, 1, max_harmonics);
}

void validate_friction_curves(Scene& s) {
  auto& fc = s.friction_curves;
  if (!fc) return;
  const std::string key = fc->a_T_given_over_v_m ? "friction_curves.a_T_over_v_m" : "friction_curves.a_T";
  if (fc->a_T_given_over_v_m) {
    const double v_m = make_friction_law(s.friction.law, s.friction.parameter_map())->velocity_scale();
    fc->a_T.clear();
    for (double r : fc->a_T_over_v_m) fc->a_T.push_back(r * v_m);
  }
  if (fc->a_T.empty()) fail(s, key, "needs at least one dither strength");
  for (double a : fc->a_T) check_a_T(s, key, a);
  check_range(s, "friction_curves.v_range", fc->v_range, false);
  check_count(s, "friction_curves.points", fc->points, 2, max_points);
  // Every curve is held whole (waveforms x a_T x points): a long a_T list ran out of memory in the
  // run (std::bad_alloc, no key named) after check had accepted it.
  const double total = static_cast<double>(s.waveforms.size()) * static_cast<double>(fc->a_T.size()) * fc->points;
  if (total > max_curve_points)
    fail(s, key, std::to_string(fc->a_T.size()) + " dither strengths x " + std::to_string(s.waveforms.size()) +
                     " waveform(s) x " + std::to_string(fc->points) + " points = " + num(total) + " curve points, over " +
                     num(max_curve_points) + ": use fewer a_T values or points");
}

void validate_thresholds(Scene& s) {
  const auto& t = s.thresholds;
  if (!t) return;
  check_range(s, "thresholds.v0_range", t->v0_range, false);
  check_finite(s, "thresholds.a_T_max", t->a_T_max);
  if (!(t->a_T_max > 0.0)) fail(s, "thresholds.a_T_max", "must be > 0, got " + num(t->a_T_max));
}

void validate_intervals(Scene& s) {
  const auto& iv = s.intervals;
  if (!iv) return;
  if (iv->a_T.empty() && iv->v0.empty()) fail(s, "intervals", "give a_T = [...] and/or v0 = [...]");
  for (double a : iv->a_T) check_a_T(s, "intervals.a_T", a);
  for (double v : iv->v0) check_finite(s, "intervals.v0", v);
  check_range(s, "intervals.v0_range", iv->v0_range, false);
  check_range(s, "intervals.a_T_range", iv->a_T_range, true);
}

void validate_points(Scene& s) {
  const auto& p = s.points;
  if (!p) return;
  if (p->at.empty()) fail(s, "points.at", "needs at least one [a_T, v0] pair");
  for (const auto& [a, v] : p->at) {
    check_a_T(s, "points.at", a);
    check_finite(s, "points.at", v);
  }
}

void validate_map(Scene& s) {
  const auto& m = s.map;
  if (!m) return;
  check_range(s, "map.a_T_range", m->a_T_range, true);
  check_range(s, "map.v0_range", m->v0_range, false);
  check_count(s, "map.cells", m->cells[0], 2, max_cells);
  check_count(s, "map.cells", m->cells[1], 2, max_cells);
  if (m->boundary_points != 0 && (m->boundary_points < 2 || m->boundary_points > max_points))
    fail(s, "map.boundary_points", "must be 0 (no boundaries) or between 2 and " + std::to_string(max_points) + ", got " +
                                       std::to_string(m->boundary_points));
}

void validate_verify(Scene& s) {
  if (s.verify) validate_convergence(s, *s.verify, "verify");
}

}  // namespace quench::studies
