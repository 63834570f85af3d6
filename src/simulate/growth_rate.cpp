#include "quench/simulate/growth_rate.hpp"

#include <Eigen/Dense>

#include <array>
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

namespace {

/// The section, and the first stick: the linear fit must end where the motion leaves slip.
struct SectionAndStick final : SimObserver {
  explicit SectionAndStick(double freq) : section(freq) {}
  void on_segment(const SimSegment& seg) override { section.on_segment(seg); }
  void on_event(const SimEvent& e) override {
    if (e.kind == SimEventKind::stick && e.t < first_stick) first_stick = e.t;
  }
  PoincareObserver section;
  double first_stick = HUGE_VAL;
};

/// The centre of the perturbation: the forced periodic orbit on the section t = 0 (floquet.hpp),
/// found by Newton from averaging's equilibrium. Averaging's own Z̄ is off the orbit by O(1/R_T²)
/// (~1e-4 at R_T = 10), which would swamp a small perturbation; without a converged orbit it is
/// the fall-back, on the fast orbit of steady sliding x' = a_T G(0) (x' = 0 would be a kick of
/// size a_T G_max). Returns a note when it fell back.
std::string periodic_centre(const SimulationModel& model, double slow_equilibrium, const GrowthRateOptions& o,
                            std::array<double, 2>& centre) {
  const double a_T = model.tangential->amplitude / model.tangential->frequency;
  centre = {slow_equilibrium, a_T * model.tangential->waveform.G(0.0)};
  FloquetOptions fo;
  fo.integrator = o.integrator;
  fo.integrator.energy_balance = false;
  const FloquetResult orbit = floquet_stability(model, slow_equilibrium, fo);
  if (!orbit.converged()) return "centred on averaging's equilibrium (no periodic orbit: " + orbit.message + "); ";
  centre = orbit.orbit;
  return "";
}

/// A fast-growing perturbation can leave the linear regime before `skip`. The transient left out
/// is then shortened to a quarter of the linear window, whose length is where the deviation from
/// Z̄ first exceeds twenty times its early size (the first five section points; Z̄ is averaging's,
/// off the true fixed point by O(1/R_T²)), and at least 12 dither periods.
double shortened_skip(const std::vector<PoincareObserver::Point>& p, double centre_x, double d0, const GrowthRateOptions& o,
                      double T) {
  constexpr std::size_t early = 5;
  double ref = d0;
  for (std::size_t i = 0; i < p.size() && i < early; ++i) ref = std::max(ref, std::abs(p[i].x - centre_x));
  double window_length = o.duration;
  for (std::size_t i = early; i < p.size(); ++i)
    if (std::abs(p[i].x - centre_x) > 20.0 * ref) {
      window_length = std::max(p[i].t, 12.0 * T);
      break;
    }
  return std::min(o.skip, 0.25 * window_length);
}

/// The fits of the map over the linear window [first, last), and over its two halves.
struct WindowFit {
  std::size_t first = 0, last = 0;
  double l_all = 0.0, l1 = 0.0, l2 = 0.0, fx = 0.0;
  bool fitted = false;
};

/// Fits the section points from `skip` on, while the motion is a small perturbation in slip:
/// up to the first stick, or until the deviation from the centre has grown twentyfold.
WindowFit fit_window(const std::vector<PoincareObserver::Point>& p, double skip, double first_stick, double centre_x, double d0) {
  WindowFit w;
  while (w.first < p.size() && p[w.first].t < skip) ++w.first;
  w.last = w.first;
  while (w.last < p.size() && p[w.last].t < first_stick && std::abs(p[w.last].x - centre_x) <= 20.0 * d0) ++w.last;
  const std::size_t mid = w.first + (w.last - w.first) / 2;
  double f1 = 0.0, f2 = 0.0;
  w.fitted = fit_map(p, w.first, w.last, w.l_all, w.fx) && fit_map(p, w.first, mid, w.l1, f1) && fit_map(p, mid, w.last, w.l2, f2);
  return w;
}

}  // namespace

GrowthRate estimate_growth_rate(const SimulationModel& model, double slow_equilibrium, const GrowthRateOptions& o) {
  require(model.tangential.has_value(), "tangential", "a growth rate on the Poincaré map needs a dither frequency");
  require_positive(o.duration, "duration");
  require_nonnegative(o.skip, "skip");
  require_finite(o.perturbation, "perturbation");
  const double R = model.tangential->frequency, T = 2 * std::numbers::pi / R;
  SectionAndStick observer(R);
  std::array<double, 2> centre{};
  GrowthRate g;
  g.message = periodic_centre(model, slow_equilibrium, o, centre);
  const SimulationSummary s =
      simulate(model, SimState{0.0, centre[0] + o.perturbation, centre[1], Phase::slip_positive}, o.duration, o.integrator, &observer);
  g.run_termination = s.termination;
  if (s.termination != SimTermination::completed) {
    g.termination = GrowthRateTermination::run_stopped;
    g.message += "simulation did not complete: " + s.message;
    return g;
  }
  const auto& p = observer.section.points();
  const double d0 = std::max(std::abs(o.perturbation), 1e-300);
  WindowFit w = fit_window(p, o.skip, observer.first_stick, centre[0], d0);
  if (!w.fitted) {
    const double skip = shortened_skip(p, centre[0], d0, o, T);
    if (skip < o.skip) {
      w = fit_window(p, skip, observer.first_stick, centre[0], d0);
      g.message = "skip shortened to " + format_number(skip, 6) + "; ";
    }
  }
  if (w.last < p.size()) g.message += "fit ends at t = " + format_number(p[w.last].t, 6) + " (the perturbation left the linear regime); ";
  g.points = static_cast<int>(w.last - w.first);
  if (!w.fitted) {
    g.message += "too few section points for a fit";
    return g;
  }
  g.rate = w.l_all / T;
  g.uncertainty = std::abs(w.l1 - w.l2) / T;
  g.fixed_point_x = w.fx;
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
