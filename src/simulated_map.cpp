#include "quench/simulated_map.hpp"

#include "quench/error.hpp"

namespace quench {

SimulatedMap simulated_stability_map(const FrictionLaw& law, const Waveform& waveform, const SystemParams& system,
                                     const Window& window, int n_a, int n_v, const SimulatedMapOptions& o,
                                     const ProgressCallback& progress) {
  system.validate();
  window.validate();
  require(n_a >= 1 && n_v >= 1 && n_a <= 4000 && n_v <= 4000, "cells", "must be in 1..4000");
  require_positive(o.R_T, "R_T");
  SimulatedMap m;
  m.a_T = cell_centres(window.a_lo, window.a_hi, n_a);
  m.v0 = cell_centres(window.v_lo, window.v_hi, n_v);
  const std::size_t nv = m.v0.size(), cells = m.a_T.size() * nv;
  m.rate.assign(cells, 0.0);
  m.averaging_rate.assign(cells, 0.0);
  m.valid.assign(cells, 0);
  parallel_for(
      cells,
      [&](std::size_t c) {
        const double a = m.a_T[c / nv], v = m.v0[c % nv];
        const EffectiveFriction ef(law, waveform, a);
        m.averaging_rate[c] = -0.5 * (2.0 * system.zeta + system.F * ef.slope(v));
        SimulationModel model;
        model.law = &law;
        model.zeta = system.zeta;
        model.F = system.F;
        model.v0 = v;
        model.tangential = TangentialDither{waveform, a * o.R_T, o.R_T};
        const GrowthRate g = estimate_growth_rate(model, system.F * ef.value(v), o.growth);
        m.rate[c] = g.valid ? g.rate : 0.0;
        m.valid[c] = g.valid ? 1 : 0;
      },
      o.parallel, progress);
  std::size_t valid = 0, agree = 0;
  for (std::size_t c = 0; c < cells; ++c) {
    if (!m.valid[c]) continue;
    ++valid;
    agree += (m.rate[c] > 0.0) == (m.averaging_rate[c] > 0.0) ? 1 : 0;
  }
  m.agreement = valid > 0 ? static_cast<double>(agree) / static_cast<double>(valid) : 0.0;
  return m;
}

}  // namespace quench
