#include "quench/core/error.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace quench {

std::string format_number(double value, int precision) {
  if (precision <= 0) {  // shortest text that reads back as the same double
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
    if (ec == std::errc()) return std::string(buf, end);
  }
  std::ostringstream s;
  s.precision(precision);
  s << value;
  return s.str();
}

// Messages are built only on failure: these checks sit on hot paths.
void require_finite(double value, const std::string& key) {
  if (!std::isfinite(value)) throw InputError(key, "must be a finite number, got " + format_number(value));
}
void require_positive(double value, const std::string& key) {
  require_finite(value, key);
  if (!(value > 0.0)) throw InputError(key, "must be > 0, got " + format_number(value));
}
void require_nonnegative(double value, const std::string& key) {
  require_finite(value, key);
  if (!(value >= 0.0)) throw InputError(key, "must be >= 0, got " + format_number(value));
}

}  // namespace quench
