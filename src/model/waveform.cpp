#include "quench/model/waveform.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quench/core/error.hpp"
#include "quench/core/quadrature.hpp"
#include "quench/model/waveform_shapes.hpp"

namespace quench {

using std::numbers::pi;

namespace {
std::string fmt(double x) { return format_number(x, 6); }

/// The moments square the samples (<G^2>, rms): a peak outside [1e-150, 1e150] would under- or
/// overflow there and be reported as a zero or non-finite waveform, which names the wrong cause.
void require_usable_peak(double peak, const char* key) {
  constexpr double lo = 1e-150, hi = 1e150;
  if (peak == 0.0 || (peak >= lo && peak <= hi)) return;
  throw InputError(key, "the largest |value| is " + fmt(peak) + ", outside [1e-150, 1e150], where the waveform's moments " +
                            (peak < lo ? "underflow to zero" : "overflow") +
                            ": rescale the values (the normalisation sets the scale anyway)");
}
}  // namespace

// ---- shared code for every shape ---------------------------------------------------------------

double WaveformShape::solve_H(double h) const {
  // Safeguarded Newton on H(τ) − h over [0, π/2] (H is increasing there, H' = g ≥ 0).
  // Hand-written: GSL's Newton is not safeguarded and Brent ignores the derivative g we have
  // for free; this runs once per (v, a_T) in the hot path of every map.
  double lo = 0.0, hi = 0.5 * pi;
  const double h_hi = H(hi);
  if (h <= 0.0) return 0.0;
  if (h >= h_hi) return hi;
  double tau = hi * (h / h_hi);  // linear guess
  for (int it = 0; it < 200; ++it) {
    const double r = H(tau) - h;
    if (r > 0.0) hi = tau; else lo = tau;
    const double slope = g_half(tau);
    double next = slope > 0.0 ? tau - r / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    if (std::abs(next - tau) <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(tau, 1e-300) ||
        hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * hi)
      return next;
    tau = next;
  }
  return tau;  // 200 iterations of a bracketed method exhaust double precision long before
}

double WaveformShape::numerical_peak() const {
  const Extremum e = find_extremum([this](double t) { return std::abs(g_half(t)); }, 0.0, pi, true, 4097);
  return std::max({e.value, std::abs(g_half(0.0)), std::abs(g_half(pi))});
}

WaveformMoments WaveformShape::moments() const {
  WaveformMoments m;
  m.G_max = 0.5 * H(pi);
  std::vector<double> points{0.0};
  for (double b : breakpoints()) points.push_back(b);
  points.push_back(pi);
  QuadratureOptions q;
  q.rel_tol = 1e-13;
  const double G_max = m.G_max;
  m.mean_G2 = integrate_pieces([&](double t) { const double G = H(t) - G_max; return G * G; }, points, q).value / pi;
  m.rms = std::sqrt(integrate_pieces([&](double t) { const double g = g_half(t); return g * g; }, points, q).value / pi);
  m.peak = numerical_peak();
  return m;
}

// ---- Waveform --------------------------------------------------------------------------------

Waveform::Waveform(std::shared_ptr<const WaveformShape> shape, double scale) : shape_(std::move(shape)), scale_(scale) {
  require(shape_ != nullptr, "waveform", "null shape");
  require_positive(scale_, "scale");
  unit_ = shape_->moments();
  require(std::isfinite(unit_.G_max) && std::isfinite(unit_.mean_G2) && std::isfinite(unit_.peak) &&
              std::isfinite(unit_.rms),
          "waveform", "moments are not finite");
}

Waveform Waveform::sine() { return Waveform(std::make_shared<SineShape>()); }
Waveform Waveform::triangle() { return Waveform(std::make_shared<TriangleShape>()); }
Waveform Waveform::square() { return Waveform(std::make_shared<SquareShape>()); }
Waveform Waveform::fourier(std::vector<double> b) {
  double largest = 0.0;
  for (double x : b)
    if (std::isfinite(x)) largest = std::max(largest, std::abs(x));
  require_usable_peak(largest, "b");
  return Waveform(std::make_shared<FourierShape>(std::move(b)));
}
Waveform Waveform::square_series(int K) {
  require(K >= 1 && K <= 100000, "harmonics", "must be in 1..100000");
  std::vector<double> b(static_cast<std::size_t>(K));
  for (int j = 0; j < K; ++j) b[static_cast<std::size_t>(j)] = 4.0 / (pi * (2 * j + 1));
  return fourier(std::move(b));
}
Waveform Waveform::sampled(std::vector<double> y, bool symmetrize) {
  require(y.size() >= 2, "samples", "a sampled waveform needs at least 2 samples over [0, pi]");
  double peak = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    require_finite(y[i], "samples[" + std::to_string(i) + "]");
    peak = std::max(peak, std::abs(y[i]));
  }
  require_usable_peak(peak, "samples");
  const std::size_t n = y.size();
  if (symmetrize) y = symmetrized_half(std::move(y));
  else
    for (std::size_t i = 0; i < n / 2; ++i) {
      const std::size_t j = n - 1 - i;
      require(std::abs(y[i] - y[j]) <= 1e-9 * peak, "samples",
              "assumptions 3-4 (odd and antiperiodic, hence g(pi - t) = g(t)) fail: sample " + std::to_string(i) +
                  " (t = " + fmt(pi * static_cast<double>(i) / static_cast<double>(n - 1)) + ") is " + fmt(y[i]) +
                  " but sample " + std::to_string(j) + " is " + fmt(y[j]) + " (set symmetrize = true to average them)");
    }
  return Waveform(std::make_shared<SampledShape>(std::move(y)));
}

Waveform Waveform::sampled_period(const std::vector<double>& y, bool symmetrize, double tolerance) {
  const std::size_t n = y.size();
  require(n >= 4 && n % 2 == 0, "samples", "a full-period sample set needs an even count >= 4");
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    require_finite(y[i], "samples[" + std::to_string(i) + "]");
    largest = std::max(largest, std::abs(y[i]));
  }
  require_usable_peak(largest, "samples");
  const std::size_t half = n / 2;
  auto at = [&](std::size_t i) { return y[i % n]; };
  auto time = [&](std::size_t i) { return 2.0 * pi * static_cast<double>(i) / static_cast<double>(n); };
  std::vector<double> z(n);
  double peak = 0.0;
  for (double v : y) peak = std::max(peak, std::abs(v));
  require(peak > 0.0, "samples", "all samples are zero");
  if (symmetrize) {
    z = odd_antiperiodic_part(y);
  } else {
    const double tol = tolerance * peak;
    double mean = 0.0;
    for (double v : y) mean += v / static_cast<double>(n);
    require(std::abs(mean) <= tol, "samples", "assumption 1 (zero mean) fails: mean = " + fmt(mean));
    for (std::size_t i = 0; i < n; ++i) {
      require(std::abs(at(i + half) + at(i)) <= tol, "samples",
              "assumption 3 (g(t+pi) = -g(t)) fails at sample " + std::to_string(i) + " (t = " + fmt(time(i)) + ")");
      require(std::abs(at(n - i) + at(i)) <= tol, "samples",
              "assumption 4 (g odd) fails at sample " + std::to_string(i) + " (t = " + fmt(time(i)) + ")");
    }
    z = y;
  }
  std::vector<double> halfp(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(half) + 1);
  return sampled(std::move(halfp));
}

std::vector<double> Waveform::symmetrized_half(std::vector<double> y) {
  const std::size_t n = y.size();
  for (std::size_t i = 0; i < n / 2; ++i) y[i] = y[n - 1 - i] = 0.5 * (y[i] + y[n - 1 - i]);
  return y;
}

std::vector<double> Waveform::odd_antiperiodic_part(const std::vector<double>& y) {
  const std::size_t n = y.size();
  require(n >= 2 && n % 2 == 0, "samples", "a full-period sample set needs an even count");
  const std::size_t half = n / 2;
  auto at = [&](std::size_t i) { return y[i % n]; };
  // Projection onto odd, antiperiodic functions: (g(t) − g(−t) − g(t+π) + g(π−t)) / 4.
  std::vector<double> z(n);
  for (std::size_t i = 0; i < n; ++i) z[i] = 0.25 * (at(i) - at(n - i) - at(i + half) + at(half + n - i));
  return z;
}

Waveform Waveform::normalised(Normalisation n) const {
  // 1/peak would be inf and be reported as a non-finite scale, which names the wrong cause.
  if (n != Normalisation::as_given)
    require(unit_.peak > 0.0 && unit_.rms > 0.0, "waveform",
            "the waveform is identically zero (every coefficient or sample is 0): there is no " +
                std::string(n == Normalisation::unit_peak ? "peak" : "rms") + " to normalise");
  switch (n) {
    case Normalisation::as_given: return *this;
    case Normalisation::unit_peak: return Waveform(shape_, 1.0 / unit_.peak);
    case Normalisation::unit_rms: return Waveform(shape_, 1.0 / unit_.rms);
  }
  return *this;
}

double Waveform::g(double t) const {
  double r = std::fmod(t, 2.0 * pi);
  if (r < 0.0) r += 2.0 * pi;
  if (r == 0.0 || r == pi) return 0.0;
  return r < pi ? scale_ * shape_->g_half(r) : -scale_ * shape_->g_half(r - pi);
}

double Waveform::G(double t) const {
  double r = std::fmod(std::abs(t), 2.0 * pi);
  if (r > pi) r = 2.0 * pi - r;
  return scale_ * (shape_->H(r) - unit_.G_max);
}

std::vector<double> Waveform::sine_coefficients() const {
  std::vector<double> b = shape_->sine_coefficients();
  for (double& x : b) x *= scale_;
  return b;
}

std::vector<AssumptionViolation> Waveform::check_assumptions() const {
  std::vector<AssumptionViolation> out;
  const std::vector<double> b = shape_->sine_coefficients();
  if (!b.empty()) {
    // q(t) = g(t)/sin t = Σ b_k U_{k−1}(cos t) is a polynomial in cos t; q(0) = q(π) = Σ k b_k.
    double q_end = 0.0, scale_q = 0.0;
    for (std::size_t j = 0; j < b.size(); ++j) {
      const double k = static_cast<double>(2 * j + 1);
      q_end += k * b[j];
      scale_q += k * std::abs(b[j]);
    }
    auto q = [&](double t) {
      const double s = std::sin(t);
      return s > 1e-8 ? shape_->g_half(t) / s : q_end;
    };
    const int scan = 64 * static_cast<int>(b.size()) + 257;
    const Extremum e = find_extremum(q, 0.0, pi, false, scan);
    const double tol = 64.0 * std::numeric_limits<double>::epsilon() * scale_q;
    if (q_end < -tol)
      out.push_back({5, 0.0, "assumption 5 (g > 0 on (0, pi)) fails: g'(0) = sum k b_k = " + fmt(q_end) + " < 0"});
    else if (e.value < -tol)
      out.push_back({5, e.t, "assumption 5 (g > 0 on (0, pi)) fails: g(" + fmt(e.t) + ") = " + fmt(shape_->g_half(e.t)) + " < 0"});
    return out;
  }
  const std::vector<double> y = shape_->samples();
  if (!y.empty()) {
    const double step = pi / static_cast<double>(y.size() - 1);
    for (std::size_t i = 0; i < y.size(); ++i) {
      const bool end = i == 0 || i + 1 == y.size();
      if (end ? y[i] < 0.0 : !(y[i] > 0.0)) {
        out.push_back({5, static_cast<double>(i) * step,
                       "assumption 5 (g > 0 on (0, pi)) fails at sample " + std::to_string(i) + " (t = " +
                           fmt(static_cast<double>(i) * step) + "): g = " + fmt(y[i])});
        break;
      }
    }
    return out;
  }
  // Exact shapes satisfy 1–5 by construction; a user shape is scanned.
  if (kind() != WaveformKind::sine && kind() != WaveformKind::triangle && kind() != WaveformKind::square) {
    const Extremum e = find_extremum([&](double t) { return shape_->g_half(t); }, 0.0, pi, false, 4097);
    if (e.t > 0.0 && e.t < pi && !(e.value > 0.0))
      out.push_back({5, e.t, "assumption 5 (g > 0 on (0, pi)) fails at t = " + fmt(e.t)});
  }
  return out;
}

void Waveform::require_assumptions(const std::string& key) const {
  const auto violations = check_assumptions();
  if (!violations.empty()) throw InputError(key, violations.front().message);
}

}  // namespace quench
