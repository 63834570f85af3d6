// Stability of steady sliding (stability.hpp): D(v0, a_T) = 2 zeta + F mu_bar'(v0) (18), unstable
// where D < 0; and the named thresholds (thresholds.hpp).

#include "bindings.hpp"
#include "quench/averaging/thresholds.hpp"

namespace quench::python {

void bind_stability(py::module_& m) {
  auto sys = py::class_<SystemParams>(m, "SystemParams", "The linear part of equation (1) (scene [system]).")
                 .def(py::init<>())
                 .def_readwrite("zeta", &SystemParams::zeta, "damping ratio, >= 0")
                 .def_readwrite("F", &SystemParams::F, "scaled normal force, > 0")
                 .def("validate", &SystemParams::validate, "Raises InputError for zeta < 0, F <= 0 or non-finite values.");
  with_repr(sys);
  add_keyword_init(sys, "SystemParams(zeta=0.005, F=1.0)");

  auto so = py::class_<StabilityOptions>(m, "StabilityOptions", "How unstable sets are found.")
                .def(py::init<>())
                .def_readwrite("scan_points", &StabilityOptions::scan_points, "scan nodes per continuous piece, >= 8")
                .def_readwrite("roots", &StabilityOptions::roots, "boundary refinement (RootOptions)")
                .def_readwrite("averaging", &StabilityOptions::averaging, "AveragingOptions")
                .def_readwrite("area_rel_tol", &StabilityOptions::area_rel_tol, "relative tolerance of the area quadrature over a_T");
  with_repr(so);
  add_keyword_init(so, "StabilityOptions(**fields): C++ defaults for the fields not given.");

  auto iv = py::class_<Interval>(m, "Interval", "A closed interval [lo, hi].")
                .def(py::init<>())
                .def_readwrite("lo", &Interval::lo, "lower end")
                .def_readwrite("hi", &Interval::hi, "upper end")
                .def("length", &Interval::length, "hi - lo");
  with_repr(iv);
  add_keyword_init(iv, "Interval(lo, hi)");

  auto win = py::class_<Window>(m, "Window", "The rectangle a_lo <= a_T <= a_hi, v_lo <= v0 <= v_hi.")
                 .def(py::init<>())
                 .def_readwrite("a_lo", &Window::a_lo, "least a_T, >= 0")
                 .def_readwrite("a_hi", &Window::a_hi, "largest a_T, > a_lo")
                 .def_readwrite("v_lo", &Window::v_lo, "least v0")
                 .def_readwrite("v_hi", &Window::v_hi, "largest v0, > v_lo")
                 .def("validate", &Window::validate, "Raises InputError for an empty or non-finite window.");
  with_repr(win);
  add_keyword_init(win, "Window(a_lo, a_hi, v_lo, v_hi)");

  auto area = py::class_<AreaResult>(m, "AreaResult", "Area of {D < 0} inside a window.")
                  .def_readonly("area", &AreaResult::area, "area of {D < 0} in the window (units of a_T times v0)")
                  .def_readonly("abs_error", &AreaResult::abs_error, "estimate of the outer quadrature's error")
                  .def_readonly("evaluations", &AreaResult::evaluations, "unstable-length evaluations")
                  .def_readonly("termination", &AreaResult::termination,
                                "of the outer quadrature: 'converged' or 'tolerance_not_reached'")
                  .def_readonly("message", &AreaResult::message, "empty when converged, else why the quadrature stopped")
                  .def("brief_report", &AreaResult::brief_report, "One line: termination and message (or the error estimate).");
  with_repr(area);

  py::class_<StabilityMap>(m, "StabilityMap", "D on a cell-centred grid (no cell sits on a_T = 0 or v0 = 0).")
      .def_property_readonly("a_T", [](const StabilityMap& s) { return to_array(s.a_T); }, "cell centres in a_T")
      .def_property_readonly("v0", [](const StabilityMap& s) { return to_array(s.v0); }, "cell centres in v0")
      .def_property_readonly(
          "D",
          [](const StabilityMap& s) {
            return to_array(s.D).reshape({static_cast<py::ssize_t>(s.a_T.size()), static_cast<py::ssize_t>(s.v0.size())});
          },
          "D[i, j] at (a_T[i], v0[j]), shape (len(a_T), len(v0))")
      .def_readonly("unstable_fraction", &StabilityMap::unstable_fraction, "fraction of cells with D < 0")
      .def("cell_area", &StabilityMap::cell_area, "area of one cell");

  m.def("cell_centres", [](double lo, double hi, int n) { return to_array(cell_centres(lo, hi, n)); }, py::arg("lo"),
        py::arg("hi"), py::arg("n"), "Cell centres of n equal cells spanning [lo, hi].");

  using S = StabilityProblem;
  const auto release = py::call_guard<py::gil_scoped_release>();
  py::class_<S>(m, "StabilityProblem", "One friction law, one waveform, one system: the questions asked of steady sliding.")
      .def(py::init<const FrictionLaw&, const Waveform&, const SystemParams&, const StabilityOptions&>(), py::arg("law"),
           py::arg("waveform"), py::arg("system") = SystemParams{}, py::arg("options") = StabilityOptions{},
           py::keep_alive<1, 2>())
      .def("damping", py::vectorize(&S::damping), py::arg("a_T"), py::arg("v0"),
           "D(v0, a_T) = 2 zeta + F mu_bar'(v0) (arrays broadcast).")
      .def("unstable_v0", &S::unstable_v0, py::arg("a_T"), py::arg("v_lo"), py::arg("v_hi"), release,
           "Unstable belt speeds in [v_lo, v_hi] at fixed a_T (list of Interval).")
      .def("unstable_a_T", &S::unstable_a_T, py::arg("v0"), py::arg("a_lo"), py::arg("a_hi"), release,
           "Unstable dither strengths in [a_lo, a_hi] at fixed v0 (list of Interval).")
      .def("unstable_area", &S::unstable_area, py::arg("window"), release,
           "Area of {D < 0} inside the window: int (unstable length in v0) da_T, adaptive quadrature.")
      .def(
          "map", [](const S& s, const Window& w, int n_a, int n_v) { return s.map(w, n_a, n_v); }, py::arg("window"),
          py::arg("n_a"), py::arg("n_v"), release, "D on an n_a x n_v cell-centred grid (StabilityMap).")
      .def("law", &S::law, py::return_value_policy::reference_internal, "the friction law")
      .def("waveform", &S::waveform, "the waveform (a copy)")
      .def("system", &S::system, "SystemParams")
      .def("options", &S::options, "StabilityOptions");

  // --- stribeck_band.hpp ---
  using B = StribeckBandCheck;
  auto sb = py::class_<B>(m, "StribeckBandCheck", "The least D below a_T G_max ((32) positive when it is > 0), and where.")
                .def_readonly("min_D", &B::min_D, "least D over the sign-changing region")
                .def_readonly("a_T", &B::a_T, "where: dither strength")
                .def_readonly("tau", &B::tau, "sign change tau1 in [0, pi/2]")
                .def_readonly("v", &B::v, "belt speed v0 = -a_T G(tau1)")
                .def_readonly("g_tau", &B::g_tau, "g(tau1)")
                .def_readonly("a_T_lo", &B::a_T_lo, "range checked: lower end")
                .def_readonly("a_T_hi", &B::a_T_hi, "range checked: upper end (may be inf)")
                .def_readonly("evaluations", &B::evaluations, "evaluations of g and G")
                .def("holds", &B::holds, "min_D > 0: the Stribeck closed forms hold over the range");
  with_repr(sb);
  m.def("stribeck_condition_32", &stribeck_condition_32, py::arg("law"), py::arg("waveform"), py::arg("system"),
        py::arg("a_T_lo"), py::arg("a_T_hi"),
        "Checks the paper's (32): least D for 0 <= v0 < a_T G_max over a_T_lo <= a_T <= a_T_hi (a_T_hi may be inf).");

  // --- thresholds.hpp ---
  auto st = py::class_<StribeckThresholds>(m, "StribeckThresholds", "Closed forms of the Stribeck case (35)-(37).")
                .def_readonly("v2", &StribeckThresholds::v2, "v_2^S (36): undithered sliding unstable for 0 < v0 < v_2^S")
                .def_readonly("aL", &StribeckThresholds::aL, "a_T^L (37): every belt speed stable for a_T > a_T^L")
                .def_readonly("v1", &StribeckThresholds::v1, "v_1^S = a_T^L G_max")
                .def_readonly("condition_32", &StribeckThresholds::condition_32,
                              "StribeckBandCheck for a_T >= a_T^L: aL and v1 hold only when it holds()");
  with_repr(st);
  m.def("stribeck_thresholds", &stribeck_thresholds, py::arg("law"), py::arg("waveform"), py::arg("system"),
        "v_2^S, a_T^L and v_1^S in closed form (35)-(37), valid when the band |v0| < a_T G_max is stable.");
  m.def("stribeck_upper_boundary", &stribeck_upper_boundary, py::arg("law"), py::arg("waveform"), py::arg("system"),
        py::arg("a_T"), "Upper boundary (35) of the Stribeck unstable band at a_T; None when there is no band.");
  m.def("decreasing_v2", &decreasing_v2, py::arg("law"), py::arg("system"),
        "v_2^D (45); None when zeta = 0 or F(mu_s - mu_m) <= 2 zeta v_m.");
  m.def("decreasing_upper_boundary", &decreasing_upper_boundary, py::arg("law"), py::arg("waveform"), py::arg("system"),
        py::arg("a_T"),
        "Upper boundary of the decreasing-law unstable region at a_T from (41), valid where\n"
        "v_up >= a_T G_max; None when there is no such boundary (or zeta = 0).");
  auto nt = py::class_<NumericalThresholds>(m, "NumericalThresholds", "Thresholds found numerically from D (any law).")
                .def_readonly("v_upper_undithered", &NumericalThresholds::v_upper_undithered, "sup of the unstable v0 set at a_T = 0")
                .def_readonly("a_full_quench", &NumericalThresholds::a_full_quench,
                              "least a_T above which no v0 in range is unstable")
                .def_readonly("v_nose", &NumericalThresholds::v_nose, "v0 of the last unstable interval at a_full_quench")
                .def_readonly("note", &NumericalThresholds::note, "why a_full_quench is absent ('' when found)");
  with_repr(nt);
  m.def("numerical_thresholds", &numerical_thresholds, py::arg("problem"), py::arg("v_lo"), py::arg("v_hi"),
        py::arg("a_hi"), release,
        "v_2, a_T^L and v_1 found from D on v0 in [v_lo, v_hi], a_T in [0, a_hi] (any law).");
}

}  // namespace quench::python
