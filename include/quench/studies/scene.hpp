#pragma once
// A scene: what to compute, as plain structs with every default filled in, and its validation
// (validate_scene_inputs builds the friction law and every waveform once, so the library's own checks run
// before anything is computed). The app parses scenes from TOML (app/scene.hpp, parse_scene_file);
// a program can equally build one in code (default_scene, then the app's validate_scene).
#include <any>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "quench/studies/scene_errors.hpp"
#include "quench/optimize/certificate.hpp"
#include "quench/simulate/floquet.hpp"
#include "quench/averaging/averaging.hpp"
#include "quench/simulate/basin.hpp"
#include "quench/model/friction.hpp"
#include "quench/optimize/optimize.hpp"
#include "quench/optimize/pareto.hpp"
#include "quench/optimize/robust.hpp"
#include "quench/simulate/simulate.hpp"
#include "quench/simulate/growth_rate.hpp"
#include "quench/simulate/long_run.hpp"
#include "quench/averaging/stability.hpp"
#include "quench/core/vocabulary.hpp"
#include "quench/model/waveform.hpp"

namespace quench::studies {

/// The `shape` keyword of a [[waveform]]: the library's kinds plus the band-limited square series.
enum class ShapeKeyword { sine, triangle, square, fourier, square_series, sampled };
/// `span` of sampled data: half period [0, π] or a full period [0, 2π).
enum class SampleSpan { half, period };
/// [simulate] effects: the terms of (1) that are simulated.
enum class SimEffect { damping, friction, tangential_dither, normal_dither };
/// [simulate] initial condition: at rest, on the averaged steady-sliding orbit, or given.
enum class SimInitial { rest, steady, given };
/// [basin.sweep]: the parameter the basin fraction is plotted against (belt speed or dither amplitude).
enum class BasinParameter { v0, D_T };

}  // namespace quench::studies

namespace quench {
template <>
struct EnumNames<studies::ShapeKeyword> {
  static constexpr std::array<std::pair<studies::ShapeKeyword, std::string_view>, 6> table{
      {{studies::ShapeKeyword::sine, "sine"},
       {studies::ShapeKeyword::triangle, "triangle"},
       {studies::ShapeKeyword::square, "square"},
       {studies::ShapeKeyword::fourier, "fourier"},
       {studies::ShapeKeyword::square_series, "square_series"},
       {studies::ShapeKeyword::sampled, "sampled"}}};
};
template <>
struct EnumNames<studies::SampleSpan> {
  static constexpr std::array<std::pair<studies::SampleSpan, std::string_view>, 2> table{
      {{studies::SampleSpan::half, "half"}, {studies::SampleSpan::period, "period"}}};
};
template <>
struct EnumNames<studies::SimEffect> {
  static constexpr std::array<std::pair<studies::SimEffect, std::string_view>, 4> table{
      {{studies::SimEffect::damping, "damping"},
       {studies::SimEffect::friction, "friction"},
       {studies::SimEffect::tangential_dither, "tangential_dither"},
       {studies::SimEffect::normal_dither, "normal_dither"}}};
};
template <>
struct EnumNames<studies::SimInitial> {
  static constexpr std::array<std::pair<studies::SimInitial, std::string_view>, 3> table{
      {{studies::SimInitial::rest, "rest"}, {studies::SimInitial::steady, "steady"}, {studies::SimInitial::given, "given"}}};
};
template <>
struct EnumNames<studies::BasinParameter> {
  static constexpr std::array<std::pair<studies::BasinParameter, std::string_view>, 2> table{
      {{studies::BasinParameter::v0, "v0"}, {studies::BasinParameter::D_T, "D_T"}}};
};
}  // namespace quench

namespace quench::studies {

using Range = std::array<double, 2>;  ///< [lo, hi], lo < hi

struct FrictionSpec {
  std::string law = "stribeck";
  /// Every parameter of the law (registry defaults filled in), in registry order.
  std::vector<LawParameter> parameters;
  std::map<std::string, double> parameter_map() const;
  double parameter(const std::string& name) const;  ///< throws std::out_of_range
};

struct WaveformSpec {
  std::string label;  ///< unique within the scene
  ShapeKeyword shape = ShapeKeyword::sine;
  Normalisation normalisation = Normalisation::unit_peak;
  std::vector<double> b;     ///< fourier: b_1, b_3, b_5, ...
  int harmonics = 0;         ///< square_series: K
  std::vector<double> samples;  ///< sampled: the values (loaded from `file` when given)
  std::string file;          ///< sampled: data file as written in the scene ("" = inline samples)
  int column = 1;            ///< sampled: 1-based value column of `file` (default 2 in a file of 2+ columns)
  int time_column = 0;       ///< sampled: 1-based time column of `file`, checked for equal steps (0 = none)
  SampleSpan span = SampleSpan::half;
  bool symmetrize = false;   ///< sampled: enforce the symmetries of assumptions 3–4 instead of checking them
};

/// Builds the library waveform a spec describes (normalised). Throws quench::InputError.
Waveform build_waveform(const WaveformSpec& spec);
/// "sine", "square_series K=8", ...
std::string default_label(const WaveformSpec& spec);

// ---- outputs: each present section is computed, absent ones are not ----------------------------

struct TableSpec {
  std::vector<int> series_harmonics;  ///< band-limited square-wave series K values (may be empty)
};

struct FrictionCurvesSpec {
  bool a_T_given_over_v_m = true;     ///< the scene used a_T_over_v_m (else a_T)
  std::vector<double> a_T_over_v_m{0.0, 0.25, 0.5, 0.75, 1.0};  ///< as given (empty when a_T was given)
  std::vector<double> a_T;            ///< resolved dither strengths
  Range v_range{-0.6, 0.6};
  int points = 601;
};

struct ThresholdsSpec {
  Range v0_range{0.0, 1.0};
  double a_T_max = 1.0;
};

struct IntervalsSpec {
  std::vector<double> a_T;  ///< unstable v0 intervals at these a_T
  std::vector<double> v0;   ///< unstable a_T intervals at these v0
  Range v0_range{0.0, 2.5};
  Range a_T_range{0.0, 2.0};
};

struct PointsSpec {
  std::vector<std::array<double, 2>> at;  ///< (a_T, v0) pairs
};

struct MapSpec {
  Range a_T_range{0.0, 1.0};
  Range v0_range{0.0, 1.0};
  std::array<int, 2> cells{200, 200};  ///< [n_a, n_v]
  int boundary_points = 200;           ///< 0 = no traced boundaries
  bool area = true;
};

/// The simulated stability boundary in a_T against averaging's as R_T grows ([verify] and
/// [optimize.verify]): at each belt speed v0 and dither frequency ratio R_T, the unstable a_T set
/// by simulation (growth rate of perturbed steady sliding > 0, scan + bisection:
/// simulated_unstable_a_T) next to averaging's (D < 0, StabilityProblem::unstable_a_T).
struct ConvergenceSpec {
  std::vector<std::string> waveforms;  ///< [verify] labels (default: every [[waveform]]); unused in [optimize.verify]
  std::vector<double> v0;              ///< belt speeds (required, > 0)
  std::vector<double> R_T{10.0, 20.0, 50.0, 100.0};
  Range a_T_range{0.0, 2.0};           ///< a_T searched (both methods)
  int scan_points = 16;                ///< simulated scan nodes on a_T_range, each sign change bisected
  double a_T_tol = 1e-5;               ///< bisection tolerance of the simulated ends
  /// perturbation, duration (shorter than the library default 200: a boundary search runs one
  /// per probe), skip, integrator
  GrowthRateOptions growth{.perturbation = 1e-3, .duration = 150.0, .skip = 10.0, .integrator = {}};
  bool references = true;              ///< [optimize.verify]: also the exact sine, triangle and square
};

/// [optimize.robust]: the scenarios of a worst-case design, each list the values of one factor
/// (empty = the scene's own value); the scenarios are their Cartesian product, law-major.
struct RobustSpec {
  std::vector<std::string> laws;   ///< law families (default: the scene's law)
  std::vector<double> v_m;         ///< v_m values
  std::vector<double> delta_mu;    ///< mu_s - mu_m values (mu_m stays the scene's)
  std::vector<double> zeta;        ///< damping ratios
  RobustOptions options;           ///< smoothing, stages; scenarios resolved by validate_optimize
};

/// [optimize]: one waveform optimisation per K. The library options are kept whole (harmonics is
/// set per K); the objective context is built from these fields and the scene's law/system.
struct OptimizeSpec {
  std::vector<int> harmonics{8};     ///< one optimisation per K, in scene order
  OptimizerOptions options;          ///< objective, constraints, solver, tolerances, ...
  CertificateOptions certificate;    ///< evidence_starts of a `local` certificate
  bool compare_solver = false;       ///< also solve with the other backend
  int compare_max_harmonics = 0;     ///< skip the comparison above this K (0 = never skip)
  bool belt_speeds_from_range = false;  ///< the scene gave belt_speed_range + belt_speed_points
  std::vector<double> belt_speeds;   ///< required_strength (resolved)
  Range belt_speed_range{0.0, 0.0};  ///< as given (when belt_speeds_from_range)
  int belt_speed_points = 9;
  double a_T_max = 4.0;              ///< required_strength search range
  Range window_a_T{0.0, 0.0};        ///< window_area
  Range window_v0{0.0, 0.0};
  int window_nodes = 48;
  std::optional<ConvergenceSpec> verify;  ///< [optimize.verify]: the optimum checked by simulation
  std::optional<RobustSpec> robust;       ///< [optimize.robust]: also minimise the worst case over scenarios
};

/// [pareto]: the (G_max, <G^2>) front per K (pareto.hpp), with the exact shapes and the moment
/// objectives' optima marked on it.
struct ParetoSpec {
  std::vector<int> harmonics{2, 4, 8, 16};  ///< one front per K, in scene order
  ParetoOptions options;  ///< points, starts; options.optimizer: normalisation, constraints, seed, tolerances
  bool optima = true;     ///< also optimise each moment objective at each K and mark it
};

/// [simulate.tangential]: one run per waveform label and D_T (D_T = 0 is one undithered run).
struct SimTangentialSpec {
  std::vector<std::string> waveforms;  ///< labels of the scene's [[waveform]] list
  std::vector<double> D_T{0.0};        ///< resolved amplitudes (from D_T or D_T_range + D_T_points)
  bool D_T_from_range = false;
  Range D_T_range{0.0, 0.0};
  int D_T_points = 33;
  double R_T = 10.0;
};
/// [simulate.normal]: F(t) = F (1 + a_N g_N(R_N t)).
struct SimNormalSpec {
  std::string waveform;
  double a_N = 0.0;
  double R_N = 10.0;
};
/// [simulate.outputs]: only what is asked for is observed and computed.
struct SimOutputsSpec {
  bool series = false;
  double series_interval = 0.05;
  double series_from = 0.0;  ///< series recorded for t >= series_from (long runs: only the end)
  double poincare_from = 0.0;  ///< Poincaré points kept for t >= poincare_from (e.g. the tail the plot draws)
  bool poincare = false;
  bool envelope = false;
  bool stick_fraction = false;
  bool frequency = false;
  bool dither_power = false;
  bool energy = false;
  bool verdict = false;
  bool floquet = false;  ///< Floquet multipliers of the forced periodic orbit per run ([simulate.floquet])
  bool any() const {
    return series || poincare || envelope || stick_fraction || frequency || dither_power || energy || verdict || floquet;
  }
};
/// [simulate.floquet]: the periodic-orbit search (floquet.hpp) and the sweep's bisections.
struct SimFloquetSpec {
  FloquetOptions options{};     ///< section_phase, max_iterations, tolerance (integrator from [simulate.integrator])
  double bisection_tol = 1e-4;  ///< sweeps: stability edges and grazing bisected to this in D_T (0 = none)
};
/// [simulate.verdict]: growth-rate fit, long-run classification and sweep refinement.
struct SimVerdictSpec {
  GrowthRateOptions growth{};       ///< perturbation, duration, skip (integrator from [simulate.integrator])
  /// late_fraction, steady_spread, spread_floor, decay_ratio: the library's classifier options
  /// (long_run.hpp), shared with [basin.verdict].
  LongRunOptions long_run{};
  double bisection_tol = 1e-3;      ///< sweeps: transitions refined to this in D_T (0 = no refinement)
};
/// [simulate]: direct integration of (1) with the requested effects, one run per v0 x waveform x D_T.
struct SimulateSpec {
  std::vector<SimEffect> effects{SimEffect::damping, SimEffect::friction, SimEffect::tangential_dither};
  double t_end = 500.0;
  SimInitial initial = SimInitial::rest;
  double initial_x = 0.0, initial_v = 0.0;  ///< initial = "given"
  std::vector<double> v0{0.05};
  std::optional<SimTangentialSpec> tangential;
  std::optional<SimNormalSpec> normal;
  SimOutputsSpec outputs;
  SimVerdictSpec verdict;
  SimFloquetSpec floquet;
  IntegratorOptions integrator{};
  bool has(SimEffect e) const;
};

/// [basin.sweep]: the basin at each value of one parameter, the same initial conditions at each.
struct BasinSweepSpec {
  BasinParameter parameter = BasinParameter::v0;
  std::vector<double> values;  ///< resolved (from values, or from range + range_points)
  bool from_range = false;
  Range range{0.0, 0.0};
  int range_points = 11;
};
/// [basin.map]: the basin at every (D_T, v0) of a grid (needs [basin.tangential]); each cell
/// draws its own initial conditions (basin_map, seed from the cell index), D_T-major order.
struct BasinMapSpec {
  Range D_T_range{0.0, 0.0};
  int D_T_points = 11;
  Range v0_range{0.0, 0.0};
  int v0_points = 11;
  std::vector<double> D_T, v0;  ///< resolved from the ranges
};
/// [basin]: basin stability of the scene's system at one belt speed (and dither), over a region
/// of initial conditions (basin.hpp): effects damping and friction, tangential dither when
/// [basin.tangential] is given.
struct BasinSpec {
  double v0 = 1.0;                   ///< belt speed, finite
  std::optional<std::string> waveform;  ///< [basin.tangential] waveform label (none: undithered)
  double D_T = 0.0;                  ///< [basin.tangential], >= 0
  double R_T = 10.0;                 ///< [basin.tangential], > 0
  /// region (x_range, v_range), sampling, points + seed or cells, t_end, reached, verdict,
  /// integrator: the library's options, every default filled in.
  BasinOptions options{};
  std::optional<BasinSweepSpec> sweep;
  std::optional<BasinMapSpec> map;
};

struct Scene {
  std::string file;         ///< scene file ("" when built in code)
  std::string name;         ///< results go to <out>/<name>/
  std::string title;
  std::string description;  ///< the comment lines at the top of the file
  /// [scene] full_data (or `run --full-data`): every row and digit in the data files; by default
  /// long series and maps are written at the resolution their plot needs (app/output_detail.hpp).
  bool full_data = false;
  SystemParams system;
  FrictionSpec friction;
  std::vector<WaveformSpec> waveforms;
  AveragingOptions averaging;
  StabilityOptions stability;  ///< its `averaging` member is kept equal to `averaging`
  std::optional<TableSpec> table;
  std::optional<FrictionCurvesSpec> friction_curves;
  std::optional<ThresholdsSpec> thresholds;
  std::optional<IntervalsSpec> intervals;
  std::optional<PointsSpec> points;
  std::optional<MapSpec> map;
  std::optional<OptimizeSpec> optimize;
  std::optional<ParetoSpec> pareto;        ///< [pareto]
  std::optional<SimulateSpec> simulate;
  std::optional<ConvergenceSpec> verify;  ///< [verify]
  std::optional<BasinSpec> basin;         ///< [basin]
  /// Sections whose spec type only their app module knows (app/scene_sections.hpp,
  /// registered_slots): (name, spec), in the order they were read.
  std::vector<std::pair<std::string, std::any>> registered;
  /// Line of every key and section read ("system.zeta", "waveform[1].b", "map"): lets errors
  /// found later (while computing) point at the file position.
  std::map<std::string, int> lines;

  /// Where a dotted key is: its own line, else its section's, else the file alone.
  SourceRef where(const std::string& key) const;
};

/// A scene with the defaults of every always-present section (system, friction, averaging,
/// stability) and no waveform and no outputs: for scenes built in code.
Scene default_scene(const std::string& name);
/// Validates the input tables (name, system, friction law, waveforms and their labels, averaging
/// and stability options). Each output section has its validator below (a no-op when the scene
/// lacks the section); the app's validate_scene (app/scene_sections.hpp) runs this and then the
/// validator of every section the scene has, through the section registry.
void validate_scene_inputs(Scene& scene);
/// Checks and resolves [table], [friction_curves] (a_T from a_T_over_v_m), [thresholds],
/// [intervals], [points], [map] and [verify].
void validate_table(Scene& scene);
void validate_friction_curves(Scene& scene);
void validate_thresholds(Scene& scene);
void validate_intervals(Scene& scene);
void validate_points(Scene& scene);
void validate_map(Scene& scene);
void validate_verify(Scene& scene);

/// Checks and resolves the [optimize] section (belt speeds from a range, library option checks,
/// the objective built once for the scene's law). Part of validate_scene.
void validate_optimize(Scene& scene);
/// Checks the [pareto] section (scene_pareto.cpp).
void validate_pareto(Scene& scene);
/// Checks and resolves the [simulate] section (effects, waveform labels, D_T range, library
/// option checks). Part of validate_scene.
void validate_simulate(Scene& scene);

/// Checks the library's long-run options of `section` ("simulate.verdict", "basin.verdict").
void validate_long_run(const Scene& scene, const std::string& section, const LongRunOptions& options);
/// Checks and resolves the [basin] section (labels, sweep values, library option checks). Part of
/// validate_scene.
void validate_basin(Scene& scene);

/// Checks a [verify] or [optimize.verify] section (`section` is its dotted name); resolves the
/// default waveform list of [verify]. Part of validate_scene.
void validate_convergence(Scene& scene, ConvergenceSpec& spec, const std::string& section);
/// Throws a SceneError at `key` unless `label` is one of the scene's [[waveform]] labels.
void check_waveform_label(const Scene& scene, const std::string& key, const std::string& label);
/// The n equally spaced values of a `range_key = [lo, hi]`, `points_key = n` pair, after checking
/// lo < hi (both finite) and 2 ≤ n ≤ max_points (SceneError at the offending key).
std::vector<double> resolved_range(const Scene& scene, const std::string& range_key, const std::string& points_key,
                                   const Range& range, int points, int max_points);

/// The objective context of an [optimize] section for `law` (which must outlive the context).
ObjectiveContext objective_context(const Scene& scene, const OptimizeSpec& spec, const FrictionLaw& law);
/// Throws a SceneError for an InputError the library raised about [optimize]: library keys are
/// mapped to the scene key that set them (friction.law -> optimize.objective, ...).
[[noreturn]] void rethrow_in_optimize(const Scene& scene, const InputError& error);

/// Throws a SceneError for an InputError raised by the library while working on `section`:
/// maps the library key to "section.key" when that key exists, else to the section line.
[[noreturn]] void rethrow_in_scene(const Scene& scene, const std::string& section, const InputError& error);

/// Throws the SceneError for `key` (file:line:key from the scene's recorded positions).
[[noreturn]] void scene_fail(const Scene& scene, const std::string& key, const std::string& problem);
/// A number as scene messages show it (12 significant digits).
std::string scene_number(double x);

/// Refuses, at `key`, a dither a run cannot use, before anything runs: R_T below 1 (slower than
/// the oscillator itself, so not the fast dither the model and its verdicts are about), or a run
/// of t_end that needs more steps than the larger of integrator.max_steps and its default allows
/// (the step is at most h_max, by default a quarter of the dither period, so t_end / h_max steps
/// at the least). A max_steps lowered below what a run needs is allowed: its runs are undecided.
void check_dither_run(const Scene& scene, const std::string& key, double R_T, double t_end, const IntegratorOptions& integrator);
/// SceneError (key `system.zeta`, `friction`, or `speed_key` when the slip speed makes the law
/// steep) when the slip motion is so stiff (2 zeta + F
/// max|mu'| huge over the law's velocity scale and slip speeds up to slip_speed, or the velocity
/// scale zero) that a run to t_end (key `key`) needs more steps than max_steps, or its default,
/// allows.
void check_stiffness(const Scene& scene, const std::string& key, double t_end, const std::string& speed_key,
                     double slip_speed, const IntegratorOptions& integrator);

}  // namespace quench::studies
