#include "quench/error.hpp"

#include <cmath>
#include <sstream>

namespace quench {

namespace {
std::string show(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}
}  // namespace

// Messages are built only on failure: these checks sit on hot paths.
void require_finite(double value, const std::string& key) {
  if (!std::isfinite(value)) throw InputError(key, "must be a finite number, got " + show(value));
}
void require_positive(double value, const std::string& key) {
  require_finite(value, key);
  if (!(value > 0.0)) throw InputError(key, "must be > 0, got " + show(value));
}
void require_nonnegative(double value, const std::string& key) {
  require_finite(value, key);
  if (!(value >= 0.0)) throw InputError(key, "must be >= 0, got " + show(value));
}

}  // namespace quench
