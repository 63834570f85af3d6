#pragma once
// The round-trip check of one enum's name table (vocabulary.hpp), shared by the library's and
// the app's vocabulary tests.
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "quench/core/error.hpp"
#include "quench/core/vocabulary.hpp"

namespace quench::test {

template <class E>
void check_round_trip(const char* type) {
  INFO(type);
  std::set<std::string_view> names;
  std::set<int> values;
  for (const auto& [value, name] : EnumNames<E>::table) {
    INFO(name);
    CHECK(to_string(value) == name);
    CHECK(from_string<E>(name) == value);
    CHECK_FALSE(name.empty());
    names.insert(name);
    values.insert(static_cast<int>(value));
  }
  CHECK(names.size() == EnumNames<E>::table.size());
  CHECK(values.size() == EnumNames<E>::table.size());
  CHECK_THROWS_AS(from_string<E>("no such name", "key"), InputError);
  CHECK_THAT(enum_choices<E>(), Catch::Contains(std::string(EnumNames<E>::table.front().second)));
}

}  // namespace quench::test
