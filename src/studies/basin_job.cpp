// The [basin] job: the model of the section (damping, friction, and tangential dither when
// [basin.tangential] is given), its basin over the region of initial conditions, then the basin
// at each value of [basin.sweep] with the same initial conditions, then the (D_T, v0) map of
// [basin.map] with averaging's unstable D_T range at each v0 beside it.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <thread>

#include "quench/studies/jobs.hpp"

namespace quench::studies {

double projected_seconds(double runs, double per_run_seconds, double cores) { return runs * per_run_seconds / cores; }

namespace {

void record_map_times(const BasinMapOutput& map, const RunContext& ctx) {
  ctx.record("basin map", map.seconds);
  ctx.record("basin map cpu", map.cpu_seconds);
  ctx.record("basin map per run cpu", map.per_run_seconds);
  ctx.record("basin publication map on 1 core (projected)", projected_seconds(publication_map_runs, map.per_run_seconds, 1));
  for (int n : publication_projected_cores)
    ctx.record("basin publication map on " + std::to_string(n) + " cores (projected)",
               projected_seconds(publication_map_runs, map.per_run_seconds, n));
}

}  // namespace

BasinOutput run_basin(const Scene& scene, const BasinSpec& given, const FrictionLaw& law, const RunContext& ctx) {
  BasinSpec spec = given;
  spec.options.integrator = ctx.checked(spec.options.integrator);
  std::optional<Waveform> waveform;
  if (spec.waveform)
    for (const auto& w : scene.waveforms)
      if (w.label == *spec.waveform) waveform = build_waveform(w);
  const auto model = [&](double v0, double D_T) {
    SimulationModel m;
    m.law = &law;
    m.zeta = scene.system.zeta;
    m.F = scene.system.F;
    m.v0 = v0;
    if (waveform && D_T > 0.0) m.tangential = TangentialDither{*waveform, D_T, spec.R_T};
    return m;
  };
  BasinOutput out;
  auto start = std::chrono::steady_clock::now();
  out.basin = basin_stability(model(spec.v0, spec.D_T), spec.options, ctx.parallel, ctx.progress_for("basin"));
  out.seconds = seconds_since(start);
  ctx.record("basin", out.seconds);
  if (spec.sweep) {
    const BasinSweepSpec& sw = *spec.sweep;
    start = std::chrono::steady_clock::now();
    const auto at = [&](double value) {
      return sw.parameter == BasinParameter::v0 ? model(value, spec.D_T) : model(spec.v0, value);
    };
    std::vector<BasinStability> basins =
        basin_sweep(at, sw.values, spec.options, false, ctx.parallel, ctx.progress_for("basin sweep"));
    for (std::size_t i = 0; i < basins.size(); ++i) out.sweep.push_back({sw.values[i], std::move(basins[i])});
    out.sweep_seconds = seconds_since(start);
    ctx.record("basin sweep", out.sweep_seconds);
  }
  if (!spec.map) return out;
  const BasinMapSpec& ms = *spec.map;
  std::vector<SimulationModel> cells;
  for (double D_T : ms.D_T)
    for (double v0 : ms.v0) cells.push_back(model(v0, D_T));
  BasinMapOutput& map = out.map.emplace();
  start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  std::vector<BasinStability> basins =
      basin_map(cells, spec.options, ctx.parallel, ctx.progress_for("basin map"));
  map.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  map.seconds = seconds_since(start);
  const double runs = static_cast<double>(cells.size() * spec.options.count());
  map.threads = static_cast<unsigned>(std::min<double>(std::max(1u, std::thread::hardware_concurrency()), runs));
  // CPU, not wall x threads: others' work on a shared machine would count as ours
  map.per_run_seconds = map.cpu_seconds / runs;
  record_map_times(map, ctx);
  for (std::size_t k = 0; k < basins.size(); ++k)
    map.cells.push_back({ms.D_T[k / ms.v0.size()], ms.v0[k % ms.v0.size()], std::move(basins[k])});
  for (double v0 : ms.v0)
    map.averaging_unstable_D_T.push_back(averaging_unstable_D_T(scene, law, *waveform, scene.system.zeta, v0, spec.R_T,
                                                                ms.D_T.front(), ms.D_T.back()));
  return out;
}

}  // namespace quench::studies
