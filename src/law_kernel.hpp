#pragma once
// The friction law as the integrators' right-hand sides evaluate it, at every stage: the built-in
// laws' formulas inlined (the same expressions as friction.cpp, so the values are bit-identical),
// any other law through its virtual functions. The virtual call cost more than the formula.
#include <cmath>

#include "quench/friction.hpp"

namespace quench {

class LawKernel {
 public:
  explicit LawKernel(const FrictionLaw& law) : law_(&law) {
    if (const auto* d = dynamic_cast<const DecreasingLaw*>(&law)) {
      kind_ = Kind::decreasing;
      base_ = d->mu_m();
      span_ = d->mu_s() - d->mu_m();
      slope_ = -span_ / d->v_m();
      v_m_ = d->v_m();
    } else if (const auto* s = dynamic_cast<const StribeckLaw*>(&law)) {
      kind_ = Kind::stribeck;
      base_ = s->mu_s();
      span_ = 1.5 * (s->mu_s() - s->mu_m());
      slope_ = -1.5 * (s->mu_s() - s->mu_m()) / s->v_m();
      v_m_ = s->v_m();
    }
  }
  /// FrictionLaw::mu_plus_continued(w).
  double mu(double w) const {
    switch (kind_) {
      case Kind::decreasing: return base_ + span_ * std::exp(-w / v_m_);
      case Kind::stribeck: {
        const double x = w / v_m_;
        return base_ - span_ * (x - x * x * x / 3.0);
      }
      case Kind::other: break;
    }
    return law_->mu_plus_continued(w);
  }
  /// FrictionLaw::dmu_plus_continued(w).
  double dmu(double w) const {
    switch (kind_) {
      case Kind::decreasing: return slope_ * std::exp(-w / v_m_);
      case Kind::stribeck: {
        const double x = w / v_m_;
        return slope_ * (1.0 - x * x);
      }
      case Kind::other: break;
    }
    return law_->dmu_plus_continued(w);
  }
  /// mu(w) and dmu(w) together: one exp for the exponential law.
  void both(double w, double& value, double& derivative) const {
    if (kind_ == Kind::decreasing) {
      const double e = std::exp(-w / v_m_);
      value = base_ + span_ * e;
      derivative = slope_ * e;
      return;
    }
    value = mu(w);
    derivative = dmu(w);
  }

 private:
  enum class Kind { other, decreasing, stribeck };
  const FrictionLaw* law_;
  Kind kind_ = Kind::other;
  double base_ = 0.0, span_ = 0.0, slope_ = 0.0, v_m_ = 1.0;
};

}  // namespace quench
