// The [basin] job: the model of the section (damping, friction, and tangential dither when
// [basin.tangential] is given), its basin over the region of initial conditions, then the basin
// at each value of [basin.sweep] with the same initial conditions.
#include <chrono>

#include "app/distributed.hpp"
#include "app/jobs.hpp"

namespace quench::app {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

BasinOutput run_basin(const Scene& scene, const BasinSpec& spec, const FrictionLaw& law, const ProgressFactory& progress) {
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
  out.basin = basin_stability(model(spec.v0, spec.D_T), spec.options, distributed::parallel_options(), progress ? progress("basin") : ProgressCallback{});
  out.seconds = seconds_since(start);
  if (!spec.sweep) return out;
  const BasinSweepSpec& sw = *spec.sweep;
  start = std::chrono::steady_clock::now();
  const auto at = [&](double value) {
    return sw.parameter == BasinParameter::v0 ? model(value, spec.D_T) : model(spec.v0, value);
  };
  std::vector<BasinStability> basins =
      basin_sweep(at, sw.values, spec.options, false, distributed::parallel_options(), progress ? progress("basin sweep") : ProgressCallback{});
  for (std::size_t i = 0; i < basins.size(); ++i) out.sweep.push_back({sw.values[i], std::move(basins[i])});
  out.sweep_seconds = seconds_since(start);
  return out;
}

}  // namespace quench::app
