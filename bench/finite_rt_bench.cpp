// One finite-R_T design (the studies layer's design_at_finite_rt) at K = 8 on the Fig. 10 system
// (Stribeck law, belt speeds 0.02 … 0.17 as problems/finite_rt_stribeck.toml, unit peak), with the
// time split into the local solves, the orbit scans, the edges (Brent and grazing), the
// gradients and the candidates' checks; beside it, as the baseline run in this process, the
// averaging optimisation of the same objective and K (the design's first start).
//   build/bench/finite_rt_bench [R_T = 5] [K = 8]
// Exits 1 when the design takes longer than a minute or does not converge.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "quench/core/gsl_errors.hpp"
#include "quench/studies/finite_rt_design.hpp"

using namespace quench;

namespace {

studies::FiniteRtDesignOptions stribeck_design(const FrictionLaw& law) {
  studies::FiniteRtDesignOptions o;
  o.evaluator.law = &law;
  o.evaluator.system = {0.005, 1.0};
  o.evaluator.belt_speeds = {0.02, 0.07, 0.12, 0.17};
  o.a_T_max = 0.5;
  o.random_starts = 1;
  o.verify_t_end = 300.0;
  o.optimizer.constraints.normalisation = Normalisation::unit_peak;
  return o;
}

/// The averaging optimum of the same objective, K and belt speeds: what the design starts from.
double averaging_seconds(const studies::FiniteRtDesignOptions& d, int K) {
  ObjectiveContext c;
  c.law = d.evaluator.law;
  c.system = d.evaluator.system;
  c.belt_speeds = d.evaluator.belt_speeds;
  c.a_T_max = d.a_T_max;
  OptimizerOptions o = d.optimizer;
  o.harmonics = K;
  o.objective = d.objective;
  return optimize_waveform(o, c).summary.seconds;
}

}  // namespace

int main(int argc, char** argv) {
  quench::use_gsl_status_codes();
  const double R_T = argc > 1 ? std::atof(argv[1]) : 5.0;
  const int K = argc > 2 ? std::atoi(argv[2]) : 8;
  const auto law = make_friction_law("stribeck", {{"mu_s", 0.4}, {"mu_m", 0.29}, {"v_m", 0.2}});
  const studies::FiniteRtDesignOptions options = stribeck_design(*law);
  const double baseline = averaging_seconds(options, K);
  const studies::FiniteRtDesign d = studies::design_at_finite_rt(options, R_T, K, studies::RunContext{});
  const FiniteRtWork& w = d.work;
  std::printf("finite-R_T design, Stribeck law, 4 belt speeds, unit peak, R_T = %g, K = %d, %d local solves (%d converged)\n",
              R_T, K, d.starts, d.starts_converged);
  std::printf("  required strength %.6f (%s); averaging's optimum there %.6f\n", d.optimum.objective,
              std::string(to_string(d.optimum.summary.termination)).c_str(),
              d.candidates.size() > 1 ? d.candidates[1].objective : 0.0);
  std::printf("  %-44s %9.2f s\n", "total (wall)", d.seconds);
  std::printf("  %-44s %9.2f s\n", "local solves, objective excluded", d.optimizer_seconds - d.objective_seconds);
  std::printf("  %-44s %9.2f s\n", "orbit scans (summed over belt speeds)", w.scan_seconds);
  std::printf("  %-44s %9.2f s\n", "edges: Brent and grazing (summed)", w.edge_seconds);
  std::printf("  %-44s %9.2f s\n", "gradients (implicit function theorem)", w.gradient_seconds);
  std::printf("  %-44s %9.2f s\n", "candidates scored and checked", d.verify_seconds);
  std::printf("  %ld evaluations, %ld gradients, %ld orbit solves (%.0f us each, summed)\n", w.evaluations, w.gradients,
              w.orbit_solves, 1e6 * (w.scan_seconds + w.edge_seconds) / static_cast<double>(std::max(1L, w.orbit_solves)));
  std::printf("  baseline: the averaging optimisation of the same objective and K, %.3f s: the design costs %.0fx it\n",
              baseline, d.seconds / baseline);
  const bool ok = d.optimal() && d.seconds <= 60.0;
  std::printf("  %s: %s\n", ok ? "met" : "NOT MET", "under a minute and converged");
  return ok ? 0 : 1;
}
