#include "app/cost_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "app/output_detail.hpp"
#include "quench/core/error.hpp"

namespace quench::app {

namespace {

// Measured on the development machine (Release build; docs/guide/scenes.md, "Long runs"):
constexpr double seconds_per_map_cell = 1.2e-6;      // D at one (a_T, v0), closed-form kernels
constexpr double seconds_per_boundary = 1.0e-4;      // unstable_v0 at one a_T
constexpr double seconds_per_harmonic2 = 1.4e-7;     // a K-harmonic waveform's moments (time ∝ K²)
constexpr double seconds_per_step = 2.0e-6;          // one integrator step with its observers
constexpr double seconds_per_bare_step = 0.4e-6;     // one step of a run that only reports its end
constexpr double seconds_per_basin_step = 0.5e-6;    // basin runs carry only the long-run observer
constexpr double steps_per_time_dithered = 5.5;      // per unit time and unit R_T (steps follow the dither)
constexpr double steps_per_time_undithered = 5.5;    // per unit time
constexpr double bytes_per_number = 13.0;            // shortest round-trip text and its comma
constexpr double bytes_per_label = 10.0;
constexpr double bytes_per_reduced_number = 9.0;  // plot_digits and its sign, point and comma

unsigned worker_threads(unsigned threads) {
  if (threads > 0) return threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

int waveform_harmonics(const WaveformSpec& w) {
  if (w.shape == ShapeKeyword::square_series) return w.harmonics;
  if (w.shape == ShapeKeyword::fourier) return static_cast<int>(w.b.size());
  return 0;
}

std::string count_text(double n) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f", n);
  return buf;
}

// Steps per unit time at the integrator's tolerance, relative to DOP853 at its default 1e-10
// (the figures above): h ∝ rel_tol^(1/(q+1)) with q the error estimate's order (5 for DOP853,
// 4 for DOPRI5, which takes 1.6 times DOP853's steps at 1e-10 on the Fig. 11 run).
double tolerance_factor(const IntegratorOptions& o) {
  const double ratio = 1e-10 / o.rel_tol;
  return o.method == RkMethod::dopri5 ? 1.6 * std::pow(ratio, 0.2) : std::pow(ratio, 1.0 / 6.0);
}

double steps_per_time(double R_T, const IntegratorOptions& o) {
  return (R_T > 0.0 ? steps_per_time_dithered * R_T : steps_per_time_undithered) * tolerance_factor(o);
}

/// Steps of one simulated run of length t (R_T = 0: undithered), at most max_steps.
double run_steps(double t, double R_T, const IntegratorOptions& integrator) {
  return std::min(t * steps_per_time(R_T, integrator), static_cast<double>(integrator.max_steps));
}

/// The simulated time a run reaches: t_end, or less when max_steps stops it first.
double reached_time(double t_end, double R_T, const IntegratorOptions& integrator) {
  return run_steps(t_end, R_T, integrator) / steps_per_time(R_T, integrator);
}

void add_map(const Scene& scene, unsigned threads, CostEstimate& out) {
  const MapSpec& m = *scene.map;
  const double waveforms = static_cast<double>(scene.waveforms.size() + (scene.optimize ? 1 : 0));
  const double cells = waveforms * m.cells[0] * m.cells[1];
  // Rows written: every cell with full data, else the reduced grid (output_detail.hpp).
  const auto written = [&](int n) {
    const auto count = static_cast<std::size_t>(n);
    const std::size_t stride = scene.full_data ? 1 : grid_stride(count, map_cells_per_axis);
    return static_cast<double>((count + stride - 1) / stride);
  };
  const double rows = waveforms * written(m.cells[0]) * written(m.cells[1]);
  const double row = bytes_per_label + 3 * (scene.full_data ? bytes_per_number : bytes_per_reduced_number) + 2;
  out.parts.push_back({"map: " + count_text(waveforms) + " waveform(s) x " + count_text(1.0 * m.cells[0] * m.cells[1]) + " cells",
                       cells * seconds_per_map_cell / threads, rows * row, "map.csv"});
  if (m.boundary_points > 0)
    out.parts.push_back({"map boundaries: " + count_text(waveforms * m.boundary_points) + " a_T values",
                         waveforms * m.boundary_points * seconds_per_boundary, 0.0, ""});
}

void add_simulate(const Scene& scene, unsigned threads, CostEstimate& out) {
  const SimulateSpec& s = *scene.simulate;
  const double R_T = s.tangential ? s.tangential->R_T : 0.0;
  double runs = static_cast<double>(s.v0.size());
  if (s.tangential) runs *= static_cast<double>(s.tangential->waveforms.size() * s.tangential->D_T.size());
  double steps = runs * run_steps(s.t_end, R_T, s.integrator);
  // observers that sample or accumulate along the run cost more than the steps themselves
  const SimOutputsSpec& w = s.outputs;
  const bool observed = w.series || w.poincare || w.envelope || w.stick_fraction || w.frequency || w.dither_power || w.energy;
  if (s.outputs.verdict) steps += runs * run_steps(s.verdict.growth.duration, R_T, s.integrator);
  out.parts.push_back({"simulate: " + count_text(runs) + " run(s) to t = " + format_number(s.t_end, 3) + ", ~" +
                           format_number(steps, 2) + " steps",
                       steps * (observed ? seconds_per_step : seconds_per_bare_step) / std::min<double>(threads, runs), 0.0,
                       ""});
  const double row = bytes_per_label + 6 * bytes_per_number + 2;
  const double t_reached = reached_time(s.t_end, R_T, s.integrator);
  if (s.outputs.series) {
    const double per_run = std::max(0.0, t_reached - s.outputs.series_from) / s.outputs.series_interval;
    // reduced: the (at most 6) panel runs, each decimated (output_detail.hpp)
    const double points = scene.full_data ? runs * per_run
                                          : std::min(runs, 6.0) * std::min(per_run, static_cast<double>(series_rows_per_run));
    out.parts.push_back({"simulate series: " + count_text(points) + " points", 0.0, points * row, "time_series.csv"});
  }
  // one section point per dither period (or per unit of 2π without dither) of the recorded time
  const auto section = [&](const char* file, double from) {
    const double points = runs * std::max(0.0, t_reached - from) * std::max(R_T, 1.0) / (2.0 * M_PI);
    out.parts.push_back({std::string("simulate ") + file + ": " + count_text(points) + " points", 0.0, points * row, file});
  };
  if (s.outputs.poincare) section("poincare.csv", s.outputs.poincare_from);
  if (s.outputs.envelope) section("envelope.csv", 0.0);
}

void add_basin(const Scene& scene, unsigned threads, CostEstimate& out) {
  const BasinSpec& b = *scene.basin;
  const BasinOptions& o = b.options;
  const double points = o.sampling == BasinSampling::grid ? 1.0 * o.nx * o.ny : static_cast<double>(o.points);
  const double values = b.sweep ? 1.0 + static_cast<double>(b.sweep->values.size()) : 1.0;
  const double steps = values * points * run_steps(o.t_end, b.waveform ? b.R_T : 0.0, o.integrator);
  out.parts.push_back({"basin: " + count_text(values * points) + " runs to t = " + count_text(o.t_end), steps * seconds_per_basin_step / threads,
                       points * (bytes_per_label + 3 * bytes_per_number), "basin.csv"});
  if (!b.map) return;
  // The map's D_T = 0 cells are undithered, but a map is mostly dithered cells: count them all so.
  const double cells = static_cast<double>(b.map->D_T.size() * b.map->v0.size());
  const double map_steps = cells * points * run_steps(o.t_end, b.R_T, o.integrator);
  out.parts.push_back({"basin map: " + count_text(cells) + " cells x " + count_text(points) + " runs to t = " + count_text(o.t_end),
                       map_steps * seconds_per_basin_step / threads,
                       cells * (2 * bytes_per_label + 12 * bytes_per_number), "basin_map.csv"});
}

void add_convergence(const std::string& name, const ConvergenceSpec& c, double waveforms, unsigned threads, CostEstimate& out) {
  // Per (waveform, v0, R_T): the scan nodes, then about log2(range / tol) bisection runs per end.
  const double searches = waveforms * static_cast<double>(c.v0.size());
  const double bisection = 2.0 * std::log2(std::max(2.0, (c.a_T_range[1] - c.a_T_range[0]) / c.a_T_tol));
  double steps = 0.0;
  for (double R_T : c.R_T) steps += searches * (c.scan_points + bisection) * run_steps(c.growth.duration, R_T, c.growth.integrator);
  out.parts.push_back({name + ": " + count_text(searches * static_cast<double>(c.R_T.size())) + " boundary searches",
                       steps * seconds_per_step / threads, 0.0, ""});
}

}  // namespace

double CostEstimate::seconds() const {
  double s = 0.0;
  for (const auto& p : parts) s += p.seconds;
  return s;
}

double CostEstimate::bytes() const {
  double b = 0.0;
  for (const auto& p : parts) b += p.bytes;
  return b;
}

CostEstimate estimate_cost(const Scene& scene, unsigned threads) {
  threads = worker_threads(threads);
  CostEstimate out;
  for (const auto& w : scene.waveforms)
    if (const int K = waveform_harmonics(w); K > 0)
      out.parts.push_back({"waveform " + w.label + ": K = " + std::to_string(K) + " harmonics",
                           seconds_per_harmonic2 * K * K, 0.0, ""});
  if (scene.table)
    for (int K : scene.table->series_harmonics)
      out.parts.push_back({"table series: K = " + std::to_string(K), 2.0 * seconds_per_harmonic2 * K * K, 0.0, ""});
  if (scene.map) add_map(scene, threads, out);
  if (scene.simulate) add_simulate(scene, threads, out);
  if (scene.basin) add_basin(scene, threads, out);
  if (scene.verify)
    add_convergence("verify", *scene.verify, static_cast<double>(scene.verify->waveforms.size()), threads, out);
  if (scene.optimize && scene.optimize->verify) add_convergence("optimize.verify", *scene.optimize->verify, 4.0, threads, out);
  return out;
}

CostThresholds cost_thresholds() {
  CostThresholds t;
  const auto read = [](const char* name, double unit, double& into) {
    const char* v = std::getenv(name);
    if (v == nullptr) return;
    char* end = nullptr;
    const double x = std::strtod(v, &end);
    if (end != v && *end == '\0' && std::isfinite(x) && x > 0.0) into = x * unit;
  };
  read("QUENCH_MAX_SECONDS", 1.0, t.seconds);
  read("QUENCH_MAX_MB", 1e6, t.bytes);
  return t;
}

std::string cost_text(const CostEstimate& cost, const CostThresholds& thresholds) {
  const auto amount = [](double bytes) {
    char buf[64];
    if (bytes >= 1e9) std::snprintf(buf, sizeof buf, "%.1f GB", bytes / 1e9);
    else if (bytes >= 1e6) std::snprintf(buf, sizeof buf, "%.0f MB", bytes / 1e6);
    else return std::string("< 1 MB");
    return std::string(buf);
  };
  const auto duration = [](double s) {
    char buf[64];
    if (s >= 86400.0 * 365.0) std::snprintf(buf, sizeof buf, "%.1e years", s / (86400.0 * 365.0));
    else if (s >= 3600.0) std::snprintf(buf, sizeof buf, "%.1f hours", s / 3600.0);
    else std::snprintf(buf, sizeof buf, "%.0f s", s);
    return std::string(buf);
  };
  std::string text = "~";
  text.append(duration(cost.seconds())).append(", ~").append(amount(cost.bytes())).append(" written");
  std::vector<std::string> big;
  for (const auto& p : cost.parts) {
    if (p.seconds > 0.1 * thresholds.seconds) big.push_back(p.what + " ~" + duration(p.seconds));
    if (p.bytes > 0.1 * thresholds.bytes) big.push_back(p.file + " ~" + amount(p.bytes));
  }
  for (std::size_t i = 0; i < big.size(); ++i) text.append(i == 0 ? " (" : "; ").append(big[i]);
  if (!big.empty()) text.append(")");
  return text;
}

}  // namespace quench::app
