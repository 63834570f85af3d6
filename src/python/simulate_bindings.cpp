// Event-driven simulation (simulate.hpp) and its observers (sim_observers.hpp); observer output
// as NumPy arrays.
#include "bindings.hpp"
#include "quench/simulate/long_run.hpp"
#include "quench/simulate/sim_observers.hpp"

namespace quench::python {

namespace {
/// Records every event (the library's observers keep sections and samples; events are the
/// third thing a script wants to plot).
class EventRecorder final : public SimObserver {
 public:
  void on_event(const SimEvent& e) override { events.push_back(e); }
  std::vector<SimEvent> events;
};

/// simulate() takes one observer: this passes everything on to several.
class FanOut final : public SimObserver {
 public:
  explicit FanOut(std::vector<SimObserver*> to) : to_(std::move(to)) {}
  void on_segment(const SimSegment& s) override {
    for (auto* o : to_) o->on_segment(s);
  }
  void on_event(const SimEvent& e) override {
    for (auto* o : to_) o->on_event(e);
  }

 private:
  std::vector<SimObserver*> to_;
};

/// (n, 3) array of t, x, x'.
py::array_t<double> points_array(const std::vector<PoincareObserver::Point>& p) {
  py::array_t<double> out({static_cast<py::ssize_t>(p.size()), py::ssize_t{3}});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto r = static_cast<py::ssize_t>(i);
    a(r, 0) = p[i].t, a(r, 1) = p[i].x, a(r, 2) = p[i].y;
  }
  return out;
}
}  // namespace

void check_signals() {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

IntegratorOptions interruptible(IntegratorOptions o) {
  o.checkpoint = &check_signals;
  return o;
}

OptimizerOptions interruptible(OptimizerOptions o) {
  o.checkpoint = &check_signals;
  return o;
}

void bind_simulate(py::module_& m) {
  auto td = py::class_<TangentialDither>(m, "TangentialDither", "Tangential dither D_T g(R_T t).")
                .def(py::init<>())
                .def_readwrite("waveform", &TangentialDither::waveform, "g (Waveform)")
                .def_readwrite("amplitude", &TangentialDither::amplitude, "D_T (units of length), >= 0")
                .def_readwrite("frequency", &TangentialDither::frequency, "R_T = omega_T/omega0, > 0");
  with_repr(td);
  add_keyword_init(td, "TangentialDither(waveform=Waveform.sine(), amplitude=0.0, frequency=10.0)");
  auto nd = py::class_<NormalDither>(m, "NormalDither", "Normal-force dither F(t) = F (1 + a_N g_N(R_N t)).")
                .def(py::init<>())
                .def_readwrite("waveform", &NormalDither::waveform, "g_N (Waveform)")
                .def_readwrite("amplitude", &NormalDither::amplitude, "a_N, 0 <= a_N < 1/max|g_N|")
                .def_readwrite("frequency", &NormalDither::frequency, "R_N, > 0");
  with_repr(nd);
  add_keyword_init(nd, "NormalDither(waveform=Waveform.sine(), amplitude=0.0, frequency=10.0)");

  using M = SimulationModel;
  auto model = py::class_<M>(m, "SimulationModel",
                             "x'' + 2 zeta x' + x = F(t) mu(v0 - x') + D_T g(R_T t), time in units of 1/omega0.");
  model.def(py::init<>());
  def_law_pointer(model, &M::law, "the friction law (required)");
  model.def_readwrite("zeta", &M::zeta, ">= 0 (0: no damping term at all)")
      .def_readwrite("F", &M::F, "> 0")
      .def_readwrite("v0", &M::v0, "belt speed, finite")
      // A reference into the optional, so `model.tangential.amplitude = 2` changes the model.
      .def_property(
          "tangential",
          [](M& s) -> std::optional<TangentialDither*> { return s.tangential ? std::optional(&*s.tangential) : std::nullopt; },
          [](M& s, std::optional<TangentialDither> d) { s.tangential = std::move(d); }, py::return_value_policy::reference_internal,
          "TangentialDither or None")
      .def_property(
          "normal", [](M& s) -> std::optional<NormalDither*> { return s.normal ? std::optional(&*s.normal) : std::nullopt; },
          [](M& s, std::optional<NormalDither> d) { s.normal = std::move(d); }, py::return_value_policy::reference_internal,
          "NormalDither or None")
      .def("validate", &M::validate, "Raises InputError.");
  with_repr(model);
  add_keyword_init(model, "SimulationModel(**fields): C++ defaults for the fields not given.");

  using I = IntegratorOptions;
  auto io = py::class_<I>(m, "IntegratorOptions", "Integrator settings. (The C++ checkpoint hook is not a field here: every run from Python\nchecks for Ctrl-C and other signals, so KeyboardInterrupt ends it.)")
                .def(py::init<>())
                .def_readwrite("method", &I::method, "'dop853', 'dopri5' or 'taylor' (dop853 where a law or waveform has no Taylor kernel)")
                .def_readwrite("energy_balance", &I::energy_balance, "integrate the work of damping, friction and dither")
                .def_readwrite("variational", &I::variational, "integrate the variational equations (not with energy_balance)")
                .def_readwrite("rel_tol", &I::rel_tol, "local error control, relative, (0, 1e-2]")
                .def_readwrite("abs_tol", &I::abs_tol, "local error control, absolute, > 0")
                .def_readwrite("event_tol", &I::event_tol, "event times located to event_tol max(1, |t|)")
                .def_readwrite("h_max", &I::h_max, "step bound; 0 = a quarter of the fastest dither period, or 0.5")
                .def_readwrite("max_steps", &I::max_steps, "iteration bound over the whole run")
                .def_readwrite("max_events_at_instant", &I::max_events_at_instant, "more events within 1e-12 of one time: error status")
                .def("validate", &I::validate, "Raises InputError.");
  with_repr(io);
  add_keyword_init(io, "IntegratorOptions(**fields): C++ defaults for the fields not given.");

  auto state = py::class_<SimState>(m, "SimState", "Time, displacement, velocity x' and phase.")
                   .def(py::init<>())
                   .def_readwrite("t", &SimState::t, "time (units of 1/omega0)")
                   .def_readwrite("x", &SimState::x, "displacement")
                   .def_readwrite("y", &SimState::y, "velocity x'")
                   .def_readwrite("phase", &SimState::phase, "'slip_positive', 'slip_negative' or 'stick'");
  with_repr(state);
  add_keyword_init(state, "SimState(t=0, x=0, y=0, phase='stick')");

  auto ev = py::class_<SimEvent>(m, "SimEvent", "A stick, unstick or reversal event.")
                .def_readonly("t", &SimEvent::t, "time of the event")
                .def_readonly("kind", &SimEvent::kind, "'stick', 'unstick' or 'reversal'")
                .def_readonly("x", &SimEvent::x, "displacement there")
                .def_readonly("y", &SimEvent::y, "velocity x' there");
  with_repr(ev);

  auto eb = py::class_<EnergyBalance>(m, "EnergyBalance", "Work done on the mass; E = (x'^2 + x^2)/2.")
                .def_readonly("E0", &EnergyBalance::E0, "energy at the start")
                .def_readonly("E1", &EnergyBalance::E1, "energy at the end")
                .def_readonly("damping", &EnergyBalance::damping, "work of the damper")
                .def_readonly("friction", &EnergyBalance::friction, "work of friction")
                .def_readonly("dither", &EnergyBalance::dither, "work of the tangential dither")
                .def("residual", &EnergyBalance::residual, "E1 - E0 - (damping + friction + dither)")
                .def("scale", &EnergyBalance::scale, "|E0| + |E1| + |damping| + |friction| + |dither|");
  with_repr(eb);

  auto vs = py::class_<VariationalSummary>(m, "VariationalSummary", "State-transition matrix of a run, with saltation.")
                .def_property_readonly(
                    "phi", [](const VariationalSummary& v) { return to_array(std::vector<double>(v.phi.begin(), v.phi.end())).reshape({2, 2}); },
                    "Phi = d(x, x')(t_end)/d(x, x')(t_start), 2x2")
                .def_readonly("trace_integral", &VariationalSummary::trace_integral, "int tr J dt over the slip phases");
  with_repr(vs);

  using Su = SimulationSummary;
  auto su = py::class_<Su>(m, "SimulationSummary", "How a run ended, with its counts.")
                .def_readonly("termination", &Su::termination, "'completed', 'max_steps', 'zeno' or 'failed'")
                .def_readonly("message", &Su::message, "why a run stopped early, naming the bound (empty when completed)")
                .def_readonly("final_state", &Su::final_state, "SimState at the end")
                .def_readonly("method", &Su::method, "the method that integrated the slip phases: 'taylor' falls back to 'dop853' where it has no kernel")
                .def_readonly("method_note", &Su::method_note, "why the requested method was not used (empty when it was)")
                .def_readonly("steps", &Su::steps, "accepted steps")
                .def_readonly("rejected", &Su::rejected, "rejected steps")
                .def_readonly("stick_events", &Su::stick_events, "slip -> stick events")
                .def_readonly("unstick_events", &Su::unstick_events, "stick -> slip events")
                .def_readonly("reversal_events", &Su::reversal_events, "slip direction reversals")
                .def_readonly("stick_time", &Su::stick_time, "total time in stick")
                .def_readonly("energy", &Su::energy, "EnergyBalance, only with energy_balance")
                .def_readonly("variational", &Su::variational, "VariationalSummary, only with variational")
                .def("brief_report", &Su::brief_report, "One line: termination, message (or where it ended), counts.");
  with_repr(su);

  py::class_<SimObserver>(m, "SimObserver", "Base of the observers simulate() can feed (built-in ones only).");
  py::class_<PoincareObserver, SimObserver>(m, "PoincareObserver", "Poincare section at R_T t = 2 pi n + phase.")
      .def(py::init<double, double>(), py::arg("dither_frequency"), py::arg("phase") = 0.0)
      .def("points", [](const PoincareObserver& o) { return points_array(o.points()); }, "(n, 3) array: t, x, x'");
  py::class_<TimeSeriesObserver, SimObserver>(m, "TimeSeriesObserver", "The state every `interval` time units.")
      .def(py::init<double>(), py::arg("interval"))
      .def("samples", [](const TimeSeriesObserver& o) { return points_array(o.samples()); }, "(n, 3) array: t, x, x'");
  py::class_<EventRecorder, SimObserver>(m, "EventRecorder", "Every event of a run.")
      .def(py::init<>())
      .def_readonly("events", &EventRecorder::events, "list of SimEvent")
      .def("times", [](const EventRecorder& r) {
        std::vector<double> t;
        for (const auto& e : r.events) t.push_back(e.t);
        return to_array(t);
      }, "event times as an array");

  m.def(
      "simulate",
      [](const M& sim, const SimState& initial, double t_end, const I& options, const std::vector<SimObserver*>& observers) {
        FanOut fan(observers);
        py::gil_scoped_release release;
        return simulate(sim, initial, t_end, interruptible(options), observers.empty() ? nullptr : &fan);
      },
      py::arg("model"), py::arg("initial"), py::arg("t_end"), py::arg("options") = I{},
      py::arg("observers") = std::vector<SimObserver*>{},
      "Integrates from `initial` to t_end; `observers` (PoincareObserver, TimeSeriesObserver,\n"
      "EventRecorder, LongRunObserver) see every segment and event. The initial phase is taken\n"
      "from x'(0): stick when x'(0) = v0 exactly and the stick condition holds there, else slip.");
}

}  // namespace quench::python
