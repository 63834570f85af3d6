#include "quench/studies/scene_errors.hpp"

#include <algorithm>
#include <numeric>

namespace quench::studies {

namespace {
std::string format_message(const SourceRef& where, const std::string& key, const std::string& problem) {
  std::string out = where.file.empty() ? std::string("<scene built in code>") : where.file;
  if (where.line > 0) {
    out.push_back(':');
    out.append(std::to_string(where.line));
  }
  out.append(": ");
  if (!key.empty()) {
    out.append("key '");
    out.append(key);
    out.append("': ");
  }
  out.append(problem);
  return out;
}
}  // namespace

SceneError::SceneError(SourceRef where, std::string key, std::string problem)
    : std::runtime_error(format_message(where, key, problem)),
      where_(std::move(where)),
      key_(std::move(key)),
      problem_(std::move(problem)) {}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + cost});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = static_cast<std::size_t>(-1);
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 2);
  return best_distance <= limit ? best : std::string();
}

std::string unknown_name_message(std::string_view what, std::string_view word,
                                 const std::vector<std::string>& valid) {
  std::string out = "unknown " + std::string(what) + " '" + std::string(word) + "'";
  const std::string guess = closest_match(word, valid);
  if (!guess.empty()) out += ", did you mean '" + guess + "'?";
  std::string list;
  for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
  out += " (valid: " + list + ")";
  return out;
}

}  // namespace quench::studies
