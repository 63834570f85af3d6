#include <cmath>
#include <variant>

#include "app/scene_sections.hpp"
#include "app/reports.hpp"
#include "quench/core/version.hpp"

namespace quench::app {

using nlohmann::json;


namespace {

json range(const Range& r) { return json::array({json_number(r[0]), json_number(r[1])}); }

json moments(const WaveformMoments& m) {
  return {{"G_max", json_number(m.G_max)}, {"mean_G2", json_number(m.mean_G2)},
          {"peak", json_number(m.peak)}, {"rms", json_number(m.rms)}};
}


void put_maybe(json& j, const std::string& key, const MaybeValue& m) {
  if (m.value) {
    j[key] = json_number(*m.value);
  } else {
    j[key] = nullptr;
    j[key + "_reason"] = m.reason;
  }
}

json waveform_json(const WaveformSpec& w, const WaveformInfo* info) {
  json j{{"label", w.label}, {"shape", std::string(to_string(w.shape))},
         {"normalisation", std::string(to_string(w.normalisation))}};
  switch (w.shape) {
    case ShapeKeyword::fourier: j["b"] = json_numbers(w.b); break;
    case ShapeKeyword::square_series: j["harmonics"] = w.harmonics; break;
    case ShapeKeyword::sampled:
      j["span"] = std::string(to_string(w.span));
      j["symmetrize"] = w.symmetrize;
      j["samples_count"] = w.samples.size();
      if (!w.file.empty()) {
        j["file"] = w.file;
        j["column"] = w.column;
        j["time_column"] = w.time_column;
      } else {
        j["samples"] = json_numbers(w.samples);
      }
      break;
    default: break;
  }
  if (info != nullptr) {
    j["moments"] = moments(info->moments);
    j["scale"] = json_number(info->scale);
    if (!info->coefficients.empty()) j["sine_coefficients"] = json_numbers(info->coefficients);
    if (info->sample_count != 0) j["half_period_samples"] = info->sample_count;
  }
  return j;
}

json table_json(const TableOutput& t) {
  json rows = json::array();
  for (const auto& r : t.rows)
    rows.push_back({{"waveform", r.label}, {"shape", r.shape},
                    {"normalisation", std::string(to_string(r.normalisation))}, {"moments", moments(r.moments)}});
  json series = json::array();
  for (const auto& s : t.series)
    series.push_back({{"harmonics", s.harmonics}, {"normalisation", std::string(to_string(s.normalisation))},
                      {"moments", moments(s.moments)}});
  return {{"rows", rows}, {"square_series", series}};
}

json curves_json(const FrictionCurvesOutput& c) {
  // The curves themselves are in friction_curves.csv (shortest round-trip numbers); the JSON
  // keeps one summary per curve so result.json stays small.
  json curves = json::array();
  for (const auto& curve : c.curves) {
    std::size_t crossing = 0;
    for (const auto& p : curve.points) crossing += p.sign_change ? 1 : 0;
    curves.push_back({{"waveform", curve.waveform}, {"a_T", json_number(curve.a_T)}, {"kernel", curve.kernel},
                      {"points", curve.points.size()}, {"points_with_sign_change", crossing}});
  }
  return {{"curves", curves}, {"file", "friction_curves.csv"},
          {"columns", {"waveform", "a_T", "v", "mu_bar", "slope"}},
          {"note", "mu_bar and slope are empty in the CSV where friction is set-valued (v = 0 with a_T = 0); slope is empty where |v| = a_T G_max to rounding (a square-root singularity: no finite slope)"}};
}

json thresholds_json(const ThresholdsOutput& t) {
  json list = json::array();
  for (const auto& w : t.waveforms) {
    json closed = json::object();
    if (w.closed_form_law == "stribeck") {
      put_maybe(closed, "v2S", w.v2S);
      put_maybe(closed, "aL", w.aL);
      put_maybe(closed, "v1S", w.v1S);
    } else if (w.closed_form_law == "decreasing") {
      put_maybe(closed, "v2D", w.v2D);
    }
    json numerical = json::object();
    put_maybe(numerical, "v_upper_undithered", w.v_upper_undithered);
    put_maybe(numerical, "a_full_quench", w.a_full_quench);
    put_maybe(numerical, "v_nose", w.v_nose);
    json entry{{"waveform", w.waveform}, {"numerical", numerical}};
    if (w.closed_form_law.empty()) {
      entry["closed_form"] = nullptr;
      entry["closed_form_reason"] = "no closed forms for this friction law";
    } else {
      entry["closed_form"] = closed;
    }
    list.push_back(entry);
  }
  return {{"waveforms", list}};
}

json intervals_json(const IntervalsOutput& iv) {
  json a = json::array(), v = json::array();
  for (const auto& x : iv.v0_at_a_T)
    a.push_back({{"waveform", x.waveform}, {"a_T", json_number(x.at)}, {"unstable_v0", json_intervals(x.intervals)}});
  for (const auto& x : iv.a_T_at_v0)
    v.push_back({{"waveform", x.waveform}, {"v0", json_number(x.at)}, {"unstable_a_T", json_intervals(x.intervals)}});
  return {{"at_a_T", a}, {"at_v0", v}, {"file", "intervals.csv"}};
}

json points_json(const PointsOutput& p) {
  json list = json::array();
  for (const auto& v : p.verdicts)
    list.push_back({{"waveform", v.waveform}, {"a_T", json_number(v.a_T)}, {"v0", json_number(v.v0)},
                    {"D", json_number(v.D)}, {"verdict", v.unstable ? "unstable" : "stable"}});
  return {{"verdicts", list}};
}

json map_json(const MapOutput& m) {
  json list = json::array();
  for (const auto& w : m.waveforms) {
    json entry{{"waveform", w.waveform},
               {"cells", json::array({w.map.a_T.size(), w.map.v0.size()})},
               {"cell_area", json_number(w.map.cell_area())},
               {"unstable_fraction", json_number(w.map.unstable_fraction)},
               {"boundary_columns", w.boundaries.size()}};
    if (w.area) {
      entry["area"] = {{"value", json_number(w.area->area)}, {"abs_error", json_number(w.area->abs_error)},
                       {"evaluations", w.area->evaluations},
                       {"status", std::string(to_string(w.area->termination))}};
    } else {
      entry["area"] = nullptr;
      entry["area_reason"] = "area = false";
    }
    list.push_back(entry);
  }
  return {{"waveforms", list}, {"files", {"map.csv", "boundaries.csv"}}};
}

json summary_json(const OptimizerSummary& s) {
  return {{"termination", std::string(to_string(s.termination))},
          {"message", s.message},
          {"solver", s.solver},
          {"exchange_rounds", s.exchange_rounds},
          {"evaluations", s.evaluations},
          {"cuts", s.cuts},
          {"worst_violation", json_number(s.worst_violation)},
          {"peak_rescale", json_number(s.peak_rescale)},
          {"gradient", s.gradient},
          // no wall times (seconds, objective_seconds): they go to timings.json, through the run's sink
          {"brief_report", s.brief_report()}};
}

json certificate_json(const Certificate& c) {
  const auto maybe = [](const std::optional<double>& x) { return x ? json_number(*x) : json(nullptr); };
  json j{{"message", c.message}};
  if (const auto* d = std::get_if<DualLpCertificate>(&c.detail)) {
    j["points"] = d->points;
    j["residual_term"] = json_number(d->residual_term);
  } else if (const auto* f = std::get_if<FamilyScanCertificate>(&c.detail)) {
    j["family_s"] = json_number(f->s);
    j["attained"] = f->attained;
  } else if (const auto* e = std::get_if<LocalEvidence>(&c.detail)) {
    j["evidence_starts"] = e->starts;
    j["evidence_converged"] = e->starts_converged;
    j["evidence_best"] = maybe(e->best_start);
    j["evidence_worst"] = maybe(e->worst_start);
    j["evidence_beats_optimum"] = e->beaten;
  }
  return j;
}

json run_json(const OptimizeRun& run) {
  const OptimizationResult& r = run.result;
  return {{"solver", std::string(to_string(run.solver))},
          {"optimal", run.optimal()},
          {"worse_than_sine", run.worse_than_sine},
          {"below_unit_peak", run.below_unit_peak},
          {"objective", json_number(r.objective)},
          {"b", json_numbers(r.b)},
          {"moments", moments(r.moments)},
          {"l2_to_square", json_number(run.l2_to_square)},
          {"gap_pi_over_2_minus_G_max", json_number(run.gap)},
          {"worst_violation", json_number(run.worst_violation)},
          {"certificate", std::string(to_string(run.certificate.kind()))},
          {"bound", run.certificate.bound ? json_number(*run.certificate.bound) : json(nullptr)},
          {"gap", run.certificate.gap ? json_number(*run.certificate.gap) : json(nullptr)},
          {"certificate_detail", certificate_json(run.certificate)},
          {"summary", summary_json(r.summary)}};
}

json optimize_json(const OptimizeOutput& o) {
  json rows = json::array();
  for (const auto& row : o.rows) {
    json entry{{"harmonics", row.harmonics}, {"result", run_json(row.primary)}};
    if (row.other) {
      entry["compare"] = run_json(*row.other);
      entry["solver_difference"] = json_number(row.solver_difference);
    } else {
      entry["compare"] = nullptr;
      entry["compare_reason"] = row.other_reason;
    }
    rows.push_back(entry);
  }
  json refs = json::array();
  for (const auto& ref : o.references)
    refs.push_back({{"waveform", ref.waveform}, {"objective", json_number(ref.objective)}, {"moments", moments(ref.moments)}});
  json comparison = json::array();
  for (const auto& row : o.rows) {
    json c{{"harmonics", row.harmonics}, {"optimum", row.primary.result.b.empty() ? json(nullptr) : json_number(row.primary.result.objective)}};
    for (const auto& ref : o.references) c[ref.waveform] = json_number(ref.objective);
    comparison.push_back(c);
  }
  json j{{"runs", rows}, {"references", refs}, {"comparison", comparison},
         {"files", {"optimize.csv", "coefficients.csv", "waveforms.csv", "comparison.csv"}}};
  j["map_waveform"] = o.map_waveform.empty() ? json(nullptr) : json(o.map_waveform);
  if (!o.robust.empty()) {
    j["robust"] = robust_json(o);
    j["files"].push_back("robust.csv");
  }
  if (o.verify) {
    j["verify"] = convergence_json(*o.verify, "optimize_verify.csv");
    j["files"].push_back("optimize_verify.csv");
  } else if (!o.verify_reason.empty()) {
    j["verify"] = nullptr;
    j["verify_reason"] = o.verify_reason;
  }
  return j;
}

json optimize_inputs_json(const OptimizeSpec& spec) {
  const OptimizerOptions& o = spec.options;
  json h = json::array();
  for (int K : spec.harmonics) h.push_back(K);
  json j{{"objective", std::string(to_string(o.objective))},
         {"harmonics", h},
         {"normalisation", std::string(to_string(o.constraints.normalisation))},
         {"solver", std::string(to_string(o.solver))},
         {"algorithm", std::string(to_string(o.algorithm))},
         {"compare_solver", spec.compare_solver},
         {"compare_max_harmonics", spec.compare_max_harmonics},
         {"start", std::string(to_string(o.start))},
         {"seed", o.seed},
         {"starts", o.starts},
         {"x_tol_rel", json_number(o.x_tol_rel)},
         {"f_tol_rel", json_number(o.f_tol_rel)},
         {"max_evaluations", o.max_evaluations},
         {"feasibility_tol", json_number(o.feasibility_tol)},
         {"max_exchange_rounds", o.max_exchange_rounds},
         // not max_seconds: a time limit, kept out of result.json with the times it bounds
         {"evidence_starts", spec.certificate.evidence_starts},
         {"initial_cuts", o.initial_cuts},
         {"slew_rate", o.constraints.slew_rate ? json_number(*o.constraints.slew_rate) : json(nullptr)},
         {"coefficient_bound", o.constraints.coefficient_bound ? json_number(*o.constraints.coefficient_bound) : json(nullptr)},
         {"belt_speeds", json_numbers(spec.belt_speeds)},
         {"a_T_max", json_number(spec.a_T_max)},
         {"window_a_T", range(spec.window_a_T)},
         {"window_v0", range(spec.window_v0)},
         {"window_nodes", spec.window_nodes}};
  if (spec.belt_speeds_from_range) {
    j["belt_speed_range"] = range(spec.belt_speed_range);
    j["belt_speed_points"] = spec.belt_speed_points;
  }
  if (spec.verify) j["verify"] = convergence_inputs_json(*spec.verify, false);
  if (spec.robust) j["robust"] = robust_inputs_json(*spec.robust);
  return j;
}

}  // namespace

json inputs_json(const Scene& s, const std::vector<WaveformInfo>& infos) {
  json j;
  j["scene"] = {{"name", s.name}, {"title", s.title}, {"description", s.description}, {"full_data", s.full_data}};
  j["system"] = {{"zeta", json_number(s.system.zeta)}, {"F", json_number(s.system.F)}};
  json friction{{"law", s.friction.law}};
  for (const auto& p : s.friction.parameters) friction[p.name] = json_number(p.value);
  j["friction"] = friction;
  json waves = json::array();
  for (std::size_t i = 0; i < s.waveforms.size(); ++i)
    waves.push_back(waveform_json(s.waveforms[i], i < infos.size() ? &infos[i] : nullptr));
  j["waveforms"] = waves;
  const AveragingOptions& a = s.averaging;
  j["averaging"] = {{"method", std::string(to_string(a.method))},
                    {"rel_tol", json_number(a.quadrature.rel_tol)},
                    {"abs_tol", json_number(a.quadrature.abs_tol)},
                    {"max_subintervals", a.quadrature.max_subintervals},
                    {"panel_nodes", a.panel_nodes},
                    {"panel_resolution", json_number(a.panel_resolution)}};
  const StabilityOptions& st = s.stability;
  j["stability"] = {{"scan_points", st.scan_points},
                    {"area_rel_tol", json_number(st.area_rel_tol)},
                    {"root_x_abs_tol", json_number(st.roots.x_abs_tol)},
                    {"root_x_rel_tol", json_number(st.roots.x_rel_tol)},
                    {"root_max_iterations", st.roots.max_iterations}};
  if (s.table) {
    json h = json::array();
    for (int K : s.table->series_harmonics) h.push_back(K);
    j["table"] = {{"series_harmonics", h}};
  }
  if (const auto& fc = s.friction_curves) {
    j["friction_curves"] = {{"a_T", json_numbers(fc->a_T)}, {"v_range", range(fc->v_range)}, {"points", fc->points}};
    if (fc->a_T_given_over_v_m) j["friction_curves"]["a_T_over_v_m"] = json_numbers(fc->a_T_over_v_m);
  }
  if (const auto& t = s.thresholds)
    j["thresholds"] = {{"v0_range", range(t->v0_range)}, {"a_T_max", json_number(t->a_T_max)}};
  if (const auto& iv = s.intervals)
    j["intervals"] = {{"a_T", json_numbers(iv->a_T)}, {"v0", json_numbers(iv->v0)},
                      {"v0_range", range(iv->v0_range)}, {"a_T_range", range(iv->a_T_range)}};
  if (const auto& p = s.points) {
    json at = json::array();
    for (const auto& [a_T, v0] : p->at) at.push_back(json::array({json_number(a_T), json_number(v0)}));
    j["points"] = {{"at", at}};
  }
  if (const auto& m = s.map)
    j["map"] = {{"a_T_range", range(m->a_T_range)}, {"v0_range", range(m->v0_range)},
                {"cells", json::array({m->cells[0], m->cells[1]})}, {"boundary_points", m->boundary_points},
                {"area", m->area}};
  if (s.optimize) j["optimize"] = optimize_inputs_json(*s.optimize);
  if (s.simulate) j["simulate"] = simulate_inputs_json(*s.simulate);
  if (s.verify) j["verify"] = convergence_inputs_json(*s.verify, true);
  if (s.pareto) j["pareto"] = pareto_inputs_json(*s.pareto);
  if (s.basin) j["basin"] = basin_inputs_json(*s.basin);
  for (const auto& [name, spec] : s.registered) j[name] = find_section_module(name)->inputs_json(spec);
  return j;
}

namespace {
json notices_json(const std::vector<Notice>& notices) {
  json a = json::array();
  for (const auto& n : notices) a.push_back({{"key", n.key}, {"message", n.message}});
  return a;
}
}  // namespace

json results_json(const SceneResults& r) {
  json j;
  j["quench_version"] = quench::version;
  j["scene_file"] = r.scene.file.empty() ? json(nullptr) : json(r.scene.file);
  j["inputs"] = inputs_json(r.scene, r.waveforms);
  json out = json::object();
  if (r.table) out["table"] = table_json(*r.table);
  if (r.friction_curves) out["friction_curves"] = curves_json(*r.friction_curves);
  if (r.thresholds) out["thresholds"] = thresholds_json(*r.thresholds);
  if (r.intervals) out["intervals"] = intervals_json(*r.intervals);
  if (r.points) out["points"] = points_json(*r.points);
  if (r.map) out["map"] = map_json(*r.map);
  if (r.optimize) out["optimize"] = optimize_json(*r.optimize);
  if (r.simulate) out["simulate"] = simulate_json(r);
  if (r.verify) out["verify"] = convergence_json(*r.verify, "verify.csv");
  if (r.pareto) out["pareto"] = pareto_json(*r.pareto);
  if (r.basin) out["basin"] = basin_json(r);
  for (const auto& [name, output] : r.registered)
    if (const auto& f = find_section_module(name)->outputs_json) out[name] = f(output);
  j["outputs"] = out;
  j["warnings"] = notices_json(r.notices.warnings);
  j["incomplete"] = notices_json(r.notices.incomplete);
  return j;  // the run's wall times are in timings.json (write_results), never here
}

}  // namespace quench::app
