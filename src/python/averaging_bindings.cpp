// Effective (averaged) friction (averaging.hpp), with the quadrature and root options it uses.
#include "bindings.hpp"
#include "quench/averaging/averaging.hpp"
#include "quench/core/roots.hpp"

namespace quench::python {

void bind_averaging(py::module_& m) {
  auto quad = py::class_<QuadratureOptions>(m, "QuadratureOptions", "GSL adaptive Gauss-Kronrod settings.")
                  .def(py::init<>())
                  .def_readwrite("abs_tol", &QuadratureOptions::abs_tol, "absolute tolerance on the integral, >= 0")
                  .def_readwrite("rel_tol", &QuadratureOptions::rel_tol, "relative tolerance, >= 0 (GSL needs >= 50 eps unless abs_tol > 0)")
                  .def_readwrite("max_subintervals", &QuadratureOptions::max_subintervals, "bound on GSL's bisections, >= 1");
  with_repr(quad);
  add_keyword_init(quad, "QuadratureOptions(**fields): C++ defaults for the fields not given.");

  auto roots = py::class_<RootOptions>(m, "RootOptions", "Bracketed Brent root finding settings.")
                   .def(py::init<>())
                   .def_readwrite("x_abs_tol", &RootOptions::x_abs_tol, "stop when the bracket is narrower than abs + rel |x|")
                   .def_readwrite("x_rel_tol", &RootOptions::x_rel_tol, "relative part of that bracket width")
                   .def_readwrite("max_iterations", &RootOptions::max_iterations, "iteration bound");
  with_repr(roots);
  add_keyword_init(roots, "RootOptions(**fields): C++ defaults for the fields not given.");

  auto opts = py::class_<AveragingOptions>(m, "AveragingOptions", "How mu_bar and mu_bar' are computed.")
                  .def(py::init<>())
                  .def_readwrite("method", &AveragingOptions::method,
                                 "'automatic' (closed form or structured kernel where one exists) or 'quadrature'")
                  .def_readwrite("quadrature", &AveragingOptions::quadrature, "for the general kernel (QuadratureOptions)")
                  .def_readwrite("panel_nodes", &AveragingOptions::panel_nodes,
                                 "Gauss-Legendre nodes per panel of the structured decreasing-law kernel, 2...64")
                  .def_readwrite("panel_resolution", &AveragingOptions::panel_resolution,
                                 "panel length bound h <= panel_resolution/(rate + 1), in (0, 4]");
  with_repr(opts);
  add_keyword_init(opts, "AveragingOptions(**fields): C++ defaults for the fields not given.");

  using P = EffectiveFrictionPoint;
  auto point = py::class_<P>(m, "EffectiveFrictionPoint", "One evaluation of the effective friction at slow slip velocity v.")
                   .def_readonly("value", &P::value, "mu_bar(v)")
                   .def_readonly("slope", &P::slope, "mu_bar'(v)")
                   .def_readonly("jump_term", &P::jump_term, "the part of mu_bar' from the jump of mu at zero slip (>= 0)")
                   .def_readonly("tau1", &P::tau1, "sign change tau1 in [0, pi] (0 when u keeps one sign)")
                   .def_readonly("sign_change", &P::sign_change, "|v| < a_T G_max")
                   .def_readonly("abs_error", &P::abs_error, "quadrature error estimate of the slope (0 for closed forms)")
                   .def_readonly("termination", &P::termination,
                                 "of its quadratures: 'converged' or 'tolerance_not_reached'");
  with_repr(point);

  using E = EffectiveFriction;
  py::class_<E>(m, "EffectiveFriction",
                "mu_bar(v) = (1/pi) int_0^pi mu(v + a_T G(tau)) dtau (13) and its slope mu_bar'(v), for one\n"
                "law, waveform and dither strength a_T >= 0 (a_T/v_m <= 1e12). At a_T = 0 the law itself;\n"
                "v = 0 with a_T = 0 is set-valued and raises InputError.")
      .def(py::init<const FrictionLaw&, const Waveform&, double, const AveragingOptions&>(), py::arg("law"),
           py::arg("waveform"), py::arg("a_T"), py::arg("options") = AveragingOptions{}, py::keep_alive<1, 2>(),
           py::keep_alive<1, 3>())
      .def("evaluate", &E::evaluate, py::arg("v"), "Value, slope and diagnostics at v (EffectiveFrictionPoint).")
      .def("value", py::vectorize(&E::value), py::arg("v"), "mu_bar(v) (array or scalar).")
      .def("slope", py::vectorize(&E::slope), py::arg("v"), "mu_bar'(v) (array or scalar).")
      .def("a_T", &E::a_T, "the dither strength a_T >= 0 of this column")
      .def("kernel_name", &E::kernel_name,
           "'stribeck', 'decreasing_closed_form', 'decreasing_panels', 'quadrature', or 'law' for a_T = 0.");

  m.attr("kMaxDitherToVelocityScale") = kMaxDitherToVelocityScale;
  m.def("decreasing_log_integral", &decreasing_log_integral, py::arg("waveform"), py::arg("kappa"),
        py::arg("options") = AveragingOptions{},
        "ln I, I = int_0^pi exp(-kappa G(tau)) dtau, kappa = a_T/v_m >= 0: the decreasing law's fast-time\n"
        "integral (41); overflow-free for any kappa.");
  m.def("sign_change_time", &sign_change_time, py::arg("waveform"), py::arg("a_T"), py::arg("w"),
        "Sign change tau1 in [0, pi/2] of u = w + a_T G(tau) for 0 <= w < a_T G_max.");
}

}  // namespace quench::python
