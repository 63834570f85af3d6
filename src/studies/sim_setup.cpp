#include "sim_setup.hpp"

namespace quench::studies {

SimModels::SimModels(const Scene& scene, const SimulateSpec& spec, const FrictionLaw& law)
    : scene_(scene), spec_(spec), law_(law) {
  for (const auto& w : scene.waveforms) waveforms_.emplace(w.label, build_waveform(w));
}

EffectiveFrictionPoint SimModels::averaged(double v0, const std::string& waveform_label, double D_T) const {
  const bool dithered = !waveform_label.empty() && D_T > 0.0;
  const EffectiveFriction ef(law_, dithered ? waveform(waveform_label) : Waveform::sine(), dithered ? D_T / R_T() : 0.0,
                             scene_.averaging);
  return ef.evaluate(v0);
}

SimulationModel SimModels::model(double v0, const std::string& waveform_label, double D_T) const {
  SimulationModel m;
  m.law = &law_;
  m.zeta = zeta();
  m.F = scene_.system.F;
  m.v0 = v0;
  if (!waveform_label.empty() && D_T > 0.0) m.tangential = TangentialDither{waveform(waveform_label), D_T, R_T()};
  if (spec_.has(SimEffect::normal_dither) && spec_.normal)
    m.normal = NormalDither{waveform(spec_.normal->waveform), spec_.normal->a_N, spec_.normal->R_N};
  return m;
}

RunObservers::RunObservers(const SimOutputsSpec& o, const SimulationModel& model, double R_T, double t_end,
                           const LongRunOptions& long_run_options) {
  if (o.poincare || o.frequency) all_.add(&poincare.emplace(R_T));
  if (o.series) all_.add(&series.emplace(o.series_interval));
  if (o.envelope) all_.add(&envelope.emplace(R_T));
  if (o.frequency) all_.add(&unsticks.emplace(0.5 * t_end));
  if (o.verdict) all_.add(&long_run.emplace(model, 0.0, t_end, long_run_options));
}

SimulateSpec checked(SimulateSpec spec, const RunContext& ctx) {
  spec.integrator = ctx.checked(spec.integrator);
  spec.verdict.growth.integrator = ctx.checked(spec.verdict.growth.integrator);
  spec.floquet.options.integrator = ctx.checked(spec.floquet.options.integrator);
  return spec;
}

}  // namespace quench::studies
