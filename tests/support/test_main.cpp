// The tests' main: Catch2's, after the one process-wide setting a quench program makes
// (GSL failures as status codes, quench/core/gsl_errors.hpp).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "quench/core/gsl_errors.hpp"

int main(int argc, char** argv) {
  quench::use_gsl_status_codes();
  return Catch::Session().run(argc, argv);
}
