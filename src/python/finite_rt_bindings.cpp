// Design at a finite dither frequency: the Floquet picture of a waveform along D_T
// (quench/optimize/finite_rt.hpp) and the finite-R_T optimiser with its candidates
// (quench/studies/finite_rt_design.hpp), the computations behind a scene's [finite_rt].
#include "bindings.hpp"
#include "quench/studies/finite_rt_design.hpp"

namespace quench::python {

namespace {

void bind_finite_rt_context(py::module_& m) {
  using C = FiniteRtContext;
  auto c = py::class_<C>(m, "FiniteRtContext", "What the finite-R_T objectives need: law, system, R_T, speeds and scan.");
  c.def(py::init<>());
  def_law_pointer(c, &C::law, "the friction law (required)");
  c.def_readwrite("system", &C::system, "SystemParams")
      .def_readwrite("R_T", &C::R_T, "dither frequency ratio, > 0")
      .def_readwrite("belt_speeds", &C::belt_speeds, "required_strength: >= 1 speeds; unstable_width: exactly one")
      .def_readwrite("D_T_max", &C::D_T_max, "top of the scanned amplitudes, > 0")
      .def_readwrite("scan_points", &C::scan_points, "grid of (0, D_T_max], 4 ... 10000")
      .def_readwrite("edge_tol", &C::edge_tol, "bisection tolerance of each edge in D_T, > 0")
      .def_readwrite("difference_step", &C::difference_step, "relative step of the gradient's central differences")
      .def_readwrite("floquet", &C::floquet, "FloquetOptions of the orbit search (rel_tol 1e-12 by default)")
      .def_property(
          "threads", [](const C& x) { return x.parallel.threads; }, [](C& x, unsigned t) { x.parallel.threads = t; },
          "threads of the belt speeds' pictures, 0 = all cores")
      .def("validate", &C::validate, "Raises InputError naming the field.");
  with_repr(c);
  add_keyword_init(c, "FiniteRtContext(**fields): C++ defaults for the fields not given.");
}

void bind_finite_rt_picture(py::module_& m) {
  using E = FiniteRtEdge;
  auto e = py::class_<E>(m, "FiniteRtEdge", "One bisected change of the stability flag along D_T.")
               .def_property_readonly(
                   "kind", [](const E& x) { return x.kind == E::Kind::grazing ? "grazing" : "stability"; },
                   "'stability' (max|lambda| crosses 1) or 'grazing' (the sliding orbit starts to stick)")
               .def_readonly("D_T", &E::D_T, "midpoint of the final bracket")
               .def_readonly("bracket", &E::bracket, "stability: the final bracket (<= edge_tol); grazing: from the sliding orbit at the root to the "
                            "non-sliding one found past it")
               .def_readonly("stable_below", &E::stable_below, "the side of smaller D_T is stable")
               .def_readonly("branch", &E::branch, "a stability edge's orbit kind, else None");
  with_repr(e);
  using P = FiniteRtPicture;
  auto p = py::class_<P>(m, "FiniteRtPicture", "The Floquet picture of one waveform at one belt speed.")
               .def_readonly("v0", &P::v0, "belt speed")
               .def_readonly("edges", &P::edges, "FiniteRtEdge list, ascending D_T")
               .def_property_readonly("unstable_D_T", [](const P& x) { return interval_pairs(x.unstable_D_T); },
                                      "[[lo, hi], ...]: max|lambda| >= 1, or no orbit found, within (0, D_T_max]")
               .def_readonly("orbit_solves", &P::orbit_solves, "Floquet solves, grid and bisections")
               .def_readonly("unfound", &P::unfound, "of which Newton did not converge (counted unstable)")
               .def_readonly("scan_seconds", &P::scan_seconds, "wall time of the grid")
               .def_readonly("edge_seconds", &P::edge_seconds, "of the bisections and grazing refinements")
               .def_readonly("stable_at_top", &P::stable_at_top, "the orbit at D_T_max is stable")
               .def_property_readonly("required_D_T", &P::required_D_T, "top of the unstable set (0: none; D_T_max: unstable there)")
               .def_property_readonly("unstable_width", &P::unstable_width, "measure of the unstable set");
  with_repr(p);
  m.def(
      "finite_rt_picture",
      [](const Waveform& w, double v0, FiniteRtContext c) {
        c.floquet.integrator = interruptible(c.floquet.integrator);
        return finite_rt_picture(w, v0, c);
      },
      py::arg("waveform"), py::arg("v0"), py::arg("context"), py::call_guard<py::gil_scoped_release>(),
      "The D_T scan from 0 to D_T_max at v0 with every stability change bisected (the waveform as given: "
      "no normalisation).");
  using W = FiniteRtWork;
  auto w = py::class_<W>(m, "FiniteRtWork", "What a finite-R_T objective spent over its evaluations (wall seconds).")
               .def_readonly("evaluations", &W::evaluations, "objective values")
               .def_readonly("gradients", &W::gradients, "gradients")
               .def_readonly("orbit_solves", &W::orbit_solves, "of the pictures")
               .def_readonly("scan_seconds", &W::scan_seconds, "the grids' orbit solves (summed over belt speeds)")
               .def_readonly("edge_seconds", &W::edge_seconds, "bisections and refinements (summed over belt speeds)")
               .def_readonly("gradient_seconds", &W::gradient_seconds, "implicit-function differences")
               .def_readonly("gradient_failures", &W::gradient_failures, "gradients an orbit search denied (left at zero)")
               .def_readonly("unstable_at_top", &W::unstable_at_top, "evaluations still unstable at D_T_max");
  with_repr(w);
}

void bind_finite_rt_design(py::module_& m) {
  using O = studies::FiniteRtDesignOptions;
  auto o = py::class_<O>(m, "FiniteRtDesignOptions", "A finite-R_T design (scene [finite_rt]).").def(py::init<>());
  o.def_readwrite("objective", &O::objective, "'required_strength' or 'unstable_width'")
      .def_property(
          "evaluator", [](O& x) -> FiniteRtContext& { return x.evaluator; },
          py::cpp_function([](O& x, const FiniteRtContext& c) { x.evaluator = c; }, py::keep_alive<1, 2>()),
          py::return_value_policy::reference_internal,
          "FiniteRtContext: law, system, belt speeds, scan, tolerances (R_T and D_T_max are set per design)")
      .def_property(
          "law", [](const O& x) { return x.evaluator.law; },
          py::cpp_function([](O& x, const FrictionLaw* law) { x.evaluator.law = law; }, py::keep_alive<1, 2>()),
          py::return_value_policy::reference, "evaluator.law, kept alive as long as these options")
      .def_readwrite("a_T_max", &O::a_T_max, "scanned amplitudes: D_T_max = a_T_max R_T, > 0")
      .def_readwrite("optimizer", &O::optimizer, "OptimizerOptions: normalisation, solver, tolerances (x 1e-7, f 1e-10)")
      .def_readwrite("random_starts", &O::random_starts, "starts beyond averaging's optimum, sine and square series, 0 ... 64")
      .def_readwrite("verify_t_end", &O::verify_t_end, "> 0: each candidate checked by a run from rest to this time")
      .def_readwrite("verify_margin", &O::verify_margin, "the check's amplitude (1 + margin) D*, in (0, 1)")
      .def("validate", &O::validate, "Raises InputError naming the field.");
  with_repr(o);
  add_keyword_init(o, "FiniteRtDesignOptions(**fields): C++ defaults for the fields not given.");
  using Cand = studies::FiniteRtCandidate;
  auto k = py::class_<Cand>(m, "FiniteRtCandidate", "One waveform scored at the design's R_T.")
               .def_readonly("name", &Cand::name, "optimum, averaging_optimum, square, sine or triangle")
               .def_property_readonly("b", [](const Cand& x) { return to_array(x.b); }, "its coefficients (empty for the exact shapes)")
               .def_readonly("objective", &Cand::objective, "at R_T, units of a_T")
               .def_readonly("averaging_objective", &Cand::averaging_objective, "the same waveform scored by averaging")
               .def_readonly("v0", &Cand::v0, "the belt speed that sets it")
               .def_readonly("stable_at_top", &Cand::stable_at_top, "stabilised within D_T_max")
               .def_readonly("orbits_unfound", &Cand::orbits_unfound, "orbit searches of its deciding picture that failed")
               .def_readonly("orbit_solves", &Cand::orbit_solves, "orbit searches of its deciding picture")
               .def_readonly("floquet_above", &Cand::floquet_above, "FloquetResult at (1 + margin) D*, or None")
               .def_readonly("verdict_above", &Cand::verdict_above, "LongRun of the run from rest there, or None")
               .def_property_readonly("verified", &Cand::verified, "both checks present: orbit stable, run steady or decaying");
  with_repr(k);
  using A = studies::FiniteRtAccuracy;
  auto a = py::class_<A>(m, "FiniteRtAccuracy", "What a design's objective values are accurate to, in a_T units.")
               .def_readonly("edge", &A::edge, "the deciding edge's bisection tolerance, edge_tol/R_T")
               .def_readonly("grid_spacing", &A::grid_spacing, "D_T_max/scan_points/R_T: narrower unstable sets can be missed")
               .def_readonly("integrator_rel_tol", &A::integrator_rel_tol, "of the orbits' integrator");
  with_repr(a);
  using D = studies::FiniteRtDesign;
  auto d = py::class_<D>(m, "FiniteRtDesign", "The design at one (R_T, K).")
               .def_readonly("R_T", &D::R_T, "dither frequency ratio")
               .def_readonly("harmonics", &D::harmonics, "K")
               .def_readonly("accuracy", &D::accuracy, "FiniteRtAccuracy of its objective values")
               .def_readonly("optimum", &D::optimum, "OptimizationResult of the best local solve (its summary says how it ended)")
               .def_readonly("starts", &D::starts, "local solves")
               .def_readonly("starts_converged", &D::starts_converged, "of which converged")
               .def_readonly("best_start", &D::best_start, "best converged start's optimum, or None")
               .def_readonly("worst_start", &D::worst_start, "worst converged start's optimum, or None")
               .def_readonly("candidates", &D::candidates, "optimum first, then averaging_optimum, square, sine, triangle")
               .def_readonly("work", &D::work, "FiniteRtWork of every start's objective")
               .def_readonly("seconds", &D::seconds, "wall time of the whole design")
               .def_readonly("optimizer_seconds", &D::optimizer_seconds, "of the local solves, objective included")
               .def_readonly("objective_seconds", &D::objective_seconds, "of which in the objective and its gradient")
               .def_readonly("verify_seconds", &D::verify_seconds, "the candidates' scores and checks")
               .def_property_readonly("optimal", &D::optimal, "optimum.summary.termination == 'converged'");
  with_repr(d);
  m.def(
      "design_at_finite_rt",
      [](const O& options, double R_T, int K, unsigned threads) {
        studies::RunContext run;
        run.parallel.threads = threads;
        run.stop = studies::StopToken::polling(&check_signals);
        return studies::design_at_finite_rt(options, R_T, K, run);
      },
      py::arg("options"), py::arg("R_T"), py::arg("K"), py::arg("threads") = 0u, py::call_guard<py::gil_scoped_release>(),
      "The finite-R_T design at (R_T, K): the objective minimised from averaging's optimum, the sine, the square "
      "series and random starts, then every candidate scored and checked. Numerical outcomes are in the result "
      "(a design still unstable at D_T_max ends 'infeasible').");
}

}  // namespace

void bind_finite_rt(py::module_& m) {
  bind_finite_rt_context(m);
  bind_finite_rt_picture(m);
  bind_finite_rt_design(m);
}

}  // namespace quench::python
