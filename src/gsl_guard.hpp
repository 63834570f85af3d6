#pragma once
// GSL's default error handler aborts the process; quench reads GSL's status codes instead.
// Every translation unit that calls GSL calls disable_gsl_abort() once (cheap, idempotent).
namespace quench::detail {
void disable_gsl_abort();
}
