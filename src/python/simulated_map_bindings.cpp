// Stability maps by simulation (quench/studies/simulated_map.hpp): the growth rate of perturbed
// steady sliding in every (a_T, v0) cell at a finite R_T, beside averaging's -D/2.
#include <algorithm>

#include "bindings.hpp"
#include "quench/studies/simulated_map.hpp"

namespace quench::python {

namespace {

/// values[i * columns + j] as an (rows, columns) array.
template <class T>
py::array_t<T> grid_array(const std::vector<T>& values, std::size_t rows, std::size_t columns) {
  py::array_t<T> a({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(columns)});
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

SimulatedMapOptions interruptible_map(SimulatedMapOptions o) {
  o.growth.integrator = interruptible(o.growth.integrator);
  return o;
}

}  // namespace

void bind_simulated_map(py::module_& m) {
  using O = SimulatedMapOptions;
  auto o = py::class_<O>(m, "SimulatedMapOptions", "How a simulated stability map is computed.")
               .def(py::init<>())
               .def_readwrite("R_T", &O::R_T, "dither frequency ratio, > 0 (D_T = a_T R_T)")
               .def_readwrite("growth", &O::growth, "GrowthRateOptions of every cell")
               .def_property(
                   "threads", [](const O& x) { return x.parallel.threads; }, [](O& x, unsigned t) { x.parallel.threads = t; },
                   "worker threads, 0 = all cores (the map is the same for any count)");
  with_repr(o);
  add_keyword_init(o, "SimulatedMapOptions(**fields): C++ defaults for the fields not given.");
  using S = SimulatedMap;
  auto s = py::class_<S>(m, "SimulatedMap", "Growth rates by simulation and by averaging on a cell-centred grid.")
               .def_property_readonly("a_T", [](const S& x) { return to_array(x.a_T); }, "cell centres in a_T")
               .def_property_readonly("v0", [](const S& x) { return to_array(x.v0); }, "cell centres in v0")
               .def_property_readonly("rate", [](const S& x) { return grid_array(x.rate, x.a_T.size(), x.v0.size()); },
                                      "(n_a, n_v) simulated growth rates (rows: a_T)")
               .def_property_readonly(
                   "averaging_rate", [](const S& x) { return grid_array(x.averaging_rate, x.a_T.size(), x.v0.size()); },
                   "(n_a, n_v) averaging's -D/2")
               .def_property_readonly(
                   "valid",
                   [](const S& x) {
                     py::array_t<bool> a({static_cast<py::ssize_t>(x.a_T.size()), static_cast<py::ssize_t>(x.v0.size())});
                     std::transform(x.valid.begin(), x.valid.end(), a.mutable_data(), [](char c) { return c != 0; });
                     return a;
                   },
                   "(n_a, n_v) True where the growth-rate fit was possible")
               .def_readonly("agreement", &S::agreement, "fraction of valid cells where the two verdicts agree");
  with_repr(s);
  m.def(
      "simulated_stability_map",
      [](const FrictionLaw& law, const Waveform& waveform, const SystemParams& system, const Window& window, int n_a,
         int n_v, const O& options) {
        return simulated_stability_map(law, waveform, system, window, n_a, n_v, interruptible_map(options),
                                       check_signals_on_progress);
      },
      py::arg("law"), py::arg("waveform"), py::arg("system"), py::arg("window"), py::arg("n_a"), py::arg("n_v"),
      py::arg("options") = O{}, py::call_guard<py::gil_scoped_release>(),
      "The growth rate of perturbed steady sliding in every cell of an n_a x n_v grid of `window`, "
      "next to averaging's -D/2; cells in parallel.");
  m.def(
      "simulated_growth_rate",
      [](const FrictionLaw& law, const Waveform& waveform, const SystemParams& system, double a_T, double v0, const O& options) {
        return simulated_growth_rate(law, waveform, system, a_T, v0, interruptible_map(options));
      },
      py::arg("law"), py::arg("waveform"), py::arg("system"), py::arg("a_T"), py::arg("v0"), py::arg("options") = O{},
      py::call_guard<py::gil_scoped_release>(), "One cell of the map: the GrowthRate at (a_T, v0).");
  m.def(
      "simulated_unstable_a_T",
      [](const FrictionLaw& law, const Waveform& waveform, const SystemParams& system, double v0, double a_lo, double a_hi,
         const O& options, int scan_points, double a_tol) {
        return simulated_unstable_a_T(law, waveform, system, v0, a_lo, a_hi, interruptible_map(options), scan_points, a_tol);
      },
      py::arg("law"), py::arg("waveform"), py::arg("system"), py::arg("v0"), py::arg("a_lo"), py::arg("a_hi"),
      py::arg("options") = O{}, py::arg("scan_points") = 16, py::arg("a_tol") = 1e-3, py::call_guard<py::gil_scoped_release>(),
      "The simulated unstable a_T set at v0 (growth rate > 0): a scan, each sign change bisected to a_tol.");
}

}  // namespace quench::python
