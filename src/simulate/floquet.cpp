#include "quench/simulate/floquet.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quench/core/error.hpp"
#include "quench/core/summary.hpp"

namespace quench {

using std::numbers::pi;

void FloquetOptions::validate() const {
  require(std::isfinite(section_phase) && section_phase >= 0.0 && section_phase < 2 * pi, "section_phase",
          "must be in [0, 2π)");
  require(max_iterations >= 1 && max_iterations <= 1000, "max_iterations", "must be in 1 … 1000");
  require(tolerance > 0.0 && tolerance <= 1e-3, "tolerance", "must be in (0, 1e-3]");
  integrator.validate();
}

namespace {

// The smallest slip speed seen on the dense output (9 points per step).
class SlipMargin final : public SimObserver {
 public:
  explicit SlipMargin(double v0) : v0_(v0) {}
  void on_segment(const SimSegment& s) override {
    if (s.phase == Phase::stick) {
      min_ = 0.0;
      return;
    }
    for (int i = 0; i <= 8; ++i) {
      double x = 0.0, y = 0.0;
      s.at(s.t0 + (s.t1 - s.t0) * i / 8.0, x, y);
      min_ = std::min(min_, std::abs(v0_ - y));
    }
  }
  double min() const { return min_; }

 private:
  double v0_;
  double min_ = HUGE_VAL;
};

double period_of(const SimulationModel& model) {
  require(model.tangential.has_value(), "tangential", "Floquet stability needs a dither period (tangential dither)");
  const double R = model.tangential->frequency;
  if (model.normal && model.normal->amplitude > 0.0) {
    const double ratio = model.normal->frequency / R;
    require(std::abs(ratio - std::round(ratio)) <= 1e-12 * ratio && std::round(ratio) >= 1.0, "R_N",
            "Floquet stability needs a common period: R_N must be an integer multiple of R_T");
  }
  return 2 * pi / R;
}

double inf_norm(const std::array<double, 2>& v) { return std::max(std::abs(v[0]), std::abs(v[1])); }

}  // namespace

MapStep stroboscopic_map(const SimulationModel& model, double t0, const std::array<double, 2>& z,
                         const IntegratorOptions& options, SimObserver* observer) {
  const double T = period_of(model);
  IntegratorOptions o = options;
  o.variational = true;
  o.energy_balance = false;
  MapStep m;
  m.summary = simulate(model, {t0, z[0], z[1], Phase::slip_positive}, t0 + T, o, observer);
  m.z1 = {m.summary.final_state.x, m.summary.final_state.y};
  return m;
}

FloquetResult floquet_stability(const SimulationModel& model, double slow_equilibrium, const FloquetOptions& o,
                                const std::optional<std::array<double, 2>>& start) {
  o.validate();
  model.validate();
  require_finite(slow_equilibrium, "slow_equilibrium");
  FloquetResult r;
  r.period = period_of(model);
  const double R = model.tangential->frequency;
  r.t0 = o.section_phase / R;
  const double a_T = model.tangential->amplitude / R;
  std::array<double, 2> z = start.value_or(
      std::array<double, 2>{slow_equilibrium, a_T * model.tangential->waveform.G(o.section_phase)});
  require(std::isfinite(z[0]) && std::isfinite(z[1]), "start", "must be finite");

  auto residual_of = [&](const MapStep& m) {
    return std::array<double, 2>{m.z1[0] - z[0], m.z1[1] - z[1]};
  };
  // every evaluation of the map watches the slip margin; the accepted one's is the orbit's
  SlipMargin margin(model.v0);
  MapStep step = stroboscopic_map(model, r.t0, z, o.integrator, &margin);
  auto fail = [&](const MapStep& m) {
    r.termination = FloquetTermination::integration_failed;
    r.message = "the stroboscopic map failed at iteration " + std::to_string(r.iterations) + ": " + m.summary.message;
    return r;
  };
  if (step.summary.termination != SimTermination::completed) return fail(step);
  std::array<double, 2> res = residual_of(step);
  // Damped Newton on P(z) − z = 0 with the Jacobian M − I.
  while (inf_norm(res) > o.tolerance * (1.0 + inf_norm(z))) {
    if (r.iterations >= o.max_iterations) {
      r.termination = FloquetTermination::no_convergence;
      r.message = "Newton did not converge in " + std::to_string(o.max_iterations) + " iterations (residual " +
                  format_number(inf_norm(res), 3) + ")";
      r.orbit = z;
      r.residual = inf_norm(res);
      return r;
    }
    ++r.iterations;
    const auto& phi = step.summary.variational->phi;
    Eigen::Matrix2d J;
    J << phi[0] - 1.0, phi[1], phi[2], phi[3] - 1.0;
    const Eigen::Vector2d dz = J.fullPivLu().solve(-Eigen::Vector2d(res[0], res[1]));
    if (!dz.allFinite()) {
      r.termination = FloquetTermination::no_convergence;
      r.message = "M − I is singular at iteration " + std::to_string(r.iterations) + " (a multiplier at 1: bifurcation)";
      r.orbit = z;
      return r;
    }
    bool improved = false;
    const double before = inf_norm(res);
    for (double lambda = 1.0; lambda >= 1.0 / 1024; lambda *= 0.5) {
      const std::array<double, 2> trial{z[0] + lambda * dz(0), z[1] + lambda * dz(1)};
      SlipMargin trial_margin(model.v0);
      MapStep m = stroboscopic_map(model, r.t0, trial, o.integrator, &trial_margin);
      if (m.summary.termination != SimTermination::completed) continue;  // too far: shorten the step
      const std::array<double, 2> tr{m.z1[0] - trial[0], m.z1[1] - trial[1]};
      if (inf_norm(tr) < before) {
        z = trial;
        step = std::move(m);
        margin = trial_margin;
        res = tr;
        improved = true;
        break;
      }
    }
    if (!improved) {
      // rounding: the residual cannot fall further; accept it if it is already tiny
      if (before <= 1e3 * o.tolerance * (1.0 + inf_norm(z))) break;
      r.termination = FloquetTermination::no_convergence;
      r.message = "no damped Newton step reduced the residual " + format_number(before, 3) + " at iteration " +
                  std::to_string(r.iterations);
      r.orbit = z;
      r.residual = before;
      return r;
    }
  }
  // The orbit found: the last accepted map evaluation started on it.
  const SimulationSummary& s = step.summary;
  r.termination = FloquetTermination::converged;
  r.orbit = z;
  r.residual = inf_norm(res);
  r.monodromy = s.variational->phi;
  r.sticks = s.stick_events;
  r.reversals = s.reversal_events;
  r.unsticks = s.unstick_events;
  r.kind = s.stick_events > 0 ? OrbitKind::sticking : (s.reversal_events > 0 ? OrbitKind::reversing : OrbitKind::sliding);
  r.min_slip = r.kind == OrbitKind::sliding ? margin.min() : 0.0;
  Eigen::Matrix2d M;
  M << r.monodromy[0], r.monodromy[1], r.monodromy[2], r.monodromy[3];
  const Eigen::EigenSolver<Eigen::Matrix2d> es(M, false);
  std::array<std::complex<double>, 2> ev{es.eigenvalues()(0), es.eigenvalues()(1)};
  if (std::abs(ev[1]) > std::abs(ev[0])) std::swap(ev[0], ev[1]);
  r.multipliers = ev;
  r.spectral_radius = std::abs(ev[0]);
  if (r.spectral_radius > 0.0) r.growth_rate = std::log(r.spectral_radius) / r.period;
  r.stable = r.spectral_radius < 1.0;
  r.det = M.determinant();
  r.liouville = std::exp(s.variational->trace_integral);
  r.message = "converged in " + std::to_string(r.iterations) + " Newton iterations; " + std::string(to_string(r.kind)) +
              " orbit, max |multiplier| " + format_number(r.spectral_radius, 8);
  return r;
}

std::string FloquetResult::brief_report() const {
  return brief_line("floquet", termination, message) + "; " + std::to_string(iterations) + " Newton iterations, residual " +
         format_number(residual, 3);
}

}  // namespace quench
