#include "quench/model/friction.hpp"

#include <cmath>

#include "quench/core/error.hpp"

namespace quench {

double FrictionLaw::mu(double v) const {
  if (v > 0.0) return mu_plus(v);
  if (v < 0.0) return -mu_plus(-v);
  return 0.0;
}
double FrictionLaw::dmu(double v) const { return dmu_plus(std::abs(v)); }

double FrictionLaw::mu_plus_continued(double w) const {
  return w >= 0.0 ? mu_plus(w) : mu_plus(0.0) + dmu_plus(0.0) * w;
}

double FrictionLaw::dmu_plus_continued(double w) const { return w >= 0.0 ? dmu_plus(w) : dmu_plus(0.0); }

LevelsLaw::LevelsLaw(double mu_s, double mu_m, double v_m) : mu_s_(mu_s), mu_m_(mu_m), v_m_(v_m) {
  require_positive(mu_s, "mu_s");
  require_nonnegative(mu_m, "mu_m");
  require_positive(v_m, "v_m");
  require(mu_m <= mu_s, "mu_m", "must not exceed mu_s (the law must not rise from its static level)");
}
std::vector<LawParameter> LevelsLaw::parameters() const {
  return {{"mu_s", mu_s_, "static coefficient, > 0"},
          {"mu_m", mu_m_, "minimum (Stribeck) or large-slip limit (decreasing), 0 <= mu_m <= mu_s"},
          {"v_m", v_m_, "velocity scale, > 0 (units of v0)"}};
}

double StribeckLaw::mu_plus(double w) const {
  const double x = w / v_m_;
  return mu_s_ - 1.5 * (mu_s_ - mu_m_) * (x - x * x * x / 3.0);
}
double StribeckLaw::dmu_plus(double w) const {
  const double x = w / v_m_;
  return -1.5 * (mu_s_ - mu_m_) / v_m_ * (1.0 - x * x);
}

double DecreasingLaw::mu_plus(double w) const { return mu_m_ + (mu_s_ - mu_m_) * std::exp(-w / v_m_); }
double DecreasingLaw::dmu_plus(double w) const { return -(mu_s_ - mu_m_) / v_m_ * std::exp(-w / v_m_); }

}  // namespace quench
