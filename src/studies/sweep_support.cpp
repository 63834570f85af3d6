// What the D_T sweeps of [simulate] share: which runs make a sweep, averaging's unstable D_T
// interval next to it, and the bounded bisection of a flag between two grid points.
#include <algorithm>

#include "quench/studies/jobs.hpp"
#include "quench/averaging/stability.hpp"

namespace quench::studies {

std::vector<SweepRuns> sweep_runs(const SimulateSpec& spec, const std::vector<SimRun>& runs, bool with_undithered) {
  std::vector<SweepRuns> out;
  if (!spec.tangential) return out;
  for (double v0 : spec.v0)
    for (const auto& w : spec.tangential->waveforms) {
      SweepRuns s{v0, w, {}};
      for (std::size_t i = 0; i < runs.size(); ++i)
        if (runs[i].v0 == v0 && (runs[i].waveform == w || (with_undithered && runs[i].waveform.empty())))
          s.runs.push_back(i);
      if (s.runs.size() < 3) continue;
      std::stable_sort(s.runs.begin(), s.runs.end(), [&](std::size_t a, std::size_t b) { return runs[a].D_T < runs[b].D_T; });
      out.push_back(std::move(s));
    }
  return out;
}

std::vector<Interval> averaging_unstable_D_T(const Scene& scene, const FrictionLaw& law, const Waveform& waveform,
                                             double zeta, double v0, double R_T, double D_lo, double D_hi) {
  const StabilityProblem problem(law, waveform, SystemParams{zeta, scene.system.F}, scene.stability);
  std::vector<Interval> out;
  for (const auto& iv : problem.unstable_a_T(v0, D_lo / R_T, D_hi / R_T)) out.push_back({iv.lo * R_T, iv.hi * R_T});
  return out;
}

Interval bisect_flag(double lo, double hi, int flag_lo, double tol, const std::function<int(double)>& flag) {
  // bounded: 60 halvings take any bracket to the rounding of D_T (a tol below it would not stop)
  for (int it = 0; it < 60 && tol > 0.0 && hi - lo > tol; ++it) {
    const double mid = 0.5 * (lo + hi);
    const int f = flag(mid);
    if (f < 0) break;  // unknown here (no fit, no orbit): keep the bracket
    (f == flag_lo ? lo : hi) = mid;
  }
  return {lo, hi};
}

}  // namespace quench::studies
