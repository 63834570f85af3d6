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

namespace {

/// The Newton iterate: the point on the section, its map evaluation, residual and slip margin.
struct NewtonIterate {
  std::array<double, 2> z, residual;
  MapStep step;
  SlipMargin margin;
};

/// One damped Newton step along `dz`: the first of λ = 1, 1/2, …, 1/1024 whose residual falls
/// below the current one replaces `it`; false when none does.
bool damped_step(const SimulationModel& model, double t0, const IntegratorOptions& integrator, const Eigen::Vector2d& dz,
                 NewtonIterate& it) {
  const double before = inf_norm(it.residual);
  for (double lambda = 1.0; lambda >= 1.0 / 1024; lambda *= 0.5) {
    const std::array<double, 2> trial{it.z[0] + lambda * dz(0), it.z[1] + lambda * dz(1)};
    SlipMargin trial_margin(model.v0);
    MapStep m = stroboscopic_map(model, t0, trial, integrator, &trial_margin);
    if (m.summary.termination != SimTermination::completed) continue;  // too far: shorten the step
    const std::array<double, 2> tr{m.z1[0] - trial[0], m.z1[1] - trial[1]};
    if (inf_norm(tr) < before) {
      it.z = trial;
      it.step = std::move(m);
      it.margin = trial_margin;
      it.residual = tr;
      return true;
    }
  }
  return false;
}

/// The converged orbit's monodromy, multipliers, events and kind, from the map evaluation that
/// started on it.
void describe_orbit(const NewtonIterate& it, FloquetResult& r) {
  const SimulationSummary& s = it.step.summary;
  r.termination = FloquetTermination::converged;
  r.orbit = it.z;
  r.residual = inf_norm(it.residual);
  r.monodromy = s.variational->phi;
  r.sticks = s.stick_events;
  r.reversals = s.reversal_events;
  r.unsticks = s.unstick_events;
  r.kind = s.stick_events > 0 ? OrbitKind::sticking : (s.reversal_events > 0 ? OrbitKind::reversing : OrbitKind::sliding);
  r.min_slip = r.kind == OrbitKind::sliding ? it.margin.min() : 0.0;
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
}

FloquetResult no_convergence(FloquetResult r, std::string message, const std::array<double, 2>& z,
                             std::optional<double> residual = std::nullopt) {
  r.termination = FloquetTermination::no_convergence;
  r.message = std::move(message);
  r.orbit = z;
  if (residual) r.residual = *residual;
  return r;
}

}  // namespace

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
  const std::array<double, 2> z0 =
      start.value_or(std::array<double, 2>{slow_equilibrium, a_T * model.tangential->waveform.G(o.section_phase)});
  require(std::isfinite(z0[0]) && std::isfinite(z0[1]), "start", "must be finite");

  // every evaluation of the map watches the slip margin; the accepted one's is the orbit's
  NewtonIterate it{z0, {}, {}, SlipMargin(model.v0)};
  it.step = stroboscopic_map(model, r.t0, it.z, o.integrator, &it.margin);
  if (it.step.summary.termination != SimTermination::completed) {
    r.termination = FloquetTermination::integration_failed;
    r.message = "the stroboscopic map failed at iteration " + std::to_string(r.iterations) + ": " + it.step.summary.message;
    return r;
  }
  it.residual = {it.step.z1[0] - it.z[0], it.step.z1[1] - it.z[1]};
  // Damped Newton on P(z) − z = 0 with the Jacobian M − I.
  while (inf_norm(it.residual) > o.tolerance * (1.0 + inf_norm(it.z))) {
    const double before = inf_norm(it.residual);
    if (r.iterations >= o.max_iterations)
      return no_convergence(r, "Newton did not converge in " + std::to_string(o.max_iterations) + " iterations (residual " +
                                   format_number(before, 3) + ")",
                            it.z, before);
    ++r.iterations;
    const auto& phi = it.step.summary.variational->phi;
    Eigen::Matrix2d J;
    J << phi[0] - 1.0, phi[1], phi[2], phi[3] - 1.0;
    const Eigen::Vector2d dz = J.fullPivLu().solve(-Eigen::Vector2d(it.residual[0], it.residual[1]));
    if (!dz.allFinite())
      return no_convergence(r, "M − I is singular at iteration " + std::to_string(r.iterations) + " (a multiplier at 1: bifurcation)",
                            it.z);
    if (damped_step(model, r.t0, o.integrator, dz, it)) continue;
    // rounding: the residual cannot fall further; accept it if it is already tiny
    if (before <= 1e3 * o.tolerance * (1.0 + inf_norm(it.z))) break;
    return no_convergence(r, "no damped Newton step reduced the residual " + format_number(before, 3) + " at iteration " +
                                 std::to_string(r.iterations),
                          it.z, before);
  }
  describe_orbit(it, r);
  return r;
}

std::string FloquetResult::brief_report() const {
  return brief_line("floquet", termination, message) + "; " + std::to_string(iterations) + " Newton iterations, residual " +
         format_number(residual, 3);
}

}  // namespace quench
