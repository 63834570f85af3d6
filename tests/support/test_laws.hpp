#pragma once
// Friction laws used only by tests.
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include "quench/model/friction.hpp"

namespace quench::test {

// Forwards every call to another law: not a DecreasingLaw or StribeckLaw to the kernel.
class OpaqueLaw final : public FrictionLaw {
 public:
  explicit OpaqueLaw(const FrictionLaw& inner) : inner_(inner) {}
  std::string name() const override { return inner_.name(); }
  double mu_plus(double w) const override { return inner_.mu_plus(w); }
  double dmu_plus(double w) const override { return inner_.dmu_plus(w); }
  double mu_plus_continued(double w) const override { return inner_.mu_plus_continued(w); }
  double dmu_plus_continued(double w) const override { return inner_.dmu_plus_continued(w); }
  double velocity_scale() const override { return inner_.velocity_scale(); }
  std::vector<LawParameter> parameters() const override { return inner_.parameters(); }

 private:
  const FrictionLaw& inner_;
};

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

/// The exact state z = (x, x') at time t of a positive-slip phase under LinearLaw(mu0, c) from
/// z0 at t = 0: z' = A z + b, A = [[0, 1], [−1, −2ζ − F c]], b = (0, F(μ0 + c v0)), by the
/// matrix exponential around the equilibrium.
inline Eigen::Vector2d linear_slip_solution(double zeta, double F, double mu0, double c, double v0,
                                            const Eigen::Vector2d& z0, double t) {
  Eigen::Matrix2d A;
  A << 0, 1, -1, -2 * zeta - F * c;
  const Eigen::Vector2d b(0, F * (mu0 + c * v0));
  const Eigen::Vector2d z_star = -A.inverse() * b;
  return z_star + (A * t).exp() * (z0 - z_star);
}

}  // namespace quench::test
