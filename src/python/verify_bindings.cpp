// Verification of averaging by simulation: growth rates (growth_rate.hpp), long-run states
// (long_run.hpp) and Floquet multipliers (floquet.hpp).
#include <pybind11/complex.h>

#include "bindings.hpp"
#include "quench/simulate/floquet.hpp"
#include "quench/simulate/growth_rate.hpp"
#include "quench/simulate/long_run.hpp"

namespace quench::python {

namespace {
template <std::size_t N>
py::array_t<double> array_of(const std::array<double, N>& a) {
  return to_array(std::vector<double>(a.begin(), a.end()));
}

void bind_growth_rate(py::module_& m) {
  using O = GrowthRateOptions;
  auto o = py::class_<O>(m, "GrowthRateOptions", "Growth rate of a small perturbation of the forced orbit.")
               .def(py::init<>())
               .def_readwrite("perturbation", &O::perturbation, "initial displacement offset (units of x), > 0")
               .def_readwrite("duration", &O::duration, "simulated time, > 0")
               .def_readwrite("skip", &O::skip, "initial transient left out of the fit, in [0, duration)")
               .def_readwrite("integrator", &O::integrator, "IntegratorOptions")
               .def("validate", &O::validate, "Raises InputError naming the field.");
  with_repr(o);
  add_keyword_init(o, "GrowthRateOptions(**fields): C++ defaults for the fields not given.");
  using G = GrowthRate;
  auto g = py::class_<G>(m, "GrowthRate", "sigma = ln rho(M)/T fitted on the Poincare map; compare with -D/2.")
               .def_readonly("rate", &G::rate, "sigma (1/time): < 0 stable, > 0 unstable")
               .def_readonly("uncertainty", &G::uncertainty, "|sigma(first half) - sigma(second half)|")
               .def_readonly("fixed_point_x", &G::fixed_point_x, "fitted fixed point of the section map (x)")
               .def_readonly("points", &G::points, "section points used")
               .def_readonly("termination", &G::termination,
                             "how the estimate ended: 'fitted', 'run_stopped' (see run_termination) or 'no_fit'")
               .def_readonly("run_termination", &G::run_termination,
                             "of the perturbation run: 'completed', 'max_steps', 'zeno' or 'failed'")
               .def_readonly("message", &G::message, "notes on the fit, or why there is none")
               .def("fitted", &G::fitted, "termination == 'fitted'")
               .def("brief_report", &G::brief_report, "One line: termination, message, and the rate when fitted.");
  with_repr(g);
  m.def(
      "estimate_growth_rate",
      [](const SimulationModel& model, double slow_equilibrium, O options) {
        options.integrator = interruptible(options.integrator);
        return estimate_growth_rate(model, slow_equilibrium, options);
      },
      py::arg("model"), py::arg("slow_equilibrium"),
        py::arg("options") = O{}, py::call_guard<py::gil_scoped_release>(),
        "`slow_equilibrium` is Z_bar = F mu_bar(v0) from averaging (15): it seeds the orbit's Newton search.");
}

void bind_long_run(py::module_& m) {
  using O = LongRunOptions;
  auto o = py::class_<O>(m, "LongRunOptions", "How the tail of a run is judged.")
               .def(py::init<>())
               .def_readwrite("late_fraction", &O::late_fraction, "the tail judged, in (0, 1)")
               .def_readwrite("steady_spread", &O::steady_spread, "relative part of the fixed-point test, in [0, 1)")
               .def_readwrite("spread_floor", &O::spread_floor, "absolute part of that test, > 0")
               .def_readwrite("decay_ratio", &O::decay_ratio, "second/first half spread below this: decaying, in (0, 1]")
               .def("validate", &O::validate, "Raises InputError naming the field.");
  with_repr(o);
  add_keyword_init(o, "LongRunOptions(**fields): C++ defaults for the fields not given.");
  using L = LongRun;
  auto l = py::class_<L>(m, "LongRun", "The long-run state of one simulated motion, with the numbers that decided it.")
               .def_readonly("state", &L::state,
                             "'steady_sliding', 'dither_locked_stick', 'pure_slip_oscillation', "
                             "'stick_slip_oscillation', 'decaying' or 'undecided'")
               .def_readonly("termination", &L::termination,
                             "how the classifier ended: 'decided', 'run_stopped' or 'tail_too_short'")
               .def_readonly("message", &L::message, "the rule that decided (or why none could), with its numbers")
               .def_readonly("run_termination", &L::run_termination,
                             "of the run: 'completed', 'max_steps', 'zeno' or 'failed'")
               .def_readonly("period", &L::period, "section period: 2 pi/R_T, or 2 pi without dither")
               .def_readonly("t_tail", &L::t_tail, "start of the tail judged")
               .def_readonly("t_end", &L::t_end, "end of the tail judged")
               .def_readonly("section_points", &L::section_points, "section points in the tail")
               .def_readonly("spread", &L::spread, "size of the slow motion over the tail (max of x and x' ranges of the section)")
               .def_readonly("spread_first", &L::spread_first, "the same over the tail's first half")
               .def_readonly("spread_second", &L::spread_second, "the same over its second half")
               .def_readonly("envelope_first", &L::envelope_first, "range of the motion itself, first half")
               .def_readonly("envelope_second", &L::envelope_second, "range of the motion itself, second half")
               .def_readonly("size", &L::size, "max |x|, |x'| over the tail")
               .def_readonly("threshold", &L::threshold, "spread_floor + steady_spread size")
               .def_readonly("tail_sticks", &L::tail_sticks, "stick events in the tail")
               .def_readonly("tail_stick_time", &L::tail_stick_time, "time stuck in the tail")
               .def_readonly("sticks_per_period", &L::sticks_per_period, "tail_sticks per section period")
               .def("brief_report", &L::brief_report, "One line: termination, state and message.");
  with_repr(l);
  m.def("oscillating", &oscillating, py::arg("state"), "A sustained slow oscillation (pure slip or stick-slip).");
  m.def("slow_steady", &slow_steady, py::arg("state"), "steady_sliding or dither_locked_stick.");
  m.def("section_period", &section_period, py::arg("model"), "2 pi/R_T with tangential dither, 2 pi without.");
  py::class_<LongRunObserver, SimObserver>(m, "LongRunObserver",
                                           "Attach to a run of `model` from t_start to t_end; verdict(summary) classifies it.")
      .def(py::init<const SimulationModel&, double, double, const O&>(), py::arg("model"), py::arg("t_start"),
           py::arg("t_end"), py::arg("options") = O{})
      .def("verdict", &LongRunObserver::verdict, py::arg("summary"),
           "The LongRun of the observed run; `summary` is what simulate() returned for it.");
  m.def(
      "classify_long_run",
      [](const SimulationModel& model, const SimState& initial, double t_end, const O& options, const IntegratorOptions& integrator) {
        return classify_long_run(model, initial, t_end, options, interruptible(integrator));
      },
      py::arg("model"), py::arg("initial"), py::arg("t_end"),
        py::arg("options") = O{}, py::arg("integrator") = IntegratorOptions{}, py::call_guard<py::gil_scoped_release>(),
        "Simulates from `initial` to t_end and classifies the run.");
}

void bind_floquet(py::module_& m) {
  using O = FloquetOptions;
  auto o = py::class_<O>(m, "FloquetOptions", "Newton on the stroboscopic map P(z) - z = 0.")
               .def(py::init<>())
               .def_readwrite("section_phase", &O::section_phase, "R_T t0 in [0, 2 pi)")
               .def_readwrite("max_iterations", &O::max_iterations, "1 ... 1000")
               .def_readwrite("tolerance", &O::tolerance, "|P(z) - z| <= tolerance (1 + |z|), in (0, 1e-3]")
               .def_readwrite("integrator", &O::integrator, "IntegratorOptions of the map")
               .def("validate", &O::validate, "Raises InputError naming the field.");
  with_repr(o);
  add_keyword_init(o, "FloquetOptions(**fields): C++ defaults for the fields not given.");
  auto ms = py::class_<MapStep>(m, "MapStep", "The stroboscopic map once.")
                .def_readonly("summary", &MapStep::summary, "its variational member holds M")
                .def_property_readonly("z1", [](const MapStep& s) { return array_of(s.z1); }, "(x, x') after one period");
  with_repr(ms);
  using R = FloquetResult;
  auto r = py::class_<R>(m, "FloquetResult", "The forced periodic orbit and its Floquet multipliers.")
               .def_readonly("termination", &R::termination,
                             "how Newton ended: 'converged', 'no_convergence' or 'integration_failed'")
               .def_readonly("message", &R::message, "what happened, readable; for a failure, why")
               .def_readonly("period", &R::period, "T = 2 pi/R_T")
               .def_readonly("t0", &R::t0, "section time")
               .def_property_readonly("orbit", [](const R& x) { return array_of(x.orbit); }, "(x, x') on the section")
               .def_property_readonly("monodromy", [](const R& x) { return array_of(x.monodromy).reshape({2, 2}); }, "M, 2x2")
               .def_property_readonly(
                   "multipliers",
                   [](const R& x) { return py::array_t<std::complex<double>>(2, x.multipliers.data()); },
                   "eigenvalues of M, |lambda0| >= |lambda1|")
               .def_readonly("spectral_radius", &R::spectral_radius, "max |lambda|")
               .def_readonly("growth_rate", &R::growth_rate, "ln(max |lambda|)/T, to compare with -D/2; None when 0")
               .def_readonly("stable", &R::stable, "max |lambda| < 1")
               .def_readonly("kind", &R::kind, "'sliding', 'reversing' or 'sticking'")
               .def_readonly("sticks", &R::sticks, "stick events per period on the orbit")
               .def_readonly("reversals", &R::reversals, "reversals per period")
               .def_readonly("unsticks", &R::unsticks, "unstick events per period")
               .def_readonly("min_slip", &R::min_slip, "smallest |v_r| over the period (sliding orbits)")
               .def_readonly("det", &R::det, "det M")
               .def_readonly("liouville", &R::liouville, "exp(int tr J dt): equals det M on a sliding orbit")
               .def_readonly("iterations", &R::iterations, "Newton iterations")
               .def_readonly("residual", &R::residual, "|P(z) - z| at the answer")
               .def("converged", &R::converged, "termination == 'converged'")
               .def("brief_report", &R::brief_report, "One line: termination, message, iterations and residual.");
  with_repr(r);
  m.def(
      "stroboscopic_map",
      [](const SimulationModel& model, double t0, const std::array<double, 2>& z, const IntegratorOptions& options) {
        return stroboscopic_map(model, t0, z, interruptible(options));
      },
      py::arg("model"), py::arg("t0"), py::arg("z"), py::arg("options") = IntegratorOptions{},
      py::call_guard<py::gil_scoped_release>(), "P once from z = (x, x') at t0 (needs tangential dither).");
  m.def(
      "floquet_stability",
      [](const SimulationModel& model, double slow_equilibrium, O options, const std::optional<std::array<double, 2>>& start) {
        options.integrator = interruptible(options.integrator);
        return floquet_stability(model, slow_equilibrium, options, start);
      },
      py::arg("model"), py::arg("slow_equilibrium"), py::arg("options") = O{},
        py::arg("start") = std::nullopt, py::call_guard<py::gil_scoped_release>(),
        "The forced periodic orbit and its Floquet multipliers; Newton from Z_bar = F mu_bar(v0) or `start`.");
}
}  // namespace

void bind_verify(py::module_& m) {
  bind_growth_rate(m);
  bind_long_run(m);
  bind_floquet(m);
}

}  // namespace quench::python
