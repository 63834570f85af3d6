#pragma once
// Lossless byte encoding of results that cross a process boundary (Distributor, parallel.hpp):
// numbers as their object bytes, strings with their length. Both ends are the same binary, so
// neither endianness nor padding needs converting; decoding reads exactly what was written.
#include <cstring>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "quench/core/error.hpp"

namespace quench {

class ByteWriter {
 public:
  template <class T>
  ByteWriter& put(const T& x) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&x), sizeof x);
    return *this;
  }
  ByteWriter& put(const std::string& s) {
    put(s.size());
    out_ += s;
    return *this;
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::string& in) : in_(in) {}
  template <class T>
  void get(T& x) {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof x);
    std::memcpy(&x, in_.data() + at_, sizeof x);
    at_ += sizeof x;
  }
  void get(std::string& s) {
    std::size_t n = 0;
    get(n);
    need(n);
    s.assign(in_, at_, n);
    at_ += n;
  }
  bool done() const { return at_ == in_.size(); }
  std::size_t remaining() const { return in_.size() - at_; }

 private:
  void need(std::size_t n) const {
    if (in_.size() - at_ < n) throw InputError("bytes", "truncated result record");
  }
  const std::string& in_;
  std::size_t at_ = 0;
};

/// A vector of trivially copyable values: its size, then its elements.
template <class T>
void put_vector(ByteWriter& w, const std::vector<T>& v) {
  w.put(v.size());
  for (const T& x : v) w.put(x);
}
template <class T>
void get_vector(ByteReader& r, std::vector<T>& v) {
  std::size_t n = 0;
  r.get(n);
  if (n > r.remaining() / sizeof(T)) throw InputError("bytes", "record shorter than its vector");
  v.resize(n);
  for (T& x : v) r.get(x);
}
/// An optional: whether it is set, then put(value) when it is.
template <class T, class Put>
void put_optional(ByteWriter& w, const std::optional<T>& o, Put put) {
  w.put(o.has_value());
  if (o) put(*o);
}
template <class T, class Get>
void get_optional(ByteReader& r, std::optional<T>& o, Get get) {
  bool has = false;
  r.get(has);
  o.reset();
  if (has) get(o.emplace());
}

}  // namespace quench
