// The Floquet part of [simulate]: the forced periodic orbit of every dithered run's model with its
// multipliers (floquet.hpp), and along each D_T sweep the bisected edges where the orbit's
// stability flips and the grazing point where a sliding orbit first touches zero slip.
#include <algorithm>
#include <cmath>

#include "quench/studies/jobs.hpp"
#include "sim_setup.hpp"
#include "sweep_bytes.hpp"
#include "quench/averaging/averaging.hpp"
#include "quench/core/parallel.hpp"
#include "quench/averaging/stability.hpp"

namespace quench::studies {

namespace {

// The forced orbit of one run's model, Newton seeded by averaging's Z̄ = F μ̄(v0); a bad input
// (e.g. no common period with normal dither) becomes a failed result, not an abort of the scene.
FloquetResult orbit_at(const SimModels& models, const Scene& scene, const SimulateSpec& spec, double v0,
                       const std::string& w, double D_T) {
  try {
    return floquet_stability(models.model(v0, w, D_T), scene.system.F * models.averaged(v0, w, D_T).value,
                             spec.floquet.options);
  } catch (const InputError& e) {
    FloquetResult r;
    r.termination = FloquetTermination::integration_failed;
    r.message = e.what();
    return r;
  }
}

// A property of the orbit that a sweep bisects: −1 where the orbit was not found.
int stable_flag(const FloquetResult& r) { return r.converged() ? (r.stable ? 1 : 0) : -1; }
int sliding_flag(const FloquetResult& r) { return r.converged() ? (r.kind == OrbitKind::sliding ? 1 : 0) : -1; }

/// One bisection of a sweep: a stability edge or the grazing point between two grid amplitudes.
struct EdgeJob {
  std::size_t sweep;
  FloquetEdge::Kind kind;
  double lo, hi;
  int flag_lo;
  FloquetEdge edge{};
};

/// The orbit of every dithered run, with averaging's rate and the run's own fitted growth rate.
std::vector<FloquetRun> run_orbits(const SimModels& models, const Scene& scene, const SimulateSpec& spec,
                                   const std::vector<SimRun>& runs, const RunContext& ctx) {
  std::vector<std::size_t> dithered;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (!runs[i].waveform.empty() && runs[i].D_T > 0.0) dithered.push_back(i);
  return distributed_map<FloquetRun>(
      dithered.size(),
      [&](std::size_t k) {
        const SimRun& run = runs[dithered[k]];
        FloquetRun fr;
        fr.run = dithered[k];
        fr.result = orbit_at(models, scene, spec, run.v0, run.waveform, run.D_T);
        fr.averaging_rate = -0.5 * (2.0 * models.zeta() + scene.system.F * models.averaged(run.v0, run.waveform, run.D_T).slope);
        if (run.verdict && run.verdict->growth.fitted()) {
          fr.fit_valid = true;
          fr.fit_rate = run.verdict->growth.rate;
        }
        return fr;
      },
      encode_floquet_run, decode_floquet_run, ctx.parallel, ctx.progress_for("floquet"));
}

/// The sweeps (every (v0, waveform) group of dithered runs) into `out.sweeps`, and the
/// bisections their grid calls for: a stability flip, or a sliding orbit that starts to stick.
std::vector<EdgeJob> sweep_edges(const SimModels& models, const Scene& scene, const SimulateSpec& spec, const FrictionLaw& law,
                                 const std::vector<SimRun>& runs, FloquetOutput& out) {
  std::vector<EdgeJob> jobs;
  std::vector<std::size_t> floquet_index(runs.size(), 0);  // run -> FloquetOutput::runs index
  for (std::size_t k = 0; k < out.runs.size(); ++k) floquet_index[out.runs[k].run] = k;
  for (const SweepRuns& group : sweep_runs(spec, runs, false)) {
    FloquetSweep sw;
    sw.v0 = group.v0;
    sw.waveform = group.waveform;
    sw.R_T = models.R_T();
    for (std::size_t i : group.runs) {
      sw.runs.push_back(floquet_index[i]);
      if (!out.runs[floquet_index[i]].result.converged()) sw.unfound_D_T.push_back(runs[i].D_T);
    }
    const std::size_t index = out.sweeps.size();
    for (std::size_t g = 0; g + 1 < sw.runs.size(); ++g) {
      const FloquetRun& a = out.runs[sw.runs[g]];
      const FloquetRun& b = out.runs[sw.runs[g + 1]];
      const double lo = runs[a.run].D_T, hi = runs[b.run].D_T;
      const int sa = stable_flag(a.result), sb = stable_flag(b.result);
      if (sa >= 0 && sb >= 0 && sa != sb) jobs.push_back({index, FloquetEdge::Kind::stability, lo, hi, sa});
      const int ga = sliding_flag(a.result), gb = sliding_flag(b.result);
      if (ga == 1 && gb == 0) jobs.push_back({index, FloquetEdge::Kind::grazing, lo, hi, 1});
    }
    sw.averaging_unstable_D_T = averaging_unstable_D_T(scene, law, models.waveform(sw.waveform), models.zeta(), sw.v0, sw.R_T,
                                                       runs[group.runs.front()].D_T, runs[group.runs.back()].D_T);
    out.sweeps.push_back(std::move(sw));
  }
  return jobs;
}

/// Runs the bisections (independent of each other: they go to the MPI ranks like the orbits).
void bisect_edges(const SimModels& models, const Scene& scene, const SimulateSpec& spec, const FloquetOutput& out,
                  std::vector<EdgeJob>& jobs, const RunContext& ctx) {
  const double tol = spec.floquet.bisection_tol;
  const std::vector<FloquetEdge> edges = distributed_map<FloquetEdge>(jobs.size(), [&](std::size_t j) {
    const EdgeJob& job = jobs[j];
    FloquetEdge edge;
    const FloquetSweep& sw = out.sweeps[job.sweep];
    const Interval bracket = bisect_flag(job.lo, job.hi, job.flag_lo, tol, [&](double D) {
      ++edge.evaluations;
      const FloquetResult r = orbit_at(models, scene, spec, sw.v0, sw.waveform, D);
      if (!r.converged()) {  // bisect_flag ends on the unknown flag: say where and why
        edge.undecided_at = D;
        edge.undecided_termination = r.termination;
      }
      return job.kind == FloquetEdge::Kind::stability ? stable_flag(r) : sliding_flag(r);
    });
    edge.kind = job.kind;
    edge.D_T = 0.5 * (bracket.lo + bracket.hi);
    edge.bracket = bracket.length();
    edge.stable_below = job.kind == FloquetEdge::Kind::stability && job.flag_lo == 1;
    return edge;
  }, encode_floquet_edge, decode_floquet_edge, ctx.parallel,
     jobs.empty() ? ProgressCallback{} : ctx.progress_for("floquet bisection"));
  for (std::size_t j = 0; j < jobs.size(); ++j) jobs[j].edge = edges[j];
}

/// A sweep's edges in D_T order, and its unstable intervals: from the grid's flags, with the
/// bisected stability edges as ends.
void finish_sweep(FloquetSweep& sw, std::size_t index, const std::vector<EdgeJob>& jobs, const FloquetOutput& out,
                  const std::vector<SimRun>& runs) {
  for (const EdgeJob& job : jobs)
    if (job.sweep == index) sw.edges.push_back(job.edge);
  std::sort(sw.edges.begin(), sw.edges.end(), [](const FloquetEdge& a, const FloquetEdge& b) { return a.D_T < b.D_T; });
  const FloquetRun& first = out.runs[sw.runs.front()];
  bool open = stable_flag(first.result) == 0;
  double start = runs[first.run].D_T;
  for (const FloquetEdge& e : sw.edges) {
    if (e.kind != FloquetEdge::Kind::stability) continue;
    if (e.stable_below && !open) {
      open = true;
      start = e.D_T;
    } else if (!e.stable_below && open) {
      sw.unstable_D_T.push_back({start, e.D_T});
      open = false;
    }
  }
  if (open) sw.unstable_D_T.push_back({start, runs[out.runs[sw.runs.back()].run].D_T});
}

}  // namespace

FloquetOutput run_floquet(const Scene& scene, const SimulateSpec& given, const FrictionLaw& law,
                          const std::vector<SimRun>& runs, const RunContext& ctx) {
  const SimulateSpec spec = checked(given, ctx);
  FloquetOutput out;
  const SimModels models(scene, spec, law);
  out.runs = run_orbits(models, scene, spec, runs, ctx);
  std::vector<EdgeJob> jobs = sweep_edges(models, scene, spec, law, runs, out);
  bisect_edges(models, scene, spec, out, jobs, ctx);
  for (std::size_t s = 0; s < out.sweeps.size(); ++s) finish_sweep(out.sweeps[s], s, jobs, out, runs);
  return out;
}

}  // namespace quench::studies
