// Certificates of optimality (certificate.hpp): the dual-LP bound for unit-peak gmax is checked
// against the closed form at K = 2, against feasible waveforms it must dominate, for tightness
// at the optimum, and for closing as the optimiser's feasibility tolerance tightens.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "quench/certificate.hpp"

using namespace quench;
using std::numbers::pi;

namespace {

OptimizerOptions peak_gmax(int K) {
  OptimizerOptions o;
  o.objective = ObjectiveKind::gmax;
  o.constraints.normalisation = Normalisation::unit_peak;
  o.harmonics = K;
  return o;
}

}  // namespace

TEST_CASE("certificate: the dual-LP bound at K = 2 is the closed-form optimum sqrt(3/2)", "[certificate]") {
  // K = 2: maximise b1 + b3/3 under b1 sin t + b3 sin 3t <= 1 (and positivity): one touch at
  // sin^2 t = 2/3 with multiplier 1/sin t, so the optimum and the dual value are both sqrt(3/2).
  const OptimizerOptions o = peak_gmax(2);
  const OptimizationResult r = optimize_waveform(o);
  REQUIRE(r.optimal());
  const Certificate c = certify(o, r.b, r.objective);
  REQUIRE(c.kind == CertificateKind::dual_lp);
  REQUIRE(c.bound);
  CHECK(*c.bound >= std::sqrt(1.5) - 1e-14);  // a bound on the true optimum, so not below it
  CHECK(*c.bound <= std::sqrt(1.5) + 1e-9);
  CHECK(*c.gap >= -1e-14);
}

TEST_CASE("certificate: the bound dominates feasible waveforms and is tight at the optimum", "[certificate]") {
  for (int K : {4, 8, 16}) {
    const OptimizerOptions o = peak_gmax(K);
    const OptimizationResult r = optimize_waveform(o);
    REQUIRE(r.optimal());
    const Certificate c = certify(o, r.b, r.objective);
    REQUIRE(c.bound);
    INFO("K " << K << ": " << c.message);
    CHECK(*c.gap >= -1e-12);  // the optimum does not beat the bound (up to rounding)
    CHECK(*c.gap <= 1e-8);    // and the bound is within 1e-8 of it
    CHECK(*c.bound < pi / 2);  // below the K -> infinity limit (the square's G_max)
    // feasible K-harmonic waveforms of the class: the sine, and the square's Fejer (Cesaro)
    // mean, which is nonnegative and peaks below 1 on [0, pi]
    CHECK(1.0 <= *c.bound);
    std::vector<double> fejer(static_cast<std::size_t>(K));
    for (int j = 0; j < K; ++j) fejer[static_cast<std::size_t>(j)] = 4.0 / (pi * (2 * j + 1)) * (1.0 - (2.0 * j + 1) / (2.0 * K));
    const Waveform w = Waveform::fourier(fejer);
    REQUIRE(w.peak() <= 1.0 + 1e-12);
    double gmax = 0.0;
    for (int j = 0; j < K; ++j) gmax += fejer[static_cast<std::size_t>(j)] / (2 * j + 1);
    CHECK(gmax / w.peak() <= *c.bound);
  }
}

TEST_CASE("certificate: the gap closes as the feasibility tolerance tightens", "[certificate]") {
  OptimizerOptions o = peak_gmax(8);
  double previous = HUGE_VAL;
  for (double tol : {1e-5, 1e-8, 1e-11}) {
    o.feasibility_tol = tol;
    const OptimizationResult r = optimize_waveform(o);
    const Certificate c = certify(o, r.b, r.objective);
    REQUIRE(c.gap);
    INFO("feasibility_tol " << tol << ": gap " << *c.gap);
    CHECK(*c.gap >= -1e-12);
    CHECK(*c.gap <= previous);
    previous = *c.gap;
  }
  CHECK(previous <= 1e-8);
}

TEST_CASE("certificate: objectives without a bound yet say local", "[certificate]") {
  OptimizerOptions o;
  o.objective = ObjectiveKind::g2;
  o.constraints.normalisation = Normalisation::unit_rms;
  o.harmonics = 4;
  const OptimizationResult r = optimize_waveform(o);
  const Certificate c = certify(o, r.b, r.objective);
  CHECK(c.kind == CertificateKind::local);
  CHECK_FALSE(c.bound);
  CHECK_FALSE(c.gap);
  CHECK_THAT(c.message, Catch::Matchers::Contains("local"));
  CHECK(to_string(CertificateKind::dual_lp) == "dual LP");
  CHECK(from_string<CertificateKind>("local") == CertificateKind::local);
}
