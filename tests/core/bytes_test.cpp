// The byte codec of results that cross a process boundary: what is written is read back bit for
// bit (NaN payloads, signed zeros, empty and embedded-NUL strings), and a short record is refused
// with an InputError instead of being read past its end.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "quench/core/bytes.hpp"

using namespace quench;

TEST_CASE("bytes: numbers, strings, vectors and optionals round-trip exactly", "[bytes]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> values{0.0, -0.0, 1e-310, -HUGE_VAL, nan, 0.1};
  const std::string text("a\0b", 3);
  ByteWriter w;
  w.put(42).put(std::string()).put(text);
  put_vector(w, values);
  put_optional(w, std::optional<double>(2.5), [&](double x) { w.put(x); });
  put_optional(w, std::optional<double>(), [&](double x) { w.put(x); });
  const std::string record = w.take();

  ByteReader r(record);
  int i = 0;
  std::string empty, back;
  std::vector<double> v;
  std::optional<double> set, unset = 7.0;
  r.get(i);
  r.get(empty);
  r.get(back);
  get_vector(r, v);
  get_optional(r, set, [&](double& x) { r.get(x); });
  get_optional(r, unset, [&](double& x) { r.get(x); });
  CHECK(r.done());
  CHECK(i == 42);
  CHECK(empty.empty());
  CHECK(back == text);
  REQUIRE(v.size() == values.size());
  for (std::size_t k = 0; k < v.size(); ++k)  // bit patterns, so NaN and −0 count too
    CHECK(std::bit_cast<std::uint64_t>(v[k]) == std::bit_cast<std::uint64_t>(values[k]));
  CHECK(set == 2.5);
  CHECK_FALSE(unset.has_value());
}

TEST_CASE("bytes: a truncated record is refused, never read past its end", "[bytes]") {
  ByteWriter w;
  w.put(std::string("twelve bytes"));
  put_vector(w, std::vector<double>{1.0, 2.0, 3.0});
  const std::string record = w.take();
  for (std::size_t cut = 0; cut < record.size(); ++cut) {
    const std::string part = record.substr(0, cut);
    ByteReader r(part);
    std::string s;
    std::vector<double> v;
    INFO("record cut to " << cut << " of " << record.size() << " bytes");
    CHECK_THROWS_AS((r.get(s), get_vector(r, v)), InputError);
  }
}

TEST_CASE("bytes: a vector length larger than the record is refused before allocating", "[bytes]") {
  ByteWriter w;
  w.put(std::size_t{1} << 60);  // a corrupt length: 2^60 doubles
  const std::string record = w.take();
  ByteReader r(record);
  std::vector<double> v;
  CHECK_THROWS_AS(get_vector(r, v), InputError);
  CHECK(v.empty());
}
