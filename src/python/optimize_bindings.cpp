// Waveform optimisation (optimize.hpp), its constraints, objectives and certificates.
#include "bindings.hpp"
#include "quench/optimize/certificate.hpp"
#include "quench/optimize/optimize.hpp"

namespace quench::python {

namespace {
/// What optimize_waveform returns to Python: the result and the problem it solved. The context's
/// law is kept alive by the call's keep_alive on the context argument.
struct OptimizationRun : OptimizationResult {
  OptimizerOptions options;
  ObjectiveContext context;
};
}  // namespace

namespace {
void bind_constraints(py::module_& m) {
  using C = WaveformConstraints;
  auto c = py::class_<C>(m, "WaveformConstraints", "Constraints of waveform design besides assumption 5.")
               .def(py::init<>())
               .def_readwrite("normalisation", &C::normalisation, "'unit_peak' or 'unit_rms'")
               .def_readwrite("slew_rate", &C::slew_rate, "bound s on |g'(t)| (> 0), None by default")
               .def_readwrite("coefficient_bound", &C::coefficient_bound, "bound c on |b_k| (> 0), None by default")
               .def("validate", &C::validate, "Raises InputError.");
  with_repr(c);
  add_keyword_init(c, "WaveformConstraints(**fields): C++ defaults for the fields not given.");

  auto cut = py::class_<ConstraintCut>(m, "ConstraintCut", "One linear constraint at a point t in [0, pi/2].")
                 .def_readonly("family", &ConstraintCut::family, "'positivity', 'peak', 'slew_up' or 'slew_down'")
                 .def_readonly("t", &ConstraintCut::t, "where, in [0, pi/2]");
  with_repr(cut);
  auto cc = py::class_<ContinuumCheck>(m, "ContinuumCheck", "The worst violations on the continuum [0, pi/2].")
                .def_readonly("worst", &ContinuumCheck::worst, "largest violation (<= 0 when feasible)")
                .def_readonly("maxima", &ContinuumCheck::maxima, "local maxima, most violated first")
                .def_property_readonly("maxima_violation", [](const ContinuumCheck& r) { return to_array(r.maxima_violation); }, "their violations (array)");
  with_repr(cc);
  m.def(
      "check_continuum", [](const std::vector<double>& b, const C& constraints) { return check_continuum(b, constraints); }, py::arg("b"),
      py::arg("constraints"), "Every local maximum of every constraint family's violation for coefficients b.");
  m.def("normalisation_contradiction", &normalisation_contradiction, py::arg("constraints"), py::arg("harmonics"),
        "Why no K-harmonic series can meet the constraints with its normalisation ('' when none applies).");
}

void bind_objectives(py::module_& m) {
  auto ctx = py::class_<ObjectiveContext>(m, "ObjectiveContext", "What the physical objectives need.");
  ctx.def(py::init<>());
  def_law_pointer(ctx, &ObjectiveContext::law,
                  "required by stribeck_area/full_quench (a StribeckLaw) and the numerical objectives");
  ctx.def_readwrite("system", &ObjectiveContext::system, "SystemParams")
      .def_readwrite("belt_speeds", &ObjectiveContext::belt_speeds, "required_strength: the speeds v0 (>= 1 value, > 0)")
      .def_readwrite("a_T_max", &ObjectiveContext::a_T_max, "required_strength: search range of a_T, (0, inf)")
      .def_readwrite("window", &ObjectiveContext::window, "window_area: the (a_T, v0) Window")
      .def_readwrite("window_nodes", &ObjectiveContext::window_nodes, "window_area: Gauss-Legendre nodes over a_T")
      .def_readwrite("stability", &ObjectiveContext::stability, "StabilityOptions");
  with_repr(ctx);
  add_keyword_init(ctx, "ObjectiveContext(**fields): C++ defaults for the fields not given.");

  py::class_<Objective>(m, "Objective", "An objective of the sine coefficients b (minimised; reported in its natural sign).")
      .def("kind", &Objective::kind, "the ObjectiveKind name")
      .def(
          "evaluate",
          [](const Objective& o, const std::vector<double>& b) {
            std::vector<double> grad(b.size());
            const double v = o.evaluate(b, grad);
            return py::make_tuple(v, to_array(grad));
          },
          py::arg("b"), "(minimised value, gradient) at b.")
      .def("reported", &Objective::reported, py::arg("minimised"), "The natural-sign value from the minimised one.")
      .def("reported_for", &Objective::reported_for, py::arg("waveform"), "The reported value for any waveform.")
      .def("gradient_method", &Objective::gradient_method, "'analytic' or how the gradient is obtained")
      .def("linear", &Objective::linear, "whether the objective is linear in b (gmax)")
      .def("monotone_in_scale", &Objective::monotone_in_scale, "whether it improves when b is scaled up");
  m.def("make_objective", &make_objective, py::arg("kind"), py::arg("context") = ObjectiveContext{}, py::keep_alive<0, 2>(),
        "Builds an objective ('gmax', 'g2', 'stribeck_area', 'full_quench', 'required_strength',\n"
        "'window_area'); InputError when the context lacks what it needs.");
  m.def(
      "l2_distance_to_square", [](const std::vector<double>& b) { return l2_distance_to_square(b); }, py::arg("b"),
      "rms distance over a period between the series b and the exact unit square wave.");
}
}  // namespace

void bind_optimize(py::module_& m) {
  bind_constraints(m);
  bind_objectives(m);

  using O = OptimizerOptions;
  auto o = py::class_<O>(m, "OptimizerOptions", "Waveform optimisation settings (scene [optimize]).")
               .def(py::init<>())
               .def_readwrite("harmonics", &O::harmonics, "K, 1...256")
               .def_readwrite("objective", &O::objective, "'gmax', 'g2', 'stribeck_area', 'full_quench', 'required_strength', 'window_area'")
               .def_readwrite("constraints", &O::constraints, "WaveformConstraints")
               .def_readwrite("solver", &O::solver, "'nlopt' or 'ipopt'")
               .def_readwrite("algorithm", &O::algorithm, "NLopt: 'slsqp', 'mma', 'cobyla' or 'multistart'")
               .def_readwrite("start", &O::start, "'sine', 'square_series', 'triangle_series' or 'random'")
               .def_readwrite("start_coefficients", &O::start_coefficients, "when not empty, overrides `start`")
               .def_readwrite("seed", &O::seed, "random start and multistart")
               .def_readwrite("starts", &O::starts, "multistart: local solves from random points, >= 1")
               .def_readwrite("x_tol_rel", &O::x_tol_rel, "solver tolerance on b (relative), > 0")
               .def_readwrite("f_tol_rel", &O::f_tol_rel, "solver tolerance on the objective (relative), >= 0")
               .def_readwrite("max_evaluations", &O::max_evaluations, "per local solve, >= 10")
               .def_readwrite("feasibility_tol", &O::feasibility_tol, "target worst violation on the continuum, > 0")
               .def_readwrite("max_exchange_rounds", &O::max_exchange_rounds, ">= 1")
               .def_readwrite("initial_cuts", &O::initial_cuts, "grid cuts per family on [0, pi/2]; 0 = 4K + 16")
               .def_readwrite("max_seconds", &O::max_seconds, "wall-time limit of the whole optimisation, seconds, (0, 1e6]")
               .def_readwrite("min_G_max", &O::min_G_max, "epsilon-constraint G_max >= this (NLopt only), None by default")
               .def("validate", &O::validate, "Raises InputError.");
  with_repr(o);
  add_keyword_init(o, "OptimizerOptions(**fields): C++ defaults for the fields not given.");

  using Su = OptimizerSummary;
  auto su = py::class_<Su>(m, "OptimizerSummary", "How an optimisation ended.")
                .def_readonly("termination", &Su::termination,
                              "'converged', 'roundoff_limited', 'max_iterations', 'time_limit', 'infeasible' or 'failed'")
                .def_readonly("message", &Su::message, "the solver's own code and what it means")
                .def_readonly("solver", &Su::solver, "'nlopt slsqp', 'ipopt', ...")
                .def_readonly("exchange_rounds", &Su::exchange_rounds, "rounds of the cut exchange")
                .def_readonly("evaluations", &Su::evaluations, "objective evaluations, all rounds and starts")
                .def_readonly("cuts", &Su::cuts, "constraint cuts in the final round")
                .def_readonly("worst_violation", &Su::worst_violation, "on the continuum, <= feasibility_tol when converged")
                .def_readonly("peak_rescale", &Su::peak_rescale, "factor of the final unit-peak projection (1 = none)")
                .def_readonly("seconds", &Su::seconds, "wall time")
                .def_readonly("objective_seconds", &Su::objective_seconds, "of which spent on the objective and its gradient")
                .def_readonly("gradient", &Su::gradient, "how the objective's gradient was obtained")
                .def("brief_report", &Su::brief_report,
                     "One line: solver, termination, message, rounds, cuts, evaluations, violation (no wall time:\n"
                     "that is `seconds`).");
  with_repr(su);

  using R = OptimizationResult;
  auto r = py::class_<R>(m, "OptimizationResult", "An optimum (or the best point of a run that did not converge).")
               .def_property_readonly("b", [](const R& x) { return to_array(x.b); }, "b_1, b_3, ... (empty if no point)")
               .def_readonly("objective", &R::objective, "reported (natural-sign) value at b")
               .def_readonly("moments", &R::moments, "WaveformMoments of the waveform b describes")
               .def_readonly("condition_32", &R::condition_32,
                             "StribeckBandCheck of the closed form (stribeck_area, full_quench) at b, else None")
               .def_readonly("summary", &R::summary, "OptimizerSummary")
               .def_property_readonly("optimal", &R::optimal, "summary.termination == 'converged' (data, like every other member)");
  with_repr(r);
  auto solved = py::class_<OptimizationRun, R>(m, "OptimizationRun",
                                            "An OptimizationResult with the problem it solved, so that certify(result) "
                                            "needs nothing else.")
                 .def_readonly("options", &OptimizationRun::options, "the OptimizerOptions it ran with")
                 .def_readonly("context", &OptimizationRun::context, "the ObjectiveContext it ran with");
  with_repr(solved);

  const auto release = py::call_guard<py::gil_scoped_release>();
  m.def(
      "optimize_waveform",
      [](const O& options, const ObjectiveContext& context) {
        return OptimizationRun{optimize_waveform(interruptible(options), context), options, context};
      },
      py::arg("options") = O{}, py::arg("context") = ObjectiveContext{}, release, py::keep_alive<0, 2>(),
      "Runs the optimisation; returns an OptimizationRun (the result with its options and context). Raises "
      "InputError only for misuse; numerical outcomes are in the summary.");
  m.def("start_coefficients", [](StartKind k, int K, Normalisation n, unsigned seed) { return to_array(start_coefficients(k, K, n, seed)); },
        py::arg("kind"), py::arg("K"), py::arg("normalisation"), py::arg("seed") = 1u,
        "Coefficients of a named starting waveform with K harmonics, normalised.");

  auto co = py::class_<CertificateOptions>(m, "CertificateOptions", "Certificate settings.")
                .def(py::init<>())
                .def_readwrite("evidence_starts", &CertificateOptions::evidence_starts, "local: evidence solves, 0...1000")
                .def_readwrite("scan_points", &CertificateOptions::scan_points, "family_scan: scan nodes of s in [0, 1], >= 3")
                .def("validate", &CertificateOptions::validate, "Raises InputError.");
  with_repr(co);
  add_keyword_init(co, "CertificateOptions(**fields): C++ defaults for the fields not given.");

  auto dl = py::class_<DualLpCertificate>(m, "DualLpCertificate", "The detail of a 'dual LP' certificate.")
                .def_readonly("points", &DualLpCertificate::points, "constraint points carrying multipliers")
                .def_readonly("residual_term", &DualLpCertificate::residual_term, "B sum |rho_k|, the part the fit leaves");
  with_repr(dl);
  auto fs = py::class_<FamilyScanCertificate>(m, "FamilyScanCertificate", "The detail of a 'family scan' certificate.")
                .def_readonly("s", &FamilyScanCertificate::s, "s of the family's best member")
                .def_readonly("attained", &FamilyScanCertificate::attained, "that member meets every constraint");
  with_repr(fs);
  using Ev = LocalEvidence;
  auto ev = py::class_<Ev>(m, "LocalEvidence", "The detail of a 'local' certificate: multistart evidence, no bound.")
                .def_readonly("starts", &Ev::starts, "evidence solves run")
                .def_readonly("starts_converged", &Ev::starts_converged, "of which converged to a feasible point")
                .def_readonly("best_start", &Ev::best_start, "best of those optima (natural sign)")
                .def_readonly("worst_start", &Ev::worst_start, "worst of those optima (natural sign)")
                .def_readonly("beaten", &Ev::beaten, "an evidence start beat the optimum by > 1e-9 relative");
  with_repr(ev);
  using Ce = Certificate;
  auto ce = py::class_<Ce>(m, "Certificate", "A bound on the best value of the optimum's class, and the gap to it.")
                .def_property_readonly("kind", &Ce::kind, "'dual LP', 'family scan' or 'local': which detail it holds")
                .def_readonly("bound", &Ce::bound, "no waveform of the class does better (None for 'local')")
                .def_readonly("gap", &Ce::gap, "|objective - bound| (None for 'local')")
                .def_readonly("termination", &Ce::termination,
                              "'bounded' (bound and gap set), 'evidence' (multistart, no bound) or 'no_evidence'")
                .def_readonly("message", &Ce::message, "how the bound was obtained, or why there is none")
                .def_readonly("detail", &Ce::detail, "DualLpCertificate, FamilyScanCertificate or LocalEvidence")
                .def("brief_report", &Ce::brief_report, "One line: kind, termination and message.");
  with_repr(ce);
  m.def(
      "certify",
      [](const OptimizationRun& run, const CertificateOptions& certificate) {
        return certify(interruptible(run.options), run.context, run.b, run.objective, certificate);
      },
      py::arg("result"), py::arg("certificate_options") = CertificateOptions{}, release,
      "The certificate of what optimize_waveform returned (it carries its options and context).");
  m.def(
      "certify",
      [](const O& options, const ObjectiveContext& context, const std::vector<double>& b, double objective,
         const CertificateOptions& certificate) { return certify(interruptible(options), context, b, objective, certificate); },
      py::arg("options"), py::arg("context"), py::arg("b"), py::arg("objective"),
        py::arg("certificate_options") = CertificateOptions{}, release,
        "The certificate of an optimum b (reported objective `objective`) of the problem `options`.");
}

}  // namespace quench::python
