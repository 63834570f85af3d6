// TOML → Scene: types, unknown keys and file positions. Value checks are in validate_scene.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <toml++/toml.h>

#include "app/run_scene.hpp"
#include "app/sampled_data.hpp"
#include "app/scene_parse.hpp"
#include "app/builtin_section_keys.hpp"
#include "app/scene_section.hpp"
#include "app/scene_sections.hpp"

namespace quench::app {

namespace {

std::string leading_comments(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) {
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos) {
      if (!out.empty()) break;
      continue;
    }
    if (line[b] != '#') break;
    std::string c = line.substr(b + 1);
    if (!c.empty() && c.front() == ' ') c.erase(0, 1);
    while (!c.empty() && (c.back() == '\r' || c.back() == ' ')) c.pop_back();
    out += c + "\n";
  }
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

void read_waveform(const Section& sec, Scene& scene, const std::filesystem::path& scene_dir) {
  WaveformSpec w;
  auto shape = sec.enumeration<ShapeKeyword>("shape");
  if (!shape) sec.fail("shape", "missing: every [[waveform]] needs shape = " + enum_choices<ShapeKeyword>());
  w.shape = *shape;
  std::vector<std::string> valid{"label", "shape", "normalisation"};
  switch (w.shape) {
    case ShapeKeyword::fourier: valid.emplace_back("b"); break;
    case ShapeKeyword::square_series: valid.emplace_back("harmonics"); break;
    case ShapeKeyword::sampled:
      for (const char* k : {"samples", "file", "column", "time_column", "span", "symmetrize"}) valid.emplace_back(k);
      break;
    default: break;
  }
  sec.allow(valid);
  if (auto l = sec.string("label")) {
    if (l->empty()) sec.fail("label", "must not be empty (omit it for the default)");
    w.label = *l;
  }
  if (auto n = sec.enumeration<Normalisation>("normalisation")) w.normalisation = *n;
  if (w.shape == ShapeKeyword::fourier) {
    auto b = sec.numbers("b");
    if (!b) sec.fail("b", "missing: a fourier waveform needs b = [b_1, b_3, b_5, ...]");
    w.b = *b;
  }
  if (w.shape == ShapeKeyword::square_series) {
    auto K = sec.integer("harmonics");
    if (!K) sec.fail("harmonics", "missing: a square_series waveform needs harmonics = K");
    w.harmonics = *K;
  }
  if (w.shape == ShapeKeyword::sampled) {
    if (auto sp = sec.enumeration<SampleSpan>("span")) w.span = *sp;
    if (auto s = sec.boolean("symmetrize")) w.symmetrize = *s;
    std::optional<int> column, time_column;
    if (auto c = sec.integer("column")) {
      if (*c < 1) sec.fail("column", "columns are numbered from 1, got " + std::to_string(*c));
      column = static_cast<int>(*c);
    }
    if (auto c = sec.integer("time_column")) {
      if (*c < 0) sec.fail("time_column", "columns are numbered from 1 (0 = no time column), got " + std::to_string(*c));
      if (column && *c == *column) sec.fail("time_column", "is the value column too (column = " + std::to_string(*c) + ")");
      time_column = static_cast<int>(*c);
    }
    const bool inline_samples = sec.has("samples");
    const bool from_file = sec.has("file");
    if (inline_samples == from_file) sec.fail(inline_samples ? "file" : "samples", "give exactly one of samples = [...] or file = \"...\"");
    if (inline_samples) {
      for (const char* k : {"column", "time_column"})
        if (sec.has(k)) sec.fail(k, "only applies with file = \"...\"");
      w.samples = *sec.numbers("samples");
    } else {
      w.file = *sec.string("file");
      const std::filesystem::path p = std::filesystem::path(w.file).is_absolute() ? std::filesystem::path(w.file) : scene_dir / w.file;
      try {
        SampledFile data = read_sampled_file(p, column, time_column);
        w.samples = std::move(data.values);
        w.column = data.column;
        w.time_column = data.time_column;
      } catch (const std::runtime_error& e) {
        sec.fail("file", e.what());
      }
    }
  }
  scene.waveforms.push_back(std::move(w));
}

/// An integrator table ([simulate.integrator], [verify.integrator], [optimize.verify.integrator]).
void read_integrator(const Section& is, IntegratorOptions& o) {
  is.allow({"method", "rel_tol", "abs_tol", "event_tol", "h_max", "max_steps"});
  if (auto m = is.enumeration<RkMethod>("method")) o.method = *m;
  if (auto x = is.number("rel_tol")) o.rel_tol = *x;
  if (auto x = is.number("abs_tol")) o.abs_tol = *x;
  if (auto x = is.number("event_tol")) o.event_tol = *x;
  if (auto x = is.number("h_max")) o.h_max = *x;
  if (const toml::node* n = is.node("max_steps")) {
    auto i = n->as_integer();
    if (!i) is.wrong_type("max_steps", "an integer", *n);
    o.max_steps = static_cast<long>(i->get());
  }
}

/// The long-run classifier's keys of [simulate.verdict] and [basin.verdict] (long_run.hpp).
const std::vector<std::string> long_run_keys{"late_fraction", "steady_spread", "spread_floor", "decay_ratio"};
void read_long_run(const Section& s, LongRunOptions& o) {
  if (auto x = s.number("late_fraction")) o.late_fraction = *x;
  if (auto x = s.number("steady_spread")) o.steady_spread = *x;
  if (auto x = s.number("spread_floor")) o.spread_floor = *x;
  if (auto x = s.number("decay_ratio")) o.decay_ratio = *x;
}

/// [verify] (top_level: with waveform labels) or [optimize.verify] (with references): the
/// simulated stability boundary in a_T against averaging's as R_T grows.
ConvergenceSpec read_convergence(const Section& s, Scene& scene, bool top_level) {
  std::vector<std::string> valid{"v0", "R_T", "a_T_range", "scan_points", "a_T_tol", "perturbation", "duration", "skip",
                                 "integrator"};
  valid.insert(valid.begin(), top_level ? "waveform" : "references");
  s.allow(valid);
  ConvergenceSpec spec;
  if (top_level)
    if (auto w = s.string_list("waveform")) spec.waveforms = *w;
  if (!top_level)
    if (auto b = s.boolean("references")) spec.references = *b;
  auto v0 = s.number_list("v0");
  if (!v0) s.fail("v0", "missing: name the belt speeds, v0 = [...] (the boundary in a_T is found at each)");
  spec.v0 = *v0;
  if (auto r = s.number_list("R_T")) spec.R_T = *r;
  if (auto r = s.range("a_T_range")) spec.a_T_range = *r;
  if (auto n = s.integer("scan_points")) spec.scan_points = *n;
  if (auto x = s.number("a_T_tol")) spec.a_T_tol = *x;
  if (auto x = s.number("perturbation")) spec.growth.perturbation = *x;
  if (auto x = s.number("duration")) spec.growth.duration = *x;
  if (auto x = s.number("skip")) spec.growth.skip = *x;
  if (auto t = s.sub_table("integrator")) read_integrator(Section(*t, s.key("integrator"), scene), spec.growth.integrator);
  return spec;
}

/// One factor of [optimize.robust]: `name = [values]` or `name_range = [lo, hi]` + `name_points`.
std::vector<double> robust_factor(const Section& s, const std::string& name) {
  if (s.has(name) && s.has(name + "_range")) s.fail(name + "_range", "give exactly one of " + name + " and " + name + "_range");
  if (s.has(name + "_points") && !s.has(name + "_range")) s.fail(name + "_points", "only applies with " + name + "_range = [lo, hi]");
  if (auto v = s.number_list(name)) return *v;
  if (auto r = s.range(name + "_range")) {
    const int n = s.integer(name + "_points").value_or(3);
    if (n < 2 || n > 1000) s.fail(name + "_points", "must be in 2..1000, got " + std::to_string(n));
    if (!((*r)[0] < (*r)[1])) s.fail(name + "_range", "needs lo < hi");
    return linspace((*r)[0], (*r)[1], n);
  }
  return {};
}

RobustSpec read_robust(const Section& s) {
  s.allow({"laws", "v_m", "v_m_range", "v_m_points", "delta_mu", "delta_mu_range", "delta_mu_points", "zeta",
           "zeta_range", "zeta_points", "smoothing", "stages"});
  RobustSpec spec;
  if (auto v = s.string_list("laws")) spec.laws = *v;
  spec.v_m = robust_factor(s, "v_m");
  spec.delta_mu = robust_factor(s, "delta_mu");
  spec.zeta = robust_factor(s, "zeta");
  if (auto v = s.number("smoothing")) spec.options.smoothing = *v;
  if (auto v = s.integer("stages")) spec.options.stages = *v;
  return spec;
}

void read_optimize(const Section& s, Scene& scene) {
  s.allow({"objective", "harmonics", "normalisation", "solver", "algorithm", "compare_solver", "compare_max_harmonics",
           "start", "seed", "starts", "x_tol_rel", "f_tol_rel", "max_evaluations", "feasibility_tol",
           "max_exchange_rounds", "initial_cuts", "max_seconds", "evidence_starts", "slew_rate", "coefficient_bound", "belt_speeds", "belt_speed_range",
           "belt_speed_points", "a_T_max", "window_a_T", "window_v0", "window_nodes", "verify", "robust"});
  OptimizeSpec spec;
  OptimizerOptions& o = spec.options;
  if (auto k = s.enumeration<ObjectiveKind>("objective")) o.objective = *k;
  if (const toml::node* n = s.node("harmonics")) {
    if (n->is_integer()) spec.harmonics = {*s.integer("harmonics")};
    else spec.harmonics = *s.integers("harmonics");
  }
  if (auto n = s.enumeration<Normalisation>("normalisation")) o.constraints.normalisation = *n;
  if (auto v = s.enumeration<SolverKind>("solver")) o.solver = *v;
  if (auto v = s.enumeration<NloptAlgorithm>("algorithm")) o.algorithm = *v;
  if (auto v = s.boolean("compare_solver")) spec.compare_solver = *v;
  if (auto v = s.integer("compare_max_harmonics")) spec.compare_max_harmonics = *v;
  if (auto v = s.enumeration<StartKind>("start")) o.start = *v;
  if (auto v = s.integer("seed")) {
    if (*v < 0) s.fail("seed", "must be >= 0, got " + std::to_string(*v));
    o.seed = static_cast<unsigned>(*v);
  }
  if (auto v = s.integer("starts")) o.starts = *v;
  if (auto v = s.number("x_tol_rel")) o.x_tol_rel = *v;
  if (auto v = s.number("f_tol_rel")) o.f_tol_rel = *v;
  if (auto v = s.integer("max_evaluations")) o.max_evaluations = *v;
  if (auto v = s.number("feasibility_tol")) o.feasibility_tol = *v;
  if (auto v = s.integer("max_exchange_rounds")) o.max_exchange_rounds = *v;
  if (auto v = s.number("max_seconds")) o.max_seconds = *v;
  if (auto v = s.integer("initial_cuts")) o.initial_cuts = *v;
  if (auto v = s.integer("evidence_starts")) spec.certificate.evidence_starts = *v;
  if (auto v = s.number("slew_rate")) o.constraints.slew_rate = *v;
  if (auto v = s.number("coefficient_bound")) o.constraints.coefficient_bound = *v;
  if (s.has("belt_speeds") && s.has("belt_speed_range"))
    s.fail("belt_speed_range", "give exactly one of belt_speeds and belt_speed_range");
  if (s.has("belt_speed_points") && !s.has("belt_speed_range"))
    s.fail("belt_speed_points", "only applies with belt_speed_range = [lo, hi]");
  if (auto v = s.numbers("belt_speeds")) spec.belt_speeds = *v;
  if (auto r = s.range("belt_speed_range")) {
    spec.belt_speeds_from_range = true;
    spec.belt_speed_range = *r;
  }
  if (auto v = s.integer("belt_speed_points")) spec.belt_speed_points = *v;
  if (auto v = s.number("a_T_max")) spec.a_T_max = *v;
  if (auto r = s.range("window_a_T")) spec.window_a_T = *r;
  if (auto r = s.range("window_v0")) spec.window_v0 = *r;
  if (auto v = s.integer("window_nodes")) spec.window_nodes = *v;
  if (auto t = s.sub_table("verify")) spec.verify = read_convergence(Section(*t, s.key("verify"), scene), scene, false);
  if (auto t = s.sub_table("robust")) spec.robust = read_robust(Section(*t, s.key("robust"), scene));
  scene.optimize = spec;
}

void read_pareto(const Section& s, Scene& scene) {
  s.allow({"normalisation", "harmonics", "points", "starts", "seed", "optima", "slew_rate", "coefficient_bound",
           "max_seconds"});
  ParetoSpec spec;
  OptimizerOptions& o = spec.options.optimizer;
  if (auto n = s.enumeration<Normalisation>("normalisation")) o.constraints.normalisation = *n;
  if (const toml::node* n = s.node("harmonics")) {
    if (n->is_integer()) spec.harmonics = {*s.integer("harmonics")};
    else spec.harmonics = *s.integers("harmonics");
  }
  if (auto v = s.integer("points")) spec.options.points = *v;
  if (auto v = s.integer("starts")) spec.options.starts = *v;
  if (auto v = s.integer("seed")) {
    if (*v < 0) s.fail("seed", "must be >= 0, got " + std::to_string(*v));
    o.seed = static_cast<unsigned>(*v);
  }
  if (auto v = s.boolean("optima")) spec.optima = *v;
  if (auto v = s.number("slew_rate")) o.constraints.slew_rate = *v;
  if (auto v = s.number("coefficient_bound")) o.constraints.coefficient_bound = *v;
  if (auto v = s.number("max_seconds")) o.max_seconds = *v;
  scene.pareto = spec;
}

void read_simulate(const Section& s, Scene& scene) {
  s.allow({"effects", "t_end", "initial", "initial_x", "initial_v", "v0", "tangential", "normal", "outputs",
           "verdict", "floquet", "integrator"});
  SimulateSpec spec;
  if (const toml::node* n = s.node("effects")) {
    spec.effects.clear();
    for (const auto& e : s.array("effects", *n)) {
      auto str = e.as_string();
      if (!str) s.wrong_type("effects", "an array of strings", e);
      std::vector<std::string> names;
      std::optional<SimEffect> found;
      for (const auto& [v, name] : EnumNames<SimEffect>::table) {
        names.emplace_back(name);
        if (name == str->get()) found = v;
      }
      if (!found) s.fail("effects", unknown_name_message("effect", str->get(), names));
      if (std::find(spec.effects.begin(), spec.effects.end(), *found) != spec.effects.end())
        s.fail("effects", "effect '" + str->get() + "' listed twice");
      spec.effects.push_back(*found);
    }
  }
  if (auto v = s.number("t_end")) spec.t_end = *v;
  if (auto v = s.enumeration<SimInitial>("initial")) spec.initial = *v;
  if (s.has("initial_x") || s.has("initial_v")) {
    if (s.has("initial") && spec.initial != SimInitial::given)
      s.fail(s.has("initial_x") ? "initial_x" : "initial_v",
             "initial_x / initial_v only apply with initial = \"given\" (or without initial)");
    spec.initial = SimInitial::given;
    spec.initial_x = s.number("initial_x").value_or(0.0);
    spec.initial_v = s.number("initial_v").value_or(0.0);
  }
  if (auto v = s.number_list("v0")) spec.v0 = *v;
  if (auto t = s.sub_table("tangential")) {
    Section ts(*t, s.key("tangential"), scene);
    ts.allow({"waveform", "D_T", "D_T_range", "D_T_points", "R_T"});
    SimTangentialSpec tg;
    auto w = ts.string_list("waveform");
    if (!w) ts.fail("waveform", "missing: name a [[waveform]] label (or a list of labels)");
    tg.waveforms = *w;
    if (ts.has("D_T") && ts.has("D_T_range")) ts.fail("D_T_range", "give exactly one of D_T and D_T_range");
    if (ts.has("D_T_points") && !ts.has("D_T_range")) ts.fail("D_T_points", "only applies with D_T_range = [lo, hi]");
    if (auto d = ts.number_list("D_T")) tg.D_T = *d;
    if (auto r = ts.range("D_T_range")) {
      tg.D_T_from_range = true;
      tg.D_T_range = *r;
    }
    if (auto p = ts.integer("D_T_points")) tg.D_T_points = *p;
    if (auto r = ts.number("R_T")) tg.R_T = *r;
    spec.tangential = tg;
  }
  if (auto t = s.sub_table("normal")) {
    Section ns(*t, s.key("normal"), scene);
    ns.allow({"waveform", "a_N", "R_N"});
    SimNormalSpec nm;
    auto w = ns.string("waveform");
    if (!w) ns.fail("waveform", "missing: name a [[waveform]] label");
    nm.waveform = *w;
    if (auto a = ns.number("a_N")) nm.a_N = *a;
    if (auto r = ns.number("R_N")) nm.R_N = *r;
    spec.normal = nm;
  }
  if (auto t = s.sub_table("outputs")) {
    Section os(*t, s.key("outputs"), scene);
    os.allow({"series", "series_interval", "series_from", "poincare", "poincare_from", "envelope", "stick_fraction", "frequency",
              "dither_power", "energy", "verdict", "floquet"});
    SimOutputsSpec& o = spec.outputs;
    if (auto b = os.boolean("series")) o.series = *b;
    if (auto v = os.number("series_interval")) o.series_interval = *v;
    if (auto v = os.number("series_from")) o.series_from = *v;
    if (auto v = os.number("poincare_from")) o.poincare_from = *v;
    if (auto b = os.boolean("poincare")) o.poincare = *b;
    if (auto b = os.boolean("envelope")) o.envelope = *b;
    if (auto b = os.boolean("stick_fraction")) o.stick_fraction = *b;
    if (auto b = os.boolean("frequency")) o.frequency = *b;
    if (auto b = os.boolean("dither_power")) o.dither_power = *b;
    if (auto b = os.boolean("energy")) o.energy = *b;
    if (auto b = os.boolean("verdict")) o.verdict = *b;
    if (auto b = os.boolean("floquet")) o.floquet = *b;
  }
  if (auto t = s.sub_table("floquet")) {
    Section fs(*t, s.key("floquet"), scene);
    fs.allow({"section_phase", "max_iterations", "tolerance", "bisection_tol"});
    SimFloquetSpec& f = spec.floquet;
    if (auto x = fs.number("section_phase")) f.options.section_phase = *x;
    if (auto x = fs.integer("max_iterations")) f.options.max_iterations = *x;
    if (auto x = fs.number("tolerance")) f.options.tolerance = *x;
    if (auto x = fs.number("bisection_tol")) f.bisection_tol = *x;
  }
  if (auto t = s.sub_table("verdict")) {
    Section vs(*t, s.key("verdict"), scene);
    std::vector<std::string> valid{"perturbation", "duration", "skip", "bisection_tol"};
    valid.insert(valid.end(), long_run_keys.begin(), long_run_keys.end());
    vs.allow(valid);
    SimVerdictSpec& v = spec.verdict;
    if (auto x = vs.number("perturbation")) v.growth.perturbation = *x;
    if (auto x = vs.number("duration")) v.growth.duration = *x;
    if (auto x = vs.number("skip")) v.growth.skip = *x;
    read_long_run(vs, v.long_run);
    if (auto x = vs.number("bisection_tol")) v.bisection_tol = *x;
  }
  if (auto t = s.sub_table("integrator")) read_integrator(Section(*t, s.key("integrator"), scene), spec.integrator);
  scene.simulate = spec;
}

void read_basin(const Section& s, Scene& scene) {
  s.allow({"v0", "t_end", "x_range", "v_range", "sampling", "points", "seed", "cells", "reached", "tangential", "verdict",
           "integrator", "sweep", "map"});
  BasinSpec spec;
  BasinOptions& o = spec.options;
  if (auto v = s.number("v0")) spec.v0 = *v;
  if (auto v = s.number("t_end")) o.t_end = *v;
  auto x = s.range("x_range");
  auto v = s.range("v_range");
  if (!x) s.fail("x_range", "missing: the region of initial displacements, x_range = [lo, hi]");
  if (!v) s.fail("v_range", "missing: the region of initial velocities, v_range = [lo, hi]");
  o.region = {(*x)[0], (*x)[1], (*v)[0], (*v)[1]};
  if (auto m = s.enumeration<BasinSampling>("sampling")) o.sampling = *m;
  const bool grid = o.sampling == BasinSampling::grid;
  for (const char* k : {"points", "seed"})
    if (grid && s.has(k)) s.fail(k, "only applies with sampling = \"random\" (a grid takes cells = [nx, ny])");
  if (!grid && s.has("cells")) s.fail("cells", "only applies with sampling = \"grid\" (random sampling takes points and seed)");
  if (auto n = s.integer("points")) o.points = *n;
  if (const toml::node* n = s.node("seed")) {
    auto i = n->as_integer();
    if (!i) s.wrong_type("seed", "an integer", *n);
    if (i->get() < 0) s.fail("seed", "must be >= 0, got " + std::to_string(i->get()));
    o.seed = static_cast<std::uint64_t>(i->get());
  }
  if (auto c = s.integers("cells")) {
    if (c->size() != 2) s.fail("cells", "expected [nx, ny], got " + std::to_string(c->size()) + " integers");
    o.nx = (*c)[0];
    o.ny = (*c)[1];
  }
  if (auto names = s.string_list("reached")) {
    o.reached.clear();
    std::vector<std::string> valid;
    for (const auto& [state, name] : EnumNames<LongRunState>::table) valid.emplace_back(name);
    for (const auto& name : *names) {
      const auto it = std::find(valid.begin(), valid.end(), name);
      if (it == valid.end()) s.fail("reached", unknown_name_message("long-run state", name, valid));
      const LongRunState state = EnumNames<LongRunState>::table[static_cast<std::size_t>(it - valid.begin())].first;
      if (std::find(o.reached.begin(), o.reached.end(), state) != o.reached.end())
        s.fail("reached", "state '" + name + "' listed twice");
      o.reached.push_back(state);
    }
  }
  if (auto t = s.sub_table("tangential")) {
    Section ts(*t, s.key("tangential"), scene);
    ts.allow({"waveform", "D_T", "R_T"});
    auto w = ts.string("waveform");
    if (!w) ts.fail("waveform", "missing: name a [[waveform]] label");
    spec.waveform = *w;
    if (auto d = ts.number("D_T")) spec.D_T = *d;
    if (auto r = ts.number("R_T")) spec.R_T = *r;
  }
  if (auto t = s.sub_table("verdict")) {
    Section vs(*t, s.key("verdict"), scene);
    vs.allow(long_run_keys);
    read_long_run(vs, o.long_run);
  }
  if (auto t = s.sub_table("integrator")) read_integrator(Section(*t, s.key("integrator"), scene), o.integrator);
  if (auto t = s.sub_table("sweep")) {
    Section ws(*t, s.key("sweep"), scene);
    ws.allow({"parameter", "values", "range", "range_points"});
    BasinSweepSpec sw;
    auto p = ws.enumeration<BasinParameter>("parameter");
    if (!p) ws.fail("parameter", "missing: the swept parameter, " + enum_choices<BasinParameter>());
    sw.parameter = *p;
    if (ws.has("values") == ws.has("range")) ws.fail("range", "give exactly one of values = [...] and range = [lo, hi]");
    if (ws.has("range_points") && !ws.has("range")) ws.fail("range_points", "only applies with range = [lo, hi]");
    if (auto vals = ws.numbers("values")) sw.values = *vals;
    if (auto r = ws.range("range")) {
      sw.from_range = true;
      sw.range = *r;
    }
    if (auto n = ws.integer("range_points")) sw.range_points = *n;
    spec.sweep = sw;
  }
  if (auto t = s.sub_table("map")) {
    Section ms(*t, s.key("map"), scene);
    ms.allow({"D_T_range", "D_T_points", "v0_range", "v0_points"});
    BasinMapSpec m;
    auto dither = ms.range("D_T_range");
    auto belt = ms.range("v0_range");
    if (!dither) ms.fail("D_T_range", "missing: the dither amplitudes of the map, D_T_range = [lo, hi]");
    if (!belt) ms.fail("v0_range", "missing: the belt speeds of the map, v0_range = [lo, hi]");
    m.D_T_range = *dither;
    m.v0_range = *belt;
    if (auto n = ms.integer("D_T_points")) m.D_T_points = *n;
    if (auto n = ms.integer("v0_points")) m.v0_points = *n;
    spec.map = m;
  }
  scene.basin = spec;
}

}  // namespace

Scene parse_scene_string(const std::string& text, const std::filesystem::path& file) {
  Scene scene = default_scene(file.stem().string());
  scene.file = file.string();
  scene.description = leading_comments(text);

  toml::table root;
  try {
    root = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw SceneError({scene.file, line_of(e.source())}, "", "TOML syntax error: " + std::string(e.description()));
  }

  std::vector<std::string> sections{"scene",  "system",    "friction",  "waveform", "averaging", "stability",
                                    "table",  "friction_curves", "thresholds", "intervals", "points", "map",
                                    "optimize", "pareto", "simulate", "verify", "basin"};
  for (const auto& m : section_modules()) sections.push_back(m.name);
  for (auto&& [k, v] : root) {
    const std::string name(k.str());
    scene.lines[name] = line_of(k.source());
    if (std::find(sections.begin(), sections.end(), name) == sections.end())
      throw SceneError(scene.where(name), name, unknown_name_message("section", name, sections));
  }

  if (auto t = sub_table(root, "scene", scene)) {
    Section s(*t, "scene", scene);
    s.allow({"name", "title", "full_data"});
    if (auto n = s.string("name")) scene.name = *n;
    if (auto ti = s.string("title")) scene.title = *ti;
    if (auto fd = s.boolean("full_data")) scene.full_data = *fd;
  }
  if (auto t = sub_table(root, "system", scene)) {
    read_keys(Section(*t, "system", scene), system_keys(), scene.system);
  }
  if (auto t = sub_table(root, "friction", scene)) {
    Section s(*t, "friction", scene);
    if (auto law = s.string("law")) scene.friction.law = *law;
    std::vector<std::string> valid{"law"};
    std::vector<std::string> names;
    for (const auto& info : friction_laws()) {
      names.push_back(info.name);
      if (info.name == scene.friction.law)
        for (const auto& p : info.defaults) valid.push_back(p.name);
    }
    if (std::find(names.begin(), names.end(), scene.friction.law) == names.end())
      s.fail("law", unknown_name_message("friction law", scene.friction.law, names));
    s.allow(valid);
    scene.friction.parameters.clear();
    for (std::size_t i = 1; i < valid.size(); ++i)
      if (auto x = s.number(valid[i])) scene.friction.parameters.push_back({valid[i], *x, ""});
  }
  if (const toml::node* n = root.get("waveform")) {
    const toml::array* arr = n->as_array();
    if (!arr || !arr->is_array_of_tables())
      throw SceneError(scene.where("waveform"), "waveform", "expected [[waveform]] tables, got " + type_name(*n));
    const std::filesystem::path dir = file.parent_path();
    for (std::size_t i = 0; i < arr->size(); ++i) {
      Section s(*arr->get(i)->as_table(), "waveform[" + std::to_string(i + 1) + "]", scene);
      read_waveform(s, scene, dir);
    }
  }
  if (auto t = sub_table(root, "averaging", scene)) {
    read_keys(Section(*t, "averaging", scene), averaging_keys(), scene.averaging);
  }
  if (auto t = sub_table(root, "stability", scene)) {
    read_keys(Section(*t, "stability", scene), stability_keys(), scene.stability);
  }
  if (auto t = sub_table(root, "table", scene)) {
    read_keys(Section(*t, "table", scene), table_keys(), scene.table.emplace());
  }
  if (auto t = sub_table(root, "friction_curves", scene)) {
    Section s(*t, "friction_curves", scene);
    s.allow({"a_T_over_v_m", "a_T", "v_range", "points"});
    FrictionCurvesSpec spec;
    if (s.has("a_T_over_v_m") && s.has("a_T")) s.fail("a_T", "give exactly one of a_T_over_v_m and a_T");
    if (auto a = s.numbers("a_T")) {
      spec.a_T_given_over_v_m = false;
      spec.a_T_over_v_m.clear();
      spec.a_T = *a;
    } else {
      spec.a_T_over_v_m = s.numbers("a_T_over_v_m").value_or(std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0});
    }
    if (auto r = s.range("v_range")) spec.v_range = *r;
    if (auto p = s.integer("points")) spec.points = *p;
    scene.friction_curves = spec;
  }
  if (auto t = sub_table(root, "thresholds", scene)) {
    read_keys(Section(*t, "thresholds", scene), thresholds_keys(), scene.thresholds.emplace());
  }
  if (auto t = sub_table(root, "intervals", scene)) {
    read_keys(Section(*t, "intervals", scene), intervals_keys(), scene.intervals.emplace());
  }
  if (auto t = sub_table(root, "points", scene)) {
    read_keys(Section(*t, "points", scene), points_keys(), scene.points.emplace());
  }
  if (auto t = sub_table(root, "map", scene)) {
    Section s(*t, "map", scene);
    s.allow({"a_T_range", "v0_range", "cells", "boundary_points", "area"});
    MapSpec spec;
    auto a = s.range("a_T_range");
    auto v = s.range("v0_range");
    if (!a) s.fail("a_T_range", "missing: a map needs a_T_range = [lo, hi]");
    if (!v) s.fail("v0_range", "missing: a map needs v0_range = [lo, hi]");
    spec.a_T_range = *a;
    spec.v0_range = *v;
    if (auto c = s.integers("cells")) {
      if (c->size() != 2) s.fail("cells", "expected [n_a, n_v], got " + std::to_string(c->size()) + " integers");
      spec.cells = {(*c)[0], (*c)[1]};
    }
    if (auto b = s.integer("boundary_points")) spec.boundary_points = *b;
    if (auto ar = s.boolean("area")) spec.area = *ar;
    scene.map = spec;
  }
  if (auto t = sub_table(root, "optimize", scene)) read_optimize(Section(*t, "optimize", scene), scene);
  if (auto t = sub_table(root, "pareto", scene)) read_pareto(Section(*t, "pareto", scene), scene);
  if (auto t = sub_table(root, "simulate", scene)) read_simulate(Section(*t, "simulate", scene), scene);
  if (auto t = sub_table(root, "verify", scene)) scene.verify = read_convergence(Section(*t, "verify", scene), scene, true);
  if (auto t = sub_table(root, "basin", scene)) read_basin(Section(*t, "basin", scene), scene);
  for (const auto& m : section_modules())
    if (auto t = sub_table(root, m.name, scene)) scene.registered.emplace_back(m.name, m.parse(Section(*t, m.name, scene), scene));
  if (scene.output_sections().empty()) {
    std::string names = "[table], [friction_curves], [thresholds], [intervals], [points], [map], [optimize], [pareto], "
                        "[simulate], [verify], [basin]";
    for (const auto& m : section_modules()) names += ", [" + m.name + "]";
    throw SceneError({scene.file, 0}, "", "the scene asks for nothing: add at least one of " + names);
  }

  validate_scene(scene);
  return scene;
}

Scene parse_scene_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError({path.string(), 0}, "", "cannot open scene file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_scene_string(buffer.str(), path);
}

}  // namespace quench::app
