// The evaluator's jobs: waveform table, friction curves, thresholds, intervals, points, maps.
#include "quench/studies/jobs.hpp"

#include <chrono>
#include <cmath>


namespace quench::studies {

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

// Calls f(w, problem) for every waveform w of the scene in order, with its stability problem,
// after checking the stop (reported as `job`).
template <class F>
void for_each_problem(const Scene& scene, const BuiltScene& built, const RunContext& ctx, const char* job, F f) {
  for (std::size_t w = 0; w < built.waveforms.size(); ++w) {
    ctx.stop.throw_if_stopped(job);
    const StabilityProblem problem(*built.law, built.waveforms[w], scene.system, scene.stability);
    f(w, problem);
  }
}

}  // namespace

WaveformInfo describe(const WaveformSpec& spec, const Waveform& wf) {
  WaveformInfo info;
  info.spec = spec;
  info.moments = wf.moments();
  info.scale = wf.scale();
  info.coefficients = wf.sine_coefficients();
  info.sample_count = wf.shape().samples().size();
  return info;
}

TableOutput run_table(const Scene& scene, const TableSpec& spec, const std::vector<WaveformInfo>& infos, const RunContext& ctx) {
  TableOutput out;
  for (const auto& info : infos)
    out.rows.push_back({info.spec.label, std::string(to_string(info.spec.shape)), info.spec.normalisation, info.moments});
  (void)scene;
  for (int K : spec.series_harmonics) {
    ctx.stop.throw_if_stopped("table");
    const Waveform series = Waveform::square_series(K);
    for (Normalisation n : {Normalisation::unit_peak, Normalisation::unit_rms})
      out.series.push_back({K, n, series.normalised(n).moments()});
  }
  return out;
}

// How close (relative) |v| must be to a_T G_max to count as on the singularity: a linspace grid
// point meant to sit on it lands within a few ulps.
constexpr double singular_tolerance = 1e-12;

FrictionCurvesOutput run_curves(const Scene& scene, const FrictionCurvesSpec& spec, const BuiltScene& built,
                                const RunContext& ctx) {
  FrictionCurvesOutput out;
  const std::vector<double> v = linspace(spec.v_range[0], spec.v_range[1], spec.points);
  for (std::size_t w = 0; w < built.waveforms.size(); ++w) {
    ctx.stop.throw_if_stopped("friction curves");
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

ThresholdsOutput run_thresholds(const Scene& scene, const ThresholdsSpec& spec, const BuiltScene& built, const RunContext& ctx) {
  ThresholdsOutput out;
  for_each_problem(scene, built, ctx, "thresholds", [&](std::size_t w, const StabilityProblem& problem) {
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
      t.condition_32 = c.condition_32;
    } else if (const auto* d = dynamic_cast<const DecreasingLaw*>(built.law.get())) {
      t.closed_form_law = "decreasing";
      t.v2D = maybe(decreasing_v2(*d, scene.system),
                    "F (mu_s - mu_m) <= 2 zeta v_m: undithered sliding is stable at every speed");
    }
    const NumericalThresholds n = numerical_thresholds(problem, spec.v0_range[0], spec.v0_range[1], spec.a_T_max);
    t.v_upper_undithered = maybe(n.v_upper_undithered, "no unstable v0 in v0_range at a_T = 0");
    t.a_full_quench = maybe(n.a_full_quench, n.note);
    t.v_nose = maybe(n.v_nose, "no full-quench strength found, so no nose");
    out.waveforms.push_back(std::move(t));
  });
  return out;
}

IntervalsOutput run_intervals(const Scene& scene, const IntervalsSpec& spec, const BuiltScene& built, const RunContext& ctx) {
  IntervalsOutput out;
  for_each_problem(scene, built, ctx, "intervals", [&](std::size_t w, const StabilityProblem& problem) {
    const std::string& label = scene.waveforms[w].label;
    for (double a : spec.a_T)
      out.v0_at_a_T.push_back({label, a, problem.unstable_v0(a, spec.v0_range[0], spec.v0_range[1])});
    for (double v : spec.v0)
      out.a_T_at_v0.push_back({label, v, problem.unstable_a_T(v, spec.a_T_range[0], spec.a_T_range[1])});
  });
  return out;
}

PointsOutput run_points(const Scene& scene, const PointsSpec& spec, const BuiltScene& built, const RunContext& ctx) {
  PointsOutput out;
  for_each_problem(scene, built, ctx, "points", [&](std::size_t w, const StabilityProblem& problem) {
    for (const auto& [a, v] : spec.at) {
      double D = 0.0;
      try {
        D = problem.damping(a, v);
      } catch (const InputError& e) {
        throw InputError("points.at", "at (a_T, v0) = (" + std::to_string(a) + ", " + std::to_string(v) + "): " + e.what());
      }
      out.verdicts.push_back({scene.waveforms[w].label, a, v, D, D < 0.0});
    }
  });
  return out;
}

MapOutput run_map(const Scene& scene, const MapSpec& spec, const BuiltScene& built, const RunContext& ctx) {
  MapOutput out;
  const Window window{spec.a_T_range[0], spec.a_T_range[1], spec.v0_range[0], spec.v0_range[1]};
  for_each_problem(scene, built, ctx, "map", [&](std::size_t w, const StabilityProblem& problem) {
    const std::string& label = scene.waveforms[w].label;
    WaveformMap m;
    m.waveform = label;
    m.map = problem.map(window, spec.cells[0], spec.cells[1], ctx.progress_for("map " + label));
    if (spec.boundary_points > 0) {
      const std::vector<double> a = linspace(spec.a_T_range[0], spec.a_T_range[1], spec.boundary_points);
      const ProgressCallback bar = ctx.progress_for("boundaries " + label);
      for (std::size_t i = 0; i < a.size(); ++i) {
        m.boundaries.push_back({a[i], problem.unstable_v0(a[i], spec.v0_range[0], spec.v0_range[1])});
        bar(i + 1, a.size());
      }
    }
    if (spec.area) m.area = problem.unstable_area(window);
    out.waveforms.push_back(std::move(m));
  });
  return out;
}

}  // namespace quench::studies
