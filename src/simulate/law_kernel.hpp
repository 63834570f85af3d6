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
#include <cmath>

#include "quench/model/friction.hpp"

namespace quench {

class SlipFriction {
 public:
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

 private:
  enum class Kind { other, decreasing, stribeck };
  const FrictionLaw* law_ = nullptr;
  Kind kind_ = Kind::other;
  double sign_ = 1.0, v0_ = 0.0, F_ = 1.0;
  double c0_ = 0.0, c1_ = 0.0, base_ = 0.0, span_ = 0.0, slope_ = 0.0;
};

}  // namespace quench
