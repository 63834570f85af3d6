// PiecewiseWave: the forcing as the integrators see it (phase carried with the run, values on the
// step's smooth piece). Checked against the waveform's own g(t) and exact break phases.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>
#include <numbers>

#include "quench/model/waveform_breaks.hpp"
#include "quench/model/waveform_shapes.hpp"

using namespace quench;
using std::numbers::pi;

TEST_CASE("a piece that starts on a jump is evaluated on the side it integrates, at any t", "[waveform_breaks]") {
  // Square wave at R = 10: g jumps from +1 to −1 at phase π. A run standing exactly on the jump
  // (t = (2πk + π)/R as computed in floating point, k up to 1e5) must see the piece after it:
  // −1 at offset 0, and the piece ends one half period later.
  const Waveform sq = Waveform::square();
  const double R = 10.0;
  for (double k : {0.0, 1.0, 1e3, 1e5}) {
    PiecewiseWave w(sq, R);
    const double t = (2 * pi * k + pi) / R;
    w.start(t);
    INFO("k = " << k);
    CHECK(w.value(0.0) == -1.0);
    CHECK(w.value(1e-9) == -1.0);
    CHECK(w.to_piece_end() == Approx(pi / R).epsilon(1e-9));
    // landing on the piece's end selects the next piece exactly: +1 from its first instant
    w.advance(w.to_piece_end(), true);
    CHECK(w.phase() == 0.0);
    CHECK(w.value(0.0) == 1.0);
  }
}

TEST_CASE("offset evaluation matches g(R t) and the carried phase does not drift", "[waveform_breaks]") {
  // Triangle (kinks at π/2, 3π/2, breaks also at 0 and π): advance through 1000 periods in
  // irregular steps that stop on every break, compare with the exact triangle at the same times
  // (time summed in long double: a double sum of 10⁵ steps drifts by ~1e-9 on its own).
  const Waveform tri = Waveform::triangle();
  const double R = 9.0;
  PiecewiseWave w(tri, R);
  const long double two_pi = 2 * std::numbers::pi_v<long double>;
  auto exact = [&](long double phase) {
    const long double r = phase - two_pi * std::floor(phase / two_pi), q = two_pi / 4;
    return static_cast<double>(r < q ? r / q : (r < 3 * q ? 2 - r / q : r / q - 4));
  };
  long double t = 0.0L;
  w.start(0.0);
  double worst = 0.0;
  int i = 0, steps = 0;
  while (t < two_pi * 1000 / R) {
    const double h = std::min(0.013 * (1.0 + (i++ % 7)), w.to_piece_end());
    const bool on_end = h == w.to_piece_end();
    for (double c : {0.0, 0.3, 1.0}) worst = std::max(worst, std::abs(w.value(c * h) - exact(R * (t + c * h))));
    w.advance(h, on_end);
    t += h;
    ++steps;
  }
  INFO(steps << " steps");
  CHECK(worst <= 1e-12);
}

TEST_CASE("curvature bounds bound the second derivative of every built-in shape", "[waveform_breaks]") {
  // Second differences over a fine grid inside the smooth pieces never exceed the bound (for a
  // piecewise-linear shape they vanish); the Fourier bound Σ k² |b_k| is attained by g'' at the
  // point where every sin(kt) has the sign of b_k (t = π/2 for b_k ≥ 0 alternating as below).
  const std::vector<double> b{1.0, -0.3, 0.2, -0.05};
  const std::vector<Waveform> shapes{Waveform::sine(), Waveform::triangle(), Waveform::square(),
                                     Waveform::fourier(b), Waveform::sampled({0.0, 0.7, 1.0, 0.7, 0.0})};
  for (const Waveform& g : shapes) {
    const auto breaks = phase_breaks(g);
    const double bound = g.curvature_bound();
    const double d = 1e-4;
    double worst = 0.0;
    for (double t = 2 * d; t < 2 * pi - 2 * d; t += 0.001) {
      bool near_break = false;
      for (double br : breaks) near_break = near_break || std::abs(t - br) < 2 * d;
      if (near_break || std::abs(t - pi) < 2 * d) continue;
      worst = std::max(worst, std::abs(g.g(t + d) - 2 * g.g(t) + g.g(t - d)) / (d * d));
    }
    INFO(to_string(g.kind()));
    CHECK(worst <= bound * (1.0 + 1e-6) + 1e-5);
  }
  // Σ k²|b_k| = 1 + 9·0.3 + 25·0.2 + 49·0.05, reached by |g''(π/2)| (sin(kπ/2) = +1, −1, +1, −1)
  const double sum = 1.0 + 9 * 0.3 + 25 * 0.2 + 49 * 0.05;
  CHECK(Waveform::fourier(b).curvature_bound() == Approx(sum).epsilon(1e-15));
  const double d = 1e-4, t = pi / 2;
  const Waveform f = Waveform::fourier(b);
  CHECK(std::abs(f.g(t + d) - 2 * f.g(t) + f.g(t - d)) / (d * d) == Approx(sum).epsilon(1e-6));
}

TEST_CASE("PiecewiseWave::taylor: the series is the waveform on its piece, for every built-in shape") {
  // the reference is value(τ) itself (the shapes' formulas): a linear piece must match exactly
  // to rounding, a sine series to the truncation (R h)^(p+1)/(p+1)! Σ n^(p+1)|b_n| of order 20
  const std::vector<std::pair<std::string, Waveform>> shapes{
      {"sine", Waveform::sine()},
      {"triangle", Waveform::triangle()},
      {"square", Waveform::square()},
      {"fourier", Waveform::fourier({1.0, 0.3, -0.1})},
      {"sampled", Waveform::sampled({0.0, 0.8, 1.0, 0.8, 0.0})}};
  const double R = 10.0;
  const std::size_t order = 20;
  for (const auto& [name, w] : shapes) {
    PiecewiseWave wave(w, R);
    REQUIRE(wave.has_taylor());
    for (double t : {0.0, 0.013, 0.2, 0.47}) {
      wave.start(t);
      std::vector<double> c(order + 1, 0.0);
      const std::size_t terms = wave.taylor(order, c.data());
      REQUIRE(terms <= order + 1);
      const double span = std::min(wave.to_piece_end(), 0.05);  // R·0.05 = 0.5 rad of phase
      for (int i = 0; i <= 10; ++i) {
        const double tau = span * i / 10.0;
        double poly = 0.0;
        for (std::size_t k = order + 1; k-- > 0;) poly = poly * tau + c[k];
        // Lagrange's remainder of each harmonic: |b_n| (n R τ)^(p+1)/(p+1)!, times 2 for safety
        double truncation = 0.0;
        const auto b = w.sine_coefficients();
        for (std::size_t j = 0; j < b.size(); ++j)
          truncation += 2.0 * std::abs(b[j]) * std::pow((2.0 * static_cast<double>(j) + 1.0) * R * tau, static_cast<double>(order) + 1.0) /
                        std::tgamma(static_cast<double>(order) + 2.0);
        INFO(name << " from t = " << t << " at τ = " << tau);
        CHECK(std::abs(poly - wave.value(tau)) < 1e-14 + truncation);
      }
    }
  }
}

TEST_CASE("PiecewiseWave::to_kink passes the breaks where the waveform stays one line, and move_to crosses them") {
  // The triangle is the line 2φ/π through φ = 0 (and its mirror through π): its breaks at 0 and π
  // are where the formula changes half, not kinks; its kinks are at π/2 and 3π/2 (closed form).
  const double R = 10.0;
  PiecewiseWave tri(Waveform::triangle(), R);
  tri.start(0.1 * pi / R);  // phase 0.1π: the next kink is π/2, one piece on
  CHECK(tri.to_kink() == Approx(0.4 * pi / R).epsilon(1e-14));
  tri.start(1.6 * pi / R);  // phase 1.6π: the piece ends at 2π, the next kink is at 2π + π/2
  CHECK(tri.to_piece_end() == Approx(0.4 * pi / R).epsilon(1e-14));
  CHECK(tri.to_kink() == Approx(0.9 * pi / R).epsilon(1e-14));
  // moving past the one-line break at 2π onto phase 0.3π: the value is the line's, 2·0.3 = 0.6
  tri.move_to(2.3 * pi / R, 0.0, false);
  CHECK(tri.phase() == Approx(0.3 * pi).epsilon(1e-14));
  CHECK(tri.value(0.0) == Approx(0.6).epsilon(1e-14));
  CHECK(tri.to_kink() == Approx(0.2 * pi / R).epsilon(1e-13));
  // the square jumps at every break, and so do samples that start off zero at 0 and π
  PiecewiseWave sq(Waveform::square(), R);
  sq.start(0.5 * pi / R);
  CHECK(sq.to_kink() == sq.to_piece_end());
  PiecewiseWave skew(Waveform::sampled({0.5, 1.0, 0.5}), R);  // g(0+) = 0.5, g(2π−) = −0.5
  skew.start(1.9 * pi / R);
  CHECK(skew.to_kink() == skew.to_piece_end());
}
