// The right-hand side inlines the built-in laws and waveform shapes (src/simulate/law_kernel.hpp,
// PiecewiseWave); any other law or shape goes through its virtual functions. The reference here
// is that virtual path: wrappers that forward to a built-in law or shape but are not recognised
// as one. The inlined shapes evaluate the same expressions and must give runs equal to the last
// bit; the inlined laws fold each slip direction's constants into their formulas (one
// multiply-add before the exponential, none after), which rounds differently by a few ulps of μ,
// so their runs must agree to rounding: the same steps and events, states to 1e-12.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

#include "quench/model/friction.hpp"
#include "quench/simulate/simulate.hpp"
#include "quench/model/waveform_shapes.hpp"
#include "law_kernel.hpp"
#include "test_laws.hpp"
#include "tolerances.hpp"

using namespace quench;

namespace {

// Forwards every call to another shape: not a built-in shape to PiecewiseWave.
class OpaqueShape final : public WaveformShape {
 public:
  explicit OpaqueShape(std::shared_ptr<const WaveformShape> inner) : inner_(std::move(inner)) {}
  WaveformKind kind() const override { return inner_->kind(); }
  double g_half(double t) const override { return inner_->g_half(t); }
  double H(double tau) const override { return inner_->H(tau); }
  std::vector<double> breakpoints() const override { return inner_->breakpoints(); }
  double curvature_bound() const override { return inner_->curvature_bound(); }
  double solve_H(double h) const override { return inner_->solve_H(h); }
  WaveformMoments moments() const override { return inner_->moments(); }

 private:
  std::shared_ptr<const WaveformShape> inner_;
};

SimulationModel model(const FrictionLaw& law, const Waveform& w) {
  SimulationModel m;
  m.law = &law;
  m.v0 = 0.3;
  m.tangential = TangentialDither{w, 3.0, 10.0};
  return m;
}

// The Runge–Kutta kernels are compared here (a law or shape without a Taylor kernel would run
// DOP853 under method = taylor, so both sides must use the pair).
IntegratorOptions rk_pair() {
  IntegratorOptions o;
  o.method = IntegrationMethod::dop853;
  return o;
}

// bit_exact: states equal to the last bit; otherwise within `tol` (relative to max(1, |value|)).
void require_same(const SimulationSummary& a, const SimulationSummary& b, double tol = 0.0) {
  auto close = [tol](double u, double v) { return std::abs(u - v) <= tol * std::max(1.0, std::abs(u)); };
  REQUIRE(a.termination == b.termination);
  CHECK(a.steps == b.steps);
  CHECK(a.rejected == b.rejected);
  CHECK(a.stick_events + a.reversal_events == b.stick_events + b.reversal_events);
  CHECK(close(a.final_state.x, b.final_state.x));
  CHECK(close(a.final_state.y, b.final_state.y));
  CHECK(a.variational.has_value() == b.variational.has_value());
  if (a.variational && b.variational) {
    for (int i = 0; i < 4; ++i) CHECK(close(a.variational->phi[i], b.variational->phi[i]));
    CHECK(close(a.variational->trace_integral, b.variational->trace_integral));
  }
}

}  // namespace

TEST_CASE("the inlined friction force is the law's to a few ulps in both slip directions", "[simulate][kernels]") {
  // SlipFriction(y) = s F mu+(s (v0 - y)) and its slope -F mu+'(w), against FrictionLaw's own
  // expressions, over slips from well past zero (the continuation) to 20 v_m.
  const DecreasingLaw decreasing(0.4, 0.29, 0.2);
  const StribeckLaw stribeck(0.4, 0.29, 0.5);
  for (const FrictionLaw* law : {static_cast<const FrictionLaw*>(&decreasing), static_cast<const FrictionLaw*>(&stribeck)}) {
    for (double sign : {1.0, -1.0}) {
      const double v0 = 0.7, F = 1.3;
      const SlipFriction friction(*law, sign, v0, F);
      for (int i = 0; i <= 400; ++i) {
        const double w = -0.2 + 4.2 * i / 400.0, y = v0 - sign * w;
        const double expected = sign * F * law->mu_plus_continued(w), slope = -F * law->dmu_plus_continued(w);
        double f = 0.0, df = 0.0;
        friction.force_and_slope(y, f, df);
        INFO(law->name() << " sign " << sign << " w " << w);
        CHECK(std::abs(friction.force(y) - expected) <= test::inlined_law_rel * std::max(std::abs(expected), 0.4 * F));
        CHECK(f == friction.force(y));
        CHECK(std::abs(df - slope) <= test::inlined_law_rel * std::max(std::abs(slope), std::abs(law->dmu_plus_continued(0.0)) * F));
      }
    }
  }
}

TEST_CASE("inlined friction laws give the virtual path's runs to rounding", "[simulate][kernels]") {
  const DecreasingLaw decreasing(0.4, 0.29, 0.2);
  const StribeckLaw stribeck(0.4, 0.29, 0.5);
  for (const FrictionLaw* law : {static_cast<const FrictionLaw*>(&decreasing), static_cast<const FrictionLaw*>(&stribeck)}) {
    const test::OpaqueLaw opaque(*law);
    for (bool variational : {false, true}) {
      IntegratorOptions o = rk_pair();
      o.variational = variational;
      const Waveform w = Waveform::triangle();
      const auto fast = simulate(model(*law, w), {}, 60.0, o);
      const auto slow = simulate(model(opaque, w), {}, 60.0, o);
      INFO(law->name());
      REQUIRE(fast.stick_events + fast.reversal_events > 4);  // the events' paths are exercised
      require_same(fast, slow, test::inlined_run_rel);
    }
  }
}

TEST_CASE("inlined waveform shapes give the virtual path's runs to the last bit", "[simulate][kernels]") {
  const DecreasingLaw law(0.4, 0.29, 0.2);
  for (const Waveform& builtin : {Waveform::sine(), Waveform::triangle(), Waveform::square()}) {
    const Waveform scaled = builtin.scaled(0.75);  // the scale is applied as Waveform::g_half does
    const Waveform opaque(std::make_shared<OpaqueShape>(std::shared_ptr<const WaveformShape>(
                              &scaled.shape(), [](const WaveformShape*) {})),
                          scaled.scale());
    const auto fast = simulate(model(law, scaled), {}, 60.0, rk_pair());
    const auto slow = simulate(model(law, opaque), {}, 60.0, rk_pair());
    require_same(fast, slow);
  }
}
