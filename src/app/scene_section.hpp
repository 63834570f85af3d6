#pragma once
// One TOML table of a scene as the parsers see it: typed getters that record every key's line in
// the scene (for file:line:key errors found later) and reject wrong types, NaN/Inf and unknown
// keys. Shared by scene_parse.cpp and the registered sections (scene_sections.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "app/scene_parse.hpp"

namespace quench::app {

inline std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "string";
    case toml::node_type::integer: return "integer";
    case toml::node_type::floating_point: return "float";
    case toml::node_type::boolean: return "boolean";
    case toml::node_type::array: return "array";
    case toml::node_type::table: return "table";
    case toml::node_type::date: return "date";
    case toml::node_type::time: return "time";
    case toml::node_type::date_time: return "date-time";
    default: return "nothing";
  }
}

/// A key as a scene spells it: TOML allows the empty key `""`, which an error must still name
/// (SceneError reads an empty key as "no key" and would print none).
inline std::string key_text(std::string_view k) { return k.empty() ? std::string("\"\"") : std::string(k); }

inline int line_of(const toml::source_region& r) { return static_cast<int>(r.begin.line); }

inline std::string value_text(const toml::node& n) {
  std::ostringstream os;
  n.visit([&](auto&& v) { os << v; });
  return os.str();
}

/// One TOML table of the scene: typed getters that record lines and reject wrong types, NaN/Inf
/// and unknown keys.
class Section {
 public:
  Section(const toml::table& table, std::string path, Scene& scene)
      : table_(table), path_(std::move(path)), scene_(scene) {
    scene_.lines[path_] = line_of(table.source());
    for (auto&& [k, v] : table_) scene_.lines[key(std::string(k.str()))] = line_of(k.source());
  }

  std::string key(const std::string& k) const { return path_ + "." + key_text(k); }

  [[noreturn]] void fail(const std::string& k, const std::string& problem) const {
    throw SceneError(scene_.where(key(k)), key(k), problem);
  }

  void allow(const std::vector<std::string>& valid) const {
    for (auto&& [k, v] : table_) {
      const std::string name = key_text(k.str());
      if (std::find(valid.begin(), valid.end(), name) == valid.end())
        fail(name, unknown_name_message("key", name, valid));
    }
  }

  bool has(const std::string& k) const { return table_.contains(k); }
  const toml::node* node(const std::string& k) const { return table_.get(k); }

  [[noreturn]] void wrong_type(const std::string& k, const std::string& expected, const toml::node& n) const {
    fail(k, "expected " + expected + ", got " + type_name(n) + " (" + value_text(n) + ")");
  }

  double to_number(const std::string& k, const toml::node& n) const {
    double x = 0.0;
    if (auto i = n.as_integer()) x = static_cast<double>(i->get());
    else if (auto f = n.as_floating_point()) x = f->get();
    else wrong_type(k, "a number", n);
    if (!std::isfinite(x)) fail(k, "must be a finite number, got " + value_text(n));
    return x;
  }

  std::optional<double> number(const std::string& k) const {
    const toml::node* n = node(k);
    if (!n) return std::nullopt;
    return to_number(k, *n);
  }

  std::optional<int> integer(const std::string& k) const {
    const toml::node* n = node(k);
    if (!n) return std::nullopt;
    return to_int(k, *n);
  }

  int to_int(const std::string& k, const toml::node& n) const {
    auto i = n.as_integer();
    if (!i) wrong_type(k, "an integer", n);
    const std::int64_t v = i->get();
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
      fail(k, "integer out of range: " + std::to_string(v));
    return static_cast<int>(v);
  }

  std::optional<std::string> string(const std::string& k) const {
    const toml::node* n = node(k);
    if (!n) return std::nullopt;
    auto s = n->as_string();
    if (!s) wrong_type(k, "a string", *n);
    return s->get();
  }

  std::optional<bool> boolean(const std::string& k) const {
    const toml::node* n = node(k);
    if (!n) return std::nullopt;
    auto b = n->as_boolean();
    if (!b) wrong_type(k, "a boolean (true or false)", *n);
    return b->get();
  }

  const toml::array& array(const std::string& k, const toml::node& n) const {
    auto a = n.as_array();
    if (!a) wrong_type(k, "an array", n);
    return *a;
  }

  std::optional<std::vector<double>> numbers(const std::string& k) const {
    const toml::node* n = node(k);
    if (!n) return std::nullopt;
    std::vector<double> out;
    for (const auto& e : array(k, *n)) out.push_back(to_number(k, e));
    return out;
  }

  std::optional<std::vector<int>> integers(const std::string& k) const {
    const toml::node* n = node(k);
    if (!n) return std::nullopt;
    std::vector<int> out;
    for (const auto& e : array(k, *n)) out.push_back(to_int(k, e));
    return out;
  }

  std::optional<Range> range(const std::string& k) const {
    auto v = numbers(k);
    if (!v) return std::nullopt;
    if (v->size() != 2) fail(k, "expected [lo, hi] (2 numbers), got " + std::to_string(v->size()) + " numbers");
    return Range{(*v)[0], (*v)[1]};
  }

  std::optional<std::vector<std::array<double, 2>>> pairs(const std::string& k) const {
    const toml::node* n = node(k);
    if (!n) return std::nullopt;
    std::vector<std::array<double, 2>> out;
    for (const auto& e : array(k, *n)) {
      const toml::array& p = array(k, e);
      if (p.size() != 2) fail(k, "expected pairs [a_T, v0], got an array of " + std::to_string(p.size()));
      out.push_back({to_number(k, p[0]), to_number(k, p[1])});  // size checked: both exist
    }
    return out;
  }

  /// A number or an array of numbers (one run per value).
  std::optional<std::vector<double>> number_list(const std::string& k) const {
    const toml::node* n = node(k);
    if (!n) return std::nullopt;
    if (n->is_array()) return numbers(k);
    return std::vector<double>{to_number(k, *n)};
  }

  /// An integer or an array of integers.
  std::optional<std::vector<int>> integer_list(const std::string& k) const {
    const toml::node* n = node(k);
    if (!n) return std::nullopt;
    if (n->is_array()) return integers(k);
    return std::vector<int>{to_int(k, *n)};
  }

  /// Any integer (64 bits).
  std::optional<std::int64_t> int64(const std::string& k) const {
    const toml::node* n = node(k);
    if (!n) return std::nullopt;
    auto i = n->as_integer();
    if (!i) wrong_type(k, "an integer", *n);
    return i->get();
  }

  /// A string or an array of strings.
  std::optional<std::vector<std::string>> string_list(const std::string& k) const {
    const toml::node* n = node(k);
    if (!n) return std::nullopt;
    if (!n->is_array()) return std::vector<std::string>{*string(k)};
    std::vector<std::string> out;
    for (const auto& e : array(k, *n)) {
      auto str = e.as_string();
      if (!str) wrong_type(k, "a string or an array of strings", e);
      out.push_back(str->get());
    }
    return out;
  }

  /// A sub-table [path.k], or nullptr when absent.
  const toml::table* sub_table(const std::string& k) const {
    const toml::node* n = node(k);
    if (!n) return nullptr;
    auto t = n->as_table();
    if (!t) fail(k, "expected a table [" + key(k) + "], got " + type_name(*n));
    return t;
  }

  template <class E>
  std::optional<E> enumeration(const std::string& k) const {
    auto s = string(k);
    if (!s) return std::nullopt;
    for (const auto& [v, name] : EnumNames<E>::table)
      if (name == *s) return v;
    std::vector<std::string> names;
    for (const auto& [v, name] : EnumNames<E>::table) names.emplace_back(name);
    fail(k, unknown_name_message("value", *s, names));
  }

  /// The sub-table [path.k] as a Section (k must name a table: check with sub_table first).
  Section child(const std::string& k) const { return Section(*sub_table(k), key(k), scene_); }

  const toml::table& table() const { return table_; }
  const std::string& path() const { return path_; }
  /// The scene being read (the key lines recorded so far, its file).
  const Scene& scene() const { return scene_; }

 private:
  const toml::table& table_;
  std::string path_;
  Scene& scene_;
};

/// The top-level table [name], or nullptr when absent (SceneError when `name` is not a table).
inline const toml::table* sub_table(const toml::table& root, const std::string& name, Scene& scene) {
  const toml::node* n = root.get(name);
  if (!n) return nullptr;
  auto t = n->as_table();
  if (!t)
    throw SceneError(scene.where(name), name, "expected a table [" + name + "], got " + type_name(*n));
  return t;
}

}  // namespace quench::app
