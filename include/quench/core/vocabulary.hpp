#pragma once
// One vocabulary for every enum: the same names are used by scenes, the CLI and results.
// An enum opts in by specialising EnumNames<E> with its (value, name) table.
#include <array>
#include <string>
#include <string_view>
#include <vector>
#include <utility>

#include "quench/core/error.hpp"

namespace quench {

template <class E>
struct EnumNames;  // specialise: static constexpr std::array<std::pair<E, std::string_view>, N> table

template <class E>
constexpr std::string_view to_string(E value) {
  for (const auto& [v, name] : EnumNames<E>::table)
    if (v == value) return name;
  return "?";
}

/// All valid names of E, comma separated (for error messages and --help).
template <class E>
std::string enum_choices() {
  std::string out;
  for (const auto& [v, name] : EnumNames<E>::table) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

/// All valid names of E, in table order (for CLI choice checks).
template <class E>
std::vector<std::string> enum_names() {
  std::vector<std::string> out;
  for (const auto& [v, name] : EnumNames<E>::table) out.emplace_back(name);
  return out;
}

/// Parses a name of E; throws InputError naming `key` and listing the valid names.
template <class E>
E from_string(std::string_view name, const std::string& key = "") {
  for (const auto& [v, n] : EnumNames<E>::table)
    if (n == name) return v;
  throw InputError(key, "unknown value '" + std::string(name) + "' (valid: " + enum_choices<E>() + ")");
}

}  // namespace quench
