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

struct Events : SimObserver {
  std::vector<SimEvent> events;
  void on_event(const SimEvent& e) override { events.push_back(e); }
};

IntegratorOptions tight() {  // the accuracy studies' reference settings (accuracy_systems.hpp)
  IntegratorOptions o;
  o.rel_tol = 1e-13;
  o.abs_tol = 1e-15;
  return o;
}

SimulationModel fig11() { return test::fig11_model(8.0); }  // triangle dither D_T = 8 at R_T = 10

}  // namespace

TEST_CASE("a long run's time stays on its forcing through its sticks: Fig. 11 against the reference (issue 22)",
          "[simulate][time][reference]") {
  // A stick's end was found on a plain double sum of the forcing's pieces and then set as the run's
  // time, dropping the compensation RunTime carries: the rounding of each stick's start and end
  // times to double was lost, 615 times on this run, and the time drifted off the forcing's phase by
  // 4.9e-12 at t = 2000 (x' off by 1.4e-11, the same for DOP853 and DOPRI5 at any tolerance).
  Events events;
  const SimulationSummary q = simulate(fig11(), {}, 2000.0, tight(), &events);
  REQUIRE(q.termination == SimTermination::completed);
  const ReferenceRun exact = reference_simulate(fig11(), {}, 2000.0, ReferencePrecision::extended);
  REQUIRE(exact.termination == ReferenceTermination::completed);
  INFO(q.brief_report() << "\n" << exact.brief_report());
  // the exact model: quench's forcing runs 3.9e-17 fast (its phase is reduced modulo 2·fl(π)),
  // 7.8e-14 in time at t = 2000, 2.2e-13 in x'; the bound is that plus the integrator's error
  CHECK(std::abs(q.final_state.x - exact.final_state.x) <= test::fig11_vs_reference_abs);
  CHECK(std::abs(q.final_state.y - exact.final_state.y) <= test::fig11_vs_reference_abs);

  // every event against the reference with quench's own forcing period: the run's time only
  ReferenceOptions same_pi;
  same_pi.forcing_pi_as_double = true;
  const ReferenceRun ref = reference_simulate(fig11(), {}, 2000.0, ReferencePrecision::extended, same_pi);
  REQUIRE(ref.events.size() == events.events.size());
  long double worst = 0;
  for (std::size_t i = 0; i < ref.events.size(); ++i) {
    REQUIRE(ref.events[i].kind == events.events[i].kind);
    const long double dt = (static_cast<long double>(events.events[i].t) - ref.events[i].t) - ref.events[i].t_lo;
    worst = std::max(worst, std::fabs(dt));
  }
  CHECK(worst <= test::fig11_event_vs_reference_abs);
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
