// The finite-R_T objectives (finite_rt.hpp): values from the Floquet pictures of each belt speed,
// gradients from the implicit function theorem at the edge that sets the value.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "finite_rt_orbit.hpp"
#include "quench/core/error.hpp"
#include "quench/core/parallel.hpp"

namespace quench {

namespace {

using detail::edge_function;

/// A coefficient vector as the waveform it describes.
Waveform series(std::span<const double> b) { return Waveform::fourier(std::vector<double>(b.begin(), b.end())); }

/// dD*/db by φ(D, b) = φ(D_eval, b) at D_eval (the implicit function theorem on that level set),
/// the partials by central differences. Empty when an orbit the differences need is not found.
/// `at_D`: the orbit at D when the caller has already solved it.
std::optional<std::vector<double>> level_set_gradient(const FiniteRtContext& c, std::span<const double> b, double v0,
                                                      const FiniteRtEdge& edge, double D, double hD,
                                                      const FloquetResult* at_D = nullptr) {
  const Waveform w = series(b);
  const FloquetResult here = at_D != nullptr ? *at_D : detail::solve_orbit(c, w, v0, D, std::nullopt);
  if (!here.converged()) return std::nullopt;
  const auto up = edge_function(c, edge, w, v0, D + hD, here), down = edge_function(c, edge, w, v0, D - hD, here);
  if (!up || !down || *up == *down) return std::nullopt;
  const double phi_D = (*up - *down) / (2 * hD);
  double scale = 1e-3;
  for (double x : b) scale = std::max(scale, std::abs(x));
  const double hb = c.difference_step * scale;
  std::vector<double> grad(b.size()), bp(b.begin(), b.end());
  for (std::size_t j = 0; j < b.size(); ++j) {
    bp[j] = b[j] + hb;
    const auto plus = edge_function(c, edge, series(bp), v0, D, here);
    bp[j] = b[j] - hb;
    const auto minus = edge_function(c, edge, series(bp), v0, D, here);
    bp[j] = b[j];
    if (!plus || !minus) return std::nullopt;
    grad[j] = -((*plus - *minus) / (2 * hb)) / phi_D;
  }
  return grad;
}

/// dD*/db at one edge of the picture of `b` at v0, by φ(D*(b), b) = 0. A stability edge is
/// differentiated at the edge itself. A grazing edge has a sliding orbit on one side only: the
/// level-set gradients at Δ and 2Δ into that side (Δ = 10 difference steps, so every orbit the
/// differences need still slides) are extrapolated linearly to the edge, error O(Δ²).
std::optional<std::vector<double>> edge_gradient(const FiniteRtContext& c, std::span<const double> b, double v0,
                                                 const FiniteRtEdge& e) {
  const double hD = c.difference_step * e.D_T;
  if (e.kind == FiniteRtEdge::Kind::stability) return level_set_gradient(c, b, v0, e, e.D_T, hD);
  const FloquetResult below = detail::solve_orbit(c, series(b), v0, e.D_T - 10 * hD, std::nullopt);
  const bool slides_below = below.converged() && below.kind == OrbitKind::sliding;
  const double delta = slides_below ? -10 * hD : 10 * hD;
  const auto near = level_set_gradient(c, b, v0, e, e.D_T + delta, hD, slides_below ? &below : nullptr);
  const auto far = level_set_gradient(c, b, v0, e, e.D_T + 2 * delta, hD);
  if (!near || !far) return std::nullopt;
  std::vector<double> grad(b.size());
  for (std::size_t j = 0; j < b.size(); ++j) grad[j] = 2 * (*near)[j] - (*far)[j];
  return grad;
}

/// The pictures of every belt speed, in parallel.
std::vector<FiniteRtPicture> pictures(const FiniteRtContext& c, const Waveform& w) {
  return parallel_map<FiniteRtPicture>(
      c.belt_speeds.size(), [&](std::size_t i) { return finite_rt_picture(w, c.belt_speeds[i], c); }, c.parallel);
}

/// The edge at `D` among the picture's (an end of an unstable interval is one, or a range end).
const FiniteRtEdge* edge_at(const FiniteRtPicture& p, double D) {
  for (const FiniteRtEdge& e : p.edges)
    if (e.D_T == D) return &e;
  return nullptr;
}

double elapsed_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

class FiniteRtObjective : public FiniteRtObjectiveBase {
 public:
  explicit FiniteRtObjective(const FiniteRtContext& c) : c_(c) {}
  const char* gradient_method() const override {
    return "implicit function theorem at the edge: max|λ| − 1 (stability) or the least slip velocity (grazing), "
           "central differences of each";
  }
  FiniteRtWork work() const override { return work_; }
  const FiniteRtContext& context() const override { return c_; }

 protected:
  /// Counts an evaluation's pictures into the work.
  void count(const std::vector<FiniteRtPicture>& ps, const FiniteRtPicture& deciding) const {
    ++work_.evaluations;
    for (const FiniteRtPicture& p : ps) {
      work_.orbit_solves += p.orbit_solves;
      work_.scan_seconds += p.scan_seconds;
      work_.edge_seconds += p.edge_seconds;
    }
    if (!deciding.stable_at_top) ++work_.unstable_at_top;
  }
  /// Adds sign·dD*/db/R_T of the edge at D (no edge there: a fixed range end, nothing to add).
  void add_edge_gradient(std::span<const double> b, const FiniteRtPicture& p, double D, double sign,
                         std::span<double> grad) const {
    const FiniteRtEdge* e = edge_at(p, D);
    if (e == nullptr) return;
    const auto started = std::chrono::steady_clock::now();
    const auto g = edge_gradient(c_, b, p.v0, *e);
    work_.gradient_seconds += elapsed_since(started);
    if (!g) {
      ++work_.gradient_failures;
      return;
    }
    for (std::size_t j = 0; j < grad.size(); ++j) grad[j] += sign * (*g)[j] / c_.R_T;
  }
  FiniteRtContext c_;
  mutable FiniteRtWork work_;  // an Objective is evaluated through const calls, one at a time
};

class RequiredStrengthAtRt final : public FiniteRtObjective {
 public:
  using FiniteRtObjective::FiniteRtObjective;
  ObjectiveKind kind() const override { return ObjectiveKind::required_strength; }
  double reported_for(const Waveform& w) const override {
    const auto ps = pictures(c_, w);
    return strongest(ps).required_D_T() / c_.R_T;
  }
  double evaluate(std::span<const double> b, std::span<double> grad) const override {
    const auto ps = pictures(c_, series(b));
    const FiniteRtPicture& worst = strongest(ps);
    count(ps, worst);
    if (!grad.empty()) {
      ++work_.gradients;
      std::fill(grad.begin(), grad.end(), 0.0);
      add_edge_gradient(b, worst, worst.required_D_T(), 1.0, grad);
    }
    return worst.required_D_T() / c_.R_T;
  }

 private:
  static const FiniteRtPicture& strongest(const std::vector<FiniteRtPicture>& ps) {
    return *std::max_element(ps.begin(), ps.end(), [](const FiniteRtPicture& a, const FiniteRtPicture& b) {
      return a.required_D_T() < b.required_D_T();
    });
  }
};

class UnstableWidthAtRt final : public FiniteRtObjective {
 public:
  using FiniteRtObjective::FiniteRtObjective;
  ObjectiveKind kind() const override { return ObjectiveKind::unstable_width; }
  double reported_for(const Waveform& w) const override {
    return finite_rt_picture(w, c_.belt_speeds.front(), c_).unstable_width() / c_.R_T;
  }
  double evaluate(std::span<const double> b, std::span<double> grad) const override {
    const FiniteRtPicture p = finite_rt_picture(series(b), c_.belt_speeds.front(), c_);
    count({p}, p);
    if (!grad.empty()) {
      ++work_.gradients;
      std::fill(grad.begin(), grad.end(), 0.0);
      for (const Interval& iv : p.unstable_D_T) {
        add_edge_gradient(b, p, iv.hi, 1.0, grad);
        add_edge_gradient(b, p, iv.lo, -1.0, grad);
      }
    }
    return p.unstable_width() / c_.R_T;
  }
};

}  // namespace

std::unique_ptr<FiniteRtObjectiveBase> make_finite_rt_objective(ObjectiveKind kind, const FiniteRtContext& context) {
  context.validate();
  switch (kind) {
    case ObjectiveKind::required_strength: return std::make_unique<RequiredStrengthAtRt>(context);
    case ObjectiveKind::unstable_width:
      require(context.belt_speeds.size() == 1, "belt_speeds", "unstable_width is measured at exactly one belt speed");
      return std::make_unique<UnstableWidthAtRt>(context);
    default:
      throw InputError("objective",
                       std::string(to_string(kind)) + " has no finite-R_T evaluator (only required_strength and "
                       "unstable_width: the others are moments of the waveform or closed forms of averaging)");
  }
}

}  // namespace quench
