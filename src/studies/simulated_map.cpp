#include "quench/studies/simulated_map.hpp"

#include <algorithm>

#include "quench/core/bytes.hpp"
#include "quench/core/error.hpp"

namespace quench {

namespace {
// The growth rate of steady sliding at (a_T, v0) with D_T = a_T R_T, started from averaging's
// slow equilibrium F μ̄(v0): one cell of a simulated map, one probe of a boundary search.
GrowthRate cell_growth_rate(const FrictionLaw& law, const Waveform& waveform, const SystemParams& system,
                            const EffectiveFriction& ef, double a, double v, const SimulatedMapOptions& o) {
  SimulationModel model;
  model.law = &law;
  model.zeta = system.zeta;
  model.F = system.F;
  model.v0 = v;
  model.tangential = TangentialDither{waveform, a * o.R_T, o.R_T};
  return estimate_growth_rate(model, system.F * ef.value(v), o.growth);
}
}  // namespace

GrowthRate simulated_growth_rate(const FrictionLaw& law, const Waveform& waveform, const SystemParams& system, double a_T,
                                 double v0, const SimulatedMapOptions& o) {
  system.validate();
  require_positive(o.R_T, "R_T");
  return cell_growth_rate(law, waveform, system, EffectiveFriction(law, waveform, a_T), a_T, v0, o);
}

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
  struct Cell {  // trivially copyable: its bytes are its encoding
    double averaging_rate, rate;
    char valid;
  };
  const auto encode = [](const Cell& c) { return ByteWriter().put(c).take(); };
  const auto decode = [](const std::string& b) {
    Cell c{};
    ByteReader(b).get(c);
    return c;
  };
  const std::vector<Cell> out = distributed_map<Cell>(
      cells,
      [&](std::size_t c) {
        const double a = m.a_T[c / nv], v = m.v0[c % nv];
        const EffectiveFriction ef(law, waveform, a);
        const GrowthRate g = cell_growth_rate(law, waveform, system, ef, a, v, o);
        return Cell{-0.5 * (2.0 * system.zeta + system.F * ef.slope(v)), g.fitted() ? g.rate : 0.0, g.fitted() ? char{1} : char{0}};
      },
      encode, decode, o.parallel, progress);
  for (const Cell& c : out) {
    m.averaging_rate.push_back(c.averaging_rate);
    m.rate.push_back(c.rate);
    m.valid.push_back(c.valid);
  }
  std::size_t valid = 0, agree = 0;
  for (std::size_t c = 0; c < cells; ++c) {
    if (!m.valid[c]) continue;
    ++valid;
    agree += (m.rate[c] > 0.0) == (m.averaging_rate[c] > 0.0) ? 1 : 0;
  }
  m.agreement = valid > 0 ? static_cast<double>(agree) / static_cast<double>(valid) : 0.0;
  return m;
}

std::vector<Interval> simulated_unstable_a_T(const FrictionLaw& law, const Waveform& waveform, const SystemParams& system,
                                            double v0, double a_lo, double a_hi, const SimulatedMapOptions& o,
                                            int scan_points, double a_tol, std::vector<double>* stopped) {
  system.validate();
  require(a_hi > a_lo && a_lo >= 0.0, "a_T_range", "needs 0 <= lo < hi");
  require(scan_points >= 2 && scan_points <= 10000, "scan_points", "must be in 2..10000");
  require_positive(a_tol, "a_tol");
  // flag bit 0: unstable; bit 1: the perturbation run stopped early (no rate)
  auto probe = [&](double a) {
    const EffectiveFriction ef(law, waveform, a);
    const GrowthRate g = cell_growth_rate(law, waveform, system, ef, a, v0, o);
    return static_cast<char>((g.fitted() && g.rate > 0.0 ? 1 : 0) | (g.run_termination != SimTermination::completed ? 2 : 0));
  };
  std::vector<double> a(static_cast<std::size_t>(scan_points));
  for (int i = 0; i < scan_points; ++i) a[static_cast<std::size_t>(i)] = a_lo + (a_hi - a_lo) * i / (scan_points - 1);
  auto flags = parallel_map<char>(a.size(), [&](std::size_t i) { return probe(a[i]); }, o.parallel);
  std::vector<double> stops;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (flags[i] & 2) stops.push_back(a[i]);
    flags[i] &= 1;
  }
  auto refine = [&](double lo, double hi, bool lo_state) {  // the switch point between two scan nodes
    for (int it = 0; it < 60 && hi - lo > a_tol; ++it) {
      const double mid = 0.5 * (lo + hi);
      const char f = probe(mid);
      if (f & 2) stops.push_back(mid);
      ((f & 1) == (lo_state ? 1 : 0) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  std::vector<Interval> out;
  double start = flags[0] ? a_lo : 0.0;
  for (std::size_t i = 1; i < a.size(); ++i) {
    if (flags[i] == flags[i - 1]) continue;
    const double x = refine(a[i - 1], a[i], flags[i - 1] != 0);
    if (flags[i]) start = x;
    else out.push_back({start, x});
  }
  if (flags.back()) out.push_back({start, a_hi});
  if (stopped) {
    std::sort(stops.begin(), stops.end());
    *stopped = std::move(stops);
  }
  return out;
}

}  // namespace quench
