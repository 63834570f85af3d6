#pragma once
// Simulation set-ups that several integrator tests share: the pure-slip case with a closed-form
// reference, and the Fig. 11 system.
#include <vector>

#include <Eigen/Dense>

#include "quench/simulate/simulate.hpp"
#include "paper_params.hpp"
#include "quench/model/waveform.hpp"
#include "test_laws.hpp"

namespace quench::test {

/// Every event of a run, in order.
struct Events : SimObserver {
  std::vector<SimEvent> events;
  void on_event(const SimEvent& e) override { events.push_back(e); }
};

/// LinearLaw(0.3, 0.05), ζ = 0.02, belt speed 5, from z0 = (0.1, −0.2) in positive slip: the slip
/// velocity stays near 5, far from sticking, so the motion solves the linear ODE
/// z' = A z + b of linear_slip_solution.
struct LinearSlipCase {
  static constexpr double mu0 = 0.3, c = 0.05;
  LinearLaw law{mu0, c};
  Eigen::Vector2d z0{0.1, -0.2};

  SimulationModel model() const {
    SimulationModel m;
    m.law = &law;
    m.zeta = 0.02;
    m.v0 = 5.0;
    return m;
  }
  SimState start() const { return {0.0, z0(0), z0(1), Phase::slip_positive}; }
  /// The exact undithered state at time t.
  Eigen::Vector2d exact(double t) const {
    const SimulationModel m = model();
    return linear_slip_solution(m.zeta, m.F, mu0, c, m.v0, z0, t);
  }
};

/// The Fig. 11 system: the paper's decreasing law, ζ = 0.005, belt speed 1, a dither of
/// amplitude D_T at R_T = 10 (the triangle unless `wave` says otherwise; D_T = 8 is the figure's).
inline SimulationModel fig11_model(double D_T = 8.0, const Waveform& wave = Waveform::triangle()) {
  SimulationModel m;
  m.law = &decreasing;
  m.zeta = 0.005;
  m.v0 = 1.0;
  m.tangential = TangentialDither{wave, D_T, 10.0};
  return m;
}

/// Integrator options at a step tolerance pair, every other option at its default.
inline IntegratorOptions at_tolerances(double rel_tol, double abs_tol) {
  IntegratorOptions o;
  o.rel_tol = rel_tol;
  o.abs_tol = abs_tol;
  return o;
}

/// Records the end time of every segment the integrator reports.
struct SegmentEnds : SimObserver {
  std::vector<double> ends;
  void on_segment(const SimSegment& s) override { ends.push_back(s.t1); }
};

}  // namespace quench::test
