#pragma once
// The jobs of the studies layer: for each output section of a scene, the function that computes it
// through the library, and the plain structs it returns (everything a report needs; reports never
// recompute). No I/O: app/run_scene.cpp calls them in order and the app's reports write them.
#include <algorithm>
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "quench/studies/notices.hpp"
#include "quench/studies/run_context.hpp"
#include "quench/studies/scene.hpp"
#include "quench/simulate/basin.hpp"
#include "quench/optimize/certificate.hpp"
#include "quench/simulate/long_run.hpp"
#include "quench/averaging/thresholds.hpp"

namespace quench::studies {

/// Moments and resolved description of one scene waveform.
struct WaveformInfo {
  WaveformSpec spec;
  WaveformMoments moments;
  double scale = 1.0;                 ///< factor applied to the shape by the normalisation
  std::vector<double> coefficients;   ///< scaled sine coefficients when the shape is a series
  std::size_t sample_count = 0;       ///< sampled: number of samples kept (half period)
};

struct TableRow {
  std::string label;
  std::string shape;
  Normalisation normalisation = Normalisation::unit_peak;
  WaveformMoments moments;
};
struct SeriesRow {
  int harmonics = 0;
  Normalisation normalisation = Normalisation::unit_peak;
  WaveformMoments moments;
};
struct TableOutput {
  std::vector<TableRow> rows;      ///< one per scene waveform
  std::vector<SeriesRow> series;   ///< band-limited square series, unit_peak and unit_rms per K
};

struct CurvePoint {
  double v = 0.0;
  bool defined = true;  ///< false only at v = 0 with a_T = 0 (friction is set-valued there)
  double mu_bar = 0.0;
  double slope = 0.0;
  bool sign_change = false;
  /// |v| = a_T G_max to rounding: the slope has a square-root singularity there, so its value
  /// is a rounding artefact (any size), not a slope.
  bool singular = false;
};
struct FrictionCurve {
  std::string waveform;
  double a_T = 0.0;
  std::string kernel;
  std::vector<CurvePoint> points;
};
struct FrictionCurvesOutput {
  std::vector<FrictionCurve> curves;  ///< waveform-major, then a_T in scene order
};

/// A value that may not exist, with the reason when it does not.
struct MaybeValue {
  std::optional<double> value;
  std::string reason;  ///< why there is no value (empty when there is one)
};
struct WaveformThresholds {
  std::string waveform;
  // closed forms (law-specific; absent entries carry reasons)
  std::string closed_form_law;  ///< "stribeck", "decreasing" or "" (none for this law)
  MaybeValue v2S, aL, v1S;      ///< Stribeck (36), (37), v_1^S
  /// Stribeck: (32) for a_T ≥ a_T^L (StribeckThresholds::condition_32); when it fails, aL and v1S
  /// are not the thresholds and the numerical ones are to be trusted.
  std::optional<StribeckBandCheck> condition_32;
  MaybeValue v2D;               ///< decreasing (45)
  // numerical, from D by the general machinery
  MaybeValue v_upper_undithered, a_full_quench, v_nose;
};
struct ThresholdsOutput {
  std::vector<WaveformThresholds> waveforms;
};

struct IntervalsAt {
  std::string waveform;
  double at = 0.0;  ///< the fixed a_T (for v0 intervals) or v0 (for a_T intervals)
  std::vector<Interval> intervals;
};
struct IntervalsOutput {
  std::vector<IntervalsAt> v0_at_a_T;  ///< unstable v0 intervals at fixed a_T
  std::vector<IntervalsAt> a_T_at_v0;  ///< unstable a_T intervals at fixed v0
};

struct PointVerdict {
  std::string waveform;
  double a_T = 0.0;
  double v0 = 0.0;
  double D = 0.0;
  bool unstable = false;  ///< D < 0
};
struct PointsOutput {
  std::vector<PointVerdict> verdicts;
};

struct BoundaryColumn {
  double a_T = 0.0;
  std::vector<Interval> unstable_v0;
};
struct WaveformMap {
  std::string waveform;
  StabilityMap map;
  std::vector<BoundaryColumn> boundaries;  ///< empty when boundary_points = 0
  std::optional<AreaResult> area;          ///< when area = true
};
struct MapOutput {
  std::vector<WaveformMap> waveforms;
};

// ---- [verify], [optimize.verify] ---------------------------------------------------------------

/// One simulated boundary search: a waveform at one belt speed and one dither frequency ratio.
struct ConvergencePoint {
  std::string waveform;
  double v0 = 0.0;
  double R_T = 0.0;
  std::vector<Interval> simulated;  ///< unstable a_T by simulation (growth rate > 0)
  /// Per simulated interval, the a_T uncertainty of its ends: the growth-rate uncertainty there
  /// (growth_rate.hpp) over the slope of averaging's −D/2 in a_T. NaN where the fit is invalid
  /// (the motion sticks), where D is not smooth (a_T G_max = v0) and at the a_T_range edges.
  std::vector<Interval> uncertainty;
  std::vector<Interval> averaging;  ///< unstable a_T by averaging (D < 0); the same for every R_T
  /// Index into `simulated` of the interval matched to each averaging interval (most overlap),
  /// -1 when none overlaps it.
  std::vector<int> match;
  /// a_T of the probes whose perturbation run stopped early (no rate, counted as not unstable):
  /// the simulated set is undecided around them.
  std::vector<double> stopped_a_T;
  double seconds = 0.0;  ///< CPU time of the search (one thread)
};
/// One end of one averaging interval, followed over R_T: the convergence of the simulated end.
struct ConvergenceEnd {
  std::string waveform;
  double v0 = 0.0;
  std::size_t interval = 0;  ///< index into the averaging intervals
  bool upper = false;        ///< the interval's hi end (else lo)
  double averaging = 0.0;
  std::vector<double> R_T;        ///< the R_T at which a simulated interval matched, ascending
  std::vector<double> simulated;  ///< the simulated end there
  std::vector<double> error;      ///< simulated − averaging
  std::vector<double> uncertainty;  ///< of the simulated end (ConvergencePoint::uncertainty), NaN = unknown
  /// Slope of log|error| against log R_T by least squares (about −2 when the error falls like
  /// 1/R_T²) over the errors larger than their uncertainty; absent with fewer than two.
  MaybeValue order;
};
struct ConvergenceOutput {
  std::vector<ConvergencePoint> points;  ///< waveform-major, then v0, then R_T, in spec order
  /// Every averaging interval end strictly inside a_T_range (ends on the range edges are no
  /// boundaries), in the order of `points`.
  std::vector<ConvergenceEnd> ends;
  double resolution = 0.0;  ///< the bisection tolerance a_T_tol of the simulated ends
};
/// A waveform to verify, with the label its rows carry.
struct LabelledWaveform {
  std::string label;
  Waveform waveform;
};

/// One optimisation at one K by one backend, with what the app measures on its result.
struct OptimizeRun {
  SolverKind solver = SolverKind::nlopt;
  OptimizationResult result;
  double l2_to_square = 0.0;     ///< l2_distance_to_square(b)
  double gap = 0.0;              ///< pi/2 - G_max
  double worst_violation = 0.0;  ///< independent recheck: continuum and finite constraints
  /// App cross-check: the result is worse than the exact sine, a feasible K-harmonic point (so it
  /// is not optimal whatever the solver says).
  bool worse_than_sine = false;
  /// Unit peak asked, but the result peaks below 1 (the solver bounds the peak by 1; a slew or
  /// coefficient bound can hold it lower): not the unit-peak waveform its label says.
  bool below_unit_peak = false;
  /// The bound no waveform of the class can beat, and the optimum's gap to it (certificate.hpp).
  Certificate certificate;
  /// Converged by the solver, not caught by the cross-check, and normalised as asked.
  bool optimal() const { return result.optimal() && !worse_than_sine && !below_unit_peak; }
};
struct OptimizeRow {
  int harmonics = 0;
  OptimizeRun primary;
  std::optional<OptimizeRun> other;  ///< compare_solver (absent above compare_max_harmonics)
  std::string other_reason;          ///< why there is no comparison run
  double solver_difference = 0.0;    ///< |primary.objective - other.objective| when other is present
};
/// The objective of an exact named shape of the same normalisation.
struct ReferenceValue {
  std::string waveform;  ///< "sine", "triangle", "square"
  double objective = 0.0;
  WaveformMoments moments;
};
/// [optimize.robust] at one K: the worst-case optimum against the nominal one (the row's primary).
struct RobustRow {
  int harmonics = 0;
  RobustResult robust;                 ///< result.objective = its worst case over the scenarios
  std::vector<double> nominal_values;  ///< each scenario's objective at the nominal optimum
  std::size_t nominal_worst = 0;       ///< the nominal optimum's worst scenario
  double nominal_worst_value = 0.0;
  double nominal_optimum = 0.0;        ///< the nominal objective at the nominal optimum
  double robust_at_nominal = 0.0;      ///< the nominal (scene's) objective at the robust optimum
  /// The price of robustness at the nominal point: robust_at_nominal − the nominal optimum.
  double price() const;
};
/// A scenario in words: "decreasing v_m=0.15 mu_s=0.4 mu_m=0.29 zeta=0.005".
std::string scenario_label(const Scenario& s);

struct OptimizeOutput {
  std::vector<OptimizeRow> rows;            ///< one per K, scene order
  std::vector<ReferenceValue> references;   ///< sine, triangle, square
  std::string map_waveform;                 ///< label of the optimum added to the map ("" = none)
  std::optional<ConvergenceOutput> verify;  ///< [optimize.verify]: the optimum (and references) by simulation
  std::string verify_reason;                ///< why there is no verification when asked ("" otherwise)
  std::vector<Scenario> scenarios;          ///< [optimize.robust]
  std::vector<RobustRow> robust;            ///< one per K with [optimize.robust]
  std::string verify_scenario;              ///< robust: the scenario [optimize.verify] simulated ("" = the scene's)
};

// ---- [simulate] ----------------------------------------------------------------------------------

struct SimPoint {
  double t = 0.0, x = 0.0, y = 0.0;
};
/// Growth rate of steady sliding against averaging, and where the run itself ended up.
struct SimVerdict {
  GrowthRate growth;              ///< from steady sliding + perturbation (growth_rate.hpp)
  double slow_equilibrium = 0.0;  ///< Z̄ = F μ̄(v0)
  double averaging_D = 0.0;       ///< D = 2ζ + F μ̄'(v0) (ζ = 0 without damping)
  double averaging_rate = 0.0;    ///< −D/2
  LongRun long_run;               ///< where this run itself ended up (long_run.hpp), from its own observer
};
/// One simulation: one belt speed, one waveform (none when undithered), one D_T.
struct SimRun {
  double v0 = 0.0;
  std::string waveform;  ///< "" = undithered (no tangential dither term)
  double D_T = 0.0;
  double a_T = 0.0;      ///< D_T / R_T
  SimState initial;
  SimulationSummary summary;
  double seconds = 0.0;
  std::vector<SimPoint> series;    ///< outputs.series (t >= series_from)
  std::vector<SimPoint> poincare;  ///< outputs.poincare
  std::vector<SimPoint> envelope;  ///< outputs.envelope: (t_n, mean of x over the period ending at t_n, 0)
  std::optional<double> stick_fraction;  ///< stick_time / t_end
  std::optional<double> dither_power;    ///< energy.dither / t_end
  std::optional<MaybeValue> frequency;          ///< slow motion, from Poincaré x zero crossings (units of ω0)
  std::optional<MaybeValue> frequency_unstick;  ///< 2π / mean period between unstick events (late half)
  std::optional<SimVerdict> verdict;
};
/// A run a sweep's verdict rests on that stopped before its end time (max_steps, zeno, failed):
/// what it would have decided is undecided, never a physical state.
struct StoppedRun {
  double D_T = 0.0;
  bool growth = false;     ///< the growth-rate perturbation run (else the run itself: its long-run state)
  bool bisection = false;  ///< a bisection step (else a grid point of the sweep)
  SimTermination termination = SimTermination::max_steps;
  std::string message;     ///< the integrator's: where and why it stopped
  Interval bracket{};      ///< bisection: the bracket the change is left in (not refined to tol)
};
/// A D_T sweep at one (v0, waveform): transitions refined by bisection, against averaging.
struct SimSweep {
  double v0 = 0.0;
  std::string waveform;
  double R_T = 10.0;
  std::vector<std::size_t> runs;      ///< indices into SimulateOutput::runs, ascending D_T
  std::vector<double> rate_changes;   ///< D_T where the growth rate changes sign
  std::vector<double> state_changes;  ///< D_T where the long run switches oscillating <-> not (steady, decaying)
  std::vector<Interval> unstable_D_T;     ///< growth rate > 0
  std::vector<Interval> oscillating_D_T;  ///< long run from the initial condition oscillates
  std::vector<Interval> averaging_unstable_D_T;  ///< R_T x unstable a_T at v0 (D < 0)
  int bisection_runs = 0;
  std::vector<StoppedRun> stopped;  ///< grid points (ascending D_T, long run before growth), then bisections
  bool complete() const { return stopped.empty(); }
};
/// [simulate.outputs] floquet: the forced periodic orbit of one run's model and its multipliers.
struct FloquetRun {
  std::size_t run = 0;            ///< index into SimulateOutput::runs
  FloquetResult result;
  double averaging_rate = 0.0;    ///< −D/2 of averaging at the run's (a_T, v0)
  double fit_rate = 0.0;          ///< growth-rate fit of the same run (valid only with fit_valid)
  bool fit_valid = false;         ///< the run has a verdict with a valid fit
};
/// A bisected change along a D_T sweep: where the orbit's stability flips, or where a sliding
/// orbit first touches zero slip (grazing) and stops sliding.
struct FloquetEdge {
  enum class Kind { stability, grazing } kind = Kind::stability;
  double D_T = 0.0;
  double bracket = 0.0;  ///< width of the final bracket in D_T
  bool stable_below = false;  ///< stability edges: the side with smaller D_T is stable
  int evaluations = 0;
  /// The bisection met an orbit it could not find (Newton did not converge, or a run of the map
  /// stopped): it ended there, with the bracket wider than asked.
  std::optional<double> undecided_at;
  FloquetTermination undecided_termination = FloquetTermination::converged;
};
struct FloquetSweep {
  double v0 = 0.0;
  std::string waveform;
  double R_T = 10.0;
  std::vector<std::size_t> runs;             ///< indices into FloquetOutput::runs, ascending D_T
  std::vector<FloquetEdge> edges;            ///< ascending D_T
  std::vector<Interval> unstable_D_T;        ///< max |λ| > 1, between bisected edges
  std::vector<Interval> averaging_unstable_D_T;  ///< R_T × averaging's unstable a_T at v0
  std::vector<double> unfound_D_T;  ///< grid points whose orbit was not found: stability undecided there
  bool complete() const {
    return unfound_D_T.empty() && std::none_of(edges.begin(), edges.end(), [](const FloquetEdge& e) { return e.undecided_at; });
  }
};
struct FloquetOutput {
  std::vector<FloquetRun> runs;  ///< dithered runs, in run order
  std::vector<FloquetSweep> sweeps;
};

struct SimulateOutput {
  std::vector<SimRun> runs;
  std::vector<SimSweep> sweeps;
  std::optional<FloquetOutput> floquet;  ///< outputs.floquet
};

// ---- [basin] -----------------------------------------------------------------------------------

/// The basin fraction at one value of the swept parameter (fractions only, no per-point outcomes).
struct BasinSweepPoint {
  double value = 0.0;
  BasinStability basin;
};
/// One cell of [basin.map] (fractions only).
struct BasinMapCell {
  double D_T = 0.0, v0 = 0.0;
  BasinStability basin;
};
struct BasinMapOutput {
  std::vector<BasinMapCell> cells;  ///< D_T-major: cell i·n_v0 + j at (D_T[i], v0[j])
  /// Per v0 of the map: averaging's unstable D_T intervals (R_T × unstable a_T) inside the D_T range.
  std::vector<std::vector<Interval>> averaging_unstable_D_T;
  double seconds = 0.0;          ///< wall time of the map's runs
  unsigned threads = 1;          ///< worker threads they ran on
  double cpu_seconds = 0.0;      ///< the process's CPU time over them (all threads)
  double per_run_seconds = 0.0;  ///< cpu_seconds / runs: one run on one core, whatever else loads the machine
};
/// The wall time of `runs` independent runs of `per_run_seconds` each on `cores` cores (ideal
/// split: the runs share nothing): runs × per_run_seconds / cores.
double projected_seconds(double runs, double per_run_seconds, double cores);
/// The publication-size map the summary projects to: 200 × 200 cells × 1000 initial conditions.
constexpr int publication_map_cells = 200;
constexpr int publication_map_points = 1000;
/// publication_map_cells² × publication_map_points.
constexpr double publication_map_runs = double{publication_map_cells} * publication_map_cells * publication_map_points;
/// The core counts its wall time is projected to (console and timings.json).
constexpr std::array<int, 3> publication_projected_cores{2, 64, 1024};

struct BasinOutput {
  BasinStability basin;  ///< at the section's own v0 (and D_T), with every initial condition's outcome
  double seconds = 0.0;  ///< wall time of the basin's runs
  std::vector<BasinSweepPoint> sweep;  ///< [basin.sweep] values in order (empty without a sweep)
  double sweep_seconds = 0.0;
  std::optional<BasinMapOutput> map;  ///< [basin.map]
};

// ---- [pareto] ----------------------------------------------------------------------------------

/// A moment objective's optimum at one K, marked on that K's front.
struct ParetoOptimum {
  ObjectiveKind objective = ObjectiveKind::gmax;
  int harmonics = 0;
  OptimizeRun run;  ///< the optimisation (same normalisation and constraints), measured and certified
  double at_gmax_end = 0.0;  ///< the objective at the front's G_max end (the gmax optimum)
  double at_g2_end = 0.0;    ///< the objective at the front's <G^2> end (the g2 optimum)
};
/// An exact shape, or the K -> infinity limit of an objective's optimum.
struct ParetoMark {
  std::string label;     ///< "sine", "triangle", "square", or the objective's name (limits)
  MomentPair moments;
  std::vector<std::pair<ObjectiveKind, double>> values;  ///< the moment objectives' values there
};
struct ParetoOutput {
  std::vector<ParetoFront> fronts;           ///< one per K, scene order
  std::vector<ObjectiveKind> objectives;     ///< the moment objectives marked (stribeck_area, full_quench need a Stribeck law)
  std::vector<ParetoOptimum> optima;         ///< objective-major, then K (when [pareto] optima = true)
  std::vector<ParetoMark> shapes;            ///< sine, triangle, square under the normalisation
  /// K -> infinity: unit rms (family method) the front's closed-form limit; unit peak the
  /// square wave, where both G_max and <G^2> peak (empty for other constraints).
  std::vector<MomentPair> limit_front;
  std::vector<ParetoMark> limits;            ///< per objective: its optimum's K -> infinity limit
};

/// The scene's friction law and waveforms, built once (build_waveform) for the evaluator's jobs.
struct BuiltScene {
  std::unique_ptr<FrictionLaw> law;
  std::vector<Waveform> waveforms;  ///< one per scene waveform, in order
};
/// Moments, scale and coefficients of a built waveform, with its spec.
WaveformInfo describe(const WaveformSpec& spec, const Waveform& wf);

// The evaluator's jobs (evaluator_jobs.cpp), one per output section; `built` holds the scene's
// law and waveforms.
// They check ctx's stop between waveforms.
TableOutput run_table(const Scene& scene, const TableSpec& spec, const std::vector<WaveformInfo>& infos, const RunContext& ctx);
FrictionCurvesOutput run_curves(const Scene& scene, const FrictionCurvesSpec& spec, const BuiltScene& built, const RunContext& ctx);
ThresholdsOutput run_thresholds(const Scene& scene, const ThresholdsSpec& spec, const BuiltScene& built, const RunContext& ctx);
IntervalsOutput run_intervals(const Scene& scene, const IntervalsSpec& spec, const BuiltScene& built, const RunContext& ctx);
PointsOutput run_points(const Scene& scene, const PointsSpec& spec, const BuiltScene& built, const RunContext& ctx);
/// Maps, traced boundaries and areas of every waveform; progress bars "map <label>", "boundaries <label>".
MapOutput run_map(const Scene& scene, const MapSpec& spec, const BuiltScene& built, const RunContext& ctx);

/// An optimisation's result with what the app measures independently (continuum recheck, L2
/// distance to the square wave, below-unit-peak flag); the certificate is left to the caller.
OptimizeRun measure_run(SolverKind solver, OptimizationResult result, const WaveformConstraints& c);

/// The [pareto] job (pareto_job.cpp): the front at each K, the shapes, the moment objectives'
/// optima (certified) and the K -> infinity limits; progress bar "pareto K=…".
ParetoOutput run_pareto(const Scene& scene, const ParetoSpec& spec, const FrictionLaw& law, const RunContext& ctx);

/// The [optimize] job (optimize_job.cpp): one optimisation per K, the comparison backend, the
/// exact shapes' objectives.
OptimizeOutput run_optimize(const Scene& scene, const OptimizeSpec& spec, const FrictionLaw& law, const RunContext& ctx);
/// The optimum of the largest K whose run is optimal, as a fourier waveform (as_given) with a label
/// unique in the scene ("optimum K=64"); when no K is optimal, the largest K that produced
/// coefficients, labelled with its termination ("best found K=64 (max_iterations)"); none when no
/// K produced coefficients.
std::optional<WaveformSpec> optimum_waveform(const Scene& scene, const OptimizeOutput& out);

/// The [simulate] job (simulate_job.cpp): every run, its requested outputs, sweeps.
SimulateOutput run_simulate(const Scene& scene, const SimulateSpec& spec, const FrictionLaw& law, const RunContext& ctx);

/// The runs of one D_T sweep of [simulate] (sweep_support.cpp): one v0 × tangential waveform.
struct SweepRuns {
  double v0 = 0.0;
  std::string waveform;
  std::vector<std::size_t> runs;  ///< indices into the run list, ascending D_T
};
/// Every v0 × tangential waveform with at least 3 runs (with_undithered: the D_T = 0 run belongs
/// to each sweep of its v0).
std::vector<SweepRuns> sweep_runs(const SimulateSpec& spec, const std::vector<SimRun>& runs, bool with_undithered);
/// Averaging's unstable D_T intervals at v0: R_T × the unstable a_T in [D_lo, D_hi]/R_T.
std::vector<Interval> averaging_unstable_D_T(const Scene& scene, const FrictionLaw& law, const Waveform& waveform,
                                             double zeta, double v0, double R_T, double D_lo, double D_hi);
/// Bisects [lo, hi], where flag(lo) = flag_lo and flag(hi) differs, until it is narrower than tol
/// (0: not at all) or a flag is unknown (< 0); at most 60 halvings. Returns the final bracket.
Interval bisect_flag(double lo, double hi, int flag_lo, double tol, const std::function<int(double)>& flag);

/// The Floquet part of [simulate] (floquet_job.cpp): every dithered run's periodic orbit, then the
/// sweeps' stability edges and grazing points by bisection, in parallel.
FloquetOutput run_floquet(const Scene& scene, const SimulateSpec& spec, const FrictionLaw& law,
                          const std::vector<SimRun>& runs, const RunContext& ctx);

/// The [basin] job (basin_job.cpp): the basin at the section's parameters, then its sweep; all
/// runs in parallel (bit-identical for any thread count), progress bars "basin", "basin sweep" and
/// "basin map". Records "basin", "basin sweep", "basin map", "basin map cpu", "basin map per run
/// cpu" and the publication map's projections ("basin publication map on N cores (projected)").
BasinOutput run_basin(const Scene& scene, const BasinSpec& spec, const FrictionLaw& law, const RunContext& ctx);

/// The convergence study of [verify] and [optimize.verify] (verify_job.cpp), the one function for
/// both: for every waveform x v0 x R_T the simulated unstable a_T set against averaging's, the
/// searches in parallel (bit-identical for any thread count), progress bar `label` ("verify",
/// "optimize verify").
ConvergenceOutput run_convergence(const SystemParams& system, const StabilityOptions& stability, const ConvergenceSpec& spec,
                                  const FrictionLaw& law, const std::vector<LabelledWaveform>& waveforms,
                                  const RunContext& ctx, const std::string& label = "verify");
/// The same with the scene's system and stability options.
inline ConvergenceOutput run_convergence(const Scene& scene, const ConvergenceSpec& spec, const FrictionLaw& law,
                                         const std::vector<LabelledWaveform>& waveforms, const RunContext& ctx,
                                         const std::string& label = "verify") {
  return run_convergence(scene.system, scene.stability, spec, law, waveforms, ctx, label);
}

/// n equally spaced values from lo to hi inclusive (n ≥ 2).
std::vector<double> linspace(double lo, double hi, int n);

}  // namespace quench::studies
