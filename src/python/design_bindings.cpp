// Pareto fronts of (G_max, <G^2>) (quench/optimize/pareto.hpp) and robust designs over a set of
// friction-law scenarios (quench/optimize/robust.hpp): the computations behind a scene's [pareto]
// and [optimize.robust], with the same option names.
#include "bindings.hpp"
#include "quench/optimize/pareto.hpp"
#include "quench/optimize/robust.hpp"

namespace quench::python {

namespace {

void bind_pareto(py::module_& m) {
  auto mp = py::class_<MomentPair>(m, "MomentPair", "(G_max, <G^2>) of one waveform.")
                .def(py::init<>())
                .def_readwrite("G_max", &MomentPair::G_max, "max G = G(pi)")
                .def_readwrite("mean_G2", &MomentPair::mean_G2, "<G^2>");
  with_repr(mp);
  using O = ParetoOptions;
  auto o = py::class_<O>(m, "ParetoOptions", "Pareto front settings (scene [pareto]).")
               .def(py::init<>())
               .def_readwrite("points", &O::points, "front points per K, 3 ... 2001 (ends included)")
               .def_readwrite("starts", &O::starts, "epsilon_constraint: solves per point, 1 ... 1000")
               .def_readwrite("optimizer", &O::optimizer,
                              "OptimizerOptions of every solve: normalisation, constraints, tolerances, seed, time limit")
               .def("validate", &O::validate, "Raises InputError naming the field.");
  with_repr(o);
  add_keyword_init(o, "ParetoOptions(**fields): C++ defaults for the fields not given.");
  using P = ParetoPoint;
  auto p = py::class_<P>(m, "ParetoPoint", "One point of a front.")
               .def_readonly("parameter", &P::parameter, "s of the family, or the G_max floor epsilon")
               .def_property_readonly("b", [](const P& x) { return to_array(x.b); }, "b_1, b_3, ... (empty if none)")
               .def_readonly("moments", &P::moments, "MomentPair of b")
               .def_readonly("worst_violation", &P::worst_violation, "on the continuum and of the finite constraints")
               .def_readonly("termination", &P::termination, "of its solve (a Termination name)")
               .def_readonly("floor_active", &P::floor_active, "epsilon_constraint: the point lies on its floor")
               .def_readonly("message", &P::message, "the solver's, or how the point was obtained");
  with_repr(p);
  using F = ParetoFront;
  auto f = py::class_<F>(m, "ParetoFront", "The (G_max, <G^2>) front at K harmonics, ascending G_max.")
               .def_readonly("harmonics", &F::harmonics, "K")
               .def_readonly("method", &F::method, "'family' (exact, unit rms) or 'epsilon_constraint'")
               .def_readonly("points", &F::points, "ParetoPoint list, ascending G_max")
               .def_readonly("not_converged", &F::not_converged, "points whose solve did not converge (kept, flagged)")
               .def_readonly("gaps", &F::gaps, "epsilon_constraint: points whose floor was not active")
               .def_readonly("non_concave", &F::non_concave, "(G_max, G_max) stretches where the front bends upwards")
               .def_readonly("seconds", &F::seconds, "wall time")
               .def_property_readonly(
                   "G_max", [](const F& x) {
                     std::vector<double> v;
                     for (const auto& q : x.points) v.push_back(q.moments.G_max);
                     return to_array(v);
                   },
                   "the points' G_max as an array")
               .def_property_readonly(
                   "mean_G2", [](const F& x) {
                     std::vector<double> v;
                     for (const auto& q : x.points) v.push_back(q.moments.mean_G2);
                     return to_array(v);
                   },
                   "the points' <G^2> as an array");
  with_repr(f);
  m.def(
      "pareto_front",
      [](int K, O options) {
        options.optimizer = interruptible(options.optimizer);
        return pareto_front(K, options, check_signals_on_progress);
      },
      py::arg("K"), py::arg("options") = O{}, py::call_guard<py::gil_scoped_release>(),
      "The Pareto front of (G_max, <G^2>) at K harmonics. Solver outcomes are in the points.");
}

void bind_robust(py::module_& m) {
  auto s = py::class_<Scenario>(m, "Scenario", "One friction law and damping the brake may have.")
               .def(py::init<>())
               .def_readwrite("law", &Scenario::law, "registered law name ('stribeck', 'decreasing', ...)")
               .def_readwrite("parameters", &Scenario::parameters, "{name: value} (missing ones take the defaults)")
               .def_readwrite("zeta", &Scenario::zeta, "damping ratio >= 0 (F stays the nominal one)");
  with_repr(s);
  add_keyword_init(s, "Scenario(law='stribeck', parameters={}, zeta=0.005)");
  using O = RobustOptions;
  auto o = py::class_<O>(m, "RobustOptions", "Robust design settings (scene [optimize.robust]).")
               .def(py::init<>())
               .def_readwrite("scenarios", &O::scenarios, "Scenario list, 1 ... 10000")
               .def_readwrite("smoothing", &O::smoothing, "final smoothing tau relative to the starting worst case, (0, 0.1]")
               .def_readwrite("stages", &O::stages, "smoothing stages, 1 ... 10")
               .def("validate", &O::validate, "Raises InputError naming the field.");
  with_repr(o);
  add_keyword_init(o, "RobustOptions(**fields): C++ defaults for the fields not given.");
  using R = RobustResult;
  auto r = py::class_<R>(m, "RobustResult", "A minimax design over scenarios.")
               .def_readonly("result", &R::result, "OptimizationResult of the last stage; objective = the true worst case")
               .def_property_readonly("scenario_values", [](const R& x) { return to_array(x.scenario_values); },
                                      "each scenario's objective at result.b")
               .def_readonly("worst", &R::worst, "index of the worst scenario")
               .def_readonly("smoothing_bound", &R::smoothing_bound, "tau_final log N: the smoothing's bound on the excess")
               .def_readonly("stages_run", &R::stages_run, "smoothing stages run");
  with_repr(r);
  m.def(
      "optimize_robust",
      [](const OptimizerOptions& options, const ObjectiveContext& nominal, const O& robust) {
        robust.validate();  // before the set is built: an empty scenario list has nothing to build
        const ScenarioSet set(options.objective, nominal, robust.scenarios);
        return optimize_robust(interruptible(options), set, robust);
      },
      py::arg("options"), py::arg("nominal"), py::arg("robust"), py::call_guard<py::gil_scoped_release>(),
      "Minimises the worst case of options.objective (required_strength, window_area, full_quench or "
      "stribeck_area) over robust.scenarios; `nominal` supplies everything but the law and zeta.");
}

}  // namespace

void bind_design(py::module_& m) {
  bind_pareto(m);
  bind_robust(m);
}

}  // namespace quench::python
