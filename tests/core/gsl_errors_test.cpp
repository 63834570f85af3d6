// GSL failures reach quench as status codes once the program has called use_gsl_status_codes()
// (the tests' main does, as every quench program must): a call that fails returns its code
// instead of aborting the process.
#include <catch2/catch.hpp>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_bessel.h>
#include <gsl/gsl_sf_exp.h>

#include "quench/core/gsl_errors.hpp"

TEST_CASE("after use_gsl_status_codes a failing GSL call returns its status", "[gsl_errors]") {
  quench::use_gsl_status_codes();  // idempotent: calling it again is harmless
  gsl_sf_result r;
  // exp(1000) overflows a double: GSL reports GSL_EOVRFLW (with the default handler it aborts)
  CHECK(gsl_sf_exp_e(1000.0, &r) == GSL_EOVRFLW);
  // I0(1000) overflows too; the scaled form that quench uses does not
  CHECK(gsl_sf_bessel_I0_e(1000.0, &r) == GSL_EOVRFLW);
  CHECK(gsl_sf_bessel_I0_scaled_e(1000.0, &r) == GSL_SUCCESS);
  // the asymptotic series e^-x I0(x) = (2 pi x)^(-1/2) (1 + 1/(8x) + 9/(128x^2) + 225/(3072x^3)
  // + 11025/(98304x^4) + ...) at x = 1000, whose next term is ~1e-17 of the sum
  CHECK(r.val == Approx(0.012617240455891254).epsilon(1e-13));
}
