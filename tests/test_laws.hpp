#pragma once
// Friction laws used only by tests.
#include <string>
#include <vector>

#include "quench/friction.hpp"

namespace quench::test {

/// μ₊(w) = μ0 + c w: in pure slip the ODE is linear, with a closed-form (matrix-exponential)
/// solution; its continuation past w = 0 is the same line.
class LinearLaw final : public FrictionLaw {
 public:
  LinearLaw(double mu0, double c) : mu0_(mu0), c_(c) {}
  std::string name() const override { return "linear"; }
  double mu_plus(double w) const override { return mu0_ + c_ * w; }
  double dmu_plus(double) const override { return c_; }
  double velocity_scale() const override { return 1.0; }
  std::vector<LawParameter> parameters() const override { return {}; }

 private:
  double mu0_, c_;
};

}  // namespace quench::test
