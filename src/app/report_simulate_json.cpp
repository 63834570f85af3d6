// result.json pieces of [simulate]: the resolved section and every run's outputs.
#include <cmath>

#include "app/reports.hpp"

namespace quench::app {

using nlohmann::json;

std::string run_waveform(const SimRun& run) { return run.waveform.empty() ? std::string("none") : run.waveform; }

namespace {

json maybe_json(const MaybeValue& m) {
  if (m.value) return json_number(*m.value);
  return nullptr;
}

json run_json(const SimRun& r, const SimOutputsSpec& o) {
  const SimulationSummary& s = r.summary;
  json j{{"v0", json_number(r.v0)},
         {"waveform", run_waveform(r)},
         {"D_T", json_number(r.D_T)},
         {"a_T", json_number(r.a_T)},
         {"initial", {{"x", json_number(r.initial.x)}, {"v", json_number(r.initial.y)}}},
         {"status", to_string(s.termination)},
         {"message", s.message},
         {"final_state", {{"t", json_number(s.final_state.t)}, {"x", json_number(s.final_state.x)},
                          {"v", json_number(s.final_state.y)}, {"phase", to_string(s.final_state.phase)}}},
         {"method", to_string(s.method)},
         {"method_note", s.method_note},
         {"steps", s.steps},
         {"rejected", s.rejected},
         {"stick_events", s.stick_events},
         {"unstick_events", s.unstick_events},
         {"reversal_events", s.reversal_events},
         {"stick_time", json_number(s.stick_time)}};
  if (o.energy) {
    const EnergyBalance& e = s.energy.value();
    j["energy"] = {{"E0", json_number(e.E0)},           {"E1", json_number(e.E1)},
                   {"damping", json_number(e.damping)}, {"friction", json_number(e.friction)},
                   {"dither", json_number(e.dither)},   {"residual", json_number(e.residual())},
                   {"scale", json_number(e.scale())}};
  }
  if (r.stick_fraction) j["stick_fraction"] = json_number(*r.stick_fraction);
  if (r.dither_power) j["dither_power"] = json_number(*r.dither_power);
  if (r.frequency) {
    j["frequency"] = maybe_json(*r.frequency);
    if (!r.frequency->value) j["frequency_reason"] = r.frequency->reason;
    j["frequency_unstick"] = maybe_json(*r.frequency_unstick);
    if (!r.frequency_unstick->value) j["frequency_unstick_reason"] = r.frequency_unstick->reason;
  }
  if (o.series) j["series_points"] = r.series.size();
  if (o.poincare) j["poincare_points"] = r.poincare.size();
  if (o.envelope) j["envelope_points"] = r.envelope.size();
  if (r.verdict) {
    const SimVerdict& v = *r.verdict;
    j["verdict"] = {{"rate", v.growth.fitted() ? json_number(v.growth.rate) : json(nullptr)},
                    {"uncertainty", v.growth.fitted() ? json_number(v.growth.uncertainty) : json(nullptr)},
                    {"rate_valid", v.growth.fitted()},
                    {"rate_message", v.growth.message},
                    {"fit_points", v.growth.points},
                    {"fixed_point_x", json_number(v.growth.fixed_point_x)},
                    {"slow_equilibrium", json_number(v.slow_equilibrium)},
                    {"averaging_D", json_number(v.averaging_D)},
                    {"averaging_rate", json_number(v.averaging_rate)},
                    {"linearly_stable", v.growth.fitted() ? json(v.growth.rate < 0.0) : json(nullptr)},
                    {"averaging_stable", v.averaging_D > 0.0},
                    {"long_run", long_run_json(v.long_run)}};
  }
  return j;
}

}  // namespace

json simulate_inputs_json(const SimulateSpec& spec) {
  json effects = json::array();
  for (SimEffect e : spec.effects) effects.push_back(std::string(to_string(e)));
  json j{{"effects", effects},
         {"t_end", json_number(spec.t_end)},
         {"initial", std::string(to_string(spec.initial))},
         {"v0", json_numbers(spec.v0)}};
  if (spec.initial == SimInitial::given) {
    j["initial_x"] = json_number(spec.initial_x);
    j["initial_v"] = json_number(spec.initial_v);
  }
  if (const auto& t = spec.tangential) {
    json w = json::array();
    for (const auto& l : t->waveforms) w.push_back(l);
    j["tangential"] = {{"waveform", w}, {"D_T", json_numbers(t->D_T)}, {"R_T", json_number(t->R_T)}};
    if (t->D_T_from_range) {
      j["tangential"]["D_T_range"] = json::array({json_number(t->D_T_range[0]), json_number(t->D_T_range[1])});
      j["tangential"]["D_T_points"] = t->D_T_points;
    }
  }
  if (const auto& n = spec.normal)
    j["normal"] = {{"waveform", n->waveform}, {"a_N", json_number(n->a_N)}, {"R_N", json_number(n->R_N)}};
  const SimOutputsSpec& o = spec.outputs;
  j["outputs"] = {{"series", o.series},       {"series_interval", json_number(o.series_interval)},
                  {"series_from", json_number(o.series_from)},
                  {"poincare_from", json_number(o.poincare_from)},
                  {"poincare", o.poincare},   {"envelope", o.envelope},
                  {"stick_fraction", o.stick_fraction}, {"frequency", o.frequency},
                  {"dither_power", o.dither_power},     {"energy", o.energy},
                  {"verdict", o.verdict},               {"floquet", o.floquet}};
  const SimVerdictSpec& v = spec.verdict;
  j["verdict"] = long_run_options_json(v.long_run);
  j["verdict"]["perturbation"] = json_number(v.growth.perturbation);
  j["verdict"]["duration"] = json_number(v.growth.duration);
  j["verdict"]["skip"] = json_number(v.growth.skip);
  j["verdict"]["bisection_tol"] = json_number(v.bisection_tol);
  const SimFloquetSpec& f = spec.floquet;
  j["floquet"] = {{"section_phase", json_number(f.options.section_phase)}, {"max_iterations", f.options.max_iterations},
                  {"tolerance", json_number(f.options.tolerance)},         {"bisection_tol", json_number(f.bisection_tol)}};
  j["integrator"] = integrator_json(spec.integrator);
  return j;
}

json long_run_json(const LongRun& r) {
  return {{"state", std::string(to_string(r.state))},
          {"reason", r.message},
          {"spread", json_number(r.spread)},
          {"spread_halves", json::array({json_number(r.spread_first), json_number(r.spread_second)})},
          {"envelope_halves", json::array({json_number(r.envelope_first), json_number(r.envelope_second)})},
          {"size", json_number(r.size)},
          {"threshold", json_number(r.threshold)},
          {"tail", json::array({json_number(r.t_tail), json_number(r.t_end)})},
          {"section_period", json_number(r.period)},
          {"section_points", r.section_points},
          {"tail_stick_events", r.tail_sticks},
          {"tail_stick_time", json_number(r.tail_stick_time)},
          {"sticks_per_period", json_number(r.sticks_per_period)}};
}

json long_run_options_json(const LongRunOptions& o) {
  return {{"late_fraction", json_number(o.late_fraction)},
          {"steady_spread", json_number(o.steady_spread)},
          {"spread_floor", json_number(o.spread_floor)},
          {"decay_ratio", json_number(o.decay_ratio)}};
}

json integrator_json(const IntegratorOptions& i) {
  return {{"method", std::string(to_string(i.method))},
          {"rel_tol", json_number(i.rel_tol)},     {"abs_tol", json_number(i.abs_tol)},
          {"event_tol", json_number(i.event_tol)}, {"h_max", json_number(i.h_max)},
          {"max_steps", i.max_steps},              {"max_events_at_instant", i.max_events_at_instant}};
}

json simulate_json(const SceneResults& r) {
  const SimulateSpec& spec = *r.scene.simulate;
  const SimulateOutput& out = *r.simulate;
  json runs = json::array();
  for (const auto& run : out.runs) runs.push_back(run_json(run, spec.outputs));
  json sweeps = json::array();
  for (const auto& sw : out.sweeps) {
    json idx = json::array();
    for (std::size_t i : sw.runs) idx.push_back(i);
    json stopped = json::array();  // the runs behind undecided parts of this sweep
    for (const auto& st : sw.stopped) {
      json e{{"D_T", json_number(st.D_T)},
             {"run", st.growth ? "growth_rate" : "long_run"},
             {"bisection", st.bisection},
             {"status", std::string(to_string(st.termination))},
             {"message", st.message}};
      if (st.bisection) e["bracket"] = json_intervals({st.bracket})[0];
      stopped.push_back(e);
    }
    sweeps.push_back({{"v0", json_number(sw.v0)},
                      {"waveform", sw.waveform},
                      {"R_T", json_number(sw.R_T)},
                      {"runs", idx},
                      {"rate_sign_changes_D_T", json_numbers(sw.rate_changes)},
                      {"long_run_changes_D_T", json_numbers(sw.state_changes)},
                      {"linearly_unstable_D_T", json_intervals(sw.unstable_D_T)},
                      {"oscillating_from_initial_D_T", json_intervals(sw.oscillating_D_T)},
                      {"averaging_unstable_D_T", json_intervals(sw.averaging_unstable_D_T)},
                      {"bisection_tol", json_number(spec.verdict.bisection_tol)},
                      {"bisection_runs", sw.bisection_runs},
                      {"complete", sw.complete()},
                      {"undecided_runs", stopped}});
  }
  json files = json::array({"runs.csv"});
  if (spec.outputs.series) files.push_back("time_series.csv");
  if (spec.outputs.poincare) files.push_back("poincare.csv");
  if (spec.outputs.envelope) files.push_back("envelope.csv");
  if (!out.sweeps.empty()) files.push_back("sweep.csv");
  json result{{"runs", runs}, {"sweeps", sweeps}, {"files", files}};
  if (out.floquet) {
    result["files"].push_back("floquet.csv");
    result["floquet"] = floquet_json(r);
  }
  return result;
}

}  // namespace quench::app
