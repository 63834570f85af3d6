#pragma once
// The paper's systems the integrator and verifier accuracy studies share (docs/model.md section 1:
// ζ = 0.005, F = 1, μ_s = 0.4, μ_m = 0.29, v_m = 0.2), their reference integrator settings and
// the number format of their notes.
#include <string>

#include "quench/model/friction.hpp"
#include "quench/simulate/simulate.hpp"
#include "quench/averaging/stability.hpp"
#include "quench/studies/accuracy_common.hpp"

namespace quench::studies::accuracy {

/// A number in the studies' notes: two significant digits.
inline std::string sci(double x) { return short_number(x, 2); }

inline const SystemParams kSystem{0.005, 1.0};
inline const DecreasingLaw& decreasing_law() {
  static const DecreasingLaw law(0.4, 0.29, 0.2);
  return law;
}
inline const StribeckLaw& stribeck_law() {
  static const StribeckLaw law(0.4, 0.29, 0.2);
  return law;
}

/// Fig. 11's system (R_T = 10): decreasing law, v0 = 1, triangle dither of amplitude D_T.
constexpr double kFig11DT = 8.0, kFig11RT = 10.0;
inline SimulationModel fig11_model(double D_T = kFig11DT) {
  SimulationModel m;
  m.law = &decreasing_law();
  m.zeta = kSystem.zeta;
  m.F = kSystem.F;
  m.v0 = 1.0;
  m.tangential = TangentialDither{Waveform::triangle(), D_T, kFig11RT};
  return m;
}

/// The reference: DOP853 at tolerances 1000× below the default's (within 30× of rounding).
constexpr double kRefRelTol = 1e-13, kRefAbsTol = 1e-15, kRefEventTol = 1e-15;
inline IntegratorOptions reference_options(IntegrationMethod method = IntegrationMethod::dop853) {
  IntegratorOptions o;
  o.method = method;
  o.rel_tol = kRefRelTol;
  o.abs_tol = kRefAbsTol;
  o.event_tol = kRefEventTol;
  return o;
}
/// rel_tol with abs_tol in the default's ratio to it (the knob moves both).
inline IntegratorOptions at_rel_tol(IntegrationMethod method, double rel_tol) {
  const IntegratorOptions defaults;
  IntegratorOptions o;
  o.method = method;
  o.rel_tol = rel_tol;
  o.abs_tol = rel_tol * (defaults.abs_tol / defaults.rel_tol);
  return o;
}

}  // namespace quench::studies::accuracy
