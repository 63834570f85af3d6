#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "paper_system.hpp"
#include "quench/optimize/optimize.hpp"

using namespace quench;
using std::numbers::pi;

namespace {
OptimizerOptions options(ObjectiveKind objective, Normalisation n, int K, SolverKind solver = SolverKind::nlopt) {
  OptimizerOptions o;
  o.objective = objective;
  o.constraints.normalisation = n;
  o.harmonics = K;
  o.solver = solver;
  return o;
}

// Independent dense scan: max g and min g/sin t over 200 001 points of [0, π].
std::pair<double, double> dense_scan(const std::vector<double>& b) {
  const Waveform w = Waveform::fourier(b);
  double gmax = -HUGE_VAL, qmin = HUGE_VAL;
  for (int i = 1; i < 200000; ++i) {
    const double t = pi * i / 200000;
    gmax = std::max(gmax, w.g_half(t));
    qmin = std::min(qmin, w.g_half(t) / std::sin(t));
  }
  return {gmax, qmin};
}
}  // namespace

TEST_CASE("unit rms, g2: the sine sqrt(2) sin t for every K (Table 1)", "[optimize][paper]") {
  for (int K : {1, 2, 5, 12}) {
    const auto r = optimize_waveform(options(ObjectiveKind::g2, Normalisation::unit_rms, K));
    INFO("K " << K << ": " << r.summary.brief_report());
    REQUIRE(r.optimal());
    CHECK(r.objective == Approx(1.0).epsilon(1e-10));
    CHECK(r.b[0] == Approx(std::sqrt(2.0)).epsilon(1e-8));
    for (std::size_t j = 1; j < r.b.size(); ++j) CHECK(std::abs(r.b[j]) <= 1e-6);
  }
}

TEST_CASE("unit rms, gmax: b_k proportional to 1/k, G_max -> pi/2 (Table 1)", "[optimize][paper]") {
  // Lagrange: maximise Σ b_k/k on ½Σb_k² = 1 → b_k = c/k, c = √(2/Σ1/k²), G_max = √(2 Σ 1/k²).
  for (int K : {1, 3, 8, 32}) {
    const auto r = optimize_waveform(options(ObjectiveKind::gmax, Normalisation::unit_rms, K));
    double s = 0.0;
    for (int j = 0; j < K; ++j) s += 1.0 / ((2.0 * static_cast<double>(j) + 1) * (2.0 * static_cast<double>(j) + 1));
    INFO("K " << K << ": " << r.summary.brief_report());
    REQUIRE(r.optimal());
    CHECK(r.objective == Approx(std::sqrt(2 * s)).epsilon(1e-10));
    for (int j = 0; j < K; ++j)
      CHECK(r.b[static_cast<std::size_t>(j)] == Approx(std::sqrt(2 / s) / (2 * j + 1)).epsilon(1e-7));
    CHECK(r.objective < pi / 2);
  }
}

TEST_CASE("unit peak, gmax: NLopt and Ipopt agree, optimum feasible on the continuum, rising to pi/2",
          "[optimize][paper]") {
  double previous = 0.0;
  for (int K : {2, 4, 8}) {
    const auto a = optimize_waveform(options(ObjectiveKind::gmax, Normalisation::unit_peak, K));
    const auto b = optimize_waveform(options(ObjectiveKind::gmax, Normalisation::unit_peak, K, SolverKind::ipopt));
    INFO("K " << K << ": " << a.summary.brief_report() << " | " << b.summary.brief_report());
    REQUIRE(a.optimal());
    REQUIRE(b.optimal());
    CHECK(std::abs(a.objective - b.objective) <= 1e-9);  // the two back-ends reach the same optimum to 1e-9
    CHECK(a.objective > previous);
    CHECK(a.objective < pi / 2);
    previous = a.objective;
    const auto [gmax, qmin] = dense_scan(a.b);
    CHECK(gmax <= 1.0 + 1e-9);
    CHECK(qmin >= -1e-9);
  }
  // K = 2 has a closed form: G_max = √(3/2) (at b1 = 3√6/8·…; checked by both solvers above).
  CHECK(optimize_waveform(options(ObjectiveKind::gmax, Normalisation::unit_peak, 2)).objective ==
        Approx(std::sqrt(1.5)).epsilon(1e-9));
}

TEST_CASE("unit peak, g2 from random starts: below the square's pi^2/12 and rising with K", "[optimize][paper]") {
  double previous = 0.0;
  for (int K : {1, 4, 8}) {
    OptimizerOptions o = options(ObjectiveKind::g2, Normalisation::unit_peak, K);
    o.algorithm = NloptAlgorithm::multistart;
    o.starts = 8;
    const auto r = optimize_waveform(o);
    INFO(r.summary.brief_report());
    REQUIRE(r.optimal());
    CHECK(r.objective > previous);
    CHECK(r.objective < pi * pi / 12);
    previous = r.objective;
    const auto [gmax, qmin] = dense_scan(r.b);
    CHECK(gmax <= 1.0 + 1e-9);
    CHECK(qmin >= -1e-9);
  }
  CHECK(previous > 0.80);  // K = 8: 0.8037 (the square: 0.8225)
}

TEST_CASE("the same seed gives the same result", "[optimize]") {
  OptimizerOptions o = options(ObjectiveKind::g2, Normalisation::unit_peak, 5);
  o.algorithm = NloptAlgorithm::multistart;
  o.starts = 6;
  o.seed = 42;
  const auto a = optimize_waveform(o), b = optimize_waveform(o);
  CHECK(a.b == b.b);
  CHECK(a.objective == b.objective);
}

TEST_CASE("contradictory constraints end as infeasible with no optimum", "[optimize]") {
  OptimizerOptions o = options(ObjectiveKind::gmax, Normalisation::unit_rms, 4);
  o.constraints.coefficient_bound = 0.1;  // ½ Σ b² ≤ 0.02 < 1
  const auto r = optimize_waveform(o);
  CHECK(r.summary.termination == Termination::infeasible);
  CHECK_FALSE(r.optimal());
  CHECK(r.b.empty());
  CHECK_THAT(r.summary.message, Catch::Matchers::Contains("coefficient_bound"));
}

TEST_CASE("hard case: an optimizer start that breaks the constraints still reaches the optimum", "[optimize][hard]") {
  OptimizerOptions o = options(ObjectiveKind::gmax, Normalisation::unit_peak, 4);
  const double reference = optimize_waveform(o).objective;
  o.start_coefficients = {2.0, -1.5, 1.0, 3.0};  // negative lobes and a peak far above 1
  const auto r = optimize_waveform(o);
  INFO(r.summary.brief_report());
  REQUIRE(r.optimal());
  CHECK(r.objective == Approx(reference).epsilon(1e-8));
}

TEST_CASE("a slew-rate bound is honoured on the continuum", "[optimize]") {
  OptimizerOptions o = options(ObjectiveKind::gmax, Normalisation::unit_peak, 6);
  o.constraints.slew_rate = 3.0;
  const auto r = optimize_waveform(o);
  INFO(r.summary.brief_report());
  REQUIRE(r.optimal());
  double worst = 0.0;
  for (int i = 0; i <= 100000; ++i) {
    const double t = pi * i / 100000;
    double gp = 0.0;
    for (std::size_t j = 0; j < r.b.size(); ++j) gp += (2.0 * static_cast<double>(j) + 1) * r.b[j] * std::cos((2.0 * static_cast<double>(j) + 1) * t);
    worst = std::max(worst, std::abs(gp));
  }
  CHECK(worst <= 3.0 + 1e-9);
  // the bound costs G_max against the unconstrained optimum
  CHECK(r.objective < optimize_waveform(options(ObjectiveKind::gmax, Normalisation::unit_peak, 6)).objective);
}

TEST_CASE("Stribeck area and full quench optima under unit rms beat sine and square", "[optimize]") {
  ObjectiveContext c;
  c.law = &test::stribeck;
  c.system = test::paper;
  for (ObjectiveKind k : {ObjectiveKind::stribeck_area, ObjectiveKind::full_quench}) {
    const auto r = optimize_waveform(options(k, Normalisation::unit_rms, 8), c);
    INFO(r.summary.brief_report());
    REQUIRE(r.optimal());
    const auto f = make_objective(k, c);
    const std::vector<double> sine{std::sqrt(2.0), 0, 0, 0, 0, 0, 0, 0};
    std::vector<double> square(8);
    for (std::size_t j = 0; j < 8; ++j) square[j] = 4.0 / (pi * (2.0 * static_cast<double>(j) + 1));
    const Waveform sq = Waveform::fourier(square).normalised(Normalisation::unit_rms);
    CHECK(r.objective <= f->evaluate(sine, {}) + 1e-12);
    CHECK(r.objective <= f->evaluate(sq.sine_coefficients(), {}) + 1e-12);
  }
}

TEST_CASE("NLopt and Ipopt agree to 1e-6 on (b), (c) and (d), and unit-rms optima are positive on the continuum",
          "[optimize][paper]") {
  for (auto [objective, n] : {std::pair{ObjectiveKind::g2, Normalisation::unit_rms},
                              std::pair{ObjectiveKind::gmax, Normalisation::unit_rms},
                              std::pair{ObjectiveKind::g2, Normalisation::unit_peak}}) {
    OptimizerOptions o = options(objective, n, 4);
    if (n == Normalisation::unit_peak) {
      o.algorithm = NloptAlgorithm::multistart;
      o.starts = 8;
    }
    const auto a = optimize_waveform(o);
    o.solver = SolverKind::ipopt;
    o.start_coefficients = a.b;  // Ipopt is local: (d) is non-convex, so it starts where multistart ended
    const auto b = optimize_waveform(o);
    INFO(to_string(objective) << " " << to_string(n) << ": " << a.summary.brief_report() << " | " << b.summary.brief_report());
    REQUIRE(a.optimal());
    REQUIRE(b.optimal());
    CHECK(a.objective == Approx(b.objective).epsilon(1e-6));
    const auto [gmax, qmin] = dense_scan(a.b);
    CHECK(qmin >= -1e-9);
    if (n == Normalisation::unit_peak) CHECK(gmax <= 1.0 + 1e-9);
  }
}

TEST_CASE("an exchange loop cut short is never reported as optimal", "[optimize]") {
  // One round cannot make the K = 16 unit-peak optimum feasible on the continuum; the final
  // projection would, so the result must say the loop did not finish.
  OptimizerOptions o = options(ObjectiveKind::gmax, Normalisation::unit_peak, 16);
  o.max_exchange_rounds = 1;
  const auto r = optimize_waveform(o);
  CHECK_FALSE(r.optimal());
  CHECK(r.summary.termination == Termination::max_iterations);
  CHECK_THAT(r.summary.message, Catch::Matchers::Contains("exchange loop"));
  // a very tight feasibility target still optimises (NLopt's own tolerance has a floor)
  o.max_exchange_rounds = 40;
  o.feasibility_tol = 1e-15;
  const auto t = optimize_waveform(o);
  CHECK(t.objective > 1.5);
}

TEST_CASE("MMA and COBYLA reach the unit-rms optima too", "[optimize]") {
  for (NloptAlgorithm alg : {NloptAlgorithm::mma, NloptAlgorithm::cobyla}) {
    OptimizerOptions o = options(ObjectiveKind::gmax, Normalisation::unit_rms, 3);
    o.algorithm = alg;
    const auto r = optimize_waveform(o);
    double s = 0.0;
    for (int j = 0; j < 3; ++j) s += 1.0 / ((2.0 * j + 1) * (2.0 * j + 1));
    INFO(r.summary.brief_report());
    REQUIRE(r.optimal());
    CHECK(r.objective == Approx(std::sqrt(2 * s)).epsilon(1e-6));
  }
}

TEST_CASE("a slew bound that rules the normalisation out is infeasible at every K, for the same reason", "[optimize]") {
  // Before, unit rms with slew_rate 0.5 ended "infeasible" at K = 4 and "max_iterations" at K = 8,
  // and unit peak with 0.1 "converged" on a waveform of peak 0.137.
  for (Normalisation n : {Normalisation::unit_peak, Normalisation::unit_rms}) {
    std::string reason;
    for (int K : {4, 8}) {
      OptimizerOptions o = options(ObjectiveKind::g2, n, K);
      o.constraints.slew_rate = n == Normalisation::unit_peak ? 0.1 : 0.5;
      const auto r = optimize_waveform(o);
      INFO(to_string(n) << " K = " << K << ": " << r.summary.message);
      CHECK(r.summary.termination == Termination::infeasible);
      CHECK(r.b.empty());
      CHECK_THAT(r.summary.message, Catch::Matchers::Contains("slew_rate"));
      if (K == 4) reason = r.summary.message;
      else CHECK(r.summary.message == reason);
    }
  }
}

TEST_CASE("a solve that ends on a point breaking the constraints is infeasible, not max_iterations", "[optimize]") {
  // K = 1 under unit rms: g = sqrt 2 sin t, slew sqrt 2 = 1.414 > 1.2; no point meets both, though
  // 1.2 passes the K-independent bound 2 sqrt(3)/pi = 1.103.
  OptimizerOptions o = options(ObjectiveKind::g2, Normalisation::unit_rms, 1);
  o.constraints.slew_rate = 1.2;
  const auto r = optimize_waveform(o);
  CHECK(r.summary.termination == Termination::infeasible);
  CHECK_THAT(r.summary.message, Catch::Matchers::Contains("not feasible") && Catch::Matchers::Contains("K = 1"));
}

TEST_CASE("the problem MMA stalled on: COBYLA solves it, MMA is refused with the reason", "[optimize][hard]") {
  // Unit-peak gmax at K = 8: NLopt's MMA ran for minutes without output (the issue); it is now
  // refused before any solve, and COBYLA, derivative-free, reaches SLSQP's optimum in bounded work.
  OptimizerOptions o = options(ObjectiveKind::gmax, Normalisation::unit_peak, 8);
  const auto reference = optimize_waveform(o);  // SLSQP
  REQUIRE(reference.optimal());
  o.algorithm = NloptAlgorithm::mma;
  try {
    (void)optimize_waveform(o);
    FAIL("MMA under unit peak must be refused");
  } catch (const InputError& e) {
    CHECK(e.key() == "algorithm");
    CHECK_THAT(std::string(e.what()), Catch::Matchers::Contains("unit-peak") && Catch::Matchers::Contains("cobyla"));
  }
  o.algorithm = NloptAlgorithm::cobyla;
  const auto c = optimize_waveform(o);
  INFO(c.summary.brief_report());
  REQUIRE(c.optimal());
  CHECK(c.objective == Approx(reference.objective).epsilon(1e-8));
  CHECK(c.summary.evaluations <= o.max_evaluations * o.max_exchange_rounds);  // bounded by the options
}

TEST_CASE("max_seconds ends a run with time_limit and its best point, for every solver", "[optimize]") {
  // Unit-peak gmax at K = 32 takes NLopt ~0.2 s and Ipopt seconds; a 2 ms budget cannot finish.
  for (SolverKind solver : {SolverKind::nlopt, SolverKind::ipopt}) {
    OptimizerOptions o = options(ObjectiveKind::gmax, Normalisation::unit_peak, 32, solver);
    o.max_seconds = 2e-3;
    const auto r = optimize_waveform(o);
    INFO(r.summary.brief_report());
    CHECK(r.summary.termination == Termination::time_limit);
    CHECK_FALSE(r.optimal());
    CHECK(r.b.size() == 32u);
    CHECK(std::isfinite(r.objective));
    CHECK(r.summary.seconds < 1.0);  // the budget, plus one solver iteration and the final check
  }
  // multistart counts its starts against the same budget
  OptimizerOptions m = options(ObjectiveKind::g2, Normalisation::unit_peak, 16);
  m.algorithm = NloptAlgorithm::multistart;
  m.starts = 10000;
  m.max_seconds = 0.05;
  const auto r = optimize_waveform(m);
  CHECK(r.summary.termination == Termination::time_limit);
  CHECK(r.summary.seconds < 2.0);
  OptimizerOptions bad;
  bad.max_seconds = 0.0;
  CHECK_THROWS_AS(bad.validate(), InputError);
}

namespace {
struct StopHere {};  // what the checkpoint below throws: not a std::exception, as an interrupt is not
struct CallCounter {
  int calls = 0, throw_at = 0;
};
void count_and_stop(const void* state) {
  auto* c = const_cast<CallCounter*>(static_cast<const CallCounter*>(state));
  if (++c->calls == c->throw_at) throw StopHere{};
}
}  // namespace

TEST_CASE("a checkpoint that throws inside a solver's callback ends the optimisation with that exception, for every solver",
          "[optimize][interrupt]") {
  // The first call is the exchange round's own; the second is the first objective evaluation,
  // inside NLopt's C code or Ipopt's iteration, where an exception must not cross the solver.
  const std::vector<std::pair<SolverKind, NloptAlgorithm>> solvers{
      {SolverKind::nlopt, NloptAlgorithm::slsqp}, {SolverKind::nlopt, NloptAlgorithm::multistart},
      {SolverKind::nlopt, NloptAlgorithm::cobyla}, {SolverKind::ipopt, NloptAlgorithm::slsqp}};
  for (const auto& [solver, algorithm] : solvers) {
    for (int throw_at : {1, 2, 5}) {
      INFO(to_string(solver) << " " << to_string(algorithm) << ", throw at call " << throw_at);
      OptimizerOptions o = options(ObjectiveKind::g2, Normalisation::unit_peak, 16, solver);
      o.algorithm = algorithm;
      CallCounter counter{0, throw_at};
      o.checkpoint = Checkpoint(&count_and_stop, &counter);
      CHECK_THROWS_AS(optimize_waveform(o), StopHere);
      CHECK(counter.calls == throw_at);  // nothing ran the checkpoint after it threw
    }
  }
  // Without a throw the checkpoint changes nothing: the same optimum as without it.
  OptimizerOptions o = options(ObjectiveKind::g2, Normalisation::unit_peak, 8);
  const auto plain = optimize_waveform(o);
  CallCounter never{0, -1};
  o.checkpoint = Checkpoint(&count_and_stop, &never);
  const auto watched = optimize_waveform(o);
  CHECK(never.calls >= 1);
  CHECK(watched.b == plain.b);
  CHECK(watched.summary.brief_report() == plain.summary.brief_report());
}

TEST_CASE("Ipopt's warm-started exchange rounds on a working set reach NLopt's optimum to 1e-9 (K = 16, 32)",
          "[optimize]") {
  // From round 2 Ipopt starts at the last round's primal-dual point and sees only the cuts near
  // activity (src/optimize/optimize.cpp, working_set), with the exact (zero) Hessian of the linear gmax;
  // the loop still checks every cut on the continuum. K = 32 is optimize_bench's study (a).
  for (int K : {16, 32}) {
    const auto a = optimize_waveform(options(ObjectiveKind::gmax, Normalisation::unit_peak, K));
    const auto b = optimize_waveform(options(ObjectiveKind::gmax, Normalisation::unit_peak, K, SolverKind::ipopt));
    INFO("K = " << K << ": " << a.summary.brief_report() << " | " << b.summary.brief_report());
    REQUIRE(a.optimal());
    REQUIRE(b.optimal());
    CHECK(b.summary.exchange_rounds > 2);  // the warm start and the working set were used
    CHECK(std::abs(a.objective - b.objective) <= 1e-9);
    const auto [gmax, qmin] = dense_scan(b.b);
    CHECK(gmax <= 1.0 + 1e-9);
    CHECK(qmin >= -1e-9);
  }
}
