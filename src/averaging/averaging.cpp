#include "quench/averaging/averaging.hpp"

#include <cmath>
#include <numbers>
#include <string_view>

#include "averaging_kernels.hpp"
#include "quench/core/error.hpp"

namespace quench {

void AveragingOptions::validate() const {
  quadrature.validate();
  require(panel_nodes >= 2 && panel_nodes <= 64, "panel_nodes", "must be in [2, 64], got " + std::to_string(panel_nodes));
  require(panel_resolution > 0.0 && panel_resolution <= 4.0, "panel_resolution",
          "must be in (0, 4], got " + format_number(panel_resolution));
}

namespace detail {
double jump_term(double static_level, double a_T, double g_at_tau1) {
  const double j = 2.0 * static_level / (std::numbers::pi * a_T * g_at_tau1);
  // Finite for every a_T ≥ ~1e-300; below (subnormal a_T) it exceeds the largest double: a
  // clear error instead of an infinite slope.
  if (!std::isfinite(j))
    throw InputError("a_T", "the jump term 2 mu(0+)/(pi a_T g(tau1)) of the slope overflows double at a_T = " +
                                format_number(a_T) + ", g(tau1) = " + format_number(g_at_tau1) +
                                " (a_T is too small to represent the effective slope)");
  return j;
}
}  // namespace detail

namespace {

// a_T = 0: the effective law is the law itself.
class LawKernel final : public AveragingKernel {
 public:
  explicit LawKernel(const FrictionLaw& law) : law_(law) {}
  EffectiveFrictionPoint evaluate_nonnegative(double w) const override {
    require(w > 0.0, "v", "effective friction at zero slip without dither (a_T = 0) is set-valued");
    EffectiveFrictionPoint p;
    p.value = law_.mu_plus(w);
    p.slope = law_.dmu_plus(w);
    return p;
  }
  const char* name() const override { return "law"; }

 private:
  const FrictionLaw& law_;
};

}  // namespace

double sign_change_time(const Waveform& waveform, double a_T, double w) {
  // H(τ1) = G_max − w/a_T, written as (a_T G_max − w)/a_T so the difference is formed once.
  const double d = a_T * waveform.G_max() - w;
  return waveform.shape().solve_H(d / (a_T * waveform.scale()));
}

EffectiveFriction::EffectiveFriction(const FrictionLaw& law, const Waveform& waveform, double a_T,
                                     const AveragingOptions& options)
    : law_(&law), a_T_(a_T) {
  require_nonnegative(a_T, "a_T");
  options.validate();
  if (a_T == 0.0) {
    kernel_ = std::make_unique<LawKernel>(law);
    return;
  }
  // Below a_T G_max the law's layers around the sign changes are v_m/(a_T g) wide in fast time;
  // near 1e-16·τ1 they are below the resolution of τ in double precision (μ̄' loses ~3e-17·a_T/v_m
  // relative, tests/studies/hard_cases_test.cpp), so beyond 1e12 the answer would be noise.
  if (!(a_T <= kMaxDitherToVelocityScale * law.velocity_scale()))
    throw InputError("a_T", "a_T/v_m = " + format_number(a_T / law.velocity_scale(), 6) +
                                " exceeds 1e12: the friction law's boundary layers (width v_m/a_T) are below double-precision "
                                "resolution of the fast time, so the effective slope cannot be computed (the law is "
                                "effectively discontinuous: use its Coulomb limit)");
  if (options.method == AveragingMethod::automatic) {
    kernel_ = detail::make_stribeck_kernel(law, waveform, a_T);
    if (!kernel_) kernel_ = detail::make_decreasing_kernel(law, waveform, a_T, options);
  }
  if (!kernel_) kernel_ = detail::make_quadrature_kernel(law, waveform, a_T, options);
}

EffectiveFriction::~EffectiveFriction() = default;
EffectiveFriction::EffectiveFriction(EffectiveFriction&&) noexcept = default;
EffectiveFriction& EffectiveFriction::operator=(EffectiveFriction&&) noexcept = default;

EffectiveFrictionPoint EffectiveFriction::evaluate(double v) const {
  require_finite(v, "v");
  EffectiveFrictionPoint p = kernel_->evaluate_nonnegative(std::abs(v));
  if (v < 0.0) p.value = -p.value;  // μ̄ odd, μ̄' even
  if (v == 0.0) p.value = 0.0;      // exactly, by oddness (the kernels leave rounding there)
  return p;
}

const char* EffectiveFriction::kernel_name() const { return kernel_->name(); }

bool has_structured_kernel(const FrictionLaw& law) {
  // the dispatcher's own choice for a representative column (the kernels depend on the law's
  // family, not on the waveform or a_T)
  const double a_T = law.velocity_scale();
  return EffectiveFriction(law, Waveform::sine(), a_T).kernel_name() != std::string_view("quadrature");
}

}  // namespace quench
