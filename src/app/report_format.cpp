// Number and interval formatting shared by every report (JSON and console).
#include <cmath>
#include <cstdio>

#include "app/reports.hpp"

namespace quench::app {

using nlohmann::json;

json json_number(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json json_numbers(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(json_number(x));
  return a;
}

json json_intervals(const std::vector<Interval>& v) {
  json a = json::array();
  for (const auto& i : v) a.push_back(json::array({json_number(i.lo), json_number(i.hi)}));
  return a;
}

std::string text_number(double x, int precision) {
  if (!std::isfinite(x)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, x);
  return buf;
}

std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

std::string intervals_text(const std::vector<Interval>& v, int precision) {
  if (v.empty()) return "none";
  std::string out;
  for (const auto& i : v) {
    if (!out.empty()) out.append(" U ");
    out.append("[").append(text_number(i.lo, precision)).append(", ").append(text_number(i.hi, precision)).append("]");
  }
  return out;
}

}  // namespace quench::app

namespace quench::app {

std::string fixed_text(int precision, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", precision, x);
  return buf;
}
std::string general_text(int precision, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, x);
  return buf;
}
std::string sci_text(int precision, double x) {
  if (!std::isfinite(x)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*e", precision, x);
  return buf;
}

std::size_t label_width(const SceneResults& r) {
  std::size_t w = 8;
  for (const auto& info : r.waveforms) w = std::max(w, info.spec.label.size() + 2);
  return w;
}

nlohmann::json json_range(const Range& r) { return nlohmann::json::array({json_number(r[0]), json_number(r[1])}); }

nlohmann::json moments_json(const WaveformMoments& m) {
  return {{"G_max", json_number(m.G_max)}, {"mean_G2", json_number(m.mean_G2)}, {"peak", json_number(m.peak)},
          {"rms", json_number(m.rms)}};
}

nlohmann::json condition_32_json(const StribeckBandCheck& c) {
  return {{"holds", c.holds()}, {"min_D", json_number(c.min_D)}, {"a_T", json_number(c.a_T)}, {"v0", json_number(c.v)},
          {"g_tau1", json_number(c.g_tau)}};
}

void put_maybe(nlohmann::json& j, const std::string& key, const MaybeValue& m) {
  if (m.value) {
    j[key] = json_number(*m.value);
  } else {
    j[key] = nullptr;
    j[key + "_reason"] = m.reason;
  }
}

std::string scene_title(const SceneResults& r) { return r.scene.title.empty() ? r.scene.name : r.scene.title; }

}  // namespace quench::app
