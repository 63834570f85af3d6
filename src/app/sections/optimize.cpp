// [optimize]: one waveform optimisation per K (NLopt or Ipopt), each with its certificate, the
// exact shapes for comparison, and the optional [optimize.robust] worst-case design and
// [optimize.verify] check of the optimum by simulation. The report is optimize_report.cpp.
#include "app/cost_model.hpp"
#include "app/incomplete.hpp"
#include "app/scene_sections.hpp"
#include "app/sections/belt_speed_keys.hpp"
#include "app/sections/optimize_report.hpp"
#include "app/sections/shared_tables.hpp"

namespace quench::app {

namespace {

/// One factor of [optimize.robust]: `name = [values]`, or `name_range = [lo, hi]` with
/// `name_points` (default 3), resolved into the values.
template <class Get>
KeyTable<RobustSpec> robust_factor_rows(const std::string& name, const std::string& what, Get values) {
  using R = RobustSpec;
  return {scene_key<R>(name, values, what + " values (default: the scene's own)"),
          custom_key<R>(
              name + "_range", "[lo, hi]", what + " values equally spaced on [lo, hi]", "lo < hi; exclusive with " + name,
              [name, values](const Section& s, R& spec) {
                auto r = s.range(name + "_range");
                if (!r) return;
                const int n = s.integer(name + "_points").value_or(3);
                if (n < 2 || n > 1000) s.fail(name + "_points", "must be in 2..1000, got " + std::to_string(n));
                if (!((*r)[0] < (*r)[1])) s.fail(name + "_range", "needs lo < hi");
                values(spec) = linspace((*r)[0], (*r)[1], n);
              },
              [](const R&) { return std::string("none"); }),
          read_elsewhere(custom_key<R>(
              name + "_points", "integer", "values on " + name + "_range", "in [2, 1000]", {},
              [](const R&) { return std::string("3"); }))};
}

KeyTable<RobustSpec> robust_keys() {
  using R = RobustSpec;
  KeyTable<R> keys{scene_key<R>("laws", [](R& r) -> auto& { return r.laws; }, "friction-law families of the scenarios (default: the scene's law)")};
  for (auto rows : {robust_factor_rows("v_m", "Stribeck velocity v_m", [](R& r) -> auto& { return r.v_m; }),
                    robust_factor_rows("delta_mu", "mu_s - mu_m", [](R& r) -> auto& { return r.delta_mu; }),
                    robust_factor_rows("zeta", "damping ratio", [](R& r) -> auto& { return r.zeta; })})
    keys.insert(keys.end(), rows.begin(), rows.end());
  keys.push_back(scene_key<R>("smoothing", [](R& r) -> auto& { return r.options.smoothing; },
                              "final smoothing of the worst case, relative to its starting value", checked_by_validation("in (0, 0.1]")));
  keys.push_back(scene_key<R>("stages", [](R& r) -> auto& { return r.options.stages; }, "smoothing stages",
                              checked_by_validation("in [1, 10]")));
  return keys;
}

void robust_check(const Section& s, RobustSpec&) {
  for (const std::string name : {"v_m", "delta_mu", "zeta"}) {
    if (s.has(name) && s.has(name + "_range")) s.fail(name + "_range", "give exactly one of " + name + " and " + name + "_range");
    if (s.has(name + "_points") && !s.has(name + "_range")) s.fail(name + "_points", "only applies with " + name + "_range = [lo, hi]");
  }
}

KeyTable<OptimizeSpec> solver_keys() {
  using O = OptimizeSpec;
  return {
      scene_key<O>("objective", [](O& o) -> auto& { return o.options.objective; }, "what the design minimises"),
      scene_key<O>("harmonics", [](O& o) -> auto& { return o.harmonics; }, "bandwidths K: one optimisation per value, in order",
                   checked_by_validation("at least one, each in [1, 256]")),
      scene_key<O>("normalisation", [](O& o) -> auto& { return o.options.constraints.normalisation; },
                   "the design constraint: unit peak or unit rms", checked_by_validation("unit_peak or unit_rms")),
      scene_key<O>("solver", [](O& o) -> auto& { return o.options.solver; }, "the optimisation backend"),
      scene_key<O>("algorithm", [](O& o) -> auto& { return o.options.algorithm; }, "NLopt's algorithm (solver = \"nlopt\")",
                   checked_by_validation("mma only under unit_rms")),
      scene_key<O>("compare_solver", [](O& o) -> auto& { return o.compare_solver; }, "also solve with the other backend"),
      scene_key<O>("compare_max_harmonics", [](O& o) -> auto& { return o.compare_max_harmonics; },
                   "skip the comparison above this K (0 = compare at every K)", checked_by_validation(">= 0")),
      scene_key<O>("start", [](O& o) -> auto& { return o.options.start; }, "the starting point of the local solves"),
      scene_key<O>("seed", [](O& o) -> auto& { return o.options.seed; }, "seed of random starts and multistart", at_least(0)),
      scene_key<O>("starts", [](O& o) -> auto& { return o.options.starts; }, "multistart: local solves from random points",
                   checked_by_validation("in [1, 10000]")),
      scene_key<O>("x_tol_rel", [](O& o) -> auto& { return o.options.x_tol_rel; }, "solver tolerance on b (relative)",
                   checked_by_validation("in (0, 1)")),
      scene_key<O>("f_tol_rel", [](O& o) -> auto& { return o.options.f_tol_rel; }, "solver tolerance on the objective (relative)",
                   checked_by_validation("in [0, 1)")),
      scene_key<O>("max_evaluations", [](O& o) -> auto& { return o.options.max_evaluations; }, "objective evaluations per local solve",
                   checked_by_validation(">= 10")),
      scene_key<O>("feasibility_tol", [](O& o) -> auto& { return o.options.feasibility_tol; },
                   "largest violation of the waveform constraints on the continuum", checked_by_validation("in (0, 1)")),
      scene_key<O>("max_exchange_rounds", [](O& o) -> auto& { return o.options.max_exchange_rounds; },
                   "rounds of the cutting-plane exchange (constraint cuts added where violated)", checked_by_validation("in [1, 1000]")),
      scene_key<O>("initial_cuts", [](O& o) -> auto& { return o.options.initial_cuts; },
                   "grid cuts per constraint family on [0, pi/2] (0 = 4K + 16)", checked_by_validation("in [0, 100000]")),
      scene_key<O>("max_seconds", [](O& o) -> auto& { return o.options.max_seconds; }, "wall-time limit of one optimisation",
                   checked_by_validation("in (0, 1e6]")),
      scene_key<O>("evidence_starts", [](O& o) -> auto& { return o.certificate.evidence_starts; },
                   "random starts behind a `local` certificate's evidence", checked_by_validation("in [0, 1000]")),
      scene_key<O>("slew_rate", [](O& o) -> auto& { return o.options.constraints.slew_rate; }, "bound on |g'(t)| (none = unbounded)",
                   checked_by_validation("> 0")),
      scene_key<O>("coefficient_bound", [](O& o) -> auto& { return o.options.constraints.coefficient_bound; },
                   "bound on every |b_k| (none = unbounded)", checked_by_validation("> 0"))};
}

KeyTable<OptimizeSpec> objective_keys() {
  using O = OptimizeSpec;
  KeyTable<O> keys = belt_speed_keys<O>("required_strength: the belt speeds v0 to quench; unstable_width: its one belt speed",
                                        "required_strength: belt speeds equally spaced on [lo, hi]", "in [2, 10000]");
  KeyTable<O> rest = {
      scene_key<O>("a_T_max", [](O& o) -> auto& { return o.a_T_max; }, "required_strength, unstable_width: largest a_T searched",
                   checked_by_validation("> 0")),
      scene_key<O>("window_a_T", [](O& o) -> auto& { return o.window_a_T; }, "window_area: the a_T side of the window",
                   checked_by_validation("0 <= lo < hi")),
      scene_key<O>("window_v0", [](O& o) -> auto& { return o.window_v0; }, "window_area: the v0 side of the window",
                   checked_by_validation("lo < hi")),
      scene_key<O>("window_nodes", [](O& o) -> auto& { return o.window_nodes; }, "window_area: quadrature nodes per side",
                   checked_by_validation(">= 2")),
      sub_table_key<O, ConvergenceSpec>("verify", [](O& o) -> auto& { return o.verify; }, convergence_keys(false),
                                        "The optimum (and the exact shapes) checked by simulation: the simulated stability "
                                        "boundary against averaging's. Writes optimize_verify.csv and .png."),
      sub_table_key<O, RobustSpec>("robust", [](O& o) -> auto& { return o.robust; }, robust_keys(),
                                   "Also minimise the worst case over scenarios (the Cartesian product of the factors, "
                                   "law-major). Writes robust.csv and robust.png.",
                                   robust_check)};
  keys.insert(keys.end(), rest.begin(), rest.end());
  return keys;
}

KeyTable<OptimizeSpec> optimize_keys() {
  KeyTable<OptimizeSpec> keys = solver_keys();
  const KeyTable<OptimizeSpec> rest = objective_keys();
  keys.insert(keys.end(), rest.begin(), rest.end());
  return keys;
}

void optimize_check(const Section& s, OptimizeSpec&) { check_belt_speed_keys(s); }

/// Why a run is not optimal, in one line.
std::string not_optimal_text(const OptimizeRun& run) {
  const OptimizerSummary& s = run.result.summary;
  if (run.result.optimal() && run.below_unit_peak)
    return "peaks at " + text_number(run.result.moments.peak, 5) + ", not 1: not the unit-peak optimum its label says";
  if (run.result.optimal() && run.worse_than_sine) return "converged by the solver, but worse than the exact sine";
  return std::string(to_string(s.termination)) + ": " + s.message;
}

void optimize_incomplete(const OptimizeOutput& out, const SceneResults& r, Notices& notices) {
  if (out.verify) convergence_incomplete(*out.verify, "optimize.verify", notices);
  for (const auto& row : out.rows) {
    const std::string K = "K = " + std::to_string(row.harmonics) + " (";
    if (!row.primary.optimal())
      notices.mark_incomplete("optimize", K + std::string(to_string(row.primary.solver)) + "): " + not_optimal_text(row.primary));
    if (const auto& c = row.primary.result.condition_32; c && !c->holds())
      notices.mark_incomplete("optimize.objective", K + std::string(to_string(row.primary.solver)) + "): the optimum breaks (32): " +
                                                        condition_32_failure_text(*c) + " below a_T G_max, so its " +
                                                        std::string(to_string(r.scene.optimize->options.objective)) +
                                                        " closed form is not its unstable region's figure");
    // the comparison only checks the primary run: its failure leaves the answer standing
    if (row.other && !row.other->optimal())
      notices.warn("optimize.compare_solver",
                   K + std::string(to_string(row.other->solver)) + " comparison): " + not_optimal_text(*row.other));
  }
}

/// The time of one evaluation of the scene's objective: the boundary searches of a numerical one.
double evaluation_seconds(const OptimizeSpec& spec, const Scene& scene) {
  using namespace cost_model;
  const double law = boundary_law_factor(scene);
  const int nodes = spec.window_nodes;
  switch (spec.options.objective) {
    case ObjectiveKind::required_strength: return law * seconds_per_strength_search * static_cast<double>(spec.belt_speeds.size());
    case ObjectiveKind::window_area: return law * seconds_per_window_node * nodes * nodes;
    case ObjectiveKind::unstable_width: return law * seconds_per_strength_search;  // one speed, both ends
    default: return 0.0;
  }
}

void optimize_cost(const OptimizeSpec& spec, const Scene& scene, const CostContext& ctx, CostEstimate& out) {
  using namespace cost_model;
  const double eval = evaluation_seconds(spec, scene);
  double nominal = 0.0, evidence = 0.0, compare = 0.0, robust = 0.0;
  OptimizerOptions single = spec.options;  // an evidence start: one local solve from a random point
  if (single.algorithm == NloptAlgorithm::multistart) single.algorithm = NloptAlgorithm::slsqp;
  OptimizerOptions other = spec.options;
  other.solver = spec.options.solver == SolverKind::nlopt ? SolverKind::ipopt : SolverKind::nlopt;
  const double scenarios = spec.robust ? static_cast<double>(spec.robust->options.scenarios.size()) : 0.0;
  OptimizerOptions worst_case = spec.options;
  worst_case.objective = ObjectiveKind::window_area;  // a smooth maximum: nonlinear for Ipopt
  for (int K : spec.harmonics) {
    nominal += optimisation_seconds(spec.options, K, eval);
    if (certificate_kind(spec.options) == CertificateKind::local) evidence += spec.certificate.evidence_starts * random_start_factor * optimisation_seconds(single, K, eval);
    if (spec.compare_solver && (spec.compare_max_harmonics == 0 || K <= spec.compare_max_harmonics))
      compare += optimisation_seconds(other, K, eval);
    if (spec.robust) robust += spec.robust->options.stages * optimisation_seconds(worst_case, K, eval * scenarios);
  }
  const std::string per = count_text(static_cast<double>(spec.harmonics.size())) + " K value(s)";
  out.parts.push_back({"optimize: " + per, nominal, 0.0, ""});
  if (evidence > 0.0)
    out.parts.push_back({"optimize evidence: " + std::to_string(spec.certificate.evidence_starts) + " starts per K", evidence, 0.0, ""});
  if (compare > 0.0) out.parts.push_back({"optimize compare_solver", compare, 0.0, ""});
  if (robust > 0.0) out.parts.push_back({"optimize.robust: " + count_text(scenarios) + " scenarios", robust, 0.0, ""});
  if (spec.verify) convergence_cost("optimize.verify", *spec.verify, 4.0, ctx.threads, out);
}

}  // namespace

SectionModule optimize_section() {
  TypedSection<OptimizeSpec, OptimizeOutput> s;
  s.name = "optimize";
  s.example = "[optimize]\nobjective = \"gmax\"\nharmonics = 2\n";
  s.summary = "Optimal dither waveforms: one optimisation of the Fourier coefficients per K, with a certificate of optimality "
              "and the exact shapes for comparison. Writes optimize.csv, coefficients.csv, waveforms.csv, comparison.csv, "
              "optimum_g.png and optimize_convergence.png.";
  s.keys = optimize_keys();
  s.check = optimize_check;
  s.validate = validate_optimize;
  s.works_without_waveforms = true;
  s.slots = member_slots(&Scene::optimize, &SceneResults::optimize);
  s.run = [](const Scene& scene, const OptimizeSpec& spec, BuiltScene& built, SceneResults&, const RunContext& ctx) {
    try {
      return run_optimize(scene, spec, *built.law, ctx);
    } catch (const InputError& e) {
      rethrow_in_optimize(scene, e);
    }
  };
  s.inputs_json = optimize_inputs;
  s.outputs_json = [](const OptimizeOutput& out, const SceneResults&) { return optimize_outputs(out); };
  s.csv_files = optimize_csv;
  s.plot_scripts = optimize_plots;
  s.console = optimize_console;
  s.cost = optimize_cost;
  s.incomplete = optimize_incomplete;
  return make_section(std::move(s));
}

}  // namespace quench::app
