// Basin stability (quench/simulate/basin.hpp): the fraction of a region of initial conditions
// whose runs settle to each long-run state, at one model, along a sweep of models, or over a map
// of them (the computations behind a scene's [basin], [basin.sweep] and [basin.map]).
#include "bindings.hpp"
#include "quench/simulate/basin.hpp"

namespace quench::python {

namespace {

/// (N, 2) array of initial conditions (x, x').
py::array_t<double> basin_points_array(const std::vector<BasinPoint>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    v(i, 0) = points[i].x;
    v(i, 1) = points[i].v;
  }
  return a;
}

ParallelOptions basin_threads(unsigned threads) {
  ParallelOptions p;
  p.threads = threads;
  return p;
}

/// The region's two ranges as [lo, hi] lists, the scene's x_range and v_range.
template <class C>
void def_range(C& c, const char* name, double BasinRegion::*lo, double BasinRegion::*hi, const char* doc) {
  c.def_property(
      name, [lo, hi](const BasinRegion& r) { return std::vector<double>{r.*lo, r.*hi}; },
      [lo, hi, name](BasinRegion& r, const std::vector<double>& v) {
        require(v.size() == 2, name, "expected [lo, hi]");
        r.*lo = v[0];
        r.*hi = v[1];
      },
      doc);
}

void bind_basin_options(py::module_& m) {
  auto region = py::class_<BasinRegion>(m, "BasinRegion", "Initial conditions x in x_range, x' in v_range.").def(py::init<>());
  def_range(region, "x_range", &BasinRegion::x_lo, &BasinRegion::x_hi, "[lo, hi] of the initial displacement");
  def_range(region, "v_range", &BasinRegion::v_lo, &BasinRegion::v_hi, "[lo, hi] of the initial velocity x'");
  with_repr(region);
  add_keyword_init(region, "BasinRegion(x_range=[-1, 1], v_range=[-1, 1])");
  using O = BasinOptions;
  auto o = py::class_<O>(m, "BasinOptions", "Basin stability settings (scene [basin]).")
               .def(py::init<>())
               .def_readwrite("region", &O::region, "BasinRegion")
               .def_readwrite("sampling", &O::sampling, "'random' (counter-based, reproducible) or 'grid' (cell centres)")
               .def_readwrite("points", &O::points, "random: N, 1 ... 10^7")
               .def_readwrite("seed", &O::seed, "random: the same seed gives the same points")
               .def_readwrite("nx", &O::nx, "grid: cells in x, 1 ... 2000")
               .def_readwrite("ny", &O::ny, "grid: cells in x', 1 ... 2000")
               .def_readwrite("t_end", &O::t_end, "simulated time of every run, > 0")
               .def_readwrite("integrator", &O::integrator, "IntegratorOptions (rel_tol 1e-8, abs_tol 1e-10 by default)")
               .def_readwrite("long_run", &O::long_run, "LongRunOptions of the classifier")
               .def_readwrite("reached", &O::reached, "the LongRunState names that count as reaching the attractor")
               .def("validate", &O::validate, "Raises InputError naming the field.")
               .def("count", &O::count, "N: points, or nx*ny");
  with_repr(o);
  add_keyword_init(o, "BasinOptions(**fields): C++ defaults for the fields not given.");
}

void bind_basin_results(py::module_& m) {
  auto fr = py::class_<BasinFraction>(m, "BasinFraction", "count of n, p = count/n and its standard error sqrt(p(1-p)/n).")
                .def_readonly("count", &BasinFraction::count, "runs in the class")
                .def_readonly("fraction", &BasinFraction::fraction, "p")
                .def_readonly("standard_error", &BasinFraction::standard_error, "sqrt(p(1-p)/n)");
  with_repr(fr);
  using B = BasinStability;
  auto b = py::class_<B>(m, "BasinStability", "The basin of a set of runs; undecided runs are never counted as a value.")
               .def_property_readonly(
                   "initial",
                   [](const B& x) { return basin_points_array(x.initial); },
                   "(N, 2) array of the initial conditions (x, x'); empty for sweeps and maps")
               .def_readonly("outcomes", &B::outcomes, "LongRun per initial condition (empty for sweeps and maps)")
               .def_property_readonly(
                   "states",
                   [](const B& x) {
                     py::dict d;
                     for (std::size_t i = 0; i < x.states.size(); ++i)
                       d[py::str(std::string(EnumNames<LongRunState>::table[i].second))] = x.states[i];
                     return d;
                   },
                   "{state name: BasinFraction}: decided states over the decided runs; 'undecided' over all runs")
               .def_readonly("reached_states", &B::reached_states, "BasinOptions.reached")
               .def_readonly("reached", &B::reached, "BasinFraction of the reached states, over the decided runs")
               .def_readonly("runs", &B::runs, "N")
               .def_readonly("undecided", &B::undecided, "runs without a verdict")
               .def_readonly("stopped", &B::stopped, "of those, the runs that stopped before t_end")
               .def_property_readonly("decided", &B::decided, "at least half of the runs have a verdict (only then an answer)")
               .def("undecided_text", &B::undecided_text, "'' when every run is decided, else why not");
  with_repr(b);
}

void bind_basin_runs(py::module_& m) {
  const auto release = py::call_guard<py::gil_scoped_release>();
  m.def(
      "basin_stability",
      [](const SimulationModel& model, BasinOptions options, unsigned threads) {
        options.integrator = interruptible(options.integrator);
        return basin_stability(model, options, basin_threads(threads), check_signals_on_progress);
      },
      py::arg("model"), py::arg("options") = BasinOptions{}, py::arg("threads") = 0u, release,
      "Every initial condition of `options` run to t_end and classified; threads = 0: all cores (the result "
      "is the same for any thread count).");
  m.def(
      "basin_sweep",
      [](const std::vector<SimulationModel>& models, BasinOptions options, bool keep_outcomes, unsigned threads) {
        options.integrator = interruptible(options.integrator);
        std::vector<double> index(models.size());
        for (std::size_t i = 0; i < models.size(); ++i) index[i] = static_cast<double>(i);
        const auto model_at = [&models](double i) { return models[static_cast<std::size_t>(i)]; };
        return basin_sweep(model_at, index, options, keep_outcomes, basin_threads(threads), check_signals_on_progress);
      },
      py::arg("models"), py::arg("options") = BasinOptions{}, py::arg("keep_outcomes") = false, py::arg("threads") = 0u,
      release,
      "The basin of each model (one per value of a swept parameter) with the same initial conditions "
      "(common random numbers); keep_outcomes=False keeps the fractions only.");
  m.def(
      "basin_map",
      [](const std::vector<SimulationModel>& cells, BasinOptions options, unsigned threads) {
        options.integrator = interruptible(options.integrator);
        return basin_map(cells, options, basin_threads(threads), check_signals_on_progress);
      },
      py::arg("cells"), py::arg("options") = BasinOptions{}, py::arg("threads") = 0u, release,
      "The basin in each cell of a parameter map (cells: one model each); cell c draws its initial "
      "conditions with basin_cell_seed(options.seed, c). Fractions only.");
  m.def("basin_cell_seed", &basin_cell_seed, py::arg("seed"), py::arg("cell"), "The seed of cell `cell` of a basin map.");
  m.def(
      "basin_initial_conditions",
      [](const BasinOptions& o) { return basin_points_array(basin_initial_conditions(o)); },
      py::arg("options"), "(N, 2) array of the initial conditions (x, x') of `options`, in run order.");
}

}  // namespace

void bind_basin(py::module_& m) {
  bind_basin_options(m);
  bind_basin_results(m);
  bind_basin_runs(m);
}

}  // namespace quench::python
