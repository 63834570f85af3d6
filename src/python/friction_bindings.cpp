// Friction laws (friction.hpp): odd laws mu(v_r) of the slip velocity v_r = v0 - x', each given
// by its slip-positive branch mu_plus(w), w >= 0. Held by shared_ptr so that the objects that
// keep a pointer to a law (StabilityProblem, SimulationModel, ...) can keep it alive.
#include <map>
#include <memory>

#include "bindings.hpp"
#include "quench/model/friction.hpp"

namespace quench::python {

void bind_friction(py::module_& m) {
  auto param = py::class_<LawParameter>(m, "LawParameter", "A named scalar parameter of a law.")
                   .def_readonly("name", &LawParameter::name, "the scene key, e.g. 'mu_s'")
                   .def_readonly("value", &LawParameter::value, "its value")
                   .def_readonly("doc", &LawParameter::doc, "meaning, unit and valid range");
  with_repr(param);

  using L = FrictionLaw;
  py::class_<L, std::shared_ptr<L>>(m, "FrictionLaw",
                                    "A friction law mu(v_r), odd, with a jump of 2 mu(0+) at v_r = 0 (sticking holds while\n"
                                    "|f| <= mu(0+) F). Velocities in the model's dimensionless units.")
      .def("name", &L::name, "Registry name, e.g. 'stribeck'.")
      .def("mu_plus", py::vectorize(&L::mu_plus), py::arg("w"), "mu_+(w) for w >= 0 (mu_+(0) = static level).")
      .def("dmu_plus", py::vectorize(&L::dmu_plus), py::arg("w"), "d mu_+/dw for w >= 0.")
      .def("mu_plus_continued", py::vectorize(&L::mu_plus_continued), py::arg("w"),
           "mu_+ continued smoothly to small w < 0 (what the integrator evaluates just past a zero of v_r).")
      .def("dmu_plus_continued", py::vectorize(&L::dmu_plus_continued), py::arg("w"), "d/dw of mu_plus_continued.")
      .def("mu", py::vectorize(&L::mu), py::arg("v"), "mu(v) for v != 0 (odd extension); 0 at v = 0 (set-valued there).")
      .def("dmu", py::vectorize(&L::dmu), py::arg("v"), "mu'(v) for v != 0 (even).")
      .def("velocity_scale", &L::velocity_scale, "A velocity scale of the law (v_m for the built-in laws).")
      .def("static_level", &L::static_level, "mu_+(0).")
      .def("parameters", &L::parameters, "The law's parameters (name, value, doc).")
      .def("__repr__", [](const L& law) {
        std::string out = law.name() + "(";
        for (const auto& p : law.parameters())
          out += (out.back() == '(' ? "" : ", ") + p.name + "=" + py::repr(py::float_(p.value)).cast<std::string>();
        return out + ")";
      });

  py::class_<LevelsLaw, L, std::shared_ptr<LevelsLaw>>(
      m, "LevelsLaw", "Base of the built-in laws: static level mu_s, limiting level mu_m, velocity scale v_m.")
      .def("mu_s", &LevelsLaw::mu_s, "static level mu_s > 0")
      .def("mu_m", &LevelsLaw::mu_m, "minimum (Stribeck) or large-slip limit (decreasing), 0 <= mu_m <= mu_s")
      .def("v_m", &LevelsLaw::v_m, "velocity scale v_m > 0");

  py::class_<StribeckLaw, LevelsLaw, std::shared_ptr<StribeckLaw>>(
      m, "StribeckLaw",
      "Stribeck law (3): mu_+(w) = mu_s - (3/2)(mu_s - mu_m)[w/v_m - (w/v_m)^3/3], minimum mu_m at w = v_m.\n"
      "Requires 0 <= mu_m <= mu_s, mu_s > 0, v_m > 0 (InputError).")
      .def(py::init<double, double, double>(), py::arg("mu_s"), py::arg("mu_m"), py::arg("v_m"))
      .def("a1", &StribeckLaw::a1, "-(3/2)(mu_s - mu_m)/v_m (22)")
      .def("a3", &StribeckLaw::a3, "(1/2)(mu_s - mu_m)/v_m^3 (22)");

  py::class_<DecreasingLaw, LevelsLaw, std::shared_ptr<DecreasingLaw>>(
      m, "DecreasingLaw",
      "Decreasing exponential law (4): mu_+(w) = mu_m + (mu_s - mu_m) exp(-w/v_m).\n"
      "Requires 0 <= mu_m <= mu_s, mu_s > 0, v_m > 0 (InputError).")
      .def(py::init<double, double, double>(), py::arg("mu_s"), py::arg("mu_m"), py::arg("v_m"));

  auto info = py::class_<FrictionLawInfo>(m, "FrictionLawInfo", "Registry entry: a law's name, doc and scene keys with defaults.")
                  .def_readonly("name", &FrictionLawInfo::name, "registry name (scene [friction] law)")
                  .def_readonly("doc", &FrictionLawInfo::doc, "what the law is")
                  .def_readonly("defaults", &FrictionLawInfo::defaults, "every key the law accepts, with its default value");
  with_repr(info);

  m.def("friction_laws", &friction_laws, "All registered laws (FrictionLawInfo).");
  m.def("friction_law_info", &friction_law_info, py::arg("name"), "Looks a law up by name; InputError lists the registered names.");
  m.def(
      "make_friction_law",
      [](const std::string& name, std::map<std::string, double> params, const py::kwargs& kwargs) {
        for (const auto& [k, v] : kwargs) {
          const std::string key = k.cast<std::string>();
          // a str or None would fail deep in the cast with a bare RuntimeError; a bool is no number
          if (py::isinstance<py::bool_>(v) || !(py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v)))
            throw py::type_error("make_friction_law(): keyword '" + key + "' must be a number, got " +
                                 std::string(py::str(py::type::of(v).attr("__name__"))));
          params[key] = v.cast<double>();
        }
        return std::shared_ptr<L>(make_friction_law(name, params));
      },
      py::arg("name"), py::arg("params") = std::map<std::string, double>{},
      "A law from its registry name and parameters (the scene's [friction] keys, as a dict or as\n"
      "keywords: make_friction_law('decreasing', mu_s=0.4, mu_m=0.29, v_m=0.2)). Missing keys take\n"
      "the defaults; unknown keys raise InputError.");
}

}  // namespace quench::python
