#include "sim_run_bytes.hpp"

#include "quench/core/bytes.hpp"
#include "quench/core/error.hpp"

namespace quench::studies {

namespace {

// Every field in declaration order; PODs (SimState, SimPoint, EnergyBalance, ...) as their bytes.
void put_maybe(ByteWriter& w, const MaybeValue& m) {
  put_optional(w, m.value, [&](double v) { w.put(v); });
  w.put(m.reason);
}
void get_maybe(ByteReader& r, MaybeValue& m) {
  get_optional(r, m.value, [&](double& v) { r.get(v); });
  r.get(m.reason);
}

void put_verdict(ByteWriter& w, const SimVerdict& v) {
  const GrowthRate& g = v.growth;
  w.put(g.rate).put(g.uncertainty).put(g.fixed_point_x).put(g.points).put(g.termination).put(g.run_termination).put(g.message);
  w.put(v.slow_equilibrium).put(v.averaging_D).put(v.averaging_rate).put(encode_long_run(v.long_run));
}
void get_verdict(ByteReader& r, SimVerdict& v) {
  GrowthRate& g = v.growth;
  r.get(g.rate), r.get(g.uncertainty), r.get(g.fixed_point_x), r.get(g.points), r.get(g.termination), r.get(g.run_termination);
  r.get(g.message), r.get(v.slow_equilibrium), r.get(v.averaging_D), r.get(v.averaging_rate);
  std::string long_run;
  r.get(long_run);
  v.long_run = decode_long_run(long_run);
}

}  // namespace

std::string encode_sim_run(const SimRun& run) {
  ByteWriter w;
  w.put(run.v0).put(run.waveform).put(run.D_T).put(run.a_T).put(run.initial);
  const SimulationSummary& s = run.summary;
  w.put(s.termination).put(s.message).put(s.final_state).put(s.steps).put(s.rejected).put(s.stick_events);
  w.put(s.unstick_events).put(s.reversal_events).put(s.stick_time).put(s.method).put(s.method_note);
  put_optional(w, s.energy, [&](const EnergyBalance& e) { w.put(e); });
  put_optional(w, s.variational, [&](const VariationalSummary& v) { w.put(v); });
  w.put(run.seconds);
  put_vector(w, run.series);
  put_vector(w, run.poincare);
  put_vector(w, run.envelope);
  put_optional(w, run.stick_fraction, [&](double v) { w.put(v); });
  put_optional(w, run.dither_power, [&](double v) { w.put(v); });
  put_optional(w, run.frequency, [&](const MaybeValue& m) { put_maybe(w, m); });
  put_optional(w, run.frequency_unstick, [&](const MaybeValue& m) { put_maybe(w, m); });
  put_optional(w, run.verdict, [&](const SimVerdict& v) { put_verdict(w, v); });
  return w.take();
}

SimRun decode_sim_run(const std::string& bytes) {
  SimRun run;
  ByteReader r(bytes);
  r.get(run.v0), r.get(run.waveform), r.get(run.D_T), r.get(run.a_T), r.get(run.initial);
  SimulationSummary& s = run.summary;
  r.get(s.termination), r.get(s.message), r.get(s.final_state), r.get(s.steps), r.get(s.rejected), r.get(s.stick_events);
  r.get(s.unstick_events), r.get(s.reversal_events), r.get(s.stick_time), r.get(s.method), r.get(s.method_note);
  get_optional(r, s.energy, [&](EnergyBalance& e) { r.get(e); });
  get_optional(r, s.variational, [&](VariationalSummary& v) { r.get(v); });
  r.get(run.seconds);
  get_vector(r, run.series);
  get_vector(r, run.poincare);
  get_vector(r, run.envelope);
  get_optional(r, run.stick_fraction, [&](double& v) { r.get(v); });
  get_optional(r, run.dither_power, [&](double& v) { r.get(v); });
  get_optional(r, run.frequency, [&](MaybeValue& m) { get_maybe(r, m); });
  get_optional(r, run.frequency_unstick, [&](MaybeValue& m) { get_maybe(r, m); });
  get_optional(r, run.verdict, [&](SimVerdict& v) { get_verdict(r, v); });
  if (!r.done()) throw InputError("bytes", "SimRun record longer than expected");
  return run;
}

}  // namespace quench::studies
