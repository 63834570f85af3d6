// The Python module `quench`: bindings of the library and of the studies layer, and run_scene (the
// app's scene runner); only run_scene reads or writes files.
#include <algorithm>

#include "quench/core/gsl_errors.hpp"
#include "bindings.hpp"
#include "quench/studies/scene_errors.hpp"
#include "quench/core/error.hpp"
#include "quench/core/version.hpp"

namespace quench::python {

std::vector<std::string> field_names(const py::handle& type) {
  const py::object property = py::module_::import("builtins").attr("property");
  // Base classes first (an OptimizationRun lists the OptimizationResult's fields, then its own).
  const py::tuple mro = type.attr("__mro__");
  std::vector<std::string> out;
  for (std::size_t i = mro.size(); i-- > 0;) {
    if (!py::hasattr(mro[i], "__dict__")) continue;
    for (const auto& item : py::dict(mro[i].attr("__dict__"))) {
      const auto name = item.first.cast<std::string>();
      if (name.rfind("__", 0) != 0 && py::isinstance(item.second, property) &&
          std::find(out.begin(), out.end(), name) == out.end())
        out.push_back(name);
    }
  }
  return out;
}

std::string fields_repr(const py::handle& self) {
  const py::handle type = py::type::of(self);
  std::string out = type.attr("__name__").cast<std::string>() + "(";
  bool first = true;
  for (const auto& name : field_names(type)) {
    out += (first ? "" : ", ") + name + "=" + py::repr(self.attr(name.c_str())).cast<std::string>();
    first = false;
  }
  return out + ")";
}

void add_keyword_init(py::handle cls, const char* doc) {
  const py::object base_init = cls.attr("__init__");
  const auto name = cls.attr("__name__").cast<std::string>();
  cls.attr("__init__") = py::cpp_function(
      [base_init, name](const py::object& self, const py::args& args, const py::kwargs& kwargs) {
        base_init(self);  // the C++ default constructor: every field at its documented default
        const auto names = field_names(py::type::of(self));
        if (args.size() > names.size())
          throw py::type_error(name + "() takes at most " + std::to_string(names.size()) + " positional arguments");
        for (std::size_t i = 0; i < args.size(); ++i) py::setattr(self, names[i].c_str(), args[i]);
        for (const auto& [key, value] : kwargs) {
          const auto k = key.cast<std::string>();
          if (std::find(names.begin(), names.end(), k) == names.end()) {
            std::string valid;
            for (const auto& n : names) valid += (valid.empty() ? "" : ", ") + n;
            throw py::type_error(name + "(): unknown field '" + k + "' (valid: " + valid + ")");
          }
          py::setattr(self, key, value);
        }
      },
      py::is_method(cls), py::name("__init__"), doc);
}

std::vector<std::array<double, 2>> interval_pairs(const std::vector<Interval>& v) {
  std::vector<std::array<double, 2>> out;
  for (const auto& i : v) out.push_back({i.lo, i.hi});
  return out;
}

void check_signals_on_progress(std::size_t, std::size_t) { check_signals(); }

py::array_t<double> to_array(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

void bind_errors(py::module_& m) {
  // Created once and never freed: the translator below may run until the interpreter exits.
  static PyObject* input_error =
      PyErr_NewExceptionWithDoc("quench.InputError",
                                "A value given to the library that breaks a documented precondition "
                                "(C++ quench::InputError). The message is the library's; `key` names "
                                "the parameter it is about ('' when none).",
                                PyExc_ValueError, nullptr);
  m.add_object("InputError", py::handle(input_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object exc = py::reinterpret_steal<py::object>(PyObject_CallFunction(input_error, "s", e.what()));
      if (!exc) return;  // the call failed and set its own Python error
      py::setattr(exc, "key", py::str(e.key()));
      PyErr_SetObject(input_error, exc.ptr());
    } catch (const studies::SceneError& e) {  // a scene's error: the message names file, line and key
      py::object exc = py::reinterpret_steal<py::object>(PyObject_CallFunction(input_error, "s", e.what()));
      if (!exc) return;
      py::setattr(exc, "key", py::str(e.key()));
      PyErr_SetObject(input_error, exc.ptr());
    }
  });
}

}  // namespace quench::python

PYBIND11_MODULE(quench, m) {
  quench::use_gsl_status_codes();
  using namespace quench::python;
  m.doc() =
      "quench: dither waveforms that quench friction-induced vibration.\n\n"
      "Bindings of the C++ library (same names as the C++ API, include/quench/*.hpp):\n"
      "  waveforms      Waveform.sine/triangle/square/fourier/square_series/sampled/sampled_period\n"
      "  friction       StribeckLaw, DecreasingLaw, make_friction_law, friction_laws\n"
      "  averaging      EffectiveFriction (mu_bar, mu_bar'), decreasing_log_integral\n"
      "  stability      SystemParams, StabilityProblem (damping D, unstable_v0/unstable_a_T, map,\n"
      "                 unstable_area), stribeck_thresholds, stribeck_condition_32, decreasing_v2,\n"
      "                 numerical_thresholds\n"
      "  optimisation   OptimizerOptions, optimize_waveform, certify(result), pareto_front,\n"
      "                 optimize_robust\n"
      "  finite R_T     FiniteRtContext, finite_rt_picture, FiniteRtDesignOptions, design_at_finite_rt\n"
      "  simulation     SimulationModel, simulate, PoincareObserver, TimeSeriesObserver, EventRecorder\n"
      "  verification   estimate_growth_rate, classify_long_run, floquet_stability,\n"
      "                 run_convergence (the [verify] study of the studies layer),\n"
      "                 simulated_stability_map, simulated_unstable_a_T\n"
      "  basins         BasinOptions, basin_stability, basin_sweep, basin_map\n"
      "  scenes         run_scene (the whole program: result.json as dicts, tables as NumPy)\n\n"
      "Time and speeds are the model's dimensionless units (time in 1/omega0, docs/model.md).\n"
      "Enums are their vocabulary strings (\"unit_peak\", \"gmax\", \"converged\"); sampled values,\n"
      "grids, maps and time series are NumPy float64 arrays. Bad input raises quench.InputError\n"
      "(a ValueError) with the library's message.";
  m.attr("__version__") = quench::version;
  bind_errors(m);
  bind_waveform(m);
  bind_friction(m);
  bind_averaging(m);
  bind_stability(m);
  bind_optimize(m);
  bind_simulate(m);
  bind_verify(m);
  bind_design(m);
  bind_basin(m);
  bind_studies(m);
  bind_simulated_map(m);
  bind_finite_rt(m);
  bind_scene(m);
}
