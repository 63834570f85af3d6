#pragma once
// Key tables: one row per scene key of a section — its name, TOML type, the spec member it sets,
// its default (read off a default-constructed spec), the values allowed and a one-line doc. The
// parser (read_keys), the section's settings in result.json (key_values) and the generated scene
// reference (docs/scene-reference.md, `quench scene-reference`) all come from the same rows, so a
// key cannot be parsed without being documented or documented with a stale default.
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "app/scene_section.hpp"
#include "quench/core/vocabulary.hpp"

namespace quench::app {

/// The closed or open bounds a numeric key must lie in (none by default).
struct KeyBounds {
  std::optional<double> lo, hi;
  bool lo_open = false, hi_open = false;
  /// The allowed values in words when the rule is checked elsewhere (validate_scene or the
  /// library's validate()): shown in the reference, not checked while reading.
  std::string checked_elsewhere;
  /// "> 0", ">= 2", "in [2, 64]", "in (0, 1)", "" (any finite value)
  std::string text() const;
  bool contains(double x) const {
    if (!checked_elsewhere.empty()) return true;
    if (lo && (lo_open ? !(x > *lo) : !(x >= *lo))) return false;
    if (hi && (hi_open ? !(x < *hi) : !(x <= *hi))) return false;
    return true;
  }
};
inline KeyBounds positive() { return {0.0, std::nullopt, true, false, {}}; }
inline KeyBounds at_least(double lo) { return {lo, std::nullopt, false, false, {}}; }
inline KeyBounds between(double lo, double hi) { return {lo, hi, false, false, {}}; }
inline KeyBounds open_between(double lo, double hi) { return {lo, hi, true, true, {}}; }
/// Documents a rule that validate_scene or a library validate() checks (with its own message).
inline KeyBounds checked_by_validation(std::string text) { return {std::nullopt, std::nullopt, false, false, std::move(text)}; }

/// A number as TOML text: scene_number's 12 significant digits, with a point when it has none (so
/// the text reads back as a TOML float).
inline std::string toml_number(double x) {
  std::string s = scene_number(x);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}
inline std::string KeyBounds::text() const {
  const auto num = scene_number;
  if (!checked_elsewhere.empty()) return checked_elsewhere;
  if (lo && hi) return "in " + std::string(lo_open ? "(" : "[") + num(*lo) + ", " + num(*hi) + (hi_open ? ")" : "]");
  if (lo) return std::string(lo_open ? "> " : ">= ") + num(*lo);
  if (hi) return std::string(hi_open ? "< " : "<= ") + num(*hi);
  return "";
}

/// One key of a section whose spec is `Spec`.
template <class Spec>
struct SceneKey {
  std::string name;
  std::string type;    ///< "number", "integer", "boolean", "string", "[lo, hi]", "array of numbers", ...
  std::string bounds;  ///< the values allowed, in words ("" = any value of the type)
  std::string doc;     ///< one line: what it sets, with units
  std::function<void(const Section&, Spec&)> read;    ///< parses the key into the spec when present
  std::function<std::string(const Spec&)> toml_text;  ///< the spec's value as TOML text
};

/// The documentation of one key, independent of the spec type (for the scene reference).
struct KeyDoc {
  std::string name, type, default_value, bounds, doc;
};

namespace detail {
template <class T>
struct KeyCodec;  // how a member type is read from TOML, shown as text and named
template <>
struct KeyCodec<double> {
  static constexpr const char* type = "number";
  static std::optional<double> read(const Section& s, const std::string& k) { return s.number(k); }
  static std::string text(double x) { return toml_number(x); }
  static double number(double x) { return x; }
};
template <>
struct KeyCodec<int> {
  static constexpr const char* type = "integer";
  static std::optional<int> read(const Section& s, const std::string& k) { return s.integer(k); }
  static std::string text(int x) { return std::to_string(x); }
  static double number(int x) { return x; }
};
template <>
struct KeyCodec<bool> {
  static constexpr const char* type = "boolean";
  static std::optional<bool> read(const Section& s, const std::string& k) { return s.boolean(k); }
  static std::string text(bool x) { return x ? "true" : "false"; }
};
template <>
struct KeyCodec<std::string> {
  static constexpr const char* type = "string";
  static std::optional<std::string> read(const Section& s, const std::string& k) { return s.string(k); }
  static std::string text(const std::string& x) { return "\"" + x + "\""; }
};
template <>
struct KeyCodec<Range> {
  static constexpr const char* type = "[lo, hi]";
  static std::optional<Range> read(const Section& s, const std::string& k) { return s.range(k); }
  static std::string text(const Range& r) { return "[" + toml_number(r[0]) + ", " + toml_number(r[1]) + "]"; }
};
template <>
struct KeyCodec<std::vector<double>> {
  static constexpr const char* type = "array of numbers";
  static std::optional<std::vector<double>> read(const Section& s, const std::string& k) { return s.numbers(k); }
  static std::string text(const std::vector<double>& v) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + toml_number(v[i]);
    return out + "]";
  }
};
template <>
struct KeyCodec<std::vector<int>> {
  static constexpr const char* type = "array of integers";
  static std::optional<std::vector<int>> read(const Section& s, const std::string& k) { return s.integers(k); }
  static std::string text(const std::vector<int>& v) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + std::to_string(v[i]);
    return out + "]";
  }
};
template <>
struct KeyCodec<std::vector<std::array<double, 2>>> {
  static constexpr const char* type = "array of [a_T, v0] pairs";
  static std::optional<std::vector<std::array<double, 2>>> read(const Section& s, const std::string& k) {
    return s.pairs(k);
  }
  static std::string text(const std::vector<std::array<double, 2>>& v) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i)
      out += std::string(i ? ", " : "") + "[" + toml_number(v[i][0]) + ", " + toml_number(v[i][1]) + "]";
    return out + "]";
  }
};
}  // namespace detail

/// A key bound to the member `member(spec)` (a callable returning a reference, so nested members
/// work: [](Spec& s) -> double& { return s.options.tol; }). Numbers and integers are checked
/// against `bounds` when read; enums take their vocabulary names (vocabulary.hpp).
template <class Spec, class Member>
SceneKey<Spec> scene_key(std::string name, Member member, std::string doc, KeyBounds bounds = {}) {
  using T = std::remove_cvref_t<std::invoke_result_t<Member, Spec&>>;
  SceneKey<Spec> k;
  k.name = std::move(name);
  k.doc = std::move(doc);
  k.bounds = bounds.text();
  if constexpr (std::is_enum_v<T>) {
    k.type = "string: " + enum_choices<T>();
    k.read = [member, key = k.name](const Section& s, Spec& spec) {
      if (auto v = s.enumeration<T>(key)) member(spec) = *v;
    };
    k.toml_text = [member](const Spec& spec) {
      return "\"" + std::string(to_string(member(const_cast<Spec&>(spec)))) + "\"";
    };
  } else {
    using Codec = detail::KeyCodec<T>;
    k.type = Codec::type;
    k.read = [member, key = k.name, bounds](const Section& s, Spec& spec) {
      auto v = Codec::read(s, key);
      if (!v) return;
      if constexpr (std::is_same_v<T, double> || std::is_same_v<T, int>)
        if (!bounds.contains(Codec::number(*v))) s.fail(key, "must be " + bounds.text() + ", got " + Codec::text(*v));
      member(spec) = *v;
    };
    // const_cast: the accessor is written once for reading and writing; this use only reads
    k.toml_text = [member](const Spec& spec) { return Codec::text(member(const_cast<Spec&>(spec))); };
  }
  return k;
}

/// A section's key table.
template <class Spec>
using KeyTable = std::vector<SceneKey<Spec>>;

/// Rejects keys not in the table (SceneError naming the valid ones), then reads every row.
template <class Spec>
void read_keys(const Section& section, const KeyTable<Spec>& table, Spec& spec) {
  std::vector<std::string> names;
  for (const auto& k : table) names.push_back(k.name);
  section.allow(names);
  for (const auto& k : table) k.read(section, spec);
}

/// (key, TOML text of its value in `spec`) for every row: the settings a run used.
template <class Spec>
std::vector<std::pair<std::string, std::string>> key_values(const KeyTable<Spec>& table, const Spec& spec) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& k : table) out.emplace_back(k.name, k.toml_text(spec));
  return out;
}

/// The rows' documentation, with defaults read off `Spec{}`.
template <class Spec>
std::vector<KeyDoc> key_docs(const KeyTable<Spec>& table, const Spec& defaults = Spec{}) {
  std::vector<KeyDoc> out;
  for (const auto& k : table) out.push_back({k.name, k.type, k.toml_text(defaults), k.bounds, k.doc});
  return out;
}

}  // namespace quench::app
