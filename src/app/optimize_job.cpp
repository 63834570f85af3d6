// The [optimize] job: one optimisation per K (and the other backend when asked), measured by the
// app independently of the optimizer (continuum recheck, L2 distance to the square wave).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/jobs.hpp"

namespace quench::app {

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

/// [optimize.verify]: the optimum of the largest K (and the references) by simulation.
void verify_optimum(const Scene& scene, const OptimizeSpec& spec, const FrictionLaw& law, const ProgressFactory& progress,
                    OptimizeOutput& out) {
  const auto optimum = optimum_waveform(scene, out);
  if (!optimum) {
    out.verify_reason = "no K produced coefficients: there is no optimum to verify";
    return;
  }
  try {
    std::vector<LabelledWaveform> waveforms{{optimum->label, build_waveform(*optimum)}};
    if (spec.verify->references)
      for (auto& r : reference_shapes(spec.options.constraints.normalisation)) waveforms.push_back(std::move(r));
    out.verify = run_convergence(scene, *spec.verify, law, waveforms,
                                 progress ? progress("optimize verify") : ProgressCallback{});
  } catch (const InputError& e) {
    rethrow_in_scene(scene, "optimize.verify", e);
  }
}

}  // namespace

OptimizeOutput run_optimize(const Scene& scene, const OptimizeSpec& spec, const FrictionLaw& law,
                            const ProgressFactory& progress) {
  OptimizeOutput out;
  const ObjectiveContext context = objective_context(scene, spec, law);
  const Normalisation n = spec.options.constraints.normalisation;
  const auto objective = make_objective(spec.options.objective, context);
  for (const auto& [name, w] : reference_shapes(n)) out.references.push_back({name, objective->reported_for(w), w.moments()});
  ProgressCallback bar = progress ? progress("optimize " + std::string(to_string(spec.options.objective))) : ProgressCallback{};
  for (std::size_t i = 0; i < spec.harmonics.size(); ++i) {
    OptimizeRow row;
    row.harmonics = spec.harmonics[i];
    OptimizerOptions o = spec.options;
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
      if (row.other->certificate.kind == CertificateKind::local)
        row.other->certificate.message = "local; see the " + std::string(to_string(spec.options.solver)) +
                                         " run's multistart evidence";
      row.solver_difference = std::abs(row.primary.result.objective - row.other->result.objective);
    }
    out.rows.push_back(std::move(row));
    if (bar) bar(i + 1, spec.harmonics.size());
  }
  if (spec.verify) verify_optimum(scene, spec, law, progress, out);
  return out;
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

}  // namespace quench::app
