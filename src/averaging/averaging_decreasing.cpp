// Decreasing law μ₊(w) = μ_m + Δ e^{−w/v_m}, Δ = μ_s − μ_m. With κ = a_T/v_m and d = a_T G_max − v:
//   v ≥ a_T G_max:  S = e^{−v/v_m} ∫_0^π e^{−κG} (one integral per a_T for every such v),
//                   μ̄ = μ_m + (Δ/π) S,  μ̄' = −(Δ/(π v_m)) S                       (28), (41);
//   v < a_T G_max:  S₊ = ∫_{τ1}^π e^{−u/v_m},  S₋ = ∫_0^{τ1} e^{−|u|/v_m},
//                   μ̄ = μ_m (1 − 2τ1/π) + (Δ/π)(S₊ − S₋),
//                   μ̄' = 2μ_s/(π a_T g(τ1)) − (Δ/(π v_m))(S₊ + S₋)                 (29), (43).
// Every S is formed from exponents ≤ 0, so nothing overflows whatever a_T/v_m.
// Closed forms re-derived here (not copied from the paper's appendix B, which has misprints):
//   square,  G = c(τ − π/2), β = κc:  S₊ = −expm1(−(v + a_T G_max)/v_m)/β,  S₋ = −expm1(−d/v_m)/β,
//            I = 2 sinh(βπ/2)/β;
//   sine,    G = −c cos τ:           I = π I0(κc)  (lower branch by panels: no closed form);
//   triangle, x² = a_T G_max/v_m, x1² = d/v_m, F = Dawson's integral:
//            S₋ = √(π/β) F(x1),  S₊ = √(π/β) [ (√π/2) e^{x1²}(erf x − erf x1) + e^{−v/v_m} F(x) ],
//            I = √(π/β) [ F(x) + (√π/2) e^{x²} erf x ].
#include <gsl/gsl_sf_bessel.h>
#include <gsl/gsl_sf_dawson.h>
#include <gsl/gsl_sf_erf.h>

#include <algorithm>
#include <array>
#include <span>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "averaging_kernels.hpp"
#include "quench/core/error.hpp"

namespace quench {

namespace {

using std::numbers::pi;
constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// P_0(x) … P_{n−1}(x) into out (n = out.size()), by the three-term recurrence.
void legendre(double x, std::span<double> out) {
  if (out.empty()) return;
  out[0] = 1.0;
  if (out.size() > 1) out[1] = x;
  for (std::size_t n = 1; n + 1 < out.size(); ++n) {
    const double dn = static_cast<double>(n);
    out[n + 1] = ((2.0 * dn + 1.0) * x * out[n] - dn * out[n - 1]) / (dn + 1.0);
  }
}

double log_add_exp(double a, double b) {
  if (a == kNegInf) return b;
  if (b == kNegInf) return a;
  const double m = std::max(a, b);
  return m + std::log1p(std::exp(-std::abs(a - b)));
}

// The panel length bound h ≤ panel_resolution / (rate + 1), rate = κ·peak + 2K − 1 (K harmonics).
double panel_length(const Waveform& w, double kappa, const AveragingOptions& o) {
  const double K = static_cast<double>(std::max<std::size_t>(w.sine_coefficients().size(), 1));
  const double rate = kappa * w.peak() + 2.0 * K - 1.0;
  return o.panel_resolution / (rate + 1.0);
}

// The waveform's kinks and jumps in (0, π), with 0 and π: panels never straddle them.
std::vector<double> panel_cuts(const Waveform& w) {
  std::vector<double> cuts{0.0};
  for (double b : w.shape().breakpoints()) cuts.push_back(b);
  cuts.push_back(pi);
  return cuts;
}

// Panels the rule needs: the set-up costs O(nodes²) per panel and stores 2·nodes numbers each,
// so it grows like a_T/v_m.
double panel_count(const Waveform& w, double kappa, const AveragingOptions& o) {
  const double h_max = panel_length(w, kappa, o);
  const std::vector<double> cuts = panel_cuts(w);
  double n = 0.0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) n += std::max(1.0, std::ceil((cuts[i + 1] - cuts[i]) / h_max));
  return n;
}

// Beyond this many panels (a_T/v_m ≳ 10⁴: nearly discontinuous laws) the one-off set-up costs
// more than per-point adaptive quadrature of a whole stability scan, and at v_m → 0 it would
// exhaust memory: the dispatcher then uses the general quadrature kernel, and ln I its own
// adaptive rule (adaptive_log_I). Far above any map's need (a_T/v_m = 10, 32 harmonics: ~120).
constexpr double kMaxPanels = 16384.0;

// ln ∫_0^π e^{−κG} = κ G_max + ln ∫_0^π e^{−κH} by adaptive quadrature, split where κH = 4^m
// (m = 0…8) so that the layer at τ = 0, of width ~ 1/(κ g) or 1/√(κ g'), is seen however thin.
double adaptive_log_I(const Waveform& w, double kappa) {
  std::vector<double> pts = panel_cuts(w);
  const std::size_t K = w.sine_coefficients().size();
  for (std::size_t i = 1; K > 1 && i < K; ++i) pts.push_back(pi * static_cast<double>(i) / static_cast<double>(K));
  const double top = 0.5 * w.shape().H(pi);  // unit-shape G_max = H(π/2)
  for (double m = 1.0; m <= 65536.0; m *= 4.0) {
    const double h = m / (kappa * w.scale());
    if (!(h < top)) break;
    pts.push_back(w.shape().solve_H(h));
  }
  std::sort(pts.begin(), pts.end());
  QuadratureOptions q;
  q.abs_tol = 0.0;  // the integral is ~1/κ: only a relative tolerance means anything
  q.rel_tol = 1e-13;
  q.max_subintervals = 1000;
  const QuadratureResult r = integrate_pieces([&](double t) { return std::exp(-kappa * w.H(t)); }, pts, q);
  return kappa * w.G_max() + std::log(r.value);
}

// Composite Gauss–Legendre panels over [0, π] with log-domain prefix sums of ∫ e^{+κH} and
// suffix sums of ∫ e^{−κH}. On each panel the integrands are also kept as Legendre series (the
// interpolants through the Gauss nodes), so the partial panel cut by τ1 is integrated exactly
// from those series: after the per-a_T set-up a point costs τ1 and O(nodes) flops — no
// exponentials, no waveform evaluations. Hand-written: no library offers this cumulative,
// log-scaled quadrature, and it is the map's inner loop.
class PanelSums {
 public:
  PanelSums(const Waveform& w, double kappa, const AveragingOptions& o) : w_(w), kappa_(kappa), p_(o.panel_nodes) {
    const GaussLegendreRule rule = gauss_legendre(p_);
    const std::size_t p = static_cast<std::size_t>(p_);
    // T[n][q] = (2n+1)/2 · w_q P_n(x_q): node values → Legendre coefficients (exact for degree < p).
    std::vector<double> T(p * p), P(p + 1);
    for (std::size_t q = 0; q < p; ++q) {
      legendre(rule.nodes[q], P);
      for (std::size_t n = 0; n < p; ++n)
        T[n * p + q] = 0.5 * (2.0 * static_cast<double>(n) + 1.0) * rule.weights[q] * P[n];
    }
    const double h_max = panel_length(w, kappa, o);
    const std::vector<double> cuts = panel_cuts(w);
    edges_.push_back(0.0);
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      const double len = cuts[i + 1] - cuts[i];
      const int m = std::max(1, static_cast<int>(std::ceil(len / h_max)));
      for (int j = 1; j <= m; ++j) edges_.push_back(j == m ? cuts[i + 1] : cuts[i] + len * j / m);
    }
    const std::size_t M = edges_.size() - 1;
    prefix_plus_.assign(M + 1, kNegInf);
    suffix_minus_.assign(M + 1, kNegInf);
    h_max_.resize(M);
    h_min_.resize(M);
    c_plus_.assign(M * p, 0.0);
    c_minus_.assign(M * p, 0.0);
    std::vector<double> H(p), fp(p), fm(p), lp(M), lm(M);
    for (std::size_t j = 0; j < M; ++j) {
      const double a = edges_[j], b = edges_[j + 1];
      for (std::size_t q = 0; q < p; ++q) H[q] = w.H(0.5 * (a + b) + 0.5 * (b - a) * rule.nodes[q]);
      h_max_[j] = *std::max_element(H.begin(), H.end());
      h_min_[j] = *std::min_element(H.begin(), H.end());
      for (std::size_t q = 0; q < p; ++q) {
        fp[q] = std::exp(kappa * (H[q] - h_max_[j]));
        fm[q] = std::exp(-kappa * (H[q] - h_min_[j]));
      }
      for (std::size_t n = 0; n < p; ++n)
        for (std::size_t q = 0; q < p; ++q) {
          c_plus_[j * p + n] += T[n * p + q] * fp[q];
          c_minus_[j * p + n] += T[n * p + q] * fm[q];
        }
      lp[j] = kappa * h_max_[j] + std::log((b - a) * c_plus_[j * p]);
      lm[j] = -kappa * h_min_[j] + std::log((b - a) * c_minus_[j * p]);
    }
    for (std::size_t j = 0; j < M; ++j) prefix_plus_[j + 1] = log_add_exp(prefix_plus_[j], lp[j]);
    for (std::size_t j = M; j-- > 0;) suffix_minus_[j] = log_add_exp(suffix_minus_[j + 1], lm[j]);
  }

  /// ln ∫_0^π e^{−κG} = κ G_max + ln ∫_0^π e^{−κH}.
  double log_I() const { return kappa_ * w_.G_max() + suffix_minus_[0]; }

  /// {S₊, S₋} for the sign change τ1 with δ = d/v_m = κ H(τ1).
  std::pair<double, double> lower(double tau1, double delta) const {
    const auto it = std::upper_bound(edges_.begin(), edges_.end(), tau1);
    const std::size_t j = std::min<std::size_t>(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - edges_.begin() - 1, 0)),
                                                edges_.size() - 2);
    const double a = edges_[j], b = edges_[j + 1];
    const double s1 = std::clamp(2.0 * (tau1 - a) / (b - a) - 1.0, -1.0, 1.0);
    // ∫_{-1}^{s1} P_n = (P_{n+1}(s1) − P_{n−1}(s1))/(2n+1) for n ≥ 1, s1 + 1 for n = 0;
    // ∫_{s1}^{1} P_n is its negative for n ≥ 1 and 1 − s1 for n = 0.
    const std::size_t p = static_cast<std::size_t>(p_);
    std::array<double, 66> P{};
    legendre(s1, std::span<double>(P.data(), p + 1));
    double left = c_plus_[j * p] * (s1 + 1.0), right = c_minus_[j * p] * (1.0 - s1);
    for (std::size_t n = 1; n < p; ++n) {
      const double il = (P[n + 1] - P[n - 1]) / (2.0 * static_cast<double>(n) + 1.0);
      left += c_plus_[j * p + n] * il;
      right -= c_minus_[j * p + n] * il;
    }
    const double half = 0.5 * (b - a);
    const double s_minus = std::exp(prefix_plus_[j] - delta) + half * std::exp(kappa_ * h_max_[j] - delta) * left;
    const double s_plus = std::exp(suffix_minus_[j + 1] + delta) + half * std::exp(delta - kappa_ * h_min_[j]) * right;
    return {s_plus, s_minus};
  }

  std::size_t panels() const { return edges_.size() - 1; }

 private:
  Waveform w_;
  double kappa_;
  int p_;
  std::vector<double> edges_, h_max_, h_min_;
  std::vector<double> c_plus_, c_minus_;  // Legendre coefficients of e^{±κ(H − H_ref)} per panel
  std::vector<double> prefix_plus_;       // ln ∫_0^{edge_j} e^{+κH}
  std::vector<double> suffix_minus_;      // ln ∫_{edge_j}^π e^{−κH}
};

// e^{x1²}(erf x − erf x1) for 0 ≤ x1 ≤ x, without overflow: through log erfc for x1 ≥ 1.
double scaled_erf_difference(double x1, double x) {
  if (x1 < 1.0) return std::exp(x1 * x1) * (gsl_sf_erf(x) - gsl_sf_erf(x1));
  return std::exp(x1 * x1 + gsl_sf_log_erfc(x1)) - std::exp(x1 * x1 + gsl_sf_log_erfc(x));
}

// Closed-form ln I and, where one exists, the lower-branch sums; nullopt for other shapes.
class ClosedForm {
 public:
  ClosedForm(const Waveform& w, double kappa) : w_(w), kind_(w.kind()), beta_(kappa * w.scale()) {}

  static bool available(const Waveform& w) {
    return w.kind() == WaveformKind::sine || w.kind() == WaveformKind::square || w.kind() == WaveformKind::triangle;
  }
  bool has_lower() const { return kind_ != WaveformKind::sine; }

  double log_I() const {
    switch (kind_) {
      case WaveformKind::sine: return std::log(pi * gsl_sf_bessel_I0_scaled(beta_)) + beta_;
      case WaveformKind::square: return 0.5 * pi * beta_ + std::log(-std::expm1(-pi * beta_) / beta_);
      case WaveformKind::triangle: {
        const double x = std::sqrt(beta_ * pi) / 2.0;
        // ln π − ln β, not ln(π/β): π/β overflows for β below ~2e-308 (a_T → 0)
        return 0.5 * (std::log(pi) - std::log(beta_)) + x * x +
               std::log(std::exp(-x * x) * gsl_sf_dawson(x) + 0.5 * std::sqrt(pi) * gsl_sf_erf(x));
      }
      default: return 0.0;
    }
  }

  /// {S₊, S₋} at slip v with d = a_T G_max − v > 0, v_m given.
  std::pair<double, double> lower(double v, double d, double v_m, double a_T) const {
    if (kind_ == WaveformKind::square) {
      return {-std::expm1(-(v + a_T * w_.G_max()) / v_m) / beta_, -std::expm1(-d / v_m) / beta_};
    }
    const double x = std::sqrt(beta_ * pi) / 2.0, x1 = std::sqrt(d / v_m);
    const double root = std::sqrt(pi) / std::sqrt(beta_);  // √(π/β) without forming π/β (overflow)
    const double s_minus = root * gsl_sf_dawson(x1);
    const double s_plus = root * (0.5 * std::sqrt(pi) * scaled_erf_difference(x1, x) + std::exp(-v / v_m) * gsl_sf_dawson(x));
    return {s_plus, s_minus};
  }

 private:
  Waveform w_;
  WaveformKind kind_;
  double beta_;
};

class DecreasingKernel final : public AveragingKernel {
 public:
  DecreasingKernel(const DecreasingLaw& law, const Waveform& w, double a_T, const AveragingOptions& o)
      : law_(law), w_(w), a_(a_T), kappa_(a_T / law.v_m()) {
    const bool closed = ClosedForm::available(w);
    if (closed) closed_.emplace(w, kappa_);
    if (!closed || !closed_->has_lower()) panels_.emplace(w, kappa_, o);
    log_I_ = closed ? closed_->log_I() : panels_->log_I();
    name_ = closed ? (closed_->has_lower() ? "decreasing_closed_form" : "decreasing_closed_form+panels")
                   : "decreasing_panels";
  }

  EffectiveFrictionPoint evaluate_nonnegative(double v) const override {
    const double delta_mu = law_.mu_s() - law_.mu_m(), v_m = law_.v_m();
    const double d = a_ * w_.G_max() - v;
    EffectiveFrictionPoint p;
    if (d <= 0.0) {
      const double S = std::exp(-v / v_m + log_I_);
      p.value = law_.mu_m() + delta_mu / pi * S;
      p.slope = -delta_mu / (pi * v_m) * S;
      return p;
    }
    p.sign_change = true;
    p.tau1 = sign_change_time(w_, a_, v);
    const auto [s_plus, s_minus] =
        (closed_ && closed_->has_lower()) ? closed_->lower(v, d, v_m, a_) : panels_->lower(p.tau1, d / v_m);
    p.jump_term = detail::jump_term(law_.mu_s(), a_, w_.g_half(p.tau1));
    p.value = law_.mu_m() * (1.0 - 2.0 * p.tau1 / pi) + delta_mu / pi * (s_plus - s_minus);
    p.slope = p.jump_term - delta_mu / (pi * v_m) * (s_plus + s_minus);
    return p;
  }
  const char* name() const override { return name_; }

 private:
  const DecreasingLaw& law_;
  Waveform w_;
  double a_, kappa_;
  double log_I_ = 0.0;
  std::optional<ClosedForm> closed_;
  std::optional<PanelSums> panels_;
  const char* name_ = "";
};

}  // namespace

double decreasing_log_integral(const Waveform& waveform, double kappa, const AveragingOptions& options) {
  require_nonnegative(kappa, "a_T/v_m");
  if (kappa == 0.0) return std::log(pi);
  if (options.method == AveragingMethod::automatic && ClosedForm::available(waveform))
    return ClosedForm(waveform, kappa).log_I();
  if (panel_count(waveform, kappa, options) > kMaxPanels) return adaptive_log_I(waveform, kappa);
  return PanelSums(waveform, kappa, options).log_I();
}

namespace detail {
std::unique_ptr<AveragingKernel> make_decreasing_kernel(const FrictionLaw& law, const Waveform& w, double a_T,
                                                        const AveragingOptions& options) {
  const auto* d = dynamic_cast<const DecreasingLaw*>(&law);
  if (d == nullptr) return nullptr;
  const bool needs_panels = !ClosedForm::available(w) || w.kind() == WaveformKind::sine;  // sine: lower branch
  if (needs_panels && panel_count(w, a_T / d->v_m(), options) > kMaxPanels) return nullptr;  // → quadrature
  return std::make_unique<DecreasingKernel>(*d, w, a_T, options);
}
}  // namespace detail

}  // namespace quench
