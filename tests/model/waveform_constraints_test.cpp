#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "quench/model/waveform_constraints.hpp"

using namespace quench;
using std::numbers::pi;

TEST_CASE("constraint rows evaluate g, g/sin t and g' exactly", "[constraints]") {
  const std::vector<double> b{1.0, -0.2, 0.05, 0.01};
  const Waveform w = Waveform::fourier(b);
  WaveformConstraints c;
  c.slew_rate = 2.0;
  for (double t : {0.0, 1e-6, 0.4, 1.2, 0.5 * pi}) {
    const double g = w.g_half(t);
    double gp = 0.0;
    for (std::size_t j = 0; j < b.size(); ++j) gp += (2.0 * static_cast<double>(j) + 1) * b[j] * std::cos((2.0 * static_cast<double>(j) + 1) * t);
    const double q = t > 0 ? g / std::sin(t) : 1.0 - 0.6 + 0.25 + 0.07;  // q(0) = Σ k b_k
    CHECK(constraint_violation({ConstraintFamily::positivity, t}, c, b) == Approx(-q).epsilon(1e-10));
    CHECK(constraint_violation({ConstraintFamily::peak, t}, c, b) == Approx(g - 1.0).margin(1e-14));
    CHECK(constraint_violation({ConstraintFamily::slew_up, t}, c, b) == Approx(gp - 2.0).margin(1e-13));
    CHECK(constraint_violation({ConstraintFamily::slew_down, t}, c, b) == Approx(-gp - 2.0).margin(1e-13));
  }
}

TEST_CASE("the continuum check finds the Gibbs overshoot of a square-wave series", "[constraints]") {
  const Waveform s = Waveform::square_series(32);
  const ContinuumCheck check = check_continuum(s.sine_coefficients(), WaveformConstraints{});
  REQUIRE(!check.maxima.empty());
  CHECK(check.maxima.front().family == ConstraintFamily::peak);
  CHECK(check.worst == Approx(s.peak() - 1.0).epsilon(1e-10));  // Waveform's own peak search, independent scan
  // a positive waveform under its peak: feasible
  CHECK(check_continuum(std::vector<double>{0.9}, WaveformConstraints{}).worst <= 0.0);
}

TEST_CASE("a slew or coefficient bound that rules the normalisation out is named with its bound", "[constraints]") {
  // Bounds from g(0) = 0, |g'| <= s (so |g| <= s t on [0, pi/2]) and |g| <= sum |b_k|:
  // unit peak needs s >= 2/pi and K c >= 1; unit rms needs s >= 2 sqrt(3)/pi and K c^2/2 >= 1.
  WaveformConstraints peak, rms;
  rms.normalisation = Normalisation::unit_rms;
  peak.slew_rate = 0.1;  // max g <= 0.1 pi/2 = 0.15708
  CHECK_THAT(normalisation_contradiction(peak, 4), Catch::Contains("max g <= s pi/2 = 0.1571"));
  CHECK(normalisation_contradiction(peak, 4) == normalisation_contradiction(peak, 8));  // the same at every K
  peak.slew_rate = 2.0 / pi + 1e-9;
  CHECK(normalisation_contradiction(peak, 4).empty());
  rms.slew_rate = 0.5;  // rms <= 0.5 pi/(2 sqrt 3) = 0.45345
  CHECK_THAT(normalisation_contradiction(rms, 4), Catch::Contains("rms <= s pi/(2 sqrt 3) = 0.4534"));
  rms.slew_rate = 2.0 * std::sqrt(3.0) / pi + 1e-9;
  CHECK(normalisation_contradiction(rms, 4).empty());
  // The rms bound is the triangle's: slope 2/pi at peak 1, rms 1/sqrt 3, so slope s gives s pi/(2 sqrt 3).
  CHECK(Waveform::triangle().moments().rms == Approx(1.0 / std::sqrt(3.0)).epsilon(1e-9));
  WaveformConstraints c;
  c.coefficient_bound = 0.2;
  CHECK_THAT(normalisation_contradiction(c, 4), Catch::Contains("K c = 0.8"));
  CHECK(normalisation_contradiction(c, 5).empty());
  c.normalisation = Normalisation::unit_rms;  // K c^2/2 = 0.08 at K = 4; 1 needs K = 50
  CHECK_THAT(normalisation_contradiction(c, 4), Catch::Contains("at most 0.08"));
  CHECK(normalisation_contradiction(c, 50).empty());
}
