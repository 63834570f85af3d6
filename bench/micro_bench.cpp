// Microbenchmarks (Google Benchmark): the evaluator, the optimizer and the integrator,
// each figure a ratio against a baseline measured in the same process. Every benchmark names its
// baseline ("…/vs_<baseline>"); the baselines themselves are named "…/baseline_…" and run first
// in their group. The reporter adds the ratio as a counter to the usual table and prints a
// summary table at the end (quoted in docs/guide/benchmarks.md):
//   x_faster  = baseline time / time            (the baseline is the slow general method)
//   x_cost    = time / baseline time            (the cost in units of the baseline operation)
//   per step  = (time / steps) / baseline time  (integrator: one step in right-hand sides)
// Run: build/bench/micro_bench (or `cmake --build build --target micro`); the usual Google
// Benchmark flags apply (--benchmark_filter=evaluator, --benchmark_min_time=…); with
// --benchmark_repetitions=n the ratios are formed from the medians.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "quench/core/gsl_errors.hpp"
#include "quench/averaging/averaging.hpp"
#include "quench/optimize/objectives.hpp"
#include "quench/optimize/optimize.hpp"
#include "quench/core/polynomial_roots.hpp"
#include "quench/simulate/simulate.hpp"
#include "quench/averaging/stability.hpp"
#include "quench/averaging/thresholds.hpp"

using namespace quench;
using std::numbers::pi;

namespace {

// The paper's system (docs/model.md, section 1).
const StribeckLaw stribeck(0.4, 0.29, 0.2);
const DecreasingLaw decreasing(0.4, 0.29, 0.2);
const SystemParams paper{0.005, 1.0};

enum class Ratio { none, x_faster, x_cost, per_step };
struct Entry {
  std::string name, baseline;
  Ratio ratio = Ratio::none;
  std::function<void(benchmark::State&)> run;
};
std::vector<Entry>& entries() {
  static std::vector<Entry> e;
  return e;
}
void add(std::string name, std::string baseline, Ratio r, std::function<void(benchmark::State&)> f) {
  entries().push_back({std::move(name), std::move(baseline), r, std::move(f)});
}

// --- evaluator ------------------------------------------------------------------------------

struct Case {
  std::string name;
  const FrictionLaw* law;
  Waveform w;
};
const double kAT = 0.5;
std::vector<Case> evaluator_cases() {
  return {{"stribeck_sine", &stribeck, Waveform::sine()},
          {"decreasing_sine", &decreasing, Waveform::sine()},
          {"decreasing_triangle", &decreasing, Waveform::triangle()},
          {"decreasing_square", &decreasing, Waveform::square()},
          {"decreasing_fourier32", &decreasing, Waveform::square_series(32).normalised(Normalisation::unit_peak)}};
}
// 16 slip velocities over (0, 2 a_T G_max): both branches, cycled so no point is cached.
std::vector<double> slips(const Waveform& w) {
  std::vector<double> v;
  for (int i = 0; i < 16; ++i) v.push_back((i + 0.5) / 8.0 * kAT * w.G_max());
  return v;
}
void evaluate_points(benchmark::State& state, const Case& c, AveragingMethod method) {
  AveragingOptions o;
  o.method = method;
  const EffectiveFriction ef(*c.law, c.w, kAT, o);
  const std::vector<double> v = slips(c.w);
  std::size_t i = 0;
  for (auto _ : state) {
    const EffectiveFrictionPoint p = ef.evaluate(v[i++ & 15]);
    benchmark::DoNotOptimize(p.value);
    benchmark::DoNotOptimize(p.slope);
  }
  state.SetLabel(ef.kernel_name());
}

void register_evaluator() {
  const auto cases = evaluator_cases();
  for (const Case& c : cases)
    add("evaluator/baseline_quadrature/" + c.name, "", Ratio::none,
        [c](benchmark::State& s) { evaluate_points(s, c, AveragingMethod::quadrature); });
  const char* kernel[] = {"stribeck_exact", "decreasing_closed_form", "decreasing_closed_form", "decreasing_closed_form",
                          "decreasing_panels"};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case c = cases[i];
    add("evaluator/" + std::string(kernel[i]) + "/" + c.name + "/vs_quadrature", "evaluator/baseline_quadrature/" + c.name,
        Ratio::x_faster, [c](benchmark::State& s) { evaluate_points(s, c, AveragingMethod::automatic); });
  }
  const Case f = cases.back();
  add("evaluator/decreasing_panels/fourier32_column_setup/vs_quadrature_point", "evaluator/baseline_quadrature/" + f.name,
      Ratio::x_cost, [f](benchmark::State& s) {
        for (auto _ : s) {
          const EffectiveFriction ef(*f.law, f.w, kAT);
          benchmark::DoNotOptimize(&ef);
        }
      });
  // Stability: one boundary by scan + Brent against the closed form (41); an area in scans.
  add("stability/baseline_closed_form_41/decreasing_sine", "", Ratio::none, [](benchmark::State& s) {
    for (auto _ : s) benchmark::DoNotOptimize(decreasing_upper_boundary(decreasing, Waveform::sine(), paper, kAT));
  });
  add("stability/boundary_scan/decreasing_sine/vs_closed_form_41", "stability/baseline_closed_form_41/decreasing_sine",
      Ratio::x_cost, [](benchmark::State& s) {
        const StabilityProblem p(decreasing, Waveform::sine(), paper);
        for (auto _ : s) benchmark::DoNotOptimize(p.unstable_v0(kAT, 0.0, 3.0));
      });
  add("stability/baseline_boundary_scan/stribeck_sine", "", Ratio::none, [](benchmark::State& s) {
    const StabilityProblem p(stribeck, Waveform::sine(), paper);
    for (auto _ : s) benchmark::DoNotOptimize(p.unstable_v0(0.1, 0.0, 0.3));
  });
  add("stability/area/stribeck_sine/vs_boundary_scan", "stability/baseline_boundary_scan/stribeck_sine", Ratio::x_cost,
      [](benchmark::State& s) {
        const StabilityProblem p(stribeck, Waveform::sine(), paper);
        int evaluations = 0;
        for (auto _ : s) {
          const AreaResult r = p.unstable_area({0.0, 0.3, 0.0, 0.3});
          evaluations = r.evaluations;
          benchmark::DoNotOptimize(r.area);
        }
        s.counters["scans"] = evaluations;
      });
}

// --- optimizer ------------------------------------------------------------------------------

ObjectiveContext objective_context(ObjectiveKind k) {
  ObjectiveContext c;
  c.system = paper;
  if (k == ObjectiveKind::required_strength) {
    c.law = &decreasing;
    c.belt_speeds = {0.5, 1.0};
    c.a_T_max = 3.0;
  } else {
    c.law = &stribeck;
  }
  return c;
}
// A positive, non-named waveform of K harmonics (b_k ∝ 1/k² with a sign pattern kept small).
std::vector<double> test_coefficients(int K) {
  std::vector<double> b(static_cast<std::size_t>(K));
  for (int j = 0; j < K; ++j)
    b[static_cast<std::size_t>(j)] = j == 0 ? 1.0 : (j % 3 == 2 ? -0.02 : 0.3) / ((2.0 * j + 1) * (2.0 * j + 1));
  return b;
}

void register_optimizer() {
  for (ObjectiveKind k : {ObjectiveKind::full_quench, ObjectiveKind::required_strength})
    for (int K : {8, 32}) {
      const std::string tag = std::string(to_string(k)) + "_K" + std::to_string(K);
      auto body = [k, K](benchmark::State& s, bool gradient) {
        const ObjectiveContext c = objective_context(k);
        const auto f = make_objective(k, c);
        const std::vector<double> b = test_coefficients(K);
        std::vector<double> g(static_cast<std::size_t>(K));
        for (auto _ : s) {
          benchmark::DoNotOptimize(gradient ? f->evaluate(b, g) : f->evaluate(b, {}));
          benchmark::DoNotOptimize(g.data());
        }
        s.SetLabel(f->gradient_method());
      };
      add("optimizer/baseline_value/" + tag, "", Ratio::none, [body](benchmark::State& s) { body(s, false); });
      add("optimizer/value+gradient/" + tag + "/vs_value", "optimizer/baseline_value/" + tag, Ratio::x_cost,
          [body](benchmark::State& s) { body(s, true); });
    }
  auto short_run = [](benchmark::State& s, ObjectiveKind k, Normalisation n) {
    OptimizerOptions o;
    o.objective = k;
    o.harmonics = 8;
    o.constraints.normalisation = n;
    const ObjectiveContext c = objective_context(k);
    OptimizationResult r;
    for (auto _ : s) {
      r = optimize_waveform(o, c);
      benchmark::DoNotOptimize(r.objective);
    }
    s.counters["evaluations"] = r.summary.evaluations;
    s.counters["rounds"] = r.summary.exchange_rounds;
    s.SetLabel(std::string(to_string(r.summary.termination)));
  };
  add("optimizer/short_run/full_quench_rms_K8/vs_value+gradient", "optimizer/value+gradient/full_quench_K8/vs_value",
      Ratio::x_cost, [short_run](benchmark::State& s) { short_run(s, ObjectiveKind::full_quench, Normalisation::unit_rms); });
  add("optimizer/short_run/gmax_peak_K8_exchange/vs_value+gradient", "optimizer/value+gradient/full_quench_K8/vs_value",
      Ratio::x_cost, [short_run](benchmark::State& s) { short_run(s, ObjectiveKind::gmax, Normalisation::unit_peak); });
}

// --- integrator -----------------------------------------------------------------------------

// Decreasing law, v0 = 1, R_T = 10: pure slip at a_T = 0.3 from the averaged equilibrium.
SimulationModel slip_model(const Waveform& w, double D_T) {
  SimulationModel m;
  m.law = &decreasing;
  m.v0 = 1.0;
  m.tangential = TangentialDither{w, D_T, 10.0};
  return m;
}
SimState slip_start(const Waveform& w) {
  return {0.0, EffectiveFriction(decreasing, w, 0.3).value(1.0), 0.3 * w.G(0.0), Phase::slip_positive};
}
void run_simulation(benchmark::State& s, const SimulationModel& m, const SimState& start, double t_end,
                    const IntegratorOptions& o) {
  SimulationSummary r;
  for (auto _ : s) {
    r = simulate(m, start, t_end, o);
    benchmark::DoNotOptimize(r.final_state.x);
  }
  s.counters["steps"] = static_cast<double>(r.steps);
  s.counters["events"] = static_cast<double>(r.stick_events + r.unstick_events + r.reversal_events);
}

void register_integrator() {
  // One right-hand side as the integrator forms it: the law's continued branch, the waveform's
  // half-period shape at the reduced phase, the linear terms.
  add("integrator/baseline_rhs/decreasing_sine", "", Ratio::none, [](benchmark::State& s) {
    const Waveform w = Waveform::sine();
    double t = 0.0, x = 0.3, y = 0.01;
    for (auto _ : s) {
      t += 1e-3;
      const double phase = std::fmod(10.0 * t, 2 * pi);
      const double g = phase < pi ? w.g_half(phase) : -w.g_half(phase - pi);
      const double acc = -x - 0.01 * y + decreasing.mu_plus_continued(1.0 - y) + 3.0 * g;
      benchmark::DoNotOptimize(acc);
      benchmark::DoNotOptimize(x);
    }
  });
  for (IntegrationMethod method : {IntegrationMethod::dop853, IntegrationMethod::dopri5})
    add("integrator/slip_step/" + std::string(to_string(method)) + "/per_step_vs_rhs", "integrator/baseline_rhs/decreasing_sine",
        Ratio::per_step, [method](benchmark::State& s) {
          IntegratorOptions o;
          o.method = method;
          run_simulation(s, slip_model(Waveform::sine(), 3.0), slip_start(Waveform::sine()), 20.0, o);
        });
  add("integrator/baseline_pure_slip_t200/triangle", "", Ratio::none, [](benchmark::State& s) {
    run_simulation(s, slip_model(Waveform::triangle(), 3.0), slip_start(Waveform::triangle()), 200.0, {});
  });
  add("integrator/fig11_run_t200_DT8/vs_pure_slip_t200", "integrator/baseline_pure_slip_t200/triangle", Ratio::x_cost,
      [](benchmark::State& s) { run_simulation(s, slip_model(Waveform::triangle(), 8.0), {}, 200.0, {}); });
  // Event location on one DOP853 dense output: the slip velocity as a degree-7 polynomial in θ
  // with one down-crossing at θ = 0.6137 (its first root), against one Horner evaluation.
  static const double w7[] = {0.02, -0.05, 0.01, 0.004, -0.002, 0.0007, -0.0001, 0.00002};
  add("integrator/baseline_horner_deg7", "", Ratio::none, [](benchmark::State& s) {
    double theta = 0.3;
    for (auto _ : s) {
      theta = theta < 0.9 ? theta + 1e-3 : 0.1;
      benchmark::DoNotOptimize(polynomial_value(w7, theta));
    }
  });
  add("integrator/event_location/first_down_crossing_deg7/vs_horner", "integrator/baseline_horner_deg7", Ratio::x_cost,
      [](benchmark::State& s) {
        for (auto _ : s) benchmark::DoNotOptimize(first_down_crossing(w7, 1e-14));
      });
  add("integrator/event_screen/bernstein_bound_deg7/vs_horner", "integrator/baseline_horner_deg7", Ratio::x_cost,
      [](benchmark::State& s) {
        for (auto _ : s) benchmark::DoNotOptimize(lower_bound_on_unit_interval(w7));
      });
}

// --- reporting ------------------------------------------------------------------------------

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    std::vector<Run> copy = runs;
    for (Run& r : copy) {
      // one figure per benchmark: the run itself, or with --benchmark_repetitions the median
      if (r.error_occurred) continue;
      if (r.run_type == Run::RT_Aggregate ? r.aggregate_name != "median" : r.repetitions > 1) continue;
      const std::string name = r.run_name.str();
      const double seconds = r.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(r.time_unit);
      times_[name] = seconds;
      const Entry* e = find(name);
      if (e == nullptr || e->ratio == Ratio::none) continue;
      const auto base = times_.find(e->baseline);
      if (base == times_.end()) continue;  // filtered out: no ratio
      double ratio = 0.0;
      const char* counter = "";
      switch (e->ratio) {
        case Ratio::x_faster: ratio = base->second / seconds, counter = "x_faster"; break;
        case Ratio::x_cost: ratio = seconds / base->second, counter = "x_cost"; break;
        case Ratio::per_step: {
          const auto steps = r.counters.find("steps");
          const double n = steps == r.counters.end() ? 1.0 : steps->second.value;
          ratio = seconds / n / base->second, counter = "rhs_per_step";
          break;
        }
        case Ratio::none: break;
      }
      r.counters[counter] = ratio;
      rows_.push_back({name, seconds, e->baseline, counter, ratio});
    }
    ConsoleReporter::ReportRuns(copy);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nratios against baselines run in this process (time per iteration):\n\n");
    std::printf("| benchmark | time | baseline | baseline time | ratio |\n|---|---|---|---|---|\n");
    for (const Row& row : rows_)
      std::printf("| `%s` | %s | `%s` | %s | %.3g %s |\n", row.name.c_str(), human(row.seconds).c_str(), row.baseline.c_str(),
                  human(times_[row.baseline]).c_str(), row.ratio, row.counter);
  }

 private:
  struct Row {
    std::string name;
    double seconds;
    std::string baseline;
    const char* counter;
    double ratio;
  };
  static const Entry* find(const std::string& name) {
    for (const Entry& e : entries())
      if (e.name == name) return &e;
    return nullptr;
  }
  static std::string human(double s) {
    char buf[32];
    if (s >= 1e-3) std::snprintf(buf, sizeof buf, "%.3g ms", s * 1e3);
    else if (s >= 1e-6) std::snprintf(buf, sizeof buf, "%.3g µs", s * 1e6);
    else std::snprintf(buf, sizeof buf, "%.3g ns", s * 1e9);
    return buf;
  }
  std::map<std::string, double> times_;
  std::vector<Row> rows_;
};

}  // namespace

int main(int argc, char** argv) {
  quench::use_gsl_status_codes();
  register_evaluator();
  register_optimizer();
  register_integrator();
  for (const Entry& e : entries()) {
    auto* b = benchmark::RegisterBenchmark(e.name.c_str(), e.run);
    b->Unit(benchmark::kMicrosecond);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
