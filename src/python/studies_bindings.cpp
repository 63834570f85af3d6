// The studies layer's convergence study (quench/studies/jobs.hpp, run_convergence): the simulated
// stability boundary in a_T against averaging's as R_T grows, the computation behind a scene's
// [verify] section, with the same options (ConvergenceSpec, the scene keys of [verify]).
#include "bindings.hpp"
#include "quench/studies/jobs.hpp"

namespace quench::python {

void bind_studies(py::module_& m) {
  using studies::ConvergenceSpec;
  using S = ConvergenceSpec;
  auto s = py::class_<S>(m, "ConvergenceSpec",
                         "Options of the convergence study, the keys of a scene's [verify] section (same names).")
               .def(py::init<>())
               .def_readwrite("v0", &S::v0, "belt speeds (required, each > 0)")
               .def_readwrite("R_T", &S::R_T, "dither frequency ratios, each > 0")
               .def_property(
                   "a_T_range", [](const S& x) { return std::vector<double>{x.a_T_range[0], x.a_T_range[1]}; },
                   [](S& x, const std::vector<double>& r) {
                     require(r.size() == 2, "a_T_range", "expected [lo, hi]");
                     x.a_T_range = {r[0], r[1]};
                   },
                   "[lo, hi]: a_T searched by both methods, 0 <= lo < hi")
               .def_readwrite("scan_points", &S::scan_points, "simulated scan nodes on a_T_range, >= 2")
               .def_readwrite("a_T_tol", &S::a_T_tol, "bisection tolerance of the simulated ends, > 0")
               .def_readwrite("growth", &S::growth, "GrowthRateOptions: perturbation, duration, skip, integrator");
  with_repr(s);
  add_keyword_init(s, "ConvergenceSpec(**fields): the [verify] defaults for the fields not given.");

  using P = studies::ConvergencePoint;
  auto p = py::class_<P>(m, "ConvergencePoint", "One boundary search: a waveform at one v0 and one R_T.")
               .def_readonly("waveform", &P::waveform, "its label")
               .def_readonly("v0", &P::v0, "belt speed")
               .def_readonly("R_T", &P::R_T, "dither frequency ratio")
               .def_property_readonly("simulated", [](const P& x) { return interval_pairs(x.simulated); },
                                      "unstable a_T intervals by simulation (growth rate > 0), [[lo, hi], ...]")
               .def_property_readonly("uncertainty", [](const P& x) { return interval_pairs(x.uncertainty); },
                                      "a_T uncertainty of each simulated end (NaN where unknown)")
               .def_property_readonly("averaging", [](const P& x) { return interval_pairs(x.averaging); },
                                      "unstable a_T intervals by averaging (D < 0)")
               .def_readonly("match", &P::match, "per averaging interval, the simulated one matched to it (-1: none)")
               .def_readonly("stopped_a_T", &P::stopped_a_T, "a_T of probes whose run stopped early (undecided there)")
               .def_readonly("seconds", &P::seconds, "CPU time of the search");
  with_repr(p);
  using E = studies::ConvergenceEnd;
  auto e = py::class_<E>(m, "ConvergenceEnd", "One end of one averaging interval, followed over R_T.")
               .def_readonly("waveform", &E::waveform, "its label")
               .def_readonly("v0", &E::v0, "belt speed")
               .def_readonly("interval", &E::interval, "index into the averaging intervals")
               .def_readonly("upper", &E::upper, "the interval's upper end (else lower)")
               .def_readonly("averaging", &E::averaging, "averaging's end")
               .def_property_readonly("R_T", [](const E& x) { return to_array(x.R_T); }, "ascending R_T with a match")
               .def_property_readonly("simulated", [](const E& x) { return to_array(x.simulated); }, "simulated end")
               .def_property_readonly("error", [](const E& x) { return to_array(x.error); }, "simulated - averaging")
               .def_property_readonly("uncertainty", [](const E& x) { return to_array(x.uncertainty); },
                                      "of the simulated end (NaN = unknown)")
               .def_property_readonly("order", [](const E& x) { return x.order.value; },
                                      "slope of log|error| against log R_T (about -2), or None")
               .def_property_readonly("order_reason", [](const E& x) { return x.order.reason; },
                                      "why there is no order (empty when there is one)");
  with_repr(e);
  using O = studies::ConvergenceOutput;
  auto o = py::class_<O>(m, "ConvergenceOutput", "What run_convergence returns.")
               .def_readonly("points", &O::points, "waveform-major, then v0, then R_T, in spec order")
               .def_readonly("ends", &O::ends, "every averaging interval end strictly inside a_T_range")
               .def_readonly("resolution", &O::resolution, "the bisection tolerance a_T_tol");
  with_repr(o);

  m.def(
      "run_convergence",
      [](const FrictionLaw& law, const std::vector<std::pair<std::string, Waveform>>& waveforms, const SystemParams& system,
         const ConvergenceSpec& spec, const StabilityOptions& stability) {
        std::vector<studies::LabelledWaveform> labelled;
        for (const auto& [label, w] : waveforms) labelled.push_back({label, w});
        // This call's run: all cores, and Ctrl-C through Python's signal check, which the
        // context's progress callbacks and integrator checkpoints run.
        studies::RunContext run;
        run.stop = studies::StopToken::polling(&check_signals);
        py::gil_scoped_release release;
        return studies::run_convergence(system, stability, spec, law, labelled, run);
      },
      py::arg("law"), py::arg("waveforms"), py::arg("system"), py::arg("spec"), py::arg("stability") = StabilityOptions{},
      "The [verify] study (studies layer): for every (label, waveform) x v0 x R_T the unstable a_T set by simulation "
      "(growth rate of perturbed steady sliding, scan + bisection) against averaging's, and each interval end's error "
      "and its observed order in R_T (averaging is exact as R_T -> infinity; expect about -2). Searches run on all cores.");
}

}  // namespace quench::python
