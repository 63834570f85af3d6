#include <cmath>
#include <variant>

#include "app/scene_sections.hpp"
#include "app/reports.hpp"
#include "quench/core/version.hpp"

namespace quench::app {

using nlohmann::json;


namespace {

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
    j["moments"] = moments_json(info->moments);
    j["scale"] = json_number(info->scale);
    if (!info->coefficients.empty()) j["sine_coefficients"] = json_numbers(info->coefficients);
    if (info->sample_count != 0) j["half_period_samples"] = info->sample_count;
  }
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
  for (const auto& m : section_modules()) m.inputs_json(s, j);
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
  for (const auto& m : section_modules()) m.outputs_json(r, out);
  j["outputs"] = out;
  j["warnings"] = notices_json(r.notices.warnings);
  j["incomplete"] = notices_json(r.notices.incomplete);
  return j;  // the run's wall times are in timings.json (write_results), never here
}

}  // namespace quench::app
