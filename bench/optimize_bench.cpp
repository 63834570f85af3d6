// The optimality studies (a) unit peak gmax, (b) unit rms g2, (c) unit rms
// gmax at K = 32 with NLopt SLSQP (and Ipopt for comparison), each timed in this process, with
// the time in the objective (the evaluator) against the rest (solver + exchange loop).
//   build/bench/optimize_bench [K = 32]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "quench/core/gsl_errors.hpp"
#include "quench/optimize/optimize.hpp"

using namespace quench;

int main(int argc, char** argv) {
  quench::use_gsl_status_codes();
  const int K = argc > 1 ? std::atoi(argv[1]) : 32;
  struct Study {
    const char* name;
    ObjectiveKind objective;
    Normalisation n;
  };
  const Study studies[] = {{"(a) unit peak, gmax", ObjectiveKind::gmax, Normalisation::unit_peak},
                           {"(b) unit rms, g2", ObjectiveKind::g2, Normalisation::unit_rms},
                           {"(c) unit rms, gmax", ObjectiveKind::gmax, Normalisation::unit_rms}};
  int status = 0;
  std::printf("K = %d\n%-22s %-8s %14s %10s %12s %12s %8s %s\n", K, "study", "solver", "objective", "time [s]",
              "objective[s]", "solver[s]", "rounds", "termination");
  for (const Study& s : studies) {
    double seconds[2] = {0.0, 0.0}, value[2] = {0.0, 0.0};
    for (SolverKind solver : {SolverKind::nlopt, SolverKind::ipopt}) {
      OptimizerOptions o;
      o.harmonics = K;
      o.objective = s.objective;
      o.constraints.normalisation = s.n;
      o.solver = solver;
      const OptimizationResult r = optimize_waveform(o);
      const OptimizerSummary& m = r.summary;
      std::printf("%-22s %-8s %14.10f %10.4f %12.2e %12.4f %8d %s\n", s.name, std::string(to_string(solver)).c_str(),
                  r.objective, m.seconds, m.objective_seconds, m.seconds - m.objective_seconds, m.exchange_rounds,
                  std::string(to_string(m.termination)).c_str());
      if (solver == SolverKind::nlopt && (m.seconds > 0.5 || !r.optimal())) status = 1;
      seconds[solver == SolverKind::ipopt] = m.seconds;
      value[solver == SolverKind::ipopt] = r.objective;
    }
    std::printf("%-22s Ipopt / NLopt time %.2fx, |objective difference| %.1e\n", s.name, seconds[1] / seconds[0],
                std::abs(value[1] - value[0]));
  }
  return status;
}
