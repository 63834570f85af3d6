// Certificates of optimality (certificate.hpp): the dual-LP bound for unit-peak gmax is checked
// against the closed form at K = 2, against feasible waveforms it must dominate, for tightness
// at the optimum, and for closing as the optimiser's feasibility tolerance tightens.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include <random>
#include <variant>

#include "paper_system.hpp"
#include "quench/optimize/certificate.hpp"
#include "quench/core/error.hpp"
#include "quench/optimize/moment_front.hpp"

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
  const Certificate c = certify(o, {}, r.b, r.objective);
  REQUIRE(c.kind() == CertificateKind::dual_lp);
  CHECK(c.termination == CertificateTermination::bounded);
  const auto* dual = std::get_if<DualLpCertificate>(&c.detail);
  REQUIRE(dual);
  CHECK(dual->points >= 1);  // the touching point carries the multiplier
  CHECK_THAT(c.message, Catch::Matchers::StartsWith("weak LP duality on " + std::to_string(dual->points) + " "));
  CHECK_THAT(c.brief_report(), Catch::Matchers::StartsWith("certificate (dual LP): bounded — weak LP duality on "));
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
    const Certificate c = certify(o, {}, r.b, r.objective);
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

TEST_CASE("certificate: the bound and a dense-grid LP relaxation bracket the same optimum", "[certificate]") {
  // Independent upper bound: the LP with the peak and positivity constraints imposed only on a
  // grid of 4000 points per family (one solve, no exchange) is a relaxation, so its value is
  // at least the true optimum. Its excess over the optimum is the grid's: a touch point is missed
  // by at most h/2, costing ~ curvature x h^2, h = (pi/2)/3999, ~1e-7 here. The dual-LP bound is
  // a proof too: both lie above the optimum, and within their resolutions of each other.
  for (int K : {4, 8}) {
    const OptimizerOptions o = peak_gmax(K);
    const OptimizationResult r = optimize_waveform(o);
    REQUIRE(r.optimal());
    const Certificate c = certify(o, {}, r.b, r.objective);
    OptimizerOptions grid = o;
    grid.initial_cuts = 4000;
    grid.max_exchange_rounds = 1;
    const OptimizationResult g = optimize_waveform(grid);
    // G_max of the relaxation's point before the final projection onto peak 1 (which divided it by
    // its peak, a factor peak_rescale <= 1)
    const double relaxation = g.moments.G_max / g.summary.peak_rescale;
    INFO("K " << K << ": optimum " << r.objective << ", bound " << *c.bound << ", grid relaxation " << relaxation);
    CHECK(relaxation >= r.objective - 1e-12);
    CHECK(*c.bound >= r.objective - 1e-12);
    CHECK(std::abs(*c.bound - relaxation) <= 2e-7);  // twice the grid's estimated excess (measured 5e-8, 8e-8)
  }
}

TEST_CASE("certificate: the gap closes as the feasibility tolerance tightens", "[certificate]") {
  OptimizerOptions o = peak_gmax(8);
  double previous = HUGE_VAL;
  for (double tol : {1e-5, 1e-8, 1e-11}) {
    o.feasibility_tol = tol;
    const OptimizationResult r = optimize_waveform(o);
    const Certificate c = certify(o, {}, r.b, r.objective);
    REQUIRE(c.gap);
    INFO("feasibility_tol " << tol << ": gap " << *c.gap);
    CHECK(*c.gap >= -1e-12);
    CHECK(*c.gap <= previous);
    previous = *c.gap;
  }
  CHECK(previous <= 1e-8);
}

TEST_CASE("certificate: the family scan's bound is never beaten by random waveforms and equals the multistart optimum",
          "[certificate]") {
  // Unit rms, K = 4, the four moment objectives: the bound is the best of the front family
  // (moment_front.hpp). Independent checks: 20 000 random unit-rms waveforms (positivity not
  // imposed, the bound is the relaxation's) never do better, and NLopt's multistart (16 SLSQP
  // solves from random starts, positivity imposed) lands on the bound to the solver's tolerance.
  ObjectiveContext ctx;
  ctx.law = &test::stribeck;
  ctx.system = test::paper;
  for (ObjectiveKind k : {ObjectiveKind::gmax, ObjectiveKind::g2, ObjectiveKind::stribeck_area, ObjectiveKind::full_quench}) {
    OptimizerOptions o;
    o.objective = k;
    o.constraints.normalisation = Normalisation::unit_rms;
    o.harmonics = 4;
    o.algorithm = NloptAlgorithm::multistart;
    const OptimizationResult r = optimize_waveform(o, ctx);
    INFO(to_string(k) << ": " << r.summary.brief_report());
    REQUIRE(r.optimal());
    const Certificate c = certify(o, ctx, r.b, r.objective);
    REQUIRE(c.kind() == CertificateKind::family_scan);
    CHECK(c.termination == CertificateTermination::bounded);
    REQUIRE(c.bound);
    const auto* scan = std::get_if<FamilyScanCertificate>(&c.detail);
    REQUIRE(scan);
    CHECK(scan->attained);
    // SLSQP's tolerances (x_tol_rel 1e-12) leave ~1e-13 relative in the objective
    CHECK(std::abs(*c.gap) <= 1e-12 * (1.0 + std::abs(r.objective)));
    CHECK(*c.gap >= -1e-14 * (1.0 + std::abs(r.objective)));
    const auto f = make_objective(k, ctx);
    const double bound_minimised = f->evaluate(rms_front_coefficients(4, scan->s), {});
    std::mt19937 rng(11);
    std::normal_distribution<double> n01;
    int better = 0;
    for (int trial = 0; trial < 20000; ++trial) {
      std::vector<double> b(4);
      double ss = 0.0;
      for (double& x : b) {
        x = n01(rng);
        ss += 0.5 * x * x;
      }
      for (double& x : b) x /= std::sqrt(ss);
      if (f->evaluate(b, {}) < bound_minimised - 1e-14) ++better;
    }
    CHECK(better == 0);
  }
}

TEST_CASE("certificate: without a bound, local with multistart evidence", "[certificate]") {
  // g2 under unit peak (maximising a convex function over a polytope: no bound here). The
  // evidence: 6 seeded random starts, all of which reach the optimum found from the sine.
  OptimizerOptions o;
  o.objective = ObjectiveKind::g2;
  o.constraints.normalisation = Normalisation::unit_peak;
  o.harmonics = 4;
  const OptimizationResult r = optimize_waveform(o);
  REQUIRE(r.optimal());
  CertificateOptions opts;
  opts.evidence_starts = 6;
  const Certificate c = certify(o, {}, r.b, r.objective, opts);
  CHECK(c.kind() == CertificateKind::local);
  CHECK(c.termination == CertificateTermination::evidence);
  CHECK_FALSE(c.bound);
  CHECK_FALSE(c.gap);
  const auto& ev = std::get<LocalEvidence>(c.detail);
  CHECK(ev.starts == 6);
  REQUIRE(ev.starts_converged >= 1);
  CHECK_FALSE(ev.beaten);
  CHECK(*ev.best_start <= r.objective * (1 + 1e-9));  // maximised: no start above the optimum
  CHECK_THAT(c.message, Catch::Matchers::Contains("local"));
  CHECK_THAT(c.brief_report(), Catch::Matchers::StartsWith("certificate (local): evidence — no global bound for g2"));
  opts.evidence_starts = 0;
  const Certificate none = certify(o, {}, r.b, r.objective, opts);
  CHECK(none.termination == CertificateTermination::no_evidence);
  CHECK(std::get<LocalEvidence>(none.detail).starts == 0);
  CHECK_THAT(none.message, Catch::Matchers::EndsWith("(no multistart evidence: evidence_starts = 0)"));
  // no optimum to certify: no bound, no evidence, and the message says the optimum is local
  const Certificate empty = certify(o, {}, {}, 0.0);
  CHECK(empty.termination == CertificateTermination::no_evidence);
  CHECK(empty.kind() == CertificateKind::local);
  opts.evidence_starts = -1;
  CHECK_THROWS_AS(certify(o, {}, r.b, r.objective, opts), InputError);
  CHECK(to_string(CertificateKind::dual_lp) == "dual LP");
  CHECK(from_string<CertificateKind>("family scan") == CertificateKind::family_scan);
  CHECK(from_string<CertificateKind>("local") == CertificateKind::local);
}

TEST_CASE("certificate: an optimum that passes its bound says why, and no point is never called a local optimum",
          "[certificate]") {
  // Unit peak with |g'| <= 0.64 at K = 4: the solver's point breaks the slew constraints by ~5e-12
  // (within feasibility_tol), so it lies just outside the class the dual bound is for and its
  // G_max exceeds the bound by about as much.
  OptimizerOptions o = peak_gmax(4);
  o.constraints.slew_rate = 0.64;
  const OptimizationResult r = optimize_waveform(o);
  const Certificate c = certify(o, {}, r.b, r.objective);
  REQUIRE(c.gap);
  INFO(c.brief_report() << "; worst violation " << r.summary.worst_violation);
  REQUIRE(*c.gap < 0.0);
  CHECK(-*c.gap <= 10.0 * o.feasibility_tol);
  CHECK_THAT(c.message, Catch::Contains("passes this bound by") && Catch::Contains("breaks the constraints by"));
  // Where the optimisation produced no point (an infeasible slew bound under unit rms), there is
  // nothing to certify: not "the optimum is local".
  OptimizerOptions rms = o;
  rms.constraints.normalisation = Normalisation::unit_rms;
  rms.objective = ObjectiveKind::g2;
  const OptimizationResult none = optimize_waveform(rms);
  REQUIRE(none.summary.termination == Termination::infeasible);
  const Certificate nothing = certify(rms, {}, none.b, none.objective);
  CHECK_THAT(nothing.message, Catch::Contains("no optimum to certify"));
  CHECK_THAT(nothing.message, !Catch::Contains("local"));
  CHECK_FALSE(nothing.bound);
}
