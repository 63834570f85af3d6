// Stribeck law: its smooth part is the cubic a1 u + a3 u³, so with ⟨G⟩ = ⟨G³⟩ = 0 (21) the
// average is exact for any waveform given τ1 and g(τ1) ((22)–(24), (32)–(33)):
//   μ̄ = μ_s ⟨sign u⟩ + (a1 + 3 a3 a_T² ⟨G²⟩) v + a3 v³,  ⟨sign u⟩ = 1 − 2τ1/π.
#include <numbers>

#include "averaging_kernels.hpp"

namespace quench::detail {

namespace {

class StribeckKernel final : public AveragingKernel {
 public:
  StribeckKernel(const StribeckLaw& law, const Waveform& w, double a_T) : law_(law), w_(w), a_(a_T) {
    dither_ = 3.0 * law.a3() * a_T * a_T * w.mean_G2();
  }
  EffectiveFrictionPoint evaluate_nonnegative(double v) const override {
    EffectiveFrictionPoint p;
    if (a_ * w_.G_max() - v <= 0.0) {
      p.value = law_.mu_plus(v) + dither_ * v;
      p.slope = law_.dmu_plus(v) + dither_;
      return p;
    }
    p.sign_change = true;
    p.tau1 = sign_change_time(w_, a_, v);
    p.jump_term = jump_term(law_.mu_s(), a_, w_.g_half(p.tau1));
    p.value = law_.mu_s() * (1.0 - 2.0 * p.tau1 / std::numbers::pi) + (law_.a1() + dither_) * v + law_.a3() * v * v * v;
    p.slope = p.jump_term + law_.a1() + dither_ + 3.0 * law_.a3() * v * v;
    return p;
  }
  const char* name() const override { return "stribeck"; }

 private:
  const StribeckLaw& law_;
  Waveform w_;
  double a_;
  double dither_;  // 3 a3 a_T² ⟨G²⟩
};

}  // namespace

std::unique_ptr<AveragingKernel> make_stribeck_kernel(const FrictionLaw& law, const Waveform& w, double a_T) {
  const auto* s = dynamic_cast<const StribeckLaw*>(&law);
  if (s == nullptr) return nullptr;
  return std::make_unique<StribeckKernel>(*s, w, a_T);
}

}  // namespace quench::detail
