// Waveforms (waveform.hpp): a shape on the half period times a scale; t in radians of the fast
// dither phase R_T t, g dimensionless.
#include "bindings.hpp"
#include "quench/model/waveform.hpp"

namespace quench::python {

void bind_waveform(py::module_& m) {
  auto moments = py::class_<WaveformMoments>(m, "WaveformMoments", "Moments of a waveform (g dimensionless, t in radians).")
                     .def_readonly("G_max", &WaveformMoments::G_max, "max G = G(pi) (38)")
                     .def_readonly("mean_G2", &WaveformMoments::mean_G2, "<G^2> (39)")
                     .def_readonly("peak", &WaveformMoments::peak, "max |g| over a period")
                     .def_readonly("rms", &WaveformMoments::rms, "rms of g");
  with_repr(moments);

  auto violation = py::class_<AssumptionViolation>(m, "AssumptionViolation", "A violation of one of the assumptions 1-5.")
                       .def_readonly("assumption", &AssumptionViolation::assumption, "1 ... 5")
                       .def_readonly("t", &AssumptionViolation::t, "where (radians in [0, 2 pi)), or the sample time")
                       .def_readonly("message", &AssumptionViolation::message, "what is violated, readable");
  with_repr(violation);

  using W = Waveform;
  // The constructors with the scene path's assumption check after them (opt out: check_assumptions=False).
  const auto checked = [](W w, bool check_assumptions, const char* key) {
    if (check_assumptions) w.require_assumptions(key);
    return w;
  };
  py::class_<W>(m, "Waveform",
                "A dither waveform g satisfying the paper's assumptions 1-5 (zero mean, period 2 pi,\n"
                "g(t +- pi) = -g(t), odd, g > 0 on (0, pi)): a shape on the half period times a scale.\n"
                "Build one with the static constructors (sine, triangle, square, fourier,\n"
                "square_series, sampled, sampled_period). t is the fast dither phase R_T t (radians).")
      .def_static("sine", &W::sine, "g = sin t.")
      .def_static("triangle", &W::triangle, "Exact triangle (7)-(9), peak 1.")
      .def_static("square", &W::square, "Exact square wave, +-1.")
      .def_static("fourier", [checked](std::vector<double> b, bool check) { return checked(W::fourier(std::move(b)), check, "b"); }, py::arg("b"), py::arg("check_assumptions") = true,
                  "sum_j b[j] sin((2j+1) t): b = (b_1, b_3, b_5, ...). Raises InputError for an empty or\n"
                  "non-finite list, and (as a scene does) for coefficients that break assumption 5 (g > 0 on\n"
                  "(0, pi)) unless check_assumptions=False.")
      .def_static("square_series", &W::square_series, py::arg("K"),
                  "The K-harmonic truncated square-wave series b_k = 4/(pi k) (overshoots 1: Gibbs).")
      .def_static("sampled", [checked](std::vector<double> y, bool symmetrize, bool check) {
                    return checked(W::sampled(std::move(y), symmetrize), check, "half_period_samples");
                  }, py::arg("half_period_samples"),
                  py::arg("symmetrize") = false, py::arg("check_assumptions") = true,
                  "Samples g(t_i), t_i = i pi/(n-1), i = 0..n-1, n >= 2, over one half period (end samples\n"
                  "are g(0+) and g(pi-)), linearly interpolated. They must be symmetric (y_i = y_{n-1-i}\n"
                  "to 1e-9 peak, assumptions 3-4) unless `symmetrize` averages each pair first; assumption 5\n"
                  "is checked unless check_assumptions=False.")
      .def_static("sampled_period", [checked](const std::vector<double>& y, bool symmetrize, double tolerance, bool check) {
                    return checked(W::sampled_period(y, symmetrize, tolerance), check, "period_samples");
                  }, py::arg("period_samples"),
                  py::arg("symmetrize"), py::arg("tolerance") = 1e-9, py::arg("check_assumptions") = true,
                  "Samples over one full period, t_i = 2 pi i/n, n even >= 4. Checks assumptions 1, 3, 4 to\n"
                  "tolerance*peak (InputError naming the first that fails), or (symmetrize=True) projects\n"
                  "onto the odd, antiperiodic part first; then keeps the half period. Assumption 5 is checked\n"
                  "unless check_assumptions=False.")
      .def_static("symmetrized_half", [](std::vector<double> y) { return to_array(W::symmetrized_half(std::move(y))); },
                  py::arg("half_period_samples"), "The half-period samples sampled(y, True) uses: each pair y_i, y_{n-1-i} averaged.")
      .def_static("odd_antiperiodic_part", [](const std::vector<double>& y) { return to_array(W::odd_antiperiodic_part(y)); },
                  py::arg("period_samples"), "The odd, antiperiodic part of full-period samples (what sampled_period(y, True) keeps).")
      .def("normalised", &W::normalised, py::arg("normalisation"),
           "The waveform scaled to 'unit_peak' (max |g| = 1), 'unit_rms' ((1/2pi) int g^2 = 1) or 'as_given'.")
      .def("scaled", &W::scaled, py::arg("factor"), "The waveform times `factor`.")
      .def("g", py::vectorize(&W::g), py::arg("t"), "g(t) for any real t (array or scalar); 0 at the jump points t = n pi.")
      .def("G", py::vectorize(&W::G), py::arg("t"), "Zero-mean antiderivative G(t) (6), even and 2 pi-periodic.")
      .def("H", py::vectorize(&W::H), py::arg("tau"), "H(tau) = int_0^tau g, tau in [0, pi].")
      .def("g_half", py::vectorize(&W::g_half), py::arg("t"),
           "g on [0, pi], with the one-sided limits g(0+) and g(pi-) at the ends.")
      .def("curvature_bound", &W::curvature_bound, "A guaranteed bound on |g''| between breakpoints (0 if piecewise linear).")
      .def("G_max", &W::G_max, "max G = H(pi)/2 (38).")
      .def("mean_G2", &W::mean_G2, "<G^2> = (1/2pi) int G^2 (39).")
      .def("peak", &W::peak, "max |g|.")
      .def("rms", &W::rms, "((1/2pi) int g^2)^(1/2).")
      .def("moments", &W::moments, "G_max, mean_G2, peak and rms together (WaveformMoments).")
      .def("scale", &W::scale, "The scale factor applied to the shape.")
      .def("kind", &W::kind, "'sine', 'triangle', 'square', 'fourier' or 'sampled'.")
      .def("sine_coefficients", [](const W& w) { return to_array(w.sine_coefficients()); },
           "b_1, b_3, ... of the scaled waveform if it is a finite series (else empty).")
      .def("samples", [](const W& w) { return to_array(w.shape().samples()); },
           "The unscaled half-period samples of a sampled shape (else empty).")
      .def("breakpoints", [](const W& w) { return to_array(w.shape().breakpoints()); },
           "Points in (0, pi) where g has a kink or a jump, sorted.")
      .def("check_assumptions", &W::check_assumptions,
           "Violations of assumption 5 and finiteness (1-4 hold by construction); empty when all hold.")
      .def("require_assumptions", &W::require_assumptions, py::arg("key") = "waveform",
           "Raises InputError(key, ...) naming the first violated assumption and where.")
      .def("__repr__", [](const W& w) {
        return "Waveform(kind='" + std::string(to_string(w.kind())) + "', scale=" + py::repr(py::float_(w.scale())).cast<std::string>() +
               ", peak=" + py::repr(py::float_(w.peak())).cast<std::string>() + ")";
      });
}

}  // namespace quench::python
