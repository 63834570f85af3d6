// A 1000 × 1000 (a_T, v0) stability map for the decreasing law with a
// 32-harmonic Fourier waveform, structured kernel vs per-point direct quadrature, same process.
//   build/bench/map_bench [cells = 1000] [reference_stride = 10]
// Prints both times, their ratio, and the accuracy of D against the per-point quadrature,
// measured relative to the size of the terms D is made of (2ζ + F(|jump| + |smooth part|)),
// since D itself crosses zero on every boundary.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "quench/core/gsl_errors.hpp"
#include "quench/averaging/stability.hpp"

using namespace quench;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  quench::use_gsl_status_codes();
  const int n = argc > 1 ? std::atoi(argv[1]) : 1000;
  // The reference costs ~130 s for all 10⁶ points; by default it runs on every 10th row and
  // column (10⁴ points) and its time is extrapolated. Pass 1 for the full reference.
  const int stride = argc > 2 ? std::atoi(argv[2]) : 10;
  const DecreasingLaw law(0.4, 0.29, 0.2);
  const SystemParams sys{0.005, 1.0};
  const Waveform w = Waveform::square_series(32).normalised(Normalisation::unit_peak);
  const Window win{0.0, 2.0, 0.0, 2.5};

  const StabilityProblem fast(law, w, sys);
  const auto t0 = Clock::now();
  const StabilityMap m = fast.map(win, n, n);
  const double t_fast = std::chrono::duration<double>(Clock::now() - t0).count();

  AveragingOptions direct;
  direct.method = AveragingMethod::quadrature;
  double worst = 0.0;
  long points = 0;
  const auto t1 = Clock::now();
  for (int i = 0; i < n; i += stride) {
    const double a = m.a_T[static_cast<std::size_t>(i)];
    for (int j = 0; j < n; j += stride) {
      const double v = m.v0[static_cast<std::size_t>(j)];
      const EffectiveFriction ef(law, w, a, direct);  // per point, as a naive map would
      const EffectiveFrictionPoint p = ef.evaluate(v);
      const double D_ref = 2 * sys.zeta + sys.F * p.slope;
      const double scale = 2 * sys.zeta + sys.F * (std::abs(p.jump_term) + std::abs(p.slope - p.jump_term));
      const double D_fast = m.D[static_cast<std::size_t>(i) * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)];
      worst = std::max(worst, std::abs(D_fast - D_ref) / scale);
      ++points;
    }
    if (i % (50 * stride) == 0) std::fprintf(stderr, "\rreference: column %d / %d", i, n);
  }
  std::fprintf(stderr, "\n");
  const double t_ref_points = std::chrono::duration<double>(Clock::now() - t1).count();
  const double t_ref = t_ref_points * (static_cast<double>(n) * n) / static_cast<double>(points);

  std::printf("map %d x %d, decreasing law, 32-harmonic square series (unit peak), a_T in [0,2], v0 in [0,2.5]\n", n, n);
  std::printf("structured kernel (one column set-up per a_T): %.3f s\n", t_fast);
  std::printf("per-point direct quadrature: %.3f s%s\n", t_ref,
              stride > 1 ? " (extrapolated from every stride-th point)" : "");
  std::printf("speed-up: %.1fx\n", t_ref / t_fast);
  std::printf("max relative error in D (vs term scale) over %ld points: %.2e\n", points, worst);
  std::printf("unstable fraction: %.4f\n", m.unstable_fraction);
  return worst <= 1e-9 ? 0 : 1;
}
