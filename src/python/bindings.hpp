#pragma once
// Shared by the binding files: enums as their vocabulary strings, keyword constructors and
// reprs for plain structs, NumPy conversions. Everything else is pybind11's own machinery.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <string>
#include <type_traits>
#include <vector>

#include "quench/averaging/stability.hpp"
#include "quench/model/friction.hpp"
#include "quench/optimize/optimize.hpp"
#include "quench/simulate/simulate.hpp"
#include "quench/core/vocabulary.hpp"

namespace quench::python {
namespace py = pybind11;

/// Enums with a vocabulary table (vocabulary.hpp): scenes, results and Python use the same names.
template <class E>
concept Vocabulary = std::is_enum_v<E> && requires { EnumNames<E>::table; };

/// Names of the fields of a bound class (its properties), in definition order.
std::vector<std::string> field_names(const py::handle& type);
/// "Name(field=value, ...)" from the properties of a bound object.
std::string fields_repr(const py::handle& self);

/// Adds __repr__ listing every field (def_readonly/def_readwrite/def_property).
template <class C>
C& with_repr(C& c) {
  c.def("__repr__", [](const py::object& self) { return fields_repr(self); });
  return c;
}

/// An options struct: a constructor taking any of its fields as keywords (an unknown name is a
/// TypeError listing the valid ones), so `OptimizerOptions(harmonics=4)` starts from the C++
/// defaults. The fields are set on the instance itself, so keep_alive on a setter (a law held by
/// pointer) lasts as long as the object. Call after the fields are defined.
void add_keyword_init(py::handle cls, const char* doc);

/// The `law` field of a struct that points to a law (ObjectiveContext, SimulationModel): the
/// setter keeps the Python law alive as long as the struct, so the pointer cannot dangle.
template <class T>
void def_law_pointer(py::class_<T>& c, const FrictionLaw* T::*field, const char* doc) {
  c.def_property(
      "law", [field](const T& t) { return t.*field; },
      py::cpp_function([field](T& t, const FrictionLaw* law) { t.*field = law; }, py::keep_alive<1, 2>()),
      py::return_value_policy::reference, doc);
}

/// Runs Python's signal handlers (taking the GIL), throwing py::error_already_set when one raised
/// (Ctrl-C: KeyboardInterrupt).
void check_signals();
/// check_signals as a progress callback (done, total), for loops that report on the calling thread.
void check_signals_on_progress(std::size_t done, std::size_t total);

/// `o` with a checkpoint that runs Python's signal handlers (every 1024 integrator iterations), so
/// Ctrl-C (KeyboardInterrupt) or any exception a handler raises ends a long run. The run is
/// abandoned by that exception, as the CLI abandons one on SIGINT.
IntegratorOptions interruptible(IntegratorOptions o);
/// `o` whose solves check for Ctrl-C (check_signals) from their objective callbacks.
OptimizerOptions interruptible(OptimizerOptions o);

/// Intervals as [[lo, hi], ...] (a list of pairs, as result.json writes them).
std::vector<std::array<double, 2>> interval_pairs(const std::vector<Interval>& v);

/// std::vector<double> as a new 1-D float64 array.
py::array_t<double> to_array(const std::vector<double>& v);

// One registration function per area (each in its own *_bindings.cpp).
void bind_errors(py::module_& m);
void bind_waveform(py::module_& m);
void bind_friction(py::module_& m);
void bind_averaging(py::module_& m);
void bind_stability(py::module_& m);
void bind_optimize(py::module_& m);
void bind_simulate(py::module_& m);
void bind_verify(py::module_& m);
void bind_design(py::module_& m);          // Pareto fronts and robust designs
void bind_basin(py::module_& m);           // basin stability: single, sweep, map
void bind_studies(py::module_& m);         // the studies layer (quench_studies): convergence
void bind_simulated_map(py::module_& m);   // studies: stability maps by simulation
void bind_finite_rt(py::module_& m);       // finite-R_T pictures and design (optimize, studies)
void bind_scene(py::module_& m);    // run_scene (scene_bindings.cpp, through the app)

}  // namespace quench::python

namespace pybind11::detail {
/// A vocabulary enum converts to and from its name: `options.objective = "gmax"` and
/// `result.summary.termination == "converged"`. A wrong name raises quench.InputError with
/// from_string's message (which lists the valid names).
template <class E>
struct type_caster<E, std::enable_if_t<quench::python::Vocabulary<E>>> {
  PYBIND11_TYPE_CASTER(E, const_name("str"));
  bool load(handle src, bool) {
    if (!isinstance<str>(src)) return false;
    value = quench::from_string<E>(src.cast<std::string>());
    return true;
  }
  static handle cast(const E& v, return_value_policy, handle) {
    const std::string_view name = quench::to_string(v);
    return str(name.data(), name.size()).release();
  }
};
}  // namespace pybind11::detail
