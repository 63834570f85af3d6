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
