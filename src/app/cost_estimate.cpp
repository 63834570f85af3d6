#include "app/cost_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "app/cost_model.hpp"
#include "app/scene_sections.hpp"
#include "quench/core/error.hpp"

namespace quench::app {

namespace {

unsigned worker_threads(unsigned threads) {
  if (threads > 0) return threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

int waveform_harmonics(const WaveformSpec& w) {
  if (w.shape == ShapeKeyword::square_series) return w.harmonics;
  if (w.shape == ShapeKeyword::fourier) return static_cast<int>(w.b.size());
  return 0;
}

}  // namespace

double CostEstimate::seconds() const {
  double s = 0.0;
  for (const auto& p : parts) s += p.seconds;
  return s;
}

double CostEstimate::bytes() const {
  double b = 0.0;
  for (const auto& p : parts) b += p.bytes;
  return b;
}

CostEstimate estimate_cost(const Scene& scene, unsigned threads) {
  threads = worker_threads(threads);
  CostEstimate out;
  for (const auto& w : scene.waveforms)
    if (const int K = waveform_harmonics(w); K > 0)
      out.parts.push_back({"waveform " + w.label + ": K = " + std::to_string(K) + " harmonics",
                           cost_model::seconds_per_harmonic2 * K * K, 0.0, ""});
  for (const auto& m : section_modules()) m.cost(scene, CostContext{threads}, out);
  return out;
}

CostThresholds cost_thresholds() {
  CostThresholds t;
  const auto read = [](const char* name, double unit, double& into) {
    const char* v = std::getenv(name);
    if (v == nullptr) return;
    char* end = nullptr;
    const double x = std::strtod(v, &end);
    // a limit the user set and mistyped must not silently become the default
    if (end == v || *end != '\0' || !std::isfinite(x) || x <= 0.0)
      throw InputError(name, std::string("environment variable ") + name + " must be a positive finite number, got '" + v + "'");
    into = x * unit;
  };
  read("QUENCH_MAX_SECONDS", 1.0, t.seconds);
  read("QUENCH_MAX_MB", 1e6, t.bytes);
  return t;
}

std::string cost_text(const CostEstimate& cost, const CostThresholds& thresholds) {
  const auto amount = [](double bytes) {
    char buf[64];
    if (bytes >= 1e9) std::snprintf(buf, sizeof buf, "%.1f GB", bytes / 1e9);
    else if (bytes >= 1e6) std::snprintf(buf, sizeof buf, "%.0f MB", bytes / 1e6);
    else return std::string("< 1 MB");
    return std::string(buf);
  };
  const auto duration = [](double s) {
    char buf[64];
    if (s >= 86400.0 * 365.0) std::snprintf(buf, sizeof buf, "%.1e years", s / (86400.0 * 365.0));
    else if (s >= 3600.0) std::snprintf(buf, sizeof buf, "%.1f hours", s / 3600.0);
    else std::snprintf(buf, sizeof buf, "%.0f s", s);
    return std::string(buf);
  };
  std::string text = "~";
  text.append(duration(cost.seconds())).append(", ~").append(amount(cost.bytes())).append(" written");
  std::vector<std::string> big;
  for (const auto& p : cost.parts) {
    if (p.seconds > 0.1 * thresholds.seconds) big.push_back(p.what + " ~" + duration(p.seconds));
    if (p.bytes > 0.1 * thresholds.bytes) big.push_back(p.file + " ~" + amount(p.bytes));
  }
  for (std::size_t i = 0; i < big.size(); ++i) text.append(i == 0 ? " (" : "; ").append(big[i]);
  if (!big.empty()) text.append(")");
  return text;
}

}  // namespace quench::app
