#pragma once
// What one [simulate] run is made of, and nothing more: the library model holds only the requested
// effects (no tangential term for an undithered run or D_T = 0, no normal term unless
// "normal_dither" is asked for, ζ = 0 — no damping term at all — without "damping"), and only the
// observers of the requested outputs are constructed and attached (none at all: simulate() gets
// no observer and builds no segment for anyone). tests/app/simulate_scene_test.cpp checks both.
#include <map>
#include <optional>
#include <string>

#include "quench/studies/observers.hpp"
#include "quench/studies/run_context.hpp"
#include "quench/studies/scene.hpp"
#include "quench/averaging/averaging.hpp"
#include "quench/simulate/long_run.hpp"

namespace quench::studies {

/// The waveforms of a scene, built once, and the library model of each run of its [simulate].
class SimModels {
 public:
  SimModels(const Scene& scene, const SimulateSpec& spec, const FrictionLaw& law);
  /// The run at belt speed v0 with tangential dither `waveform` at amplitude D_T ("" or D_T = 0:
  /// undithered).
  SimulationModel model(double v0, const std::string& waveform, double D_T) const;
  const Waveform& waveform(const std::string& label) const { return waveforms_.at(label); }
  /// Averaging at the run's (a_T, v0): μ̄(v0) and μ̄'(v0) of its waveform (the law itself when
  /// undithered) with the scene's averaging options.
  EffectiveFrictionPoint averaged(double v0, const std::string& waveform, double D_T) const;
  double R_T() const { return spec_.tangential ? spec_.tangential->R_T : 10.0; }
  double zeta() const { return spec_.has(SimEffect::damping) ? scene_.system.zeta : 0.0; }

 private:
  const Scene& scene_;
  const SimulateSpec& spec_;
  const FrictionLaw& law_;
  std::map<std::string, Waveform> waveforms_;
};

/// The observers one run needs for the requested outputs: Poincaré section (poincare,
/// frequency), time series (series), envelope (envelope), unstick times (frequency), long-run
/// classifier (verdict: it classifies this very run). stick_fraction, dither_power and energy
/// come from the run summary and need none.
class RunObservers {
 public:
  /// The run of `model` over [0, t_end]; R_T: the section frequency of the poincare output.
  RunObservers(const SimOutputsSpec& outputs, const SimulationModel& model, double R_T, double t_end,
               const LongRunOptions& long_run);
  RunObservers(const RunObservers&) = delete;
  RunObservers& operator=(const RunObservers&) = delete;

  std::optional<PoincareObserver> poincare;
  std::optional<TimeSeriesObserver> series;
  std::optional<EnvelopeObserver> envelope;
  std::optional<UnstickObserver> unsticks;  ///< after t_end / 2
  std::optional<LongRunObserver> long_run;
  /// What simulate() is given: nullptr when no output needs an observer.
  SimObserver* observer() { return all_.empty() ? nullptr : &all_; }
  std::size_t attached() const { return all_.size(); }

 private:
  MultiObserver all_;
};

/// `spec` with every integrator a [simulate] job runs (the runs', the growth rate's, Floquet's)
/// stopping when ctx's stop is requested. Keep the copy alive while the job runs.
SimulateSpec checked(SimulateSpec spec, const RunContext& ctx);

}  // namespace quench::studies
