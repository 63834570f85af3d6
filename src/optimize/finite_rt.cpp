// The Floquet picture of one waveform at one belt speed and finite R_T: the D_T scan with
// continuation and the bisection of every change of the stability flag (finite_rt.hpp).
#include "quench/optimize/finite_rt.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>

#include "finite_rt_orbit.hpp"
#include "quench/core/error.hpp"
#include "quench/core/roots.hpp"

namespace quench {

void FiniteRtContext::validate() const {
  require(law != nullptr, "friction.law", "the finite-R_T evaluator needs a friction law");
  system.validate();
  require(std::isfinite(R_T) && R_T > 0.0, "R_T", "must be finite and > 0");
  require(!belt_speeds.empty(), "belt_speeds", "needs at least one belt speed");
  for (double v : belt_speeds) require(std::isfinite(v) && v > 0.0, "belt_speeds", "every belt speed must be finite and > 0");
  require(std::isfinite(D_T_max) && D_T_max > 0.0, "D_T_max", "must be finite and > 0");
  require(scan_points >= 4 && scan_points <= 10000, "scan_points", "must be in 4 … 10000");
  require(std::isfinite(edge_tol) && edge_tol > 0.0 && edge_tol < D_T_max, "edge_tol", "must be in (0, D_T_max)");
  require(difference_step > 0.0 && difference_step < 0.1, "difference_step", "must be in (0, 0.1)");
  floquet.validate();
}

double FiniteRtPicture::unstable_width() const {
  double w = 0.0;
  for (const Interval& iv : unstable_D_T) w += iv.length();
  return w;
}

namespace {

using detail::OrbitStart;

struct GridPoint {
  double D_T;
  FloquetResult orbit;
};

/// Newton's start at the next point of an evenly spaced grid: the last orbit, extrapolated
/// linearly from the one before when both were found on one branch (the orbit is smooth in D_T
/// along a branch, and the secant predictor saves about one Newton step in five; across a change
/// of kind the last orbit itself is the nearer guess). None when the last orbit was not found.
OrbitStart continuation_start(const std::vector<GridPoint>& grid) {
  if (grid.empty() || !grid.back().orbit.converged()) return std::nullopt;
  const FloquetResult& last = grid.back().orbit;
  if (grid.size() < 2) return last.orbit;
  const FloquetResult& before = grid[grid.size() - 2].orbit;
  if (!before.converged() || before.kind != last.kind) return last.orbit;
  return std::array<double, 2>{2 * last.orbit[0] - before.orbit[0], 2 * last.orbit[1] - before.orbit[1]};
}

/// The grid D_T = 0, D_T_max/n, …, D_T_max: from zero, since undithered sliding may itself be
/// unstable (Stribeck below v_2) and an unstable set can end below the first nonzero point.
std::vector<GridPoint> scan(const Waveform& w, double v0, const FiniteRtContext& c) {
  std::vector<GridPoint> grid;
  for (int i = 0; i <= c.scan_points; ++i) {
    const double D = c.D_T_max * i / c.scan_points;
    FloquetResult r = detail::solve_orbit(c, w, v0, D, continuation_start(grid));
    grid.push_back({D, std::move(r)});
  }
  return grid;
}

/// The grazing point between a sliding orbit and a non-sliding one, and the orbits found nearest
/// to it on each side.
struct Grazing {
  double D_T = 0.0;
  GridPoint sliding, other;
};

/// Grazing is where the sliding orbit's least slip velocity φ reaches 0. A sticking orbit can
/// coexist with the sliding one just below that point (seen ~1e-7 in D_T wide), and Newton finds
/// one or the other depending on its start, so a bisected flip would be start-dependent: secant
/// steps on the sliding side instead (φ is nearly linear in D_T there), kept inside the bracket
/// [sliding end, non-sliding end], a step onto a non-sliding orbit shrinking the bracket. Empty
/// when φ cannot be evaluated at the start.
std::optional<Grazing> find_grazing(const Waveform& w, double v0, const FiniteRtContext& c, GridPoint sliding,
                                    GridPoint other, FiniteRtPicture& p) {
  const auto phi_of = [&](const GridPoint& g) { return detail::least_slip(c, w, v0, g.D_T, g.orbit); };
  std::optional<double> phi1 = phi_of(sliding);
  const double step = std::max(10 * c.edge_tol, 1e-6 * sliding.D_T);
  GridPoint previous{sliding.D_T + (sliding.D_T < other.D_T ? -step : step), {}};
  previous.orbit = detail::solve_orbit(c, w, v0, previous.D_T, sliding.orbit.orbit);
  ++p.orbit_solves;
  std::optional<double> phi0 =
      previous.orbit.converged() && previous.orbit.kind == OrbitKind::sliding ? phi_of(previous) : std::nullopt;
  if (!phi0 || !phi1 || *phi0 == *phi1) return std::nullopt;
  double root = sliding.D_T;
  for (int it = 0; it < 30; ++it) {  // bounded: secant converges in a few steps on a near-line
    root = sliding.D_T - *phi1 * (sliding.D_T - previous.D_T) / (*phi1 - *phi0);
    const double lo = std::min(sliding.D_T, other.D_T), hi = std::max(sliding.D_T, other.D_T);
    if (std::abs(other.D_T - sliding.D_T) <= c.edge_tol || std::abs(root - sliding.D_T) <= 0.01 * c.edge_tol) break;
    const double probe = (root > lo && root < hi) ? root : 0.5 * (lo + hi);
    GridPoint g{probe, detail::solve_orbit(c, w, v0, probe, sliding.orbit.orbit)};
    ++p.orbit_solves;
    const std::optional<double> phi = g.orbit.converged() && g.orbit.kind == OrbitKind::sliding ? phi_of(g) : std::nullopt;
    if (!phi) {
      other = std::move(g);
      continue;
    }
    previous = std::move(sliding);
    phi0 = phi1;
    sliding = std::move(g);
    phi1 = phi;
  }
  // The non-sliding orbit just past the root, so that both branches are judged next to grazing.
  const double past = root + (other.D_T > sliding.D_T ? 1.0 : -1.0) * std::max(10 * c.edge_tol, 1e-7 * std::abs(root));
  if ((past - sliding.D_T) * (other.D_T - past) > 0.0) {
    GridPoint g{past, detail::solve_orbit(c, w, v0, past, other.orbit.converged() ? OrbitStart(other.orbit.orbit) : OrbitStart())};
    ++p.orbit_solves;
    if (g.orbit.converged() && g.orbit.kind != OrbitKind::sliding) other = std::move(g);
  }
  return Grazing{root, std::move(sliding), std::move(other)};
}

/// Bisects the flag change between grid points a < b (the fallback when φ is not continuous
/// across the bracket: an orbit in it was not found).
FiniteRtEdge bisect(const Waveform& w, double v0, const FiniteRtContext& c, GridPoint a, GridPoint b, FiniteRtPicture& p) {
  const int flag_lo = detail::stable_flag(a.orbit);
  // bounded: 60 halvings reach the rounding of D_T
  for (int it = 0; it < 60 && b.D_T - a.D_T > c.edge_tol; ++it) {
    const double mid = 0.5 * (a.D_T + b.D_T);
    const GridPoint& nearer = (mid - a.D_T <= b.D_T - mid) ? a : b;
    GridPoint m{mid, detail::solve_orbit(c, w, v0, mid, nearer.orbit.converged() ? OrbitStart(nearer.orbit.orbit) : OrbitStart())};
    ++p.orbit_solves;
    if (!m.orbit.converged()) ++p.unfound;
    (detail::stable_flag(m.orbit) == flag_lo ? a : b) = std::move(m);
  }
  FiniteRtEdge e;
  e.D_T = 0.5 * (a.D_T + b.D_T);
  e.bracket = b.D_T - a.D_T;
  e.stable_below = flag_lo == 1;
  return e;
}

/// A stability edge between two found orbits of one kind: Brent on φ = max|λ| − 1, each probe
/// continued from the last orbit found; an orbit lost on the way falls back to bisection.
std::optional<FiniteRtEdge> brent_edge(const Waveform& w, double v0, const FiniteRtContext& c, const GridPoint& a,
                                       const GridPoint& b, FiniteRtPicture& p) {
  std::array<double, 2> last = a.orbit.orbit;
  bool lost = false;
  const auto phi = [&](double D) {
    if (D == a.D_T) return a.orbit.spectral_radius - 1.0;
    if (D == b.D_T) return b.orbit.spectral_radius - 1.0;
    const FloquetResult r = detail::solve_orbit(c, w, v0, D, last);
    ++p.orbit_solves;
    if (!r.converged() || r.kind != a.orbit.kind) {
      lost = true;
      return std::nan("");  // ends Brent: the caller bisects instead
    }
    last = r.orbit;
    return r.spectral_radius - 1.0;
  };
  RootOptions o;
  o.x_abs_tol = c.edge_tol;
  o.x_rel_tol = 0.0;
  o.max_iterations = 100;
  const RootResult r = find_root(phi, a.D_T, b.D_T, o);
  if (lost || r.termination != RootTermination::converged) return std::nullopt;
  FiniteRtEdge e;
  e.D_T = r.root;
  e.bracket = c.edge_tol;
  e.stable_below = detail::stable_flag(a.orbit) == 1;
  e.branch = a.orbit.kind;
  return e;
}

/// The edge between grid points a < b whose stability flags differ. When the orbit stops (or
/// starts) sliding in between, the grazing point is found first; the flip is at grazing only when
/// each branch keeps its end's flag up to it, otherwise it is a stability edge on the branch whose
/// flag changes (Brent between that end and the orbit nearest grazing). Without a kind change:
/// Brent on the one branch. Bisection when an orbit is missing.
FiniteRtEdge locate_edge(const Waveform& w, double v0, const FiniteRtContext& c, const GridPoint& a, const GridPoint& b,
                         FiniteRtPicture& p) {
  const int sa = detail::sliding_flag(a.orbit), sb = detail::sliding_flag(b.orbit);
  if (sa >= 0 && sb >= 0 && sa != sb) {
    const GridPoint& slide_end = sa == 1 ? a : b;
    const GridPoint& other_end = sa == 1 ? b : a;
    if (const auto g = find_grazing(w, v0, c, slide_end, other_end, p)) {
      const auto flag = [](const GridPoint& x) { return detail::stable_flag(x.orbit); };
      const GridPoint* lo = nullptr;
      const GridPoint* hi = nullptr;
      if (flag(g->sliding) != flag(slide_end)) {  // the sliding branch changes stability before grazing
        lo = &slide_end;
        hi = &g->sliding;
      } else if (flag(g->other) != flag(other_end) && g->other.orbit.converged()) {  // the other branch after it
        lo = &g->other;
        hi = &other_end;
      }
      if (lo == nullptr) {
        FiniteRtEdge e;
        e.kind = FiniteRtEdge::Kind::grazing;
        e.D_T = g->D_T;
        e.bracket = std::abs(g->other.D_T - g->sliding.D_T);
        e.stable_below = flag(a) == 1;
        return e;
      }
      if (lo->D_T > hi->D_T) std::swap(lo, hi);
      if (auto e = brent_edge(w, v0, c, *lo, *hi, p)) return *e;
      return bisect(w, v0, c, *lo, *hi, p);
    }
    return bisect(w, v0, c, a, b, p);
  }
  if (sa >= 0 && sa == sb)
    if (auto e = brent_edge(w, v0, c, a, b, p)) return *e;
  return bisect(w, v0, c, a, b, p);
}

}  // namespace

FiniteRtPicture finite_rt_picture(const Waveform& waveform, double v0, const FiniteRtContext& context) {
  context.validate();
  FiniteRtPicture p;
  p.v0 = v0;
  const auto started = std::chrono::steady_clock::now();
  const std::vector<GridPoint> grid = scan(waveform, v0, context);
  const auto scanned = std::chrono::steady_clock::now();
  p.scan_seconds = std::chrono::duration<double>(scanned - started).count();
  p.orbit_solves = static_cast<int>(grid.size());
  for (const GridPoint& g : grid)
    if (!g.orbit.converged()) ++p.unfound;
  // The grid starts at D_T = 0: the unstable set opens there when undithered sliding is unstable.
  bool open = detail::stable_flag(grid.front().orbit) == 0;
  double start = 0.0;
  for (std::size_t i = 0; i + 1 < grid.size(); ++i) {
    if (detail::stable_flag(grid[i].orbit) == detail::stable_flag(grid[i + 1].orbit)) continue;
    const FiniteRtEdge e = locate_edge(waveform, v0, context, grid[i], grid[i + 1], p);
    p.edges.push_back(e);
    if (e.stable_below) {
      open = true;
      start = e.D_T;
    } else {
      p.unstable_D_T.push_back({start, e.D_T});
      open = false;
    }
  }
  p.edge_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - scanned).count();
  p.stable_at_top = detail::stable_flag(grid.back().orbit) == 1;
  if (open) p.unstable_D_T.push_back({start, context.D_T_max});
  return p;
}

}  // namespace quench
