#pragma once
// Two error tiers (see docs/guide/errors.md):
//  * exceptions for misuse and bad input: InputError (a value that is not allowed, with the
//    name of what was wrong) — the app layer adds file, line and key;
//  * status values inside result structs for expected numerical outcomes (a quadrature that did
//    not reach its tolerance, a solver that did not converge). Those are never thrown.
#include <stdexcept>
#include <string>

namespace quench {

/// A value given to the library that breaks a documented precondition (non-physical parameter,
/// waveform that violates an assumption, empty grid...). `what()` says which and why.
class InputError : public std::invalid_argument {
 public:
  InputError(std::string key, const std::string& message)
      : std::invalid_argument(key.empty() ? message : key + ": " + message), key_(std::move(key)) {}
  /// The parameter name the error is about ("" when it is not about one parameter).
  const std::string& key() const noexcept { return key_; }

 private:
  std::string key_;
};

/// Throws InputError(key, message) unless `ok`.
inline void require(bool ok, const std::string& key, const std::string& message) {
  if (!ok) throw InputError(key, message);
}
/// The same for literal texts: nothing is allocated unless it throws (hot paths use this one).
inline void require(bool ok, const char* key, const char* message) {
  if (!ok) throw InputError(key, message);
}

/// A number for messages: `precision` significant digits, or (precision ≤ 0) the shortest text
/// that reads back as the same double.
std::string format_number(double value, int precision = 0);

/// Finite-and-positive check used for physical parameters.
void require_finite(double value, const std::string& key);
void require_positive(double value, const std::string& key);
void require_nonnegative(double value, const std::string& key);

}  // namespace quench
