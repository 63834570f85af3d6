// The independent reference integrator (reference.hpp): closed forms it must reproduce, its
// agreement with itself between long double and __float128 on the runs the accuracy studies and
// the bench use, and what it refuses. Expected values are derived here, by hand, from the model's
// equations (docs/model.md, equation (1)); none comes from a run of quench.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "paper_params.hpp"
#include "sim_cases.hpp"
#include "test_laws.hpp"
#include "tolerances.hpp"
#include "quench/simulate/reference.hpp"

using namespace quench;

namespace {

constexpr long double kPi = 3.141592653589793238462643383279502884L;

/// The event's time in long double (the reference reports it as a double-double).
long double time_of(const ReferenceEvent& e) { return static_cast<long double>(e.t) + e.t_lo; }

/// Constant friction μ₊ = μ_s: the decreasing law with μ_m = μ_s (the exponential's weight is 0).
const DecreasingLaw constant_friction(0.4, 0.4, 0.2);

/// Undamped, constant friction, a belt so fast (v0 = 50) that the mass slips forward throughout:
/// x'' + x = F μ_s + D g(R t), a linear equation with closed-form solutions.
SimulationModel undamped_slip(const Waveform& w, double D, double R) {
  SimulationModel m;
  m.law = &constant_friction;
  m.zeta = 0.0;
  m.v0 = 50.0;
  m.tangential = TangentialDither{w, D, R};
  return m;
}
SimulationModel stribeck_cycle() {  // Fig. 10: Stribeck law, undithered, v0 = 0.05 (accuracy_systems.hpp)
  SimulationModel m;
  m.law = &test::stribeck;
  m.v0 = 0.05;
  return m;
}

void check_agreement(const ReferenceAgreement& a) {
  INFO(a.extended.brief_report());
  INFO(a.quad.brief_report());
  REQUIRE(a.extended.termination == ReferenceTermination::completed);
  REQUIRE(a.quad.termination == ReferenceTermination::completed);
  REQUIRE(a.events_match);
  CHECK(a.final_x <= test::reference_self_abs);
  CHECK(a.final_y <= test::reference_self_abs);
  CHECK(a.event_t <= test::reference_self_abs);
}

/// Both precisions' final states against a closed form (x, x') at t_end, and no event on the way.
void check_closed_form(const SimulationModel& m, const SimState& start, double t_end, long double x, long double y) {
  for (ReferencePrecision p : {ReferencePrecision::extended, ReferencePrecision::quad}) {
    const ReferenceRun r = reference_simulate(m, start, t_end, p);
    INFO(r.brief_report());
    REQUIRE(r.termination == ReferenceTermination::completed);
    REQUIRE(r.events.empty());
    CHECK(r.final_state.t == t_end);
    CHECK(std::fabs(r.final_state.x - x) <= test::reference_closed_form_abs * std::max(1.0L, std::fabs(x)));
    CHECK(std::fabs(r.final_state.y - y) <= test::reference_closed_form_abs * std::max(1.0L, std::fabs(y)));
  }
}

}  // namespace

TEST_CASE("reference: damped slip under constant friction is the closed-form decaying oscillation",
          "[simulate][reference]") {
  // x'' + 2ζx' + x = F μ_s in positive slip (v0 = 10 far above |x'| ≤ 0.4): x = c + e^{−ζt}(A cos ωt
  // + B sin ωt), c = F μ_s, ω = √(1 − ζ²); x(0) = x'(0) = 0 give A = −c, B = −ζc/ω, and then
  // x' = e^{−ζt} (−ζB − ωA) sin ωt.
  SimulationModel m;
  m.law = &constant_friction;
  m.v0 = 10.0;
  const long double zeta = m.zeta, c = static_cast<long double>(0.4) * m.F, w = std::sqrt(1.0L - zeta * zeta), t = 50.0L;
  const long double A = -c, B = -zeta * c / w, decay = std::exp(-zeta * t);
  const long double x = c + decay * (A * std::cos(w * t) + B * std::sin(w * t));
  const long double y = decay * (-zeta * B - w * A) * std::sin(w * t);
  check_closed_form(m, {}, 50.0, x, y);
}

TEST_CASE("reference: undamped slip under a triangle dither is the closed form with a kick at every kink",
          "[simulate][reference]") {
  // x'' + x = c + D g(Rt), c = F μ_s, ζ = 0, positive slip throughout (v0 = 50). Between kinks g is
  // linear, so x_p = c + D g(Rt) solves it there (x_p'' = 0); x_p' = D R g' jumps by D R Δg' at a
  // kink, so the homogeneous part takes the opposite kick: x_h = A cos t + B sin t + Σ_i J_i
  // sin(t − t_i), J_i = −D R Δg'_i. The kinks are t_i = (2i + 1)π/(2R); Δg' = −4/π at the peaks
  // (even i), +4/π at the troughs (odd i). x(0) = x'(0) = 0: A = −c, B = −2DR/π.
  const double D = 1.0, R = 10.0, t_end = 20.0;
  const SimulationModel m = undamped_slip(Waveform::triangle(), D, R);
  const long double c = static_cast<long double>(0.4), t = t_end;  // F μ_s, μ_s the double 0.4
  const auto g = [&](long double s, long double& value, long double& slope) {  // the unit triangle (7)–(9)
    const long double p = s - 2 * kPi * std::floor(s / (2 * kPi));
    if (p <= kPi / 2) value = 2 * p / kPi, slope = 2 / kPi;
    else if (p <= 3 * kPi / 2) value = 2 - 2 * p / kPi, slope = -2 / kPi;
    else value = -4 + 2 * p / kPi, slope = 2 / kPi;
  };
  long double gv = 0, gs = 0;
  g(R * t, gv, gs);
  long double x = c + D * gv - c * std::cos(t) - 2 * D * R / kPi * std::sin(t);
  long double y = D * R * gs + c * std::sin(t) - 2 * D * R / kPi * std::cos(t);
  int kinks = 0;
  for (int i = 0;; ++i) {
    const long double ti = (2 * i + 1) * kPi / (2 * R);
    if (ti >= t) break;
    const long double J = (i % 2 == 0 ? 4 : -4) * D * R / kPi;
    x += J * std::sin(t - ti);
    y += J * std::cos(t - ti);
    ++kinks;
  }
  REQUIRE(kinks == 64);
  check_closed_form(m, {}, t_end, x, y);
}

TEST_CASE("reference: undamped slip under sine and Fourier dithers is the closed-form forced oscillation",
          "[simulate][reference]") {
  // x'' + x = c + D Σ b_k sin(ω_k t), ω_k = k R: x = c + Σ D b_k sin(ω_k t)/(1 − ω_k²) + A cos t +
  // B sin t with A = −c and B = −Σ D b_k ω_k/(1 − ω_k²) (x(0) = x'(0) = 0).
  const double D = 2.0, R = 10.0, t_end = 20.0;
  const std::vector<std::vector<double>> cases{{1.0}, {1.0, 0.3}};
  for (const auto& b : cases) {
    const SimulationModel m = undamped_slip(b.size() == 1 ? Waveform::sine() : Waveform::fourier(b), D, R);
    const long double c = static_cast<long double>(0.4), t = t_end;  // F μ_s, μ_s the double 0.4
    long double x = c - c * std::cos(t), y = c * std::sin(t);
    for (std::size_t k = 0; k < b.size(); ++k) {
      const long double w = (2 * k + 1) * static_cast<long double>(R), amp = D * b[k] / (1 - w * w);
      x += amp * (std::sin(w * t) - w * std::sin(t));
      y += amp * w * (std::cos(w * t) - std::cos(t));
    }
    check_closed_form(m, {}, t_end, x, y);
  }
}

TEST_CASE("reference: stick phases end where the closed-form required force leaves the static band",
          "[simulate][reference]") {
  // From belt speed (x'(0) = v0) with |f_req(0)| ≤ μ_s F the mass sticks: x = x0 + v0 t, and it
  // unsticks at the first t with |f_req| = μ_s F, f_req = 2ζ v0 + x − D g(R t).
  const double v0 = 0.05, zeta = 0.005;  // μ_s = 0.4, F = 1
  SimulationModel m;
  m.law = &test::decreasing;
  m.v0 = v0;
  struct Case {
    const char* what;
    std::optional<TangentialDither> dither;
    double x0;
    long double t_unstick;
  };
  // the model's parameters are doubles: the closed forms take them as they are (0.4 ≠ 0.4L)
  const long double lz = zeta, lv = v0, lmu = 0.4;
  const std::vector<Case> cases{
      // undithered: x reaches μ_s F − 2ζ v0 at t = (μ_s F − 2ζ v0 − x0)/v0
      {"undithered", std::nullopt, 0.0, (lmu - 2 * lz * lv) / lv},
      // square D = 0.38, x0 = 0.02: f_req = 0.0205 + v0 t − 0.38 ∈ [−0.36, −0.34] on (0, π/R); the
      // jump of g to −1 at t = π/R throws it to +0.416 > μ_s: the unstick is the break itself
      {"square jump", TangentialDither{Waveform::square(), 0.38, 10.0}, 0.02, kPi / 10},
      // triangle D = 1, R = 10: on [0, π/20] f_req = 2ζv0 + (v0 − 2DR/π) t falls to −μ_s at
      // t = (μ_s + 2ζ v0)/(2DR/π − v0) = 0.0634
      {"triangle crossing", TangentialDither{Waveform::triangle(), 1.0, 10.0}, 0.0,
       (lmu + 2 * lz * lv) / (20 / kPi - lv)},
  };
  for (const Case& c : cases) {
    m.tangential = c.dither;
    for (ReferencePrecision p : {ReferencePrecision::extended, ReferencePrecision::quad}) {
      INFO(c.what << ", " << to_string(p));
      const ReferenceRun r = reference_simulate(m, {0.0, c.x0, v0, Phase::stick}, 1.0 + static_cast<double>(c.t_unstick), p);
      REQUIRE(r.termination == ReferenceTermination::completed);
      REQUIRE(!r.events.empty());
      CHECK(r.events[0].kind == SimEventKind::unstick);
      CHECK(std::fabs(time_of(r.events[0]) - c.t_unstick) <= test::reference_stick_abs);
      CHECK(std::fabs(r.events[0].x - (c.x0 + lv * c.t_unstick)) <= test::reference_stick_abs);
      CHECK(r.events[0].y == v0);
    }
  }
}

TEST_CASE("reference: long double and __float128 agree on the Fig. 11 run to t = 2000", "[simulate][reference]") {
  const ReferenceAgreement a = reference_self_agreement(test::fig11_model(), {}, 2000.0);
  check_agreement(a);
  CHECK(a.quad.stick_events > 500);
  CHECK(a.quad.reversal_events > 500);
  CHECK(a.quad.final_state.t == 2000.0);
}

TEST_CASE("reference: long double and __float128 agree on the undithered Stribeck stick-slip cycle, whose sticks "
          "are closed forms",
          "[simulate][reference]") {
  const SimulationModel m = stribeck_cycle();
  const ReferenceAgreement a = reference_self_agreement(m, {}, 400.0);
  check_agreement(a);
  CHECK(a.quad.stick_events > 40);
  // every unstick at x = μ_s F − 2ζ v0 (f_req = 2ζ v0 + x reaches μ_s F), after a stick of
  // (μ_s F − 2ζ v0 − x_stick)/v0
  const long double x_u = static_cast<long double>(0.4) - 2 * static_cast<long double>(0.005) * static_cast<long double>(0.05);
  const auto& ev = a.quad.events;
  int checked = 0;
  for (std::size_t i = 1; i < ev.size(); ++i) {
    if (ev[i].kind != SimEventKind::unstick) continue;
    REQUIRE(ev[i - 1].kind == SimEventKind::stick);
    CHECK(std::fabs(ev[i].x - x_u) <= test::reference_stick_abs);
    // the stick's x is reported rounded to double (≤ 1.4e-17 at x ≈ 0.16), which /v0 makes 2.8e-16
    const long double duration = (x_u - ev[i - 1].x) / static_cast<long double>(0.05);
    CHECK(std::fabs(time_of(ev[i]) - time_of(ev[i - 1]) - duration) <= test::reference_stick_abs + 2.8e-16L);
    ++checked;
  }
  CHECK(checked > 40);
}

TEST_CASE("reference: long double and __float128 agree on a square-wave run that sticks and slips",
          "[simulate][reference]") {
  // The paper's square-wave point of section 5 (Stribeck, v0 = 0.05, D_T = 0.4, R_T = 10): the
  // dither's forced velocity swings by about D_T (π/R_T)/2 = 0.063 either way, more than the belt
  // speed, so the slip velocity returns to zero every period, and there |f_req| is inside the
  // static band: a stick every period, and an unstick at the next jump or crossing.
  SimulationModel m = stribeck_cycle();
  m.tangential = TangentialDither{Waveform::square(), 0.4, 10.0};
  const ReferenceAgreement a = reference_self_agreement(m, {}, 100.0);
  check_agreement(a);
  CHECK(a.quad.stick_events > 100);
  CHECK(a.quad.unstick_events > 100);
}

TEST_CASE("reference: long double and __float128 agree on sine and Fourier runs (the stick end by root isolation)",
          "[simulate][reference]") {
  SimulationModel m = stribeck_cycle();
  for (const Waveform& w : {Waveform::sine(), Waveform::fourier({1.0, 0.2})}) {
    m.tangential = TangentialDither{w, 0.4, 10.0};
    const ReferenceAgreement a = reference_self_agreement(m, {}, 60.0);
    check_agreement(a);
    CHECK(a.quad.stick_events > 20);
  }
}

TEST_CASE("reference: a run restarted from its own state at t1 goes on as the whole run", "[simulate][reference]") {
  // a start t0 ≠ 0 is placed on the forcing's pieces by k = floor(t0/Δ): the restarted run must
  // see the same forcing, in slip (t1 = 100.3) and in a stick (a stick's start)
  const ReferenceRun whole = reference_simulate(test::fig11_model(), {}, 200.0, ReferencePrecision::extended);
  const ReferenceRun first = reference_simulate(test::fig11_model(), {}, 100.3, ReferencePrecision::extended);
  REQUIRE(first.final_state.phase != Phase::stick);
  const ReferenceRun rest = reference_simulate(test::fig11_model(), first.final_state, 200.0, ReferencePrecision::extended);
  // the restart starts from the state rounded to double: 1e-16, which the motion does not grow
  CHECK(std::abs(rest.final_state.x - whole.final_state.x) <= 1e-15);
  CHECK(std::abs(rest.final_state.y - whole.final_state.y) <= 1e-15);
  CHECK(first.events.size() + rest.events.size() == whole.events.size());
  // from a stick's start: the mass at belt speed with f_req inside the band sticks there too
  const auto last_stick = std::find_if(first.events.rbegin(), first.events.rend(),
                                       [](const ReferenceEvent& e) { return e.kind == SimEventKind::stick; });
  REQUIRE(last_stick != first.events.rend());
  const ReferenceEvent& stick = *last_stick;
  const ReferenceRun from_stick =
      reference_simulate(test::fig11_model(), {stick.t, stick.x, stick.y, Phase::stick}, 200.0, ReferencePrecision::extended);
  REQUIRE(!from_stick.events.empty());
  CHECK(from_stick.events[0].kind == SimEventKind::unstick);
  CHECK(std::abs(from_stick.final_state.x - whole.final_state.x) <= 1e-15);
  CHECK(std::abs(from_stick.final_state.y - whole.final_state.y) <= 1e-15);
}

TEST_CASE("reference: refuses what it does not integrate", "[simulate][reference]") {
  SimulationModel m = test::fig11_model();
  const test::LinearLaw linear(0.3, 0.05);
  m.law = &linear;
  CHECK_THROWS_AS(reference_simulate(m, {}, 1.0), InputError);  // not a built-in law
  m = test::fig11_model();
  m.normal = NormalDither{Waveform::sine(), 0.2, 10.0};
  CHECK_THROWS_AS(reference_simulate(m, {}, 1.0), InputError);  // normal dither
  m = test::fig11_model();
  m.tangential->waveform = Waveform::sampled({0.0, 1.0, 0.0});
  CHECK_THROWS_AS(reference_simulate(m, {}, 1.0), InputError);  // a sampled waveform
  m = test::fig11_model();
  ReferenceOptions o;
  o.order = 5;
  CHECK_THROWS_AS(reference_simulate(m, {}, 1.0, ReferencePrecision::extended, o), InputError);
  CHECK_THROWS_AS(reference_simulate(m, {}, -1.0), InputError);  // before the start
}

TEST_CASE("reference: a run cut by its step bound says so", "[simulate][reference]") {
  ReferenceOptions o;
  o.max_steps = 10;
  const ReferenceRun r = reference_simulate(test::fig11_model(), {}, 100.0, ReferencePrecision::extended, o);
  CHECK(r.termination == ReferenceTermination::max_steps);
  CHECK(r.message.find("step bound 10") != std::string::npos);
  CHECK(r.brief_report().rfind("reference (extended, order 28): max_steps", 0) == 0);
  const ReferenceRun done = reference_simulate(test::fig11_model(), {}, 1.0, ReferencePrecision::quad);
  CHECK(done.brief_report().find("completed — reached t = 1;") != std::string::npos);
}
