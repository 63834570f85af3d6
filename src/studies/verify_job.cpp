// The convergence study of [verify] and [optimize.verify]: at every belt speed and dither
// frequency ratio, the simulated unstable a_T set (simulated_map.hpp: growth-rate scan and
// bisection) against averaging's (stability.hpp), with the error of every interval end, its
// uncertainty (from the growth-rate fit's) and its observed order in R_T (averaging is exact as
// R_T → ∞; the error should fall like 1/R_T²).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "quench/studies/jobs.hpp"
#include "sweep_bytes.hpp"
#include "quench/core/error.hpp"
#include "quench/core/parallel.hpp"
#include "quench/studies/simulated_map.hpp"

namespace quench::studies {

namespace {

double overlap(const Interval& a, const Interval& b) { return std::min(a.hi, b.hi) - std::max(a.lo, b.lo); }

/// For each averaging interval, the simulated interval that overlaps it most (-1: none does).
std::vector<int> match_intervals(const std::vector<Interval>& averaging, const std::vector<Interval>& simulated) {
  std::vector<int> match;
  for (const auto& a : averaging) {
    int best = -1;
    double most = 0.0;
    for (std::size_t j = 0; j < simulated.size(); ++j)
      if (const double o = overlap(a, simulated[j]); o > most) {
        most = o;
        best = static_cast<int>(j);
      }
    match.push_back(best);
  }
  return match;
}

/// Least-squares slope of log|error| against log R_T over the nonzero errors the growth-rate fit
/// resolves (|error| > uncertainty, or no uncertainty known).
MaybeValue fitted_order(const std::vector<double>& R_T, const std::vector<double>& error, const std::vector<double>& uncertainty) {
  std::vector<double> x, y;
  for (std::size_t i = 0; i < R_T.size(); ++i)
    if (error[i] != 0.0 && std::isfinite(error[i]) && !(std::abs(error[i]) <= uncertainty[i])) {
      x.push_back(std::log(R_T[i]));
      y.push_back(std::log(std::abs(error[i])));
    }
  if (x.size() < 2) return {std::nullopt, "fewer than two nonzero errors larger than their uncertainty"};
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n, my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return {sxy / sxx, ""};
}

/// The a_T uncertainty of a simulated end `a`: the growth-rate uncertainty there over the slope
/// of averaging's rate −D/2 (NaN when the fit is invalid or D is not smooth around `a`).
double end_uncertainty(const FrictionLaw& law, const Waveform& waveform, const StabilityProblem& averaging, double v0,
                       double a, const SimulatedMapOptions& o) {
  const GrowthRate g = simulated_growth_rate(law, waveform, averaging.system(), a, v0, o);
  if (!g.fitted()) return std::nan("");
  const double h = std::min(1e-4, 0.5 * a);
  const double D = averaging.damping(a, v0);
  const double left = (D - averaging.damping(a - h, v0)) / h, right = (averaging.damping(a + h, v0) - D) / h;
  // One-sided slopes that disagree: a kink or jump of D (a_T G_max = v0) lies within h.
  if (!(left * right > 0.0 && std::abs(left - right) <= 0.5 * std::max(std::abs(left), std::abs(right))))
    return std::nan("");
  return g.uncertainty / std::abs(0.25 * (left + right));
}

/// The rules validate_convergence checks with file:line:key, as InputErrors for a program that
/// calls the study directly.
void check_spec(const ConvergenceSpec& spec) {
  require(!spec.v0.empty() && !spec.R_T.empty(), "v0", "needs at least one belt speed v0 and one R_T");
  for (double v : spec.v0) require(v > 0.0 && std::isfinite(v), "v0", "must be > 0, got " + format_number(v));
  for (double R : spec.R_T) require(R > 0.0 && std::isfinite(R), "R_T", "must be > 0, got " + format_number(R));
  require(spec.a_T_range[0] >= 0.0 && spec.a_T_range[0] < spec.a_T_range[1] && std::isfinite(spec.a_T_range[1]), "a_T_range",
          "needs 0 <= lo < hi");
  require(spec.scan_points >= 2, "scan_points", "must be >= 2");
  require(spec.a_T_tol > 0.0 && spec.a_T_tol < spec.a_T_range[1] - spec.a_T_range[0], "a_T_tol",
          "must be > 0 and smaller than the a_T_range width");
  spec.growth.validate();
}

/// One series over R_T per averaging interval end inside the range, for the points of one
/// (waveform, v0), points[g .. g + nR).
void collect_ends(const ConvergenceOutput& in, std::size_t g, const std::vector<std::size_t>& by_R, double lo, double hi,
                  std::vector<ConvergenceEnd>& ends) {
  const ConvergencePoint& first = in.points[g];
  for (std::size_t i = 0; i < first.averaging.size(); ++i)
    for (bool upper : {false, true}) {
      const double a = upper ? first.averaging[i].hi : first.averaging[i].lo;
      if (a <= lo || a >= hi) continue;  // a range edge, not a boundary
      ConvergenceEnd e;
      e.waveform = first.waveform;
      e.v0 = first.v0;
      e.interval = i;
      e.upper = upper;
      e.averaging = a;
      for (std::size_t r : by_R) {
        const ConvergencePoint& p = in.points[g + r];
        if (p.match[i] < 0) continue;
        const Interval& s = p.simulated[static_cast<std::size_t>(p.match[i])];
        const double end = upper ? s.hi : s.lo;
        e.R_T.push_back(p.R_T);
        e.simulated.push_back(end);
        e.error.push_back(end - a);
        const Interval& u = p.uncertainty[static_cast<std::size_t>(p.match[i])];
        e.uncertainty.push_back(upper ? u.hi : u.lo);
      }
      e.order = fitted_order(e.R_T, e.error, e.uncertainty);
      ends.push_back(std::move(e));
    }
}

/// The simulated unstable set of one point, with the a_T uncertainty of each end.
void search_point(ConvergencePoint& p, const Waveform& w, const FrictionLaw& law, const SystemParams& system,
                  const StabilityOptions& stability, const ConvergenceSpec& spec, const GrowthRateOptions& growth) {
  const double lo = spec.a_T_range[0], hi = spec.a_T_range[1];
  SimulatedMapOptions o;
  o.R_T = p.R_T;
  o.growth = growth;
  o.parallel.threads = 1;
  const auto start = std::chrono::steady_clock::now();
  p.simulated = simulated_unstable_a_T(law, w, system, p.v0, lo, hi, o, spec.scan_points, spec.a_T_tol, &p.stopped_a_T);
  const StabilityProblem averaging(law, w, system, stability);
  const auto uncertainty = [&](double a) { return a <= lo || a >= hi ? std::nan("") : end_uncertainty(law, w, averaging, p.v0, a, o); };
  for (const auto& i : p.simulated) p.uncertainty.push_back({uncertainty(i.lo), uncertainty(i.hi)});
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

ConvergenceOutput run_convergence(const SystemParams& system, const StabilityOptions& stability, const ConvergenceSpec& spec,
                                  const FrictionLaw& law, const std::vector<LabelledWaveform>& waveforms,
                                  const RunContext& ctx, const std::string& label) {
  check_spec(spec);
  GrowthRateOptions growth = spec.growth;
  growth.integrator = ctx.checked(growth.integrator);
  ConvergenceOutput out;
  out.resolution = spec.a_T_tol;
  const double lo = spec.a_T_range[0], hi = spec.a_T_range[1];
  std::vector<const Waveform*> waveform_of;  // per point
  for (const auto& w : waveforms) {
    const StabilityProblem averaging(law, w.waveform, system, stability);
    for (double v0 : spec.v0) {
      const std::vector<Interval> unstable = averaging.unstable_a_T(v0, lo, hi);
      for (double R : spec.R_T) {
        out.points.push_back({});
        ConvergencePoint& p = out.points.back();
        p.waveform = w.label;
        p.v0 = v0;
        p.R_T = R;
        p.averaging = unstable;
        waveform_of.push_back(&w.waveform);
      }
    }
  }
  // A search costs in proportion to R_T: the largest go first so the threads (and MPI ranks)
  // finish together. Each search runs on one thread and fills only its own point.
  std::vector<std::size_t> order(out.points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return out.points[a].R_T > out.points[b].R_T; });
  const std::vector<std::string> searches = distributed_map<std::string>(
      order.size(),
      [&](std::size_t k) {
        ConvergencePoint p = out.points[order[k]];
        search_point(p, *waveform_of[order[k]], law, system, stability, spec, growth);
        return encode_convergence_search(p);
      },
      [](std::string bytes) { return bytes; }, [](const std::string& bytes) { return bytes; }, ctx.parallel, ctx.progress_for(label));
  for (std::size_t k = 0; k < order.size(); ++k) decode_convergence_search(searches[k], out.points[order[k]]);
  for (const auto& p : out.points)
    ctx.record(label + " " + p.waveform + " v0=" + format_number(p.v0) + " R_T=" + format_number(p.R_T), p.seconds);
  for (auto& p : out.points) p.match = match_intervals(p.averaging, p.simulated);

  const std::size_t nR = spec.R_T.size();
  std::vector<std::size_t> by_R(nR);
  std::iota(by_R.begin(), by_R.end(), std::size_t{0});
  std::sort(by_R.begin(), by_R.end(), [&](std::size_t a, std::size_t b) { return spec.R_T[a] < spec.R_T[b]; });
  for (std::size_t g = 0; g < out.points.size(); g += nR) collect_ends(out, g, by_R, lo, hi, out.ends);
  return out;
}

}  // namespace quench::studies
