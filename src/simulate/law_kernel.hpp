#pragma once
// The friction force as the integrators' right-hand sides evaluate it, at every stage: for one
// slip direction s = ±1 and load scale F, the force on the mass as a function of its velocity y,
//   f(y) = s·F·μ₊(w),  w = s·(v0 − y)   (μ₊ continued past w = 0, FrictionLaw::mu_plus_continued),
// and its slope df/dy = −F·μ₊'(w).
//
// Why it is written this way: a run is a chain of dependent stages, y → f(y) → next stage, so
// its speed is the latency of that chain, not its operation count. The built-in laws' formulas
// are inlined with the direction's constants folded in (no virtual call, no division): the
// decreasing law's exponent is one multiply-add of y, f one multiply-add of the exponential.
// The folded constants round differently from FrictionLaw's expressions, by a few ulps of μ
// (tests/simulate/simulate_kernels_test.cpp bounds it); any other law goes through its virtual functions.
#include <array>
#include <cmath>
#include <cstddef>

#include "quench/model/friction.hpp"

namespace quench {

class SlipFriction {
 public:
  /// Which formula force() inlines: a built-in law's, or the law's virtual functions.
  enum class Kind { other, decreasing, stribeck };
  SlipFriction() = default;
  /// direction: +1 (slip v0 − x' > 0) or −1; F: the load the force is scaled by.
  SlipFriction(const FrictionLaw& law, double direction, double v0, double F)
      : law_(&law), sign_(direction), v0_(v0), F_(F) {
    if (const auto* d = dynamic_cast<const DecreasingLaw*>(&law)) {
      // f = s F μ_m + s F (μ_s − μ_m) exp(a0 + a1 y), a1 = s / v_m, a0 = −a1 v0
      kind_ = Kind::decreasing;
      c1_ = direction / d->v_m();
      c0_ = -c1_ * v0;
      base_ = direction * F * d->mu_m();
      span_ = direction * F * (d->mu_s() - d->mu_m());
      slope_ = F * (d->mu_s() - d->mu_m()) / d->v_m();  // df/dy = slope · exp(…)
    } else if (const auto* s = dynamic_cast<const StribeckLaw*>(&law)) {
      // u = w / v_m = b0 + b1 y; f = s F μ_s − s F (3/2)(μ_s − μ_m)(u − u³/3)
      kind_ = Kind::stribeck;
      c1_ = -direction / s->v_m();
      c0_ = direction * v0 / s->v_m();
      base_ = direction * F * s->mu_s();
      span_ = direction * F * 1.5 * (s->mu_s() - s->mu_m());
      slope_ = F * 1.5 * (s->mu_s() - s->mu_m()) / s->v_m();  // df/dy = slope · (1 − u²)
    }
  }
  /// f(y).
  double force(double y) const {
    switch (kind_) {
      case Kind::decreasing: return base_ + span_ * std::exp(c0_ + c1_ * y);
      case Kind::stribeck: {
        const double u = c0_ + c1_ * y;
        return base_ - span_ * (u - u * u * u / 3.0);
      }
      case Kind::other: break;
    }
    return sign_ * F_ * law_->mu_plus_continued(sign_ * (v0_ - y));
  }
  /// f(y) and df/dy together (one exponential for the decreasing law).
  void force_and_slope(double y, double& f, double& slope) const {
    switch (kind_) {
      case Kind::decreasing: {
        const double e = std::exp(c0_ + c1_ * y);
        f = base_ + span_ * e;
        slope = slope_ * e;
        return;
      }
      case Kind::stribeck: {
        const double u = c0_ + c1_ * y;
        f = base_ - span_ * (u - u * u * u / 3.0);
        slope = slope_ * (1.0 - u * u);
        return;
      }
      case Kind::other: break;
    }
    const double w = sign_ * (v0_ - y);
    f = sign_ * F_ * law_->mu_plus_continued(w);
    slope = -F_ * law_->dmu_plus_continued(w);
  }

  /// The longest Taylor series a jet fills (orders 0 … kJetSize − 1).
  static constexpr std::size_t kJetSize = 32;
  /// The law's auxiliary series along a Taylor expansion, filled order by order (decreasing:
  /// the exponential; Stribeck: u and u²). Left uninitialised: jet() writes each order before
  /// it reads it.
  struct JetWork {
    std::array<double, kJetSize> a, b;
  };
  /// Whether jet() applies: the built-in decreasing and Stribeck laws. Other laws have no Taylor
  /// kernel, and the Taylor method falls back to DOP853 for them.
  bool has_jet() const { return kind_ != Kind::other; }
  /// Order k (< kJetSize) of the Taylor series of f(y(τ)) and of df/dy(y(τ)), from those of y
  /// (y[0 … k]) and of y' (dy[0 … k−1], dy_j = (j+1) y_{j+1}), with the orders below k held in
  /// `work`; called for k = 0, 1, 2, … in turn. Automatic differentiation of the formulas of
  /// force_and_slope():
  ///   decreasing: e = exp(c0 + c1 y), e' = c1 y' e, so k e_k = c1 Σ_{j<k} dy_j e_{k−1−j};
  ///   Stribeck:   u = c0 + c1 y, u²_k = Σ u_j u_{k−j}, u³_k = Σ u²_j u_{k−j}.
  /// The exponential is evaluated once, at k = 0; the rest are sums (dot_reversed).
  void jet(std::size_t k, const double* y, const double* dy, JetWork& work, double& f, double& slope) const {
    switch (kind_) {
      case Kind::decreasing: return jet<Kind::decreasing>(k, y, dy, work, f, slope);
      case Kind::stribeck: return jet<Kind::stribeck>(k, y, dy, work, f, slope);
      case Kind::other: break;
    }
    f = slope = 0.0;  // no kernel: callers check has_jet()
  }
  /// jet() for a law kind known at compile time (K == kind()), so that a Taylor expansion's
  /// loop over the orders has no branch on the law.
  template <Kind K>
  [[gnu::always_inline]] void jet(std::size_t k, const double* y, const double* dy, JetWork& work, double& f,
                                  double& slope) const {
    if constexpr (K == Kind::decreasing) {
      auto& e = work.a;
      e[k] = k == 0 ? std::exp(c0_ + c1_ * y[0]) : c1_ * reciprocal(k) * dot_reversed(dy, e.data(), k);
      f = (k == 0 ? base_ : 0.0) + span_ * e[k];
      slope = slope_ * e[k];
    } else if constexpr (K == Kind::stribeck) {
      auto& u = work.a;
      auto& u2 = work.b;
      u[k] = (k == 0 ? c0_ : 0.0) + c1_ * y[k];
      u2[k] = dot_reversed(u.data(), u.data(), k + 1);
      const double cube = dot_reversed(u2.data(), u.data(), k + 1);
      f = (k == 0 ? base_ : 0.0) - span_ * (u[k] - cube / 3.0);
      slope = slope_ * ((k == 0 ? 1.0 : 0.0) - u2[k]);
    } else {
      f = slope = 0.0;
    }
  }
  Kind kind() const { return kind_; }
  /// The decreasing law's folded constants: f = base + span·exp(c0 + c1·y).
  struct ExponentialForm {
    double c0, c1, base, span;
  };
  ExponentialForm exponential_form() const { return {c0_, c1_, base_, span_}; }
  /// Σ_{j<n} a_j b_{n−1−j}, the Cauchy-product term of the series recurrences, with four partial
  /// sums: the recurrences are a chain of such sums, and one accumulator would make its latency
  /// n multiply-adds long.
  [[gnu::always_inline]] static double dot_reversed(const double* a, const double* b, std::size_t n) {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    std::size_t j = 0;
    for (; j + 4 <= n; j += 4) {
      s0 += a[j] * b[n - 1 - j];
      s1 += a[j + 1] * b[n - 2 - j];
      s2 += a[j + 2] * b[n - 3 - j];
      s3 += a[j + 3] * b[n - 4 - j];
    }
    for (; j < n; ++j) s0 += a[j] * b[n - 1 - j];
    return (s0 + s1) + (s2 + s3);
  }
  /// 1/k for k < kJetSize + 1, from a table (a division in the recurrences' chain costs its latency).
  static double reciprocal(std::size_t k) {
    static constexpr auto table = [] {
      std::array<double, kJetSize + 1> t{};
      for (std::size_t i = 1; i <= kJetSize; ++i) t[i] = 1.0 / static_cast<double>(i);
      return t;
    }();
    return table[k];
  }

 private:
  const FrictionLaw* law_ = nullptr;
  Kind kind_ = Kind::other;
  double sign_ = 1.0, v0_ = 0.0, F_ = 1.0;
  double c0_ = 0.0, c1_ = 0.0, base_ = 0.0, span_ = 0.0, slope_ = 0.0;
};

}  // namespace quench
