// required_strength and window_area: objectives measured on the stability picture the averaging
// evaluator computes, for any friction law. Their boundary points are either cuts (v0 = a_T G_max,
// with analytic derivatives through ∂G_max/∂b_k = 1/k) or roots of D, whose derivatives follow
// from the implicit function theorem, ∂x/∂b = −(∂D/∂b)/(∂D/∂x), with ∂D/∂b and ∂D/∂x by central
// differences of D (step 1e-6 relative): D is smooth away from the cut, so this is accurate to
// ~1e-8, and tests/optimize/objectives_test.cpp checks it against differences of the objective itself.
#include <cmath>
#include <numbers>

#include "objective_numerical.hpp"
#include "quench/core/error.hpp"
#include "quench/core/quadrature.hpp"

namespace quench::detail {

namespace {

constexpr double kRelStep = 1e-6;

// D(a_T, v0) for a coefficient vector, and its sensitivities at a boundary point.
class DampingModel {
 public:
  explicit DampingModel(const ObjectiveContext& c) : c_(c) {}

  double D(const Waveform& w, double a, double v) const {
    const EffectiveFriction ef(*c_.law, w, a, c_.stability.averaging);
    return 2.0 * c_.system.zeta + c_.system.F * ef.slope(v);
  }
  /// ∂D/∂b_j at (a, v) by central differences over the coefficients.
  std::vector<double> dD_db(std::span<const double> b, double a, double v) const {
    std::vector<double> g(b.size());
    double scale = 0.0;
    for (double x : b) scale = std::max(scale, std::abs(x));
    const double h = kRelStep * std::max(scale, 1e-3);
    std::vector<double> bp(b.begin(), b.end());
    for (std::size_t j = 0; j < b.size(); ++j) {
      bp[j] = b[j] + h;
      const double up = D(Waveform::fourier(bp), a, v);
      bp[j] = b[j] - h;
      const double down = D(Waveform::fourier(bp), a, v);
      bp[j] = b[j];
      g[j] = (up - down) / (2.0 * h);
    }
    return g;
  }
  double dD_da(const Waveform& w, double a, double v) const {
    const double h = kRelStep * std::max(a, 1e-3);
    return (D(w, a + h, v) - D(w, std::max(a - h, 0.0), v)) / (a + h - std::max(a - h, 0.0));
  }
  double dD_dv(const Waveform& w, double a, double v) const {
    const double h = kRelStep * std::max(std::abs(v), 1e-3);
    return (D(w, a, v + h) - D(w, a, v - h)) / (2.0 * h);
  }
  const ObjectiveContext& context() const { return c_; }

 private:
  const ObjectiveContext& c_;
};

bool near(double x, double y) { return std::abs(x - y) <= 1e-11 * std::max(std::abs(x), std::abs(y)); }

double gmax_of(std::span<const double> b) {
  double G = 0.0;
  for (std::size_t j = 0; j < b.size(); ++j) G += b[j] / static_cast<double>(2 * j + 1);
  return G;
}

/// Adds sign·∂a/∂b of an end a of an unstable a_T set at v0: the cut a_T = v0/G_max
/// (analytic), a root of D(v0, a_T) = 0 (implicit function theorem), or a fixed end of the
/// range (0 or a_T_max: nothing).
void add_end_gradient(const DampingModel& model, std::span<const double> b, const Waveform& w, double a, double v0,
                      double sign, std::span<double> grad) {
  if (!(a > 0.0 && a < model.context().a_T_max)) return;
  const double G = gmax_of(b);
  if (near(a, v0 / G)) {
    for (std::size_t j = 0; j < b.size(); ++j) grad[j] += sign * (-v0 / (G * G) / static_cast<double>(2 * j + 1));
    return;
  }
  const auto dDb = model.dD_db(b, a, v0);
  const double dDa = model.dD_da(w, a, v0);
  for (std::size_t j = 0; j < b.size(); ++j) grad[j] += sign * (-dDb[j] / dDa);
}

class RequiredStrength final : public Objective {
 public:
  explicit RequiredStrength(const ObjectiveContext& c) : c_(c), model_(c_) {}
  ObjectiveKind kind() const override { return ObjectiveKind::required_strength; }
  const char* gradient_method() const override {
    return "cut: analytic; root of D: implicit function theorem with central differences of D";
  }

  double reported_for(const Waveform& w) const override { return strongest(w).first; }

  /// {max a*, the speed that sets it}.
  std::pair<double, double> strongest(const Waveform& w) const {
    const StabilityProblem problem(*c_.law, w, c_.system, c_.stability);
    double worst = 0.0, worst_v = 0.0;
    for (double v0 : c_.belt_speeds) {
      const auto iv = problem.unstable_a_T(v0, 0.0, c_.a_T_max);
      const double a_star = iv.empty() ? 0.0 : iv.back().hi;
      if (a_star > worst) {
        worst = a_star;
        worst_v = v0;
      }
    }
    return {worst, worst_v};
  }

  double evaluate(std::span<const double> b, std::span<double> grad) const override {
    const Waveform w = Waveform::fourier(std::vector<double>(b.begin(), b.end()));
    const auto [worst, worst_v] = strongest(w);
    if (!grad.empty()) {
      std::fill(grad.begin(), grad.end(), 0.0);
      add_end_gradient(model_, b, w, worst, worst_v, 1.0, grad);
    }
    return worst;
  }

 private:
  ObjectiveContext c_;
  DampingModel model_;
};

/// The measure of the unstable a_T set in [0, a_T_max] at one belt speed: the R_T → ∞ limit of
/// the finite-R_T unstable_width (finite_rt.hpp).
class UnstableWidth final : public Objective {
 public:
  explicit UnstableWidth(const ObjectiveContext& c) : c_(c), model_(c_) {}
  ObjectiveKind kind() const override { return ObjectiveKind::unstable_width; }
  const char* gradient_method() const override {
    return "cut: analytic; root of D: implicit function theorem with central differences of D";
  }
  double reported_for(const Waveform& w) const override {
    double width = 0.0;
    for (const Interval& iv : intervals(w)) width += iv.length();
    return width;
  }
  double evaluate(std::span<const double> b, std::span<double> grad) const override {
    const Waveform w = Waveform::fourier(std::vector<double>(b.begin(), b.end()));
    double width = 0.0;
    if (!grad.empty()) std::fill(grad.begin(), grad.end(), 0.0);
    for (const Interval& iv : intervals(w)) {
      width += iv.length();
      if (grad.empty()) continue;
      add_end_gradient(model_, b, w, iv.hi, v0(), 1.0, grad);
      add_end_gradient(model_, b, w, iv.lo, v0(), -1.0, grad);
    }
    return width;
  }

 private:
  double v0() const { return c_.belt_speeds.front(); }
  std::vector<Interval> intervals(const Waveform& w) const {
    return StabilityProblem(*c_.law, w, c_.system, c_.stability).unstable_a_T(v0(), 0.0, c_.a_T_max);
  }
  ObjectiveContext c_;
  DampingModel model_;
};

class WindowArea final : public Objective {
 public:
  explicit WindowArea(const ObjectiveContext& c) : c_(c), model_(c_) {
    // Composite 4-point Gauss–Legendre over a_T (fixed nodes: value and gradient use one rule).
    const GaussLegendreRule rule = gauss_legendre(4);
    const int panels = std::max(1, c_.window_nodes / 4);
    const double len = (c_.window.a_hi - c_.window.a_lo) / panels;
    for (int p = 0; p < panels; ++p)
      for (std::size_t q = 0; q < 4; ++q) {
        nodes_.push_back(c_.window.a_lo + len * (p + 0.5 * (1.0 + rule.nodes[q])));
        weights_.push_back(0.5 * len * rule.weights[q]);
      }
  }
  ObjectiveKind kind() const override { return ObjectiveKind::window_area; }
  bool monotone_in_scale() const override { return false; }
  const char* gradient_method() const override {
    return "cut: analytic; root of D: implicit function theorem with central differences of D";
  }

  double reported_for(const Waveform& w) const override {
    const StabilityProblem problem(*c_.law, w, c_.system, c_.stability);
    double area = 0.0;
    for (std::size_t i = 0; i < nodes_.size(); ++i)
      for (const Interval& iv : problem.unstable_v0(nodes_[i], c_.window.v_lo, c_.window.v_hi))
        area += weights_[i] * iv.length();
    return area;
  }

  double evaluate(std::span<const double> b, std::span<double> grad) const override {
    const Waveform w = Waveform::fourier(std::vector<double>(b.begin(), b.end()));
    const StabilityProblem problem(*c_.law, w, c_.system, c_.stability);
    const double G = gmax_of(b);
    const Window& win = c_.window;
    double area = 0.0;
    if (!grad.empty()) std::fill(grad.begin(), grad.end(), 0.0);
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const double a = nodes_[i];
      for (const Interval& iv : problem.unstable_v0(a, win.v_lo, win.v_hi)) {
        area += weights_[i] * iv.length();
        if (grad.empty()) continue;
        for (const auto& [e, sign] : {std::pair{iv.hi, 1.0}, std::pair{iv.lo, -1.0}}) {
          if (e == win.v_lo || e == win.v_hi || e == 0.0) continue;  // fixed ends
          if (near(std::abs(e), a * G)) {                              // the cut |v0| = a_T G_max
            for (std::size_t j = 0; j < b.size(); ++j)
              grad[j] += weights_[i] * sign * (e > 0 ? a : -a) / static_cast<double>(2 * j + 1);
            continue;
          }
          const auto dDb = model_.dD_db(b, a, e);
          const double dDv = model_.dD_dv(w, a, e);
          for (std::size_t j = 0; j < b.size(); ++j) grad[j] += weights_[i] * sign * (-dDb[j] / dDv);
        }
      }
    }
    return area;
  }

 private:
  ObjectiveContext c_;
  DampingModel model_;
  std::vector<double> nodes_, weights_;
};

}  // namespace

std::unique_ptr<Objective> make_required_strength(const ObjectiveContext& c) {
  require(c.law != nullptr, "friction.law", "required_strength needs a friction law");
  require(!c.belt_speeds.empty(), "belt_speeds", "required_strength needs at least one belt speed");
  for (double v : c.belt_speeds) require_positive(v, "belt_speeds");
  require_positive(c.a_T_max, "a_T_max");
  return std::make_unique<RequiredStrength>(c);
}

std::unique_ptr<Objective> make_unstable_width(const ObjectiveContext& c) {
  require(c.law != nullptr, "friction.law", "unstable_width needs a friction law");
  require(c.belt_speeds.size() == 1, "belt_speeds", "unstable_width is measured at exactly one belt speed");
  require_positive(c.belt_speeds.front(), "belt_speeds");
  require_positive(c.a_T_max, "a_T_max");
  return std::make_unique<UnstableWidth>(c);
}

std::unique_ptr<Objective> make_window_area(const ObjectiveContext& c) {
  require(c.law != nullptr, "friction.law", "window_area needs a friction law");
  c.window.validate();
  require(c.window_nodes >= 4 && c.window_nodes <= 4096, "window_nodes", "must be in 4..4096");
  return std::make_unique<WindowArea>(c);
}

}  // namespace quench::detail
