#include "quench/simulate/growth_rate.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <numbers>

#include "quench/core/error.hpp"
#include "quench/core/summary.hpp"
#include "quench/simulate/floquet.hpp"
#include "quench/simulate/sim_observers.hpp"

namespace quench {

namespace {
// Least-squares fit of p_{n+1} = M p_n + c over points [a, b); returns ln ρ(M) per map step.
bool fit_map(const std::vector<PoincareObserver::Point>& p, std::size_t a, std::size_t b, double& log_rho,
             double& fixed_x) {
  if (b < a + 4) return false;
  const Eigen::Index n = static_cast<Eigen::Index>(b - a - 1);
  Eigen::MatrixXd X(n, 3), Y(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& u = p[a + static_cast<std::size_t>(i)];
    const auto& v = p[a + static_cast<std::size_t>(i) + 1];
    X(i, 0) = u.x;
    X(i, 1) = u.y;
    X(i, 2) = 1.0;
    Y(i, 0) = v.x;
    Y(i, 1) = v.y;
  }
  const Eigen::MatrixXd W = X.colPivHouseholderQr().solve(Y);  // 3 × 2: [Mᵀ; cᵀ]
  Eigen::Matrix2d M;
  M << W(0, 0), W(1, 0), W(0, 1), W(1, 1);
  const Eigen::Vector2d c(W(2, 0), W(2, 1));
  const Eigen::EigenSolver<Eigen::Matrix2d> es(M);
  const double rho = std::max(std::abs(es.eigenvalues()(0)), std::abs(es.eigenvalues()(1)));
  if (!(rho > 0.0) || !std::isfinite(rho)) return false;
  log_rho = std::log(rho);
  const Eigen::Vector2d fp = (Eigen::Matrix2d::Identity() - M).colPivHouseholderQr().solve(c);
  fixed_x = fp(0);
  return std::isfinite(fixed_x);
}
}  // namespace

void GrowthRateOptions::validate() const {
  require(perturbation > 0.0 && std::isfinite(perturbation), "perturbation", "must be > 0, got " + format_number(perturbation));
  require(duration > 0.0 && std::isfinite(duration), "duration", "must be > 0, got " + format_number(duration));
  require(skip >= 0.0 && skip < duration, "skip", "must be in [0, duration), got " + format_number(skip));
  try {
    integrator.validate();
  } catch (const InputError& e) {
    std::string problem = e.what();
    if (!e.key().empty() && problem.rfind(e.key() + ": ", 0) == 0) problem.erase(0, e.key().size() + 2);
    throw InputError("integrator." + e.key(), problem);
  }
}

GrowthRate estimate_growth_rate(const SimulationModel& model, double slow_equilibrium, const GrowthRateOptions& o) {
  require(model.tangential.has_value(), "tangential", "a growth rate on the Poincaré map needs a dither frequency");
  require_positive(o.duration, "duration");
  require_nonnegative(o.skip, "skip");
  require_finite(o.perturbation, "perturbation");
  const double R = model.tangential->frequency, T = 2 * std::numbers::pi / R;
  // The section, and the first stick: the linear fit must end where the motion leaves slip.
  struct Observer final : SimObserver {
    explicit Observer(double freq) : section(freq) {}
    void on_segment(const SimSegment& seg) override { section.on_segment(seg); }
    void on_event(const SimEvent& e) override {
      if (e.kind == SimEventKind::stick && e.t < first_stick) first_stick = e.t;
    }
    PoincareObserver section;
    double first_stick = HUGE_VAL;
  } observer(R);
  PoincareObserver& section = observer.section;
  // The centre: the forced periodic orbit on the section t = 0 (floquet.hpp), found by Newton from
  // averaging's equilibrium. Averaging's own Z̄ is off the orbit by O(1/R_T²) (~1e-4 at R_T = 10),
  // which would swamp a small perturbation; without a converged orbit it is the fall-back, on the
  // fast orbit of steady sliding x' = a_T G(0) (x' = 0 would be a kick of size a_T G_max).
  const double a_T = model.tangential->amplitude / R;
  double centre_x = slow_equilibrium, centre_y = a_T * model.tangential->waveform.G(0.0);
  std::string centre_note;
  {
    FloquetOptions fo;
    fo.integrator = o.integrator;
    fo.integrator.energy_balance = false;
    const FloquetResult orbit = floquet_stability(model, slow_equilibrium, fo);
    if (orbit.converged()) {
      centre_x = orbit.orbit[0];
      centre_y = orbit.orbit[1];
    } else {
      centre_note = "centred on averaging's equilibrium (no periodic orbit: " + orbit.message + "); ";
    }
  }
  SimState start{0.0, centre_x + o.perturbation, centre_y, Phase::slip_positive};
  const SimulationSummary s = simulate(model, start, o.duration, o.integrator, &observer);
  GrowthRate g;
  g.message = centre_note;
  g.run_termination = s.termination;
  if (s.termination != SimTermination::completed) {
    g.termination = GrowthRateTermination::run_stopped;
    g.message += "simulation did not complete: " + s.message;
    return g;
  }
  const auto& p = section.points();
  const double d0 = std::max(std::abs(o.perturbation), 1e-300);
  // Fit only while the motion is a small perturbation in slip: stop at the first stick, or once
  // the deviation from the slow equilibrium has grown twentyfold.
  const auto linear = [&](std::size_t i) {
    return p[i].t < observer.first_stick && std::abs(p[i].x - centre_x) <= 20.0 * d0;
  };
  const auto window = [&](double skip, std::size_t& first, std::size_t& last) {
    first = 0;
    while (first < p.size() && p[first].t < skip) ++first;
    last = first;
    while (last < p.size() && linear(last)) ++last;
  };
  std::size_t first = 0, last = 0;
  window(o.skip, first, last);
  double l_all = 0.0, l1 = 0.0, l2 = 0.0, fx = 0.0, f1 = 0.0, f2 = 0.0;
  const auto fit = [&] {
    const std::size_t mid = first + (last - first) / 2;
    return fit_map(p, first, last, l_all, fx) && fit_map(p, first, mid, l1, f1) && fit_map(p, mid, last, l2, f2);
  };
  bool fitted = fit();
  if (!fitted) {
    // A fast-growing perturbation can leave the linear regime before `skip`. The transient left
    // out is then shortened to a quarter of the linear window, whose length is where the
    // deviation from Z̄ first exceeds twenty times its early size (the first five section points;
    // Z̄ is averaging's, off the true fixed point by O(1/R_T²)), and at least 12 dither periods.
    constexpr std::size_t early = 5;
    double ref = d0;
    for (std::size_t i = 0; i < p.size() && i < early; ++i) ref = std::max(ref, std::abs(p[i].x - centre_x));
    double window_length = o.duration;
    for (std::size_t i = early; i < p.size(); ++i)
      if (std::abs(p[i].x - centre_x) > 20.0 * ref) {
        window_length = std::max(p[i].t, 12.0 * T);
        break;
      }
    const double skip = std::min(o.skip, 0.25 * window_length);
    if (skip < o.skip) {
      window(skip, first, last);
      fitted = fit();
      g.message = "skip shortened to " + format_number(skip, 6) + "; ";
    }
  }
  if (last < p.size()) g.message += "fit ends at t = " + format_number(p[last].t, 6) + " (the perturbation left the linear regime); ";
  g.points = static_cast<int>(last - first);
  if (!fitted) {
    g.message += "too few section points for a fit";
    return g;
  }
  g.rate = l_all / T;
  g.uncertainty = std::abs(l1 - l2) / T;
  g.fixed_point_x = fx;
  g.termination = GrowthRateTermination::fitted;
  g.message += "fitted on " + std::to_string(g.points) + " section points";
  return g;
}

std::string GrowthRate::brief_report() const {
  std::string line = brief_line("growth rate", termination, message);
  if (fitted()) line += "; rate " + format_number(rate, 6) + " +- " + format_number(uncertainty, 2);
  return line;
}

}  // namespace quench
