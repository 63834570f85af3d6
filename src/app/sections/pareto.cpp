// [pareto]: the (G_max, <G^2>) Pareto front per K, with the exact shapes and the moment
// objectives' optima marked on it (report_pareto.cpp).
#include "app/cost_model.hpp"
#include "app/output_detail.hpp"
#include "app/scene_sections.hpp"

namespace quench::app {

namespace {

KeyTable<ParetoSpec> pareto_keys() {
  using P = ParetoSpec;
  return {
      scene_key<P>("normalisation", [](P& p) -> auto& { return p.options.optimizer.constraints.normalisation; },
                   "the design constraint: unit peak or unit rms", checked_by_validation("unit_peak or unit_rms")),
      scene_key<P>("harmonics", [](P& p) -> auto& { return p.harmonics; }, "bandwidths K: one front per value, in order",
                   checked_by_validation("at least one, each in [1, 256]")),
      scene_key<P>("points", [](P& p) -> auto& { return p.options.points; }, "front points per K (ends included)",
                   checked_by_validation("in [3, 2001]")),
      scene_key<P>("starts", [](P& p) -> auto& { return p.options.starts; },
                   "solves per front point (the previous optimum, then random starts)", checked_by_validation("in [1, 1000]")),
      scene_key<P>("seed", [](P& p) -> auto& { return p.options.optimizer.seed; }, "seed of the random starts", at_least(0)),
      scene_key<P>("optima", [](P& p) -> auto& { return p.optima; }, "also optimise each moment objective at each K and mark it"),
      scene_key<P>("slew_rate", [](P& p) -> auto& { return p.options.optimizer.constraints.slew_rate; },
                   "bound on |g'(t)| (none = unbounded)", checked_by_validation("> 0")),
      scene_key<P>("coefficient_bound", [](P& p) -> auto& { return p.options.optimizer.constraints.coefficient_bound; },
                   "bound on every |b_k| (none = unbounded)", checked_by_validation("> 0")),
      scene_key<P>("max_seconds", [](P& p) -> auto& { return p.options.optimizer.max_seconds; }, "wall-time limit of one solve",
                   checked_by_validation("in (0, 1e6]"))};
}

/// A front by ε-constraints: the ⟨G²⟩ end (four times the points' starts), the G_max end, and a
/// multistart per inner point; under unit rms without extra bounds the front is a closed-form
/// family (moment_front.hpp), nearly free. The moment optima add one optimisation each.
void pareto_cost(const ParetoSpec& spec, const Scene& scene, const CostContext&, CostEstimate& out) {
  using namespace cost_model;
  const OptimizerOptions& base = spec.options.optimizer;
  const WaveformConstraints& c = base.constraints;
  const bool family = c.normalisation == Normalisation::unit_rms && !c.slew_rate && !c.coefficient_bound;
  OptimizerOptions g2 = base;
  g2.solver = SolverKind::nlopt;
  g2.objective = ObjectiveKind::g2;
  g2.algorithm = NloptAlgorithm::multistart;
  g2.starts = spec.options.starts;
  const double inner = std::max(0, spec.options.points - 2);
  const double objectives = scene.friction.law == "stribeck" ? 4.0 : 2.0;
  double front = 0.0, optima = 0.0;
  for (int K : spec.harmonics) {
    if (!family) {
      OptimizerOptions left = g2;
      left.starts = 4 * spec.options.starts;
      // an inner point starts from its neighbour's optimum: its solves are short, ~a third of a cold one
      front += optimisation_seconds(left, K, 0.0) + inner * spec.options.starts * 0.35 * solve_seconds(g2, K, 0.0) +
               solve_seconds(base, K, 0.0);
    }
    OptimizerOptions o = base;
    if (c.normalisation == Normalisation::unit_peak) o.algorithm = NloptAlgorithm::multistart;  // all but gmax
    if (spec.optima) optima += objectives * optimisation_seconds(o, K, 0.0);
  }
  const std::string Ks = count_text(static_cast<double>(spec.harmonics.size())) + " K value(s)";
  if (front > 0.0) out.parts.push_back({"pareto: " + Ks + " x " + std::to_string(spec.options.points) + " points", front, 0.0, ""});
  if (optima > 0.0) out.parts.push_back({"pareto optima: " + Ks, optima, 0.0, ""});
}

/// A stribeck_area or full_quench optimum whose closed form does not hold ((32) fails).
void pareto_incomplete(const ParetoOutput& out, const SceneResults&, Notices& notices) {
  for (const auto& p : out.optima)
    if (const auto& c = p.run.result.condition_32; c && !c->holds())
      notices.mark_incomplete("pareto.optima", std::string(to_string(p.objective)) + " at K = " + std::to_string(p.harmonics) +
                                                   ": the optimum breaks (32): " + condition_32_failure_text(*c) +
                                                   " below a_T G_max, so its closed form is not its unstable region's figure");
}

}  // namespace

SectionModule pareto_section() {
  TypedSection<ParetoSpec, ParetoOutput> s;
  s.name = "pareto";
  s.example = "[pareto]\nharmonics = 2\npoints = 3\nstarts = 1\noptima = false\n";
  s.summary = "The (G_max, <G^2>) Pareto front per K, with the exact shapes and the moment optima marked. Writes pareto.csv, "
              "pareto_coefficients.csv, pareto_marks.csv, pareto_limit.csv and the pareto_*.png plots.";
  s.keys = pareto_keys();
  s.validate = validate_pareto;
  s.works_without_waveforms = true;
  s.slots = member_slots(&Scene::pareto, &SceneResults::pareto);
  s.run = [](const Scene& scene, const ParetoSpec& spec, BuiltScene& built, SceneResults&, const RunContext& ctx) {
    return run_pareto(scene, spec, *built.law, ctx);
  };
  s.inputs_json = pareto_inputs_json;
  s.outputs_json = [](const ParetoOutput& out, const SceneResults&) { return pareto_json(out); };
  s.csv_files = [](const ParetoOutput& out, const SceneResults& r, std::vector<OutputFile>& files) {
    pareto_csv_files(out, data_digits(r.scene), files);
  };
  s.plot_scripts = [](const ParetoOutput&, const SceneResults& r, std::vector<PlotScript>& scripts) { pareto_plot_scripts(r, scripts); };
  s.console = [](const ParetoOutput&, const SceneResults& r) { return pareto_console(r); };
  s.cost = pareto_cost;
  s.incomplete = pareto_incomplete;
  return make_section(std::move(s));
}

}  // namespace quench::app
