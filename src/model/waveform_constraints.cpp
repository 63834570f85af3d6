#include "quench/model/waveform_constraints.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quench/core/error.hpp"
#include "quench/core/quadrature.hpp"

namespace quench {

using std::numbers::pi;

void WaveformConstraints::validate() const {
  require(normalisation == Normalisation::unit_peak || normalisation == Normalisation::unit_rms, "normalisation",
          "the design constraint must be unit_peak or unit_rms");
  if (slew_rate) require_positive(*slew_rate, "slew_rate");
  if (coefficient_bound) require_positive(*coefficient_bound, "coefficient_bound");
}

std::vector<ConstraintFamily> constraint_families(const WaveformConstraints& c) {
  std::vector<ConstraintFamily> f{ConstraintFamily::positivity};
  if (c.normalisation == Normalisation::unit_peak) f.push_back(ConstraintFamily::peak);
  if (c.slew_rate) {
    f.push_back(ConstraintFamily::slew_up);
    f.push_back(ConstraintFamily::slew_down);
  }
  return f;
}

double constraint_row(const ConstraintCut& cut, const WaveformConstraints& c, std::span<double> row) {
  const std::size_t K = row.size();
  const double t = cut.t;
  switch (cut.family) {
    case ConstraintFamily::positivity: {
      // −q(t) ≤ 0 with q = g/sin t = Σ b_j U_{2j}(cos t) (Chebyshev U: no division by sin t).
      const double x = std::cos(t);
      double u_prev = 1.0, u = 2.0 * x;  // U_0, U_1
      for (std::size_t j = 0; j < K; ++j) {
        row[j] = -u_prev;  // U_{2j}
        const double u2 = 2.0 * x * u - u_prev;  // U_{2j+2}
        const double u3 = 2.0 * x * u2 - u;      // U_{2j+3}
        u_prev = u2;
        u = u3;
      }
      return 0.0;
    }
    case ConstraintFamily::peak:
      for (std::size_t j = 0; j < K; ++j) row[j] = std::sin(static_cast<double>(2 * j + 1) * t);
      return 1.0;
    case ConstraintFamily::slew_up:
    case ConstraintFamily::slew_down: {
      const double sign = cut.family == ConstraintFamily::slew_up ? 1.0 : -1.0;
      for (std::size_t j = 0; j < K; ++j) {
        const double k = static_cast<double>(2 * j + 1);
        row[j] = sign * k * std::cos(k * t);
      }
      return c.slew_rate.value_or(0.0);
    }
  }
  return 0.0;
}

double constraint_violation(const ConstraintCut& cut, const WaveformConstraints& c, std::span<const double> b) {
  std::vector<double> row(b.size());
  const double rhs = constraint_row(cut, c, row);
  double s = 0.0;
  for (std::size_t j = 0; j < b.size(); ++j) s += row[j] * b[j];
  return s - rhs;
}

ContinuumCheck check_continuum(std::span<const double> b, const WaveformConstraints& c) {
  ContinuumCheck out;
  out.worst = -std::numeric_limits<double>::infinity();
  const int n = 64 * static_cast<int>(b.size()) + 257;
  const double h = 0.5 * pi / (n - 1);
  std::vector<std::pair<double, ConstraintCut>> maxima;
  for (ConstraintFamily family : constraint_families(c)) {
    auto f = [&](double t) { return constraint_violation({family, std::clamp(t, 0.0, 0.5 * pi)}, c, b); };
    std::vector<double> v(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = f(i * h);
    for (int i = 0; i < n; ++i) {
      const double left = i > 0 ? v[static_cast<std::size_t>(i - 1)] : -HUGE_VAL;
      const double right = i + 1 < n ? v[static_cast<std::size_t>(i + 1)] : -HUGE_VAL;
      const double here = v[static_cast<std::size_t>(i)];
      if (!(here >= left && here >= right)) continue;
      Extremum e{i * h, here};
      if (i > 0 && i + 1 < n) e = find_extremum(f, (i - 1) * h, (i + 1) * h, true, 3);
      else if (i == 0) e = find_extremum(f, 0.0, h, true, 3);
      else e = find_extremum(f, (i - 1) * h, 0.5 * pi, true, 3);
      maxima.push_back({e.value, {family, e.t}});
    }
  }
  std::sort(maxima.begin(), maxima.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  for (const auto& [violation, cut] : maxima) {
    out.maxima.push_back(cut);
    out.maxima_violation.push_back(violation);
    out.worst = std::max(out.worst, violation);
  }
  return out;
}

double finite_constraint_violation(std::span<const double> b, const WaveformConstraints& c) {
  double worst = 0.0;
  if (c.coefficient_bound)
    for (double x : b) worst = std::max(worst, std::abs(x) - *c.coefficient_bound);
  if (c.normalisation == Normalisation::unit_rms) {
    double half = 0.0;
    for (double x : b) half += 0.5 * x * x;
    worst = std::max(worst, std::abs(half - 1.0));
  }
  return worst;
}

std::string normalisation_contradiction(const WaveformConstraints& c, int K) {
  using std::numbers::pi;
  const bool peak = c.normalisation == Normalisation::unit_peak;
  if (c.coefficient_bound) {
    const double b = *c.coefficient_bound;
    if (peak && K * b < 1.0)
      return "unit peak needs max g = 1, but |b_k| <= coefficient_bound = " + format_number(b, 6) + " allows at most K c = " +
             format_number(K * b, 6) + " at K = " + std::to_string(K);
    if (!peak && 0.5 * K * b * b < 1.0)
      return "unit rms needs 1/2 sum b_k^2 = 1, but |b_k| <= coefficient_bound allows at most " + format_number(0.5 * K * b * b, 6);
  }
  if (c.slew_rate) {
    const double s = *c.slew_rate;
    if (peak && s < 2.0 / pi)
      return "unit peak needs max g = 1, but g(0) = 0 and |g'| <= slew_rate = " + format_number(s, 6) +
             " keep g(t) <= s t on [0, pi/2], so max g <= s pi/2 = " + format_number(s * pi / 2.0, 4) +
             " at every K (unit peak needs slew_rate >= 2/pi = 0.63662)";
    if (!peak && s < 2.0 * std::sqrt(3.0) / pi)
      return "unit rms needs rms = 1, but g(0) = 0 and |g'| <= slew_rate = " + format_number(s, 6) +
             " keep |g(t)| <= s t on [0, pi/2], so rms <= s pi/(2 sqrt 3) = " + format_number(s * pi / (2.0 * std::sqrt(3.0)), 4) +
             " at every K (unit rms needs slew_rate >= 2 sqrt(3)/pi = 1.1027)";
  }
  return "";
}

}  // namespace quench
