#pragma once
// GSL calls its error handler before it returns a failure status, and its default handler aborts
// the process. quench reads GSL's status codes and reports them in its results (a quadrature that
// did not converge says so), so it needs the handler off. Which handler a process uses is the
// program's decision, not a library's (another library in the same process may rely on GSL's
// abort), so quench never sets it itself: a program calls use_gsl_status_codes() once at the start
// of main, before any thread starts. The quench CLI, the Python module, the tests, the benchmarks
// and the examples do.
namespace quench {

/// Turns GSL's abort-on-error handler off for the whole process (gsl_set_error_handler_off), so
/// every GSL failure reaches quench as a status code. Idempotent; not thread-safe against GSL
/// calls running at the same time, like GSL's own function.
void use_gsl_status_codes();

}  // namespace quench
