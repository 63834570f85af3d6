#include "quench/core/gsl_errors.hpp"

#include <gsl/gsl_errno.h>

namespace quench {

void use_gsl_status_codes() { gsl_set_error_handler_off(); }

}  // namespace quench
