#pragma once
// Key tables: one row per scene key of a section — its name, TOML type, the spec member it sets,
// its default (read off a default-constructed spec), the values allowed and a one-line doc. The
// parser (read_keys), the section's settings in result.json (key_values) and the generated scene
// reference (docs/scene-reference.md, `quench scene-reference`) all come from the same rows, so a
// key cannot be parsed without being documented or documented with a stale default.
#include <algorithm>
#include <array>
#include <functional>
#include <limits>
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
inline KeyBounds at_least(double lo) { return {lo, std::nullopt, false, false, {}}; }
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

/// The documentation of one key, independent of the spec type (for the scene reference).
struct KeyDoc {
  std::string name, type, default_value, bounds, doc;
};
/// One TOML table of the scene reference: its dotted path ("simulate.floquet"), what it is for,
/// and its keys.
struct TableDoc {
  std::string path, summary;
  std::vector<KeyDoc> keys;
};

/// One key of a section whose spec is `Spec`.
template <class Spec>
struct SceneKey {
  std::string name;
  std::string type;    ///< "number", "integer", "boolean", "string", "[lo, hi]", "array of numbers", ...
  std::string bounds;  ///< the values allowed, in words ("" = any value of the type)
  std::string doc;     ///< one line: what it sets, with units
  /// Non-empty for a key the table must have: the error then reads "missing: " + required.
  std::string required;
  /// The default as the reference shows it, when it is not a fixed value ("the file's stem").
  std::string default_text;
  std::function<void(const Section&, Spec&)> read;    ///< parses the key into the spec when present
  std::function<std::string(const Spec&)> toml_text;  ///< the spec's value as TOML text
  /// A sub-table row ([parent.name]): the nested tables' documentation, under `path`.
  std::function<std::vector<TableDoc>(const std::string& path, const Spec& defaults)> sub_tables;
  /// A sub-table row: rejects unknown keys in the nested tables (before anything is read).
  std::function<void(const Section& parent)> allow_nested;
};

/// `key` made required: a table without it fails with "missing: " + why.
template <class Spec>
SceneKey<Spec> required(SceneKey<Spec> key, std::string why) {
  key.required = std::move(why);
  return key;
}

/// `key` documented with a default that depends on the scene (shown as `text`).
template <class Spec>
SceneKey<Spec> defaulting_to(SceneKey<Spec> key, std::string text) {
  key.default_text = std::move(text);
  return key;
}

/// Checks of a table that need more than one key (exclusive pairs, keys that only apply with
/// another), run after its keys are read; SceneErrors through the Section.
template <class Spec>
using TableCheck = std::function<void(const Section&, Spec&)>;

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
  static constexpr const char* type = "number or array of numbers";
  static std::optional<std::vector<double>> read(const Section& s, const std::string& k) { return s.number_list(k); }
  static std::string text(const std::vector<double>& v) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + toml_number(v[i]);
    return out + "]";
  }
};
template <>
struct KeyCodec<std::vector<int>> {
  static constexpr const char* type = "integer or array of integers";
  static std::optional<std::vector<int>> read(const Section& s, const std::string& k) { return s.integer_list(k); }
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
template <>
struct KeyCodec<std::vector<std::string>> {
  static constexpr const char* type = "string or array of strings";
  static std::optional<std::vector<std::string>> read(const Section& s, const std::string& k) { return s.string_list(k); }
  static std::string text(const std::vector<std::string>& v) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", \"" : "\"") + v[i] + "\"";
    return out + "]";
  }
};
template <>
struct KeyCodec<std::optional<double>> {
  static constexpr const char* type = "number";
  static std::optional<std::optional<double>> read(const Section& s, const std::string& k) {
    if (auto x = s.number(k)) return std::optional<double>(*x);
    return std::nullopt;
  }
  static std::string text(const std::optional<double>& x) { return x ? toml_number(*x) : "none"; }
};
template <>
struct KeyCodec<std::array<int, 2>> {
  static constexpr const char* type = "[n1, n2] (2 integers)";
  static std::optional<std::array<int, 2>> read(const Section& s, const std::string& k) {
    auto v = s.integers(k);
    if (!v) return std::nullopt;
    if (v->size() != 2) s.fail(k, "expected 2 integers [n1, n2], got " + std::to_string(v->size()) + " integers");
    return std::array<int, 2>{(*v)[0], (*v)[1]};
  }
  static std::string text(const std::array<int, 2>& a) { return "[" + std::to_string(a[0]) + ", " + std::to_string(a[1]) + "]"; }
};
/// Integers wider or unsigned (seeds, step counts): read as 64 bits, checked against the type.
template <class T>
  requires(std::is_integral_v<T> && !std::is_same_v<T, int> && !std::is_same_v<T, bool>)
struct KeyCodec<T> {
  static constexpr const char* type = "integer";
  static std::optional<T> read(const Section& s, const std::string& k) {
    auto v = s.int64(k);
    if (!v) return std::nullopt;
    if constexpr (std::is_unsigned_v<T>)
      if (*v < 0) s.fail(k, "must be >= 0, got " + std::to_string(*v));
    if (static_cast<long double>(*v) > static_cast<long double>(std::numeric_limits<T>::max()))
      s.fail(k, "integer out of range: " + std::to_string(*v));
    return static_cast<T>(*v);
  }
  static std::string text(T x) { return std::to_string(x); }
  static double number(T x) { return static_cast<double>(x); }
};

template <class T>
struct is_enum_vector : std::false_type {};
template <class E>
struct is_enum_vector<std::vector<E>> : std::is_enum<E> {};

/// The vocabulary value called `name`, or nullopt.
template <class E>
std::optional<E> enum_value(const std::string& name) {
  for (const auto& [v, n] : EnumNames<E>::table)
    if (n == name) return v;
  return std::nullopt;
}
template <class E>
std::vector<std::string> enum_names() {
  std::vector<std::string> out;
  for (const auto& [v, n] : EnumNames<E>::table) out.emplace_back(n);
  return out;
}
/// A list of vocabulary names, each at most once.
template <class E>
std::optional<std::vector<E>> read_enum_list(const Section& s, const std::string& k) {
  auto names = s.string_list(k);
  if (!names) return std::nullopt;
  std::vector<E> out;
  for (const auto& name : *names) {
    const auto v = enum_value<E>(name);
    if (!v) s.fail(k, unknown_name_message("value", name, enum_names<E>()));
    if (std::find(out.begin(), out.end(), *v) != out.end()) s.fail(k, "'" + name + "' listed twice");
    out.push_back(*v);
  }
  return out;
}
template <class E>
std::string enum_list_text(const std::vector<E>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += std::string(i ? ", \"" : "\"") + std::string(to_string(v[i])) + "\"";
  return out + "]";
}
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
  if constexpr (detail::is_enum_vector<T>::value) {
    using E = typename T::value_type;
    k.type = "string or array of strings: " + enum_choices<E>();
    k.read = [member, key = k.name](const Section& s, Spec& spec) {
      if (auto v = detail::read_enum_list<E>(s, key)) member(spec) = *v;
    };
    k.toml_text = [member](const Spec& spec) { return detail::enum_list_text(member(const_cast<Spec&>(spec))); };
  } else if constexpr (std::is_enum_v<T>) {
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
      if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>)
        if (!bounds.contains(Codec::number(*v))) s.fail(key, "must be " + bounds.text() + ", got " + Codec::text(*v));
      member(spec) = *v;
    };
    // const_cast: the accessor is written once for reading and writing; this use only reads
    k.toml_text = [member](const Spec& spec) { return Codec::text(member(const_cast<Spec&>(spec))); };
  }
  return k;
}

/// A key whose reading does not map onto one member (a pair of keys resolved together, a value
/// with its own message): `read` parses it when present, `text` shows the spec's value.
template <class Spec>
SceneKey<Spec> custom_key(std::string name, std::string type, std::string doc, std::string bounds,
                          std::function<void(const Section&, Spec&)> read, std::function<std::string(const Spec&)> text) {
  return {std::move(name), std::move(type), std::move(bounds), std::move(doc), {}, {}, std::move(read), std::move(text), {}, {}};
}
/// A key only documented here and read by another row or by the table's check (the `_points`
/// of a `_range`).
template <class Spec>
SceneKey<Spec> read_elsewhere(SceneKey<Spec> key) {
  key.read = [](const Section&, Spec&) {};
  return key;
}

/// A section's key table.
template <class Spec>
using KeyTable = std::vector<SceneKey<Spec>>;

/// Rejects keys not in the table or in its present sub-tables (SceneError naming the valid ones).
template <class Spec>
void allow_keys(const Section& section, const KeyTable<Spec>& table) {
  std::vector<std::string> names;
  for (const auto& k : table) names.push_back(k.name);
  section.allow(names);
  for (const auto& k : table)
    if (k.allow_nested) k.allow_nested(section);
}

/// Rejects unknown keys (allow_keys), then reads every row (a required row that is absent fails
/// at the table's line), then runs `check`.
template <class Spec>
void read_keys(const Section& section, const KeyTable<Spec>& table, Spec& spec, const TableCheck<Spec>& check = {}) {
  allow_keys(section, table);
  for (const auto& k : table) {
    if (!k.required.empty() && !section.has(k.name)) section.fail(k.name, "missing: " + k.required);
    k.read(section, spec);
  }
  if (check) check(section, spec);
}

template <class Spec>
std::vector<KeyDoc> key_docs(const KeyTable<Spec>& table, const Spec& defaults);

/// Every table under `path`: its own keys (defaults read off `defaults`), then its sub-tables'.
template <class Spec>
std::vector<TableDoc> table_docs(const std::string& path, const std::string& summary, const KeyTable<Spec>& table,
                                 const Spec& defaults = Spec{}) {
  std::vector<TableDoc> out{{path, summary, key_docs(table, defaults)}};
  for (const auto& k : table)
    if (k.sub_tables)
      for (auto& d : k.sub_tables(path + "." + k.name, defaults)) out.push_back(std::move(d));
  return out;
}

namespace detail {
template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};
}  // namespace detail

/// A sub-table [parent.name] read by its own key table into `member(spec)` (a Sub&, or a
/// std::optional<Sub>& set when the table is present), then checked by `check`.
template <class Spec, class Sub, class Member>
SceneKey<Spec> sub_table_key(std::string name, Member member, KeyTable<Sub> keys, std::string summary,
                             TableCheck<Sub> check = {}) {
  using T = std::remove_cvref_t<std::invoke_result_t<Member, Spec&>>;
  SceneKey<Spec> k;
  k.name = std::move(name);
  k.type = "table";
  k.doc = summary;
  k.read = [member, keys, check, key = k.name](const Section& s, Spec& spec) {
    if (!s.sub_table(key)) return;
    Sub* target = nullptr;
    if constexpr (detail::is_optional<T>::value) target = &member(spec).emplace();
    else target = &member(spec);
    read_keys(s.child(key), keys, *target, check);
  };
  k.toml_text = [](const Spec&) { return std::string("(table)"); };
  k.allow_nested = [keys, key = k.name](const Section& s) {
    if (s.sub_table(key)) allow_keys(s.child(key), keys);
  };
  k.sub_tables = [member, keys, summary](const std::string& path, const Spec& defaults) {
    if constexpr (detail::is_optional<T>::value) return table_docs(path, summary, keys, Sub{});
    else return table_docs(path, summary, keys, member(const_cast<Spec&>(defaults)));
  };
  return k;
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
std::vector<KeyDoc> key_docs(const KeyTable<Spec>& table, const Spec& defaults) {
  std::vector<KeyDoc> out;
  for (const auto& k : table) {
    std::string def = !k.required.empty() ? "(required)" : !k.default_text.empty() ? k.default_text : k.toml_text(defaults);
    if (k.sub_tables) def = "(see below)";
    out.push_back({k.name, k.type, def, k.bounds, k.doc});
  }
  return out;
}
template <class Spec>
std::vector<KeyDoc> key_docs(const KeyTable<Spec>& table) {
  return key_docs(table, Spec{});
}

}  // namespace quench::app
