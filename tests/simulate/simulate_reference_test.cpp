// simulate() at tight tolerance against the independent reference integrator (reference.hpp:
// Taylor series in long double, exact time, closed-form sticks), which shares none of its code.
#include <catch2/catch.hpp>

#include <algorithm>
#include <optional>
#include <cmath>
#include <vector>

#include "paper_params.hpp"
#include "sim_cases.hpp"
#include "tolerances.hpp"
#include "quench/simulate/reference.hpp"
#include "quench/simulate/simulate.hpp"

using namespace quench;

namespace {

IntegratorOptions tight() {  // the accuracy studies' reference settings (accuracy_systems.hpp)
  IntegratorOptions o;
  o.rel_tol = 1e-13;
  o.abs_tol = 1e-15;
  return o;
}

}  // namespace

TEST_CASE("a long run's time stays on its forcing through its sticks: Fig. 11 against the reference",
          "[simulate][time][reference]") {
  // The forcing's phase was once a running sum of its own, and the run's clock lost its
  // compensation at every stick end (set to an absolute double time): over this run's 615 sticks
  // the two drifted 1.6e-11 apart in time, and x' at t = 2000 was 1.4e-11 off at every tolerance.
  // Now the phase is computed from the clock, so only the integrator's error remains.
  for (IntegrationMethod method : {IntegrationMethod::dop853, IntegrationMethod::taylor}) {
    test::Events events;
    IntegratorOptions o = tight();
    o.method = method;
    const SimulationSummary q = simulate(test::fig11_model(), {}, 2000.0, o, &events);
    REQUIRE(q.termination == SimTermination::completed);
    const ReferenceRun exact = reference_simulate(test::fig11_model(), {}, 2000.0, ReferencePrecision::extended);
    REQUIRE(exact.termination == ReferenceTermination::completed);
    INFO(q.brief_report() << "\n" << exact.brief_report());
    CHECK(std::abs(q.final_state.x - exact.final_state.x) <= test::fig11_vs_reference_abs);
    CHECK(std::abs(q.final_state.y - exact.final_state.y) <= test::fig11_vs_reference_abs);
    REQUIRE(exact.events.size() == events.events.size());
    long double worst = 0;
    for (std::size_t i = 0; i < exact.events.size(); ++i) {
      REQUIRE(exact.events[i].kind == events.events[i].kind);
      const long double dt = (static_cast<long double>(events.events[i].t) - exact.events[i].t) - exact.events[i].t_lo;
      worst = std::max(worst, std::fabs(dt));
    }
    CHECK(worst <= test::fig11_event_vs_reference_abs);
  }
}

TEST_CASE("simulate at tight tolerance agrees with the reference on stick-slip runs of every built-in waveform",
          "[simulate][reference]") {
  SimulationModel m;
  m.law = &test::stribeck;
  m.v0 = 0.05;
  struct Case {
    const char* what;
    std::optional<TangentialDither> dither;
    double t_end;
  };
  const std::vector<Case> cases{
      {"undithered Stribeck cycle", std::nullopt, 400.0},
      {"square", TangentialDither{Waveform::square(), 0.4, 10.0}, 100.0},
      {"sine", TangentialDither{Waveform::sine(), 0.4, 10.0}, 60.0},
      {"triangle", TangentialDither{Waveform::triangle(), 0.4, 10.0}, 60.0},
  };
  for (const Case& c : cases) {
    m.tangential = c.dither;
    const SimulationSummary q = simulate(m, {}, c.t_end, tight());
    const ReferenceRun r = reference_simulate(m, {}, c.t_end, ReferencePrecision::extended);
    INFO(c.what << "\n" << q.brief_report() << "\n" << r.brief_report());
    REQUIRE(q.termination == SimTermination::completed);
    REQUIRE(r.termination == ReferenceTermination::completed);
    CHECK(q.stick_events == r.stick_events);
    CHECK(q.reversal_events == r.reversal_events);
    CHECK(std::abs(q.final_state.x - r.final_state.x) <= test::short_run_vs_reference_abs);
    CHECK(std::abs(q.final_state.y - r.final_state.y) <= test::short_run_vs_reference_abs);
  }
}
