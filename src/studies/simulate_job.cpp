// The [simulate] job: one simulation per v0 x waveform x D_T with only the requested observers
// attached; verdicts (growth rate of steady sliding vs averaging's −D/2, the long-run state of the
// run itself from its own LongRunObserver); D_T
// sweeps with their transitions refined by bisection, next to averaging's unstable interval.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>

#include "quench/studies/jobs.hpp"
#include "sim_run_bytes.hpp"
#include "sim_setup.hpp"
#include "sweep_bytes.hpp"
#include "quench/averaging/averaging.hpp"
#include "quench/simulate/growth_rate.hpp"
#include "quench/core/parallel.hpp"
#include "quench/simulate/sim_observers.hpp"
#include "quench/averaging/stability.hpp"

namespace quench::studies {

namespace {

using std::numbers::pi;

/// A sweep's long-run flag: 1 oscillating, 0 not (steady, decaying), -1 no verdict.
int oscillation_flag(LongRunState s) { return s == LongRunState::undecided ? -1 : (oscillating(s) ? 1 : 0); }

/// What a run is: the model's inputs.
struct RunKey {
  double v0 = 0.0;
  std::string waveform;  ///< "" = undithered
  double D_T = 0.0;
};

class Simulator {
 public:
  Simulator(const Scene& scene, const SimulateSpec& spec, const FrictionLaw& law)
      : scene_(scene), spec_(spec), models_(scene, spec, law) {}

  double R_T() const { return models_.R_T(); }
  double zeta() const { return models_.zeta(); }
  const Waveform& waveform(const std::string& label) const { return models_.waveform(label); }
  SimulationModel model(const RunKey& k) const { return models_.model(k.v0, k.waveform, k.D_T); }

  EffectiveFrictionPoint averaged(const RunKey& k) const { return models_.averaged(k.v0, k.waveform, k.D_T); }

  SimState initial(const RunKey& k) const {
    SimState s;
    switch (spec_.initial) {
      case SimInitial::rest: break;
      case SimInitial::given:
        s.x = spec_.initial_x;
        s.y = spec_.initial_v;
        break;
      case SimInitial::steady: {
        // Slow equilibrium Z̄ = F μ̄(v0) with the fast velocity a_T G(R_T t) at t = 0.
        s.x = scene_.system.F * averaged(k).value;
        if (!k.waveform.empty() && k.D_T > 0.0) s.y = k.D_T / R_T() * waveform(k.waveform).G(0.0);
        break;
      }
    }
    s.phase = s.y < k.v0 ? Phase::slip_positive : (s.y > k.v0 ? Phase::slip_negative : Phase::stick);
    return s;
  }

  GrowthRate growth(const RunKey& k, double slow_equilibrium) const {
    SimulationModel m = model(k);
    // The Poincaré map needs a dither period: an undithered run is sampled at R_T (zero amplitude).
    if (!m.tangential) m.tangential = TangentialDither{Waveform::sine(), 0.0, R_T()};
    try {
      return estimate_growth_rate(m, slow_equilibrium, spec_.verdict.growth);
    } catch (const InputError& e) {
      GrowthRate g;  // refused inputs: no fit (termination no_fit), and the message says why
      g.message = e.what();
      return g;
    }
  }

  SimVerdict verdict_without_long_run(const RunKey& k) const {
    SimVerdict v;
    const EffectiveFrictionPoint p = averaged(k);
    v.slow_equilibrium = scene_.system.F * p.value;
    v.averaging_D = 2.0 * zeta() + scene_.system.F * p.slope;
    v.averaging_rate = -0.5 * v.averaging_D;
    v.growth = growth(k, v.slow_equilibrium);
    return v;
  }

  /// Only the long-run state (bisection): the classifier's observer, nothing else.
  SimulationSummary long_run_only(const RunKey& k, LongRun& verdict) const {
    const SimulationModel m = model(k);
    LongRunObserver long_run(m, 0.0, spec_.t_end, spec_.verdict.long_run);
    const SimulationSummary s = simulate(m, initial(k), spec_.t_end, spec_.integrator, &long_run);
    verdict = long_run.verdict(s);
    return s;
  }

  SimRun run(const RunKey& k) const {
    const auto start = std::chrono::steady_clock::now();
    const SimOutputsSpec& o = spec_.outputs;
    SimRun r;
    r.v0 = k.v0;
    r.waveform = k.waveform;
    r.D_T = k.D_T;
    r.a_T = k.D_T / R_T();
    r.initial = initial(k);
    const double t_half = 0.5 * spec_.t_end;
    const SimulationModel m = model(k);
    // Only the requested outputs' observers are constructed and attached.
    RunObservers observers(o, m, R_T(), spec_.t_end, spec_.verdict.long_run);
    const auto& poincare = observers.poincare;
    const auto& series = observers.series;
    const auto& envelope = observers.envelope;
    IntegratorOptions integrator = spec_.integrator;
    integrator.energy_balance = o.energy || o.dither_power;  // the work integrals only when asked for
    r.summary = simulate(m, r.initial, spec_.t_end, integrator, observers.observer());
    if (series)
      for (const auto& p : series->samples())
        if (p.t >= o.series_from) r.series.push_back({p.t, p.x, p.y});
    if (o.poincare)
      for (const auto& p : poincare->points())
        if (p.t >= o.poincare_from) r.poincare.push_back({p.t, p.x, p.y});
    if (envelope)
      for (const auto& p : envelope->points()) r.envelope.push_back({p.t, p.x, 0.0});
    if (o.stick_fraction) r.stick_fraction = r.summary.stick_time / spec_.t_end;
    if (o.dither_power) r.dither_power = r.summary.energy.value().dither / spec_.t_end;
    if (o.frequency) {
      r.frequency = poincare_frequency(poincare->points(), t_half);
      r.frequency_unstick = unstick_frequency(observers.unsticks->unstick_times(), t_half);
    }
    if (o.verdict) {
      SimVerdict v = verdict_without_long_run(k);
      v.long_run = observers.long_run->verdict(r.summary);  // this run, classified by its own observer
      r.verdict = v;
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  }

 private:
  MaybeValue poincare_frequency(const std::vector<PoincareObserver::Point>& p, double t_from) const {
    std::vector<PoincareObserver::Point> w;
    for (const auto& q : p)
      if (q.t >= t_from) w.push_back(q);
    if (w.size() < 8) return {std::nullopt, "too few Poincare points in the late half"};
    double mean = 0.0, lo = HUGE_VAL, hi = -HUGE_VAL;
    for (const auto& q : w) {
      mean += q.x;
      lo = std::min(lo, q.x);
      hi = std::max(hi, q.x);
    }
    mean /= static_cast<double>(w.size());
    // the classifier's converged-section test (long_run.hpp), on x alone
    const LongRunOptions& lr = spec_.verdict.long_run;
    if (hi - lo <= lr.spread_floor + lr.steady_spread * std::max(std::abs(lo), std::abs(hi)))
      return {std::nullopt, "no slow motion (steady on the Poincare section)"};
    std::vector<double> up;  // upward crossings of the mean, linearly interpolated
    for (std::size_t i = 1; i < w.size(); ++i) {
      const double a = w[i - 1].x - mean, b = w[i].x - mean;
      if (a < 0.0 && b >= 0.0) up.push_back(w[i - 1].t + (w[i].t - w[i - 1].t) * (-a) / (b - a));
    }
    if (up.size() < 3) return {std::nullopt, "fewer than 3 mean crossings of x_n in the late half"};
    const double period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
    return {2.0 * pi / period, ""};
  }

  static MaybeValue unstick_frequency(const std::vector<double>& unsticks, double t_from) {
    std::vector<double> t;
    for (double u : unsticks)
      if (u >= t_from) t.push_back(u);
    if (t.size() < 3) return {std::nullopt, "fewer than 3 unstick events in the late half"};
    const double period = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
    return {2.0 * pi / period, ""};
  }

  const Scene& scene_;
  const SimulateSpec& spec_;
  SimModels models_;
};

std::vector<RunKey> enumerate_runs(const SimulateSpec& spec) {
  std::vector<RunKey> keys;
  for (double v0 : spec.v0) {
    if (!spec.tangential) {
      keys.push_back({v0, "", 0.0});
      continue;
    }
    bool undithered = false;
    for (const auto& w : spec.tangential->waveforms)
      for (double D : spec.tangential->D_T) {
        if (D == 0.0) {
          if (undithered) continue;
          undithered = true;
          keys.push_back({v0, "", 0.0});
        } else {
          keys.push_back({v0, w, D});
        }
      }
  }
  return keys;
}

/// Intervals of the sorted grid where flag holds, with the bisected boundaries in between.
std::vector<Interval> flag_intervals(const std::vector<double>& D, const std::vector<int>& flag,
                                     const std::map<std::size_t, double>& boundary) {
  std::vector<Interval> out;
  bool open = false;
  double start = 0.0;
  const auto edge = [&](std::size_t i) { return boundary.count(i - 1) ? boundary.at(i - 1) : D[i]; };
  for (std::size_t i = 0; i < D.size(); ++i) {
    if (flag[i] < 0) continue;  // unknown point
    if (flag[i] == 1 && !open) {
      open = true;
      start = i == 0 ? D[0] : edge(i);
    }
    if (flag[i] == 0 && open) {
      out.push_back({start, edge(i)});
      open = false;
    }
  }
  if (open) out.push_back({start, D.back()});
  return out;
}

/// One bisection of a sweep: a growth-rate sign change or a long-run state change between grid
/// points gap and gap + 1.
struct SweepJob {
  std::size_t sweep;
  bool rate;        ///< growth-rate sign (else long-run state)
  std::size_t gap;  ///< between grid points gap and gap + 1
  double lo, hi;
  int flag_lo;
  double result = 0.0;
  int evaluations = 0;
  std::optional<StoppedRun> stopped;  ///< the step that met a run stopped early (bisection ended there)
};

/// A sweep's grid: its D_T and the flags of its runs (-1: unknown).
struct SweepGrid {
  std::vector<double> D;
  std::vector<int> rate, state;
};

/// The sweep of one (v0, waveform) group: its grid flags, its stopped runs, averaging's
/// unstable D_T, and the bisections its flag changes call for.
SimSweep make_sweep(const Simulator& sim, const Scene& scene, const FrictionLaw& law, const SweepRuns& group,
                    const std::vector<SimRun>& runs, std::size_t index, SweepGrid& grid, std::vector<SweepJob>& jobs) {
  SimSweep sw;
  sw.v0 = group.v0;
  sw.waveform = group.waveform;
  sw.R_T = sim.R_T();
  sw.runs = group.runs;
  std::vector<StoppedRun> growth_stops;
  for (std::size_t i : sw.runs) {
    const SimRun& r = runs[i];
    grid.D.push_back(r.D_T);
    grid.rate.push_back(r.verdict->growth.fitted() ? (r.verdict->growth.rate > 0.0 ? 1 : 0) : -1);
    grid.state.push_back(oscillation_flag(r.verdict->long_run.state));
    if (r.summary.termination != SimTermination::completed)
      sw.stopped.push_back({r.D_T, false, false, r.summary.termination, r.summary.message, {}});
    if (r.verdict->growth.run_termination != SimTermination::completed)
      growth_stops.push_back({r.D_T, true, false, r.verdict->growth.run_termination, r.verdict->growth.message, {}});
  }
  sw.stopped.insert(sw.stopped.end(), growth_stops.begin(), growth_stops.end());
  const std::vector<double>& D = grid.D;
  const std::vector<int>&rf = grid.rate, &sf = grid.state;
  for (std::size_t g = 0; g + 1 < D.size(); ++g) {
    if (rf[g] >= 0 && rf[g + 1] >= 0 && rf[g] != rf[g + 1]) jobs.push_back({index, true, g, D[g], D[g + 1], rf[g], 0.0, 0, {}});
    if (sf[g] >= 0 && sf[g + 1] >= 0 && sf[g] != sf[g + 1]) jobs.push_back({index, false, g, D[g], D[g + 1], sf[g], 0.0, 0, {}});
  }
  sw.averaging_unstable_D_T =
      averaging_unstable_D_T(scene, law, sim.waveform(sw.waveform), sim.zeta(), sw.v0, sw.R_T, D.front(), D.back());
  return sw;
}

/// Each bisection is sequential (a step needs the last) but independent of the others: the
/// bisections go to the MPI ranks like the grid runs.
void bisect_sweeps(const Simulator& sim, const SimulateSpec& spec, const SimulateOutput& out, std::vector<SweepJob>& jobs,
                   const RunContext& ctx) {
  const double tol = spec.verdict.bisection_tol;
  const ProgressCallback bbar = jobs.empty() ? ProgressCallback{} : ctx.progress_for("bisection");
  const std::vector<BisectionOutcome> outcomes = distributed_map<BisectionOutcome>(jobs.size(), [&](std::size_t j) {
    const SweepJob& job = jobs[j];
    BisectionOutcome b;
    const SimSweep& sw = out.sweeps[job.sweep];
    // A step on a run that stopped early has no flag (-1): the bisection ends there, and says so.
    const auto flag = [&](double D) -> int {
      ++b.evaluations;
      const RunKey k{sw.v0, sw.waveform, D};
      if (job.rate) {
        const SimVerdict v = sim.verdict_without_long_run(k);
        if (v.growth.run_termination != SimTermination::completed)
          b.stopped = StoppedRun{D, true, true, v.growth.run_termination, v.growth.message, {}};
        return v.growth.fitted() ? (v.growth.rate > 0.0 ? 1 : 0) : -1;
      }
      LongRun verdict;
      const SimulationSummary s = sim.long_run_only(k, verdict);
      if (s.termination != SimTermination::completed) b.stopped = StoppedRun{D, false, true, s.termination, s.message, {}};
      return oscillation_flag(verdict.state);
    };
    const Interval bracket = bisect_flag(job.lo, job.hi, job.flag_lo, tol, flag);
    b.D_T = 0.5 * (bracket.lo + bracket.hi);
    if (b.stopped) b.stopped->bracket = bracket;
    return b;
  }, encode_bisection_outcome, decode_bisection_outcome, ctx.parallel, bbar);
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    jobs[j].result = outcomes[j].D_T;
    jobs[j].evaluations = outcomes[j].evaluations;
    jobs[j].stopped = outcomes[j].stopped;
  }
}

/// A sweep's changes, bisection count, stopped bisections and intervals, from its jobs.
void finish_sweep(SimSweep& sw, std::size_t index, const std::vector<SweepJob>& jobs, const SweepGrid& grid) {
  std::map<std::size_t, double> rate_b, state_b;
  for (const SweepJob& job : jobs) {
    if (job.sweep != index) continue;
    (job.rate ? sw.rate_changes : sw.state_changes).push_back(job.result);
    (job.rate ? rate_b : state_b)[job.gap] = job.result;
    sw.bisection_runs += job.evaluations;
    if (job.stopped) sw.stopped.push_back(*job.stopped);
  }
  sw.unstable_D_T = flag_intervals(grid.D, grid.rate, rate_b);
  sw.oscillating_D_T = flag_intervals(grid.D, grid.state, state_b);
}

}  // namespace

SimulateOutput run_simulate(const Scene& scene, const SimulateSpec& given, const FrictionLaw& law, const RunContext& ctx) {
  const SimulateSpec spec = checked(given, ctx);
  SimulateOutput out;
  const Simulator sim(scene, spec, law);
  const std::vector<RunKey> keys = enumerate_runs(spec);
  // The grid runs may go to other MPI ranks, and so may the bisections below.
  out.runs = distributed_map<SimRun>(
      keys.size(), [&](std::size_t i) { return sim.run(keys[i]); }, encode_sim_run, decode_sim_run,
      ctx.parallel, ctx.progress_for("simulate"));
  for (std::size_t i = 0; i < out.runs.size(); ++i) ctx.record("simulate run " + std::to_string(i), out.runs[i].seconds);
  if (spec.outputs.floquet) out.floquet = run_floquet(scene, spec, law, out.runs, ctx);
  if (!spec.outputs.verdict || !spec.tangential) return out;

  // Sweeps: every (v0, waveform) with at least 3 distinct D_T (the undithered run belongs to each).
  std::vector<SweepJob> jobs;
  std::vector<SweepGrid> grids;
  for (const SweepRuns& group : sweep_runs(spec, out.runs, true)) {
    grids.emplace_back();
    out.sweeps.push_back(make_sweep(sim, scene, law, group, out.runs, out.sweeps.size(), grids.back(), jobs));
  }
  bisect_sweeps(sim, spec, out, jobs, ctx);
  for (std::size_t s = 0; s < out.sweeps.size(); ++s) finish_sweep(out.sweeps[s], s, jobs, grids[s]);
  return out;
}

}  // namespace quench::studies
