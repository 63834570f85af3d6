// The periodic orbit at finite R_T and the edge functions φ of finite_rt_orbit.hpp.
#include "finite_rt_orbit.hpp"

#include <algorithm>
#include <cmath>

#include "quench/averaging/averaging.hpp"
#include "quench/core/error.hpp"
#include "quench/core/quadrature.hpp"

namespace quench::detail {

namespace {

SimulationModel model_at(const FiniteRtContext& c, const Waveform& w, double v0, double D_T) {
  SimulationModel m;
  m.law = c.law;
  m.zeta = c.system.zeta;
  m.F = c.system.F;
  m.v0 = v0;
  m.tangential = TangentialDither{w, D_T, c.R_T};
  return m;
}

// The least slip speed on each step, refined on the step's dense output: the samples alone would
// move with the step boundaries and make φ jagged under a parameter change.
class LeastSlip final : public SimObserver {
 public:
  explicit LeastSlip(double v0) : v0_(v0) {}
  void on_segment(const SimSegment& s) override {
    if (s.phase == Phase::stick || !(s.t1 > s.t0)) {
      least_ = 0.0;
      return;
    }
    const auto slip = [&](double t) {
      double x = 0.0, y = 0.0;
      s.at(t, x, y);
      return std::abs(v0_ - y);
    };
    least_ = std::min(least_, find_extremum(slip, s.t0, s.t1, false, 9).value);
  }
  double least() const { return least_; }

 private:
  double v0_;
  double least_ = HUGE_VAL;
};

FloquetResult failed(const std::string& why) {
  FloquetResult r;
  r.termination = FloquetTermination::integration_failed;
  r.message = why;
  return r;
}

}  // namespace

FloquetResult solve_orbit(const FiniteRtContext& c, const Waveform& w, double v0, double D_T, const OrbitStart& start) {
  try {
    const SimulationModel model = model_at(c, w, v0, D_T);
    if (start) {
      FloquetResult r = floquet_stability(model, 0.0, c.floquet, start);
      if (r.converged()) return r;
    }
    const double slow = c.system.F * EffectiveFriction(*c.law, w, D_T / c.R_T).value(v0);
    return floquet_stability(model, slow, c.floquet);
  } catch (const InputError& e) {
    return failed(e.what());
  }
}

std::optional<double> least_slip(const FiniteRtContext& c, const Waveform& w, double v0, double D_T,
                                 const FloquetResult& orbit) {
  LeastSlip observer(v0);
  const MapStep step = stroboscopic_map(model_at(c, w, v0, D_T), orbit.t0, orbit.orbit, c.floquet.integrator, &observer);
  if (step.summary.termination != SimTermination::completed) return std::nullopt;
  return observer.least();
}

std::optional<double> edge_function(const FiniteRtContext& c, const FiniteRtEdge& edge, const Waveform& w, double v0,
                                    double D_T, const FloquetResult& near) {
  const FloquetResult r = solve_orbit(c, w, v0, D_T, near.orbit);
  if (!r.converged()) return std::nullopt;
  if (edge.kind == FiniteRtEdge::Kind::stability) {
    if (edge.branch && r.kind != *edge.branch) return std::nullopt;
    return r.spectral_radius - 1.0;
  }
  if (r.kind != OrbitKind::sliding) return std::nullopt;
  return least_slip(c, w, v0, D_T, r);
}

}  // namespace quench::detail
