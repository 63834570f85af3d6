#pragma once
// The right-hand side of a slip phase, compiled from the requested effects (simulate.cpp picks
// one instance per run): shared by the Runge–Kutta steppers (pointwise, operator()) and the Taylor
// stepper (its constants, friction kernels and forcing).
#include <array>
#include <cstddef>

#include "forcing.hpp"
#include "law_kernel.hpp"
#include "quench/simulate/simulate.hpp"

namespace quench::detail {

// The right-hand side, assembled at compile time from the requested effects and outputs: the
// state is (x, y); with the energy balance (Extra::work) also (W_damping, W_friction, W_dither);
// with the variational equations (Extra::variational) also Φ = ∂(x, y)/∂(x0, y0) row by row
// (Φ00, Φ01, Φ10, Φ11) and ∫ tr J dt, the Liouville exponent.
// Time is an offset τ from the current time of the run: the waveforms carry their own phases and
// are evaluated at φ + R·τ on the smooth piece the step lies on (waveform_breaks.hpp), so neither
// the rounding of large absolute times nor the side of a jump can disturb a stage.
enum class Extra { none, work, variational };

template <bool Damping, bool Tangential, bool Normal, Extra X>
struct Rhs {
  static constexpr bool Work = X == Extra::work, Var = X == Extra::variational;
  static constexpr bool kDamping = Damping, kTangential = Tangential, kNormal = Normal;
  static constexpr std::size_t N = Work ? 5 : (Var ? 7 : 2);
  using Vec = std::array<double, N>;
  SlipFriction positive, negative;  // the friction force in each slip direction (law_kernel.hpp)
  double zeta, F, v0;
  detail::Forcing<Tangential, Normal> forcing;
  explicit Rhs(const SimulationModel& model)
      : positive(*model.law, 1.0, model.v0, model.F),
        negative(*model.law, -1.0, model.v0, model.F),
        zeta(model.zeta),
        F(model.F),
        v0(model.v0),
        forcing(model) {}
  double normal_force(double tau) const {
    if constexpr (Normal) return F * (1.0 + forcing.load_modulation(tau));
    else return F;
  }
  // Continued past w = 0: a step that holds an event sees a smooth right-hand side; the event is
  // then located on its dense output and only the part before it is kept. Written so that the
  // chain y → friction → x'' is as short as it can be (the forcing and the rest of x'' do not
  // depend on the friction and overlap with it).
  /// The friction force of slip direction `sign` (+1 or −1).
  const SlipFriction& friction(double sign) const { return sign > 0.0 ? positive : negative; }
  void operator()(double tau, const Vec& s, double sign, Vec& ds) const { (*this)(tau, s, friction(sign), ds); }
  /// The right-hand side with the slip direction's friction already chosen (a step's stages all
  /// share it).
  [[gnu::always_inline]] void operator()(double tau, const Vec& s, const SlipFriction& friction, Vec& ds) const {
    const double x = s[0], y = s[1];
    double g = 0.0;
    if constexpr (Tangential) g = forcing.dither(tau);
    double rest = g - x;  // x'' without friction
    if constexpr (Damping) rest -= 2.0 * zeta * y;
    double load = 1.0;  // F(t)/F
    if constexpr (Normal) load = 1.0 + forcing.load_modulation(tau);
    double f = 0.0, slope = 0.0;
    if constexpr (Var) friction.force_and_slope(y, f, slope);
    else f = friction.force(y);
    if constexpr (Normal) f *= load;
    ds[0] = y;
    ds[1] = rest + f;
    if constexpr (Work) {
      ds[2] = Damping ? -2.0 * zeta * y * y : 0.0;
      ds[3] = f * y;
      ds[4] = g * y;
    }
    if constexpr (Var) {
      // J = [[0, 1], [−1, c]], c = ∂x''/∂x' = −2ζ − F(t) μ₊'(w); Φ' = J Φ
      double c = load * slope;
      if constexpr (Damping) c -= 2.0 * zeta;
      ds[2] = s[4];
      ds[3] = s[5];
      ds[4] = -s[2] + c * s[4];
      ds[5] = -s[3] + c * s[5];
      ds[6] = c;  // tr J
    }
  }
};


}  // namespace quench::detail
