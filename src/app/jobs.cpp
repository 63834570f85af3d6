#include "app/jobs.hpp"

#include <chrono>
#include <cmath>

#include "app/incomplete.hpp"
#include "app/sampled_data.hpp"

namespace quench::app {

std::vector<double> linspace(double lo, double hi, int n) {
  std::vector<double> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n - 1);
    out[static_cast<std::size_t>(i)] = i == n - 1 ? hi : lo + (hi - lo) * t;
  }
  return out;
}

namespace {

MaybeValue maybe(std::optional<double> v, std::string reason) {
  if (v && std::isfinite(*v)) return {v, ""};
  return {std::nullopt, std::move(reason)};
}
MaybeValue maybe(double v, std::string reason) { return maybe(std::optional<double>(v), std::move(reason)); }

struct Built {
  std::unique_ptr<FrictionLaw> law;
  std::vector<Waveform> waveforms;
};

WaveformInfo describe(const WaveformSpec& spec, const Waveform& wf) {
  WaveformInfo info;
  info.spec = spec;
  info.moments = wf.moments();
  info.scale = wf.scale();
  info.coefficients = wf.sine_coefficients();
  info.sample_count = wf.shape().samples().size();
  return info;
}

TableOutput run_table(const Scene& scene, const TableSpec& spec, const std::vector<WaveformInfo>& infos) {
  TableOutput out;
  for (const auto& info : infos)
    out.rows.push_back({info.spec.label, std::string(to_string(info.spec.shape)), info.spec.normalisation, info.moments});
  (void)scene;
  for (int K : spec.series_harmonics) {
    const Waveform series = Waveform::square_series(K);
    for (Normalisation n : {Normalisation::unit_peak, Normalisation::unit_rms})
      out.series.push_back({K, n, series.normalised(n).moments()});
  }
  return out;
}

// How close (relative) |v| must be to a_T G_max to count as on the singularity: a linspace grid
// point meant to sit on it lands within a few ulps.
constexpr double singular_tolerance = 1e-12;

FrictionCurvesOutput run_curves(const Scene& scene, const FrictionCurvesSpec& spec, const Built& built) {
  FrictionCurvesOutput out;
  const std::vector<double> v = linspace(spec.v_range[0], spec.v_range[1], spec.points);
  for (std::size_t w = 0; w < built.waveforms.size(); ++w) {
    for (double a_T : spec.a_T) {
      const EffectiveFriction eff(*built.law, built.waveforms[w], a_T, scene.averaging);
      FrictionCurve curve;
      curve.waveform = scene.waveforms[w].label;
      curve.a_T = a_T;
      curve.kernel = eff.kernel_name();
      curve.points.reserve(v.size());
      for (double x : v) {
        CurvePoint p;
        p.v = x;
        if (a_T == 0.0 && x == 0.0) {
          p.defined = false;
        } else {
          const EffectiveFrictionPoint e = eff.evaluate(x);
          p.mu_bar = e.value;
          p.slope = e.slope;
          p.sign_change = e.sign_change;
          p.defined = std::isfinite(e.value) && std::isfinite(e.slope);
          const double edge = a_T * built.waveforms[w].G_max();
          p.singular = a_T > 0.0 && std::abs(std::abs(x) - edge) <= singular_tolerance * edge;
        }
        curve.points.push_back(p);
      }
      out.curves.push_back(std::move(curve));
    }
  }
  return out;
}

ThresholdsOutput run_thresholds(const Scene& scene, const ThresholdsSpec& spec, const Built& built) {
  ThresholdsOutput out;
  for (std::size_t w = 0; w < built.waveforms.size(); ++w) {
    const Waveform& wf = built.waveforms[w];
    WaveformThresholds t;
    t.waveform = scene.waveforms[w].label;
    if (const auto* s = dynamic_cast<const StribeckLaw*>(built.law.get())) {
      t.closed_form_law = "stribeck";
      const StribeckThresholds c = stribeck_thresholds(*s, wf, scene.system);
      const std::string why = "radicand of (36) is negative: undithered sliding is stable at every speed";
      t.v2S = maybe(c.v2, why);
      t.aL = maybe(c.aL, why);
      t.v1S = maybe(c.v1, why);
    } else if (const auto* d = dynamic_cast<const DecreasingLaw*>(built.law.get())) {
      t.closed_form_law = "decreasing";
      t.v2D = maybe(decreasing_v2(*d, scene.system),
                    "F (mu_s - mu_m) <= 2 zeta v_m: undithered sliding is stable at every speed");
    }
    const StabilityProblem problem(*built.law, wf, scene.system, scene.stability);
    const NumericalThresholds n = numerical_thresholds(problem, spec.v0_range[0], spec.v0_range[1], spec.a_T_max);
    t.v_upper_undithered = maybe(n.v_upper_undithered, "no unstable v0 in v0_range at a_T = 0");
    t.a_full_quench = maybe(n.a_full_quench, n.note);
    t.v_nose = maybe(n.v_nose, "no full-quench strength found, so no nose");
    out.waveforms.push_back(std::move(t));
  }
  return out;
}

IntervalsOutput run_intervals(const Scene& scene, const IntervalsSpec& spec, const Built& built) {
  IntervalsOutput out;
  for (std::size_t w = 0; w < built.waveforms.size(); ++w) {
    const StabilityProblem problem(*built.law, built.waveforms[w], scene.system, scene.stability);
    const std::string& label = scene.waveforms[w].label;
    for (double a : spec.a_T)
      out.v0_at_a_T.push_back({label, a, problem.unstable_v0(a, spec.v0_range[0], spec.v0_range[1])});
    for (double v : spec.v0)
      out.a_T_at_v0.push_back({label, v, problem.unstable_a_T(v, spec.a_T_range[0], spec.a_T_range[1])});
  }
  return out;
}

PointsOutput run_points(const Scene& scene, const PointsSpec& spec, const Built& built) {
  PointsOutput out;
  for (std::size_t w = 0; w < built.waveforms.size(); ++w) {
    const StabilityProblem problem(*built.law, built.waveforms[w], scene.system, scene.stability);
    for (const auto& [a, v] : spec.at) {
      double D = 0.0;
      try {
        D = problem.damping(a, v);
      } catch (const InputError& e) {
        throw InputError("points.at", "at (a_T, v0) = (" + std::to_string(a) + ", " + std::to_string(v) + "): " + e.what());
      }
      out.verdicts.push_back({scene.waveforms[w].label, a, v, D, D < 0.0});
    }
  }
  return out;
}

MapOutput run_map(const Scene& scene, const MapSpec& spec, const Built& built, const ProgressFactory& progress) {
  MapOutput out;
  const Window window{spec.a_T_range[0], spec.a_T_range[1], spec.v0_range[0], spec.v0_range[1]};
  for (std::size_t w = 0; w < built.waveforms.size(); ++w) {
    const StabilityProblem problem(*built.law, built.waveforms[w], scene.system, scene.stability);
    const std::string& label = scene.waveforms[w].label;
    WaveformMap m;
    m.waveform = label;
    m.map = problem.map(window, spec.cells[0], spec.cells[1], progress ? progress("map " + label) : ProgressCallback{});
    if (spec.boundary_points > 0) {
      const std::vector<double> a = linspace(spec.a_T_range[0], spec.a_T_range[1], spec.boundary_points);
      ProgressCallback bar = progress ? progress("boundaries " + label) : ProgressCallback{};
      for (std::size_t i = 0; i < a.size(); ++i) {
        m.boundaries.push_back({a[i], problem.unstable_v0(a[i], spec.v0_range[0], spec.v0_range[1])});
        if (bar) bar(i + 1, a.size());
      }
    }
    if (spec.area) m.area = problem.unstable_area(window);
    out.waveforms.push_back(std::move(m));
  }
  return out;
}

template <class F>
auto in_section(const Scene& scene, const std::string& section, F&& f) {
  try {
    return f();
  } catch (const InputError& e) {
    rethrow_in_scene(scene, section, e);
  }
}

}  // namespace

SceneResults run_scene(const Scene& scene, const ProgressFactory& progress) {
  const auto start = std::chrono::steady_clock::now();
  SceneResults r;
  r.scene = scene;
  Built built;
  built.law = in_section(scene, "friction", [&] { return make_friction_law(scene.friction.law, scene.friction.parameter_map()); });
  for (std::size_t i = 0; i < scene.waveforms.size(); ++i) {
    const std::string section = "waveform[" + std::to_string(i + 1) + "]";
    built.waveforms.push_back(in_section(scene, section, [&] { return build_waveform(scene.waveforms[i]); }));
    r.waveforms.push_back(describe(scene.waveforms[i], built.waveforms.back()));
    if (auto change = symmetrize_change(scene.waveforms[i])) r.notices.warn(section + ".symmetrize", *change);
  }
  if (scene.table) r.table = in_section(scene, "table", [&] { return run_table(scene, *scene.table, r.waveforms); });
  if (scene.friction_curves)
    r.friction_curves = in_section(scene, "friction_curves", [&] { return run_curves(scene, *scene.friction_curves, built); });
  if (scene.thresholds)
    r.thresholds = in_section(scene, "thresholds", [&] { return run_thresholds(scene, *scene.thresholds, built); });
  if (scene.intervals)
    r.intervals = in_section(scene, "intervals", [&] { return run_intervals(scene, *scene.intervals, built); });
  if (scene.points) r.points = in_section(scene, "points", [&] { return run_points(scene, *scene.points, built); });
  if (scene.optimize) {
    try {
      r.optimize = run_optimize(scene, *scene.optimize, *built.law, progress);
    } catch (const InputError& e) {
      rethrow_in_optimize(scene, e);
    }
    // The map draws the optimum of the largest K against the named waveforms (laws with a map).
    const bool mapped_law = dynamic_cast<const StribeckLaw*>(built.law.get()) != nullptr ||
                            dynamic_cast<const DecreasingLaw*>(built.law.get()) != nullptr;
    if (scene.map && mapped_law)
      if (auto w = optimum_waveform(r.scene, *r.optimize)) {
        r.optimize->map_waveform = w->label;
        built.waveforms.push_back(in_section(scene, "optimize", [&] { return build_waveform(*w); }));
        r.waveforms.push_back(describe(*w, built.waveforms.back()));
        r.scene.waveforms.push_back(std::move(*w));
      }
  }
  if (scene.pareto)
    r.pareto = in_section(scene, "pareto", [&] { return run_pareto(scene, *scene.pareto, *built.law, progress); });
  if (scene.simulate)
    r.simulate = in_section(scene, "simulate", [&] { return run_simulate(scene, *scene.simulate, *built.law, progress); });
  if (scene.verify)
    r.verify = in_section(scene, "verify", [&] {
      std::vector<LabelledWaveform> waveforms;
      for (const auto& label : scene.verify->waveforms)
        for (std::size_t i = 0; i < scene.waveforms.size(); ++i)
          if (scene.waveforms[i].label == label) waveforms.push_back({label, built.waveforms[i]});
      return run_convergence(scene, *scene.verify, *built.law, waveforms, progress ? progress("verify") : ProgressCallback{});
    });
  if (scene.basin)
    r.basin = in_section(scene, "basin", [&] { return run_basin(scene, *scene.basin, *built.law, progress); });
  if (r.scene.map) r.map = in_section(scene, "map", [&] { return run_map(r.scene, *r.scene.map, built, progress); });
  collect_incomplete(r, r.notices);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace quench::app
