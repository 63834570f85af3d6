// The [optimize] job: one optimisation per K (and the other backend when asked), measured by the
// app independently of the optimizer (continuum recheck, L2 distance to the square wave).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "quench/studies/jobs.hpp"

namespace quench::studies {

OptimizeRun measure_run(SolverKind solver, OptimizationResult result, const WaveformConstraints& c) {
  OptimizeRun run;
  run.solver = solver;
  if (result.b.empty()) {
    run.l2_to_square = run.gap = run.worst_violation = std::nan("");
  } else {
    run.l2_to_square = l2_distance_to_square(result.b);
    run.gap = std::numbers::pi / 2 - result.moments.G_max;
    const double worst = std::max(check_continuum(result.b, c).worst, finite_constraint_violation(result.b, c));
    run.worst_violation = std::max(0.0, worst);
    // 1e-6: far above the solvers' rounding of an active peak (~1e-11), far below a bound's effect
    run.below_unit_peak = c.normalisation == Normalisation::unit_peak && result.moments.peak < 1.0 - 1e-6;
  }
  run.result = std::move(result);
  return run;
}

namespace {

/// Flags a result that is worse than the (feasible) sine of the constraint's normalisation.
void cross_check(OptimizeRun& run, const Objective& objective, const OptimizerOptions& o) {
  if (run.result.b.empty()) return;
  std::vector<double> sine(run.result.b.size(), 0.0);
  sine[0] = o.constraints.normalisation == Normalisation::unit_rms ? std::sqrt(2.0) : 1.0;
  const WaveformConstraints& c = o.constraints;
  if (std::max(check_continuum(sine, c).worst, finite_constraint_violation(sine, c)) > o.feasibility_tol) return;
  const double at_sine = objective.evaluate(sine, {});
  const double at_result = objective.evaluate(run.result.b, {});
  run.worse_than_sine = at_result > at_sine + 1e-9 * (1.0 + std::abs(at_sine));
}

SolverKind other_solver(SolverKind s) { return s == SolverKind::nlopt ? SolverKind::ipopt : SolverKind::nlopt; }

/// The exact named shapes under the optimisation's normalisation: the references.
std::vector<LabelledWaveform> reference_shapes(Normalisation n) {
  return {{"sine", Waveform::sine().normalised(n)},
          {"triangle", Waveform::triangle().normalised(n)},
          {"square", Waveform::square().normalised(n)}};
}

/// The waveforms [optimize.verify] simulates: `first` (and the references when asked).
std::vector<LabelledWaveform> verified_waveforms(const OptimizeSpec& spec, std::vector<LabelledWaveform> first) {
  if (spec.verify->references)
    for (auto& r : reference_shapes(spec.options.constraints.normalisation)) first.push_back(std::move(r));
  return first;
}

/// [optimize.verify]: the optimum of the largest K (and the references) by simulation.
void verify_optimum(const Scene& scene, const OptimizeSpec& spec, const FrictionLaw& law, const RunContext& ctx,
                    OptimizeOutput& out) {
  const auto optimum = optimum_waveform(scene, out);
  if (!optimum) {
    out.verify_reason = "no K produced coefficients: there is no optimum to verify";
    return;
  }
  try {
    out.verify = run_convergence(scene, *spec.verify, law, verified_waveforms(spec, {{optimum->label, build_waveform(*optimum)}}),
                                 ctx, "optimize verify");
  } catch (const InputError& e) {
    rethrow_in_scene(scene, "optimize.verify", e);
  }
}

/// [optimize.verify] with [optimize.robust]: the robust optimum of the largest K, the nominal
/// optimum of that K and the references, simulated at the robust optimum's worst scenario.
void verify_robust(const Scene& scene, const OptimizeSpec& spec, const ScenarioSet& set, const RunContext& ctx,
                   OptimizeOutput& out) {
  const RobustRow* best = nullptr;
  for (const auto& r : out.robust)
    if (!r.robust.result.b.empty() && (best == nullptr || r.harmonics > best->harmonics)) best = &r;
  if (best == nullptr) {
    out.verify_reason = "no K produced a robust optimum to verify";
    return;
  }
  const std::string K = std::to_string(best->harmonics);
  std::vector<LabelledWaveform> waveforms{{"robust K=" + K, Waveform::fourier(best->robust.result.b)}};
  for (const auto& row : out.rows)
    if (row.harmonics == best->harmonics && !row.primary.result.b.empty())
      waveforms.push_back({"nominal K=" + K, Waveform::fourier(row.primary.result.b)});
  // Scenarios tied for the worst case (within 1e-9) are all worst; of them, the one where the
  // nominal optimum does worst shows the two optima's difference best.
  const std::vector<double>& v = best->robust.scenario_values;
  std::size_t at = best->robust.worst;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i] >= v[best->robust.worst] - 1e-9 * std::abs(v[best->robust.worst]) && i < best->nominal_values.size() &&
        best->nominal_values[i] > best->nominal_values[at])
      at = i;
  Scene worst = scene;
  worst.system = set.system(at);
  out.verify_scenario = scenario_label(out.scenarios[at]);
  try {
    out.verify = run_convergence(worst, *spec.verify, set.law(at), verified_waveforms(spec, std::move(waveforms)), ctx,
                                 "optimize verify");
  } catch (const InputError& e) {
    rethrow_in_scene(scene, "optimize.verify", e);
  }
}

/// The wall times of a row's solves, "optimize K=8 nlopt" and "optimize K=8 nlopt objective" (the
/// time in the objective).
void record_solves(const OptimizeRow& row, const RunContext& ctx) {
  for (const OptimizeRun* run : {&row.primary, row.other ? &*row.other : nullptr}) {
    if (run == nullptr) continue;
    const std::string name = "optimize K=" + std::to_string(row.harmonics) + " " + std::string(to_string(run->solver));
    ctx.record(name, run->result.summary.seconds);
    ctx.record(name + " objective", run->result.summary.objective_seconds);
  }
}

/// [optimize.robust] at the K of `row`: the worst-case optimum and both optima's scenario values.
RobustRow robust_row(const OptimizerOptions& o, const ScenarioSet& set, const RobustSpec& spec, const OptimizeRow& row,
                     const Objective& nominal) {
  RobustRow r;
  r.harmonics = row.harmonics;
  r.robust = optimize_robust(o, set, spec.options);
  if (!row.primary.result.b.empty()) {
    r.nominal_values = set.values(row.primary.result.b);
    r.nominal_worst = static_cast<std::size_t>(std::max_element(r.nominal_values.begin(), r.nominal_values.end()) -
                                               r.nominal_values.begin());
    r.nominal_worst_value = r.nominal_values[r.nominal_worst];
  }
  r.nominal_optimum = row.primary.result.b.empty() ? std::nan("") : row.primary.result.objective;
  r.robust_at_nominal = r.robust.result.b.empty() ? std::nan("") : nominal.reported(nominal.evaluate(r.robust.result.b, {}));
  return r;
}

}  // namespace

OptimizeOutput run_optimize(const Scene& scene, const OptimizeSpec& spec, const FrictionLaw& law, const RunContext& ctx) {
  OptimizeOutput out;
  const ObjectiveContext context = objective_context(scene, spec, law);
  const Normalisation n = spec.options.constraints.normalisation;
  const auto objective = make_objective(spec.options.objective, context);
  for (const auto& [name, w] : reference_shapes(n)) out.references.push_back({name, objective->reported_for(w), w.moments()});
  const ProgressCallback bar = ctx.progress_for("optimize " + std::string(to_string(spec.options.objective)));
  for (std::size_t i = 0; i < spec.harmonics.size(); ++i) {
    OptimizeRow row;
    row.harmonics = spec.harmonics[i];
    OptimizerOptions o = ctx.checked(spec.options);
    o.harmonics = row.harmonics;
    row.primary = measure_run(o.solver, optimize_waveform(o, context), o.constraints);
    cross_check(row.primary, *objective, o);
    row.primary.certificate = certify(o, context, row.primary.result.b, row.primary.result.objective, spec.certificate);
    if (!spec.compare_solver) {
      row.other_reason = "compare_solver = false";
    } else if (spec.compare_max_harmonics > 0 && row.harmonics > spec.compare_max_harmonics) {
      row.other_reason = "K > compare_max_harmonics = " + std::to_string(spec.compare_max_harmonics);
    } else {
      o.solver = other_solver(o.solver);
      row.other = measure_run(o.solver, optimize_waveform(o, context), o.constraints);
      cross_check(*row.other, *objective, o);
      // a local certificate's multistart evidence is the primary's (the same starts again would only repeat it)
      CertificateOptions without_evidence = spec.certificate;
      without_evidence.evidence_starts = 0;
      row.other->certificate = certify(o, context, row.other->result.b, row.other->result.objective, without_evidence);
      if (row.other->certificate.kind() == CertificateKind::local)
        row.other->certificate.message = "local; see the " + std::string(to_string(spec.options.solver)) +
                                         " run's multistart evidence";
      row.solver_difference = std::abs(row.primary.result.objective - row.other->result.objective);
    }
    record_solves(out.rows.emplace_back(std::move(row)), ctx);
    bar(i + 1, spec.harmonics.size());
  }
  if (spec.robust) {
    out.scenarios = spec.robust->options.scenarios;
    const ScenarioSet set(spec.options.objective, context, out.scenarios);
    const ProgressCallback rbar = ctx.progress_for("optimize robust");
    for (std::size_t i = 0; i < out.rows.size(); ++i) {
      OptimizerOptions o = ctx.checked(spec.options);
      o.harmonics = out.rows[i].harmonics;
      const ScopedTiming timing(*ctx.stats, "optimize robust K=" + std::to_string(o.harmonics));
      out.robust.push_back(robust_row(o, set, *spec.robust, out.rows[i], *objective));
      rbar(i + 1, out.rows.size());
    }
    if (spec.verify) verify_robust(scene, spec, set, ctx, out);
  } else if (spec.verify) {
    verify_optimum(scene, spec, law, ctx, out);
  }
  return out;
}

std::string scenario_label(const Scenario& s) {
  std::string out = s.law;
  for (const auto& [k, v] : s.parameters) out += " " + k + "=" + format_number(v, 6);
  return out + " zeta=" + format_number(s.zeta, 6);
}

double RobustRow::price() const {
  return robust_at_nominal - nominal_optimum;
}

std::optional<WaveformSpec> optimum_waveform(const Scene& scene, const OptimizeOutput& out) {
  // The largest K whose run is optimal; only when none is, the largest K with coefficients, labelled
  // with its termination so the map and [optimize.verify] never call a non-optimum "optimum".
  const auto largest = [&](bool optimal_only) {
    const OptimizeRow* best = nullptr;
    for (const auto& row : out.rows)
      if (!row.primary.result.b.empty() && (!optimal_only || row.primary.optimal()) &&
          (best == nullptr || row.harmonics > best->harmonics))
        best = &row;
    return best;
  };
  const OptimizeRow* best = largest(true);
  const bool optimal = best != nullptr;
  if (!optimal) best = largest(false);
  if (best == nullptr) return std::nullopt;
  WaveformSpec w;
  w.shape = ShapeKeyword::fourier;
  w.normalisation = Normalisation::as_given;
  w.b = best->primary.result.b;
  w.label = optimal ? "optimum K=" + std::to_string(best->harmonics)
                    : "best found K=" + std::to_string(best->harmonics) + " (" +
                          std::string(to_string(best->primary.result.summary.termination)) + ")";
  const auto taken = [&](const std::string& label) {
    return std::any_of(scene.waveforms.begin(), scene.waveforms.end(), [&](const WaveformSpec& s) { return s.label == label; });
  };
  const std::string base = w.label;
  for (int i = 2; taken(w.label); ++i) w.label = base + " (" + std::to_string(i) + ")";
  return w;
}

}  // namespace quench::studies
