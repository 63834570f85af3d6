#pragma once
// Lossless byte encoding of results that cross a process boundary (Distributor, parallel.hpp):
// numbers as their object bytes, strings with their length. Both ends are the same binary, so
// neither endianness nor padding needs converting; decoding reads exactly what was written.
#include <cstring>
#include <string>
#include <type_traits>

#include "quench/error.hpp"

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

}  // namespace quench
