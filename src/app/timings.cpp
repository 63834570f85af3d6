#include "app/timings.hpp"

#include <sstream>
#include <vector>

namespace quench::app {

using nlohmann::json;

bool is_timing_name(const std::string& name) {
  const std::string suffix = "_seconds";
  return name == "seconds" ||
         (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0);
}

json take_timings(json& j) {
  if (j.is_object()) {
    json taken = json::object();
    for (auto it = j.begin(); it != j.end();) {
      if (is_timing_name(it.key())) {
        taken[it.key()] = std::move(*it);
        it = j.erase(it);
        continue;
      }
      if (json inner = take_timings(*it); !inner.is_null()) taken[it.key()] = std::move(inner);
      ++it;
    }
    return taken.empty() ? json() : taken;
  }
  if (j.is_array()) {
    json taken = json::array();
    bool any = false;
    for (auto& e : j) {
      taken.push_back(take_timings(e));
      any = any || !taken.back().is_null();
    }
    return any ? taken : json();
  }
  return json();
}

namespace {
std::vector<std::string> split_line(const std::string& line) {  // labels never hold commas
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}
}  // namespace

std::string without_timing_columns(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  if (!std::getline(in, line)) return csv;
  const std::vector<std::string> header = split_line(line);
  std::vector<bool> keep(header.size());
  bool drop = false;
  for (std::size_t i = 0; i < header.size(); ++i) {
    keep[i] = !is_timing_name(header[i]);
    drop = drop || !keep[i];
  }
  if (!drop) return csv;
  std::string out;
  do {
    const std::vector<std::string> fields = split_line(line);
    bool first = true;
    for (std::size_t i = 0; i < fields.size(); ++i)
      if (i >= keep.size() || keep[i]) {
        out += (first ? "" : ",") + fields[i];
        first = false;
      }
    out += "\n";
  } while (std::getline(in, line));
  return out;
}

}  // namespace quench::app
