#pragma once
// Event-driven simulation of equation (1) with exact stick-slip:
//   x'' + 2ζ x' + x = F(t) μ(v0 − x') + D_T g(R_T t),   F(t) = F (1 + a_N g_N(R_N t)),
// time in units of 1/ω0. Slip phases are integrated by a Taylor series (the default, where the law
// and waveform have a Taylor kernel; src/simulate/taylor_stepper.hpp) or by an embedded
// Dormand–Prince pair with dense output (DOP853, also the Taylor method's fallback, or DOPRI5;
// runge_kutta.hpp); events are located on the step's polynomial (first down-crossing by
// Bernstein bounds, polynomial_roots.hpp), refined to rounding, so the state at an event is an
// integrator state:
//   slip → zero slip velocity: stick if |f_req| ≤ μ_s F(t), else reversal of the slip direction;
//   stick → slip when |f_req(t)| = μ_s F(t), f_req = 2ζ v0 + x − D_T g(R_T t) (stick phases are
//   solved exactly: x = x_s + v0 (t − t_s), the end found by Brent on the explicit f_req(t));
//   kinks and jumps of the waveforms are exact step boundaries.
// A 2-state system makes a library stepper's per-step overhead dominate, so the steppers are
// written here (bench/integrator_bench.cpp measures them against GSL's rk8pd).
//
// Only the requested effects are in the right-hand side: the model is compiled into one of a
// fixed set of RHS functors (with/without damping, tangential dither, normal dither) once, and
// the inner loop contains no flag tests.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "quench/core/checkpoint.hpp"
#include "quench/model/friction.hpp"
#include "quench/simulate/runge_kutta.hpp"
#include "quench/core/vocabulary.hpp"
#include "quench/model/waveform.hpp"

namespace quench {

/// How slip phases are integrated: an embedded Runge–Kutta pair (runge_kutta.hpp) or the
/// Taylor-series method (src/simulate/taylor_stepper.hpp), which needs a Taylor kernel for the law
/// and the waveforms and otherwise falls back to DOP853 (SimulationSummary::method says which ran).
enum class IntegrationMethod { dopri5, dop853, taylor };
template <>
struct EnumNames<IntegrationMethod> {
  static constexpr std::array<std::pair<IntegrationMethod, std::string_view>, 3> table{
      {{IntegrationMethod::dopri5, "dopri5"}, {IntegrationMethod::dop853, "dop853"}, {IntegrationMethod::taylor, "taylor"}}};
};

struct TangentialDither {
  Waveform waveform = Waveform::sine();
  double amplitude = 0.0;  ///< D_T (units of length), ≥ 0
  double frequency = 10.0; ///< R_T = ω_T/ω0, > 0
};
struct NormalDither {
  Waveform waveform = Waveform::sine();
  double amplitude = 0.0;  ///< a_N, 0 ≤ a_N < 1/max|g_N| so that F(t) > 0
  double frequency = 10.0; ///< R_N, > 0
};

struct SimulationModel {
  const FrictionLaw* law = nullptr;  ///< required
  double zeta = 0.005;               ///< ≥ 0 (0: no damping term at all)
  double F = 1.0;                    ///< > 0
  double v0 = 0.05;                  ///< belt speed, finite
  std::optional<TangentialDither> tangential;
  std::optional<NormalDither> normal;
  void validate() const;             ///< throws InputError
};

struct IntegratorOptions {
  /// How slip phases are integrated (IntegrationMethod); taylor falls back to dop853 where it has
  /// no kernel (SimulationSummary::method). The default, taylor at rel_tol 1e-10, is the fastest
  /// of the three at the accuracy DOP853's default gave, ~1e-12 on the Fig. 11 run (the
  /// integrator's work-precision study, docs/guide/verifying-by-simulation.md).
  IntegrationMethod method = IntegrationMethod::taylor;
  /// Integrate the work of damping, friction and dither alongside the motion (3 more states);
  /// SimulationSummary::energy is set only then.
  bool energy_balance = false;
  /// Integrate the variational equations Φ' = J Φ alongside the motion, with the saltation
  /// matrices at every event; SimulationSummary::variational is set only then. Not together
  /// with energy_balance. All 7 states are then under error control.
  bool variational = false;
  double rel_tol = 1e-10;  ///< local error control, relative, (0, 1e-2]
  double abs_tol = 1e-12;  ///< local error control, absolute, > 0
  double event_tol = 1e-14;  ///< event times located to event_tol·max(1, |t|)
  double h_max = 0.0;      ///< step bound; 0 = a quarter of the fastest dither period, or 0.5
  long max_steps = 200000000;  ///< iteration bound over the whole run
  int max_events_at_instant = 16;  ///< more events than this within 1e-12 of one time: error status
  /// When set, called every 1024 iterations of a run (see Checkpoint).
  Checkpoint checkpoint{};
  void validate() const;
};

enum class Phase { slip_positive, slip_negative, stick };  ///< sign of v_r = v0 − x', or stick
template <>
struct EnumNames<Phase> {
  static constexpr std::array<std::pair<Phase, std::string_view>, 3> table{
      {{Phase::slip_positive, "slip_positive"}, {Phase::slip_negative, "slip_negative"}, {Phase::stick, "stick"}}};
};
enum class SimEventKind { stick, unstick, reversal };
template <>
struct EnumNames<SimEventKind> {
  static constexpr std::array<std::pair<SimEventKind, std::string_view>, 3> table{
      {{SimEventKind::stick, "stick"}, {SimEventKind::unstick, "unstick"}, {SimEventKind::reversal, "reversal"}}};
};

struct SimState {
  double t = 0.0, x = 0.0, y = 0.0;  ///< time, displacement, velocity x'
  Phase phase = Phase::stick;
};

struct SimEvent {
  double t = 0.0;
  SimEventKind kind = SimEventKind::stick;
  double x = 0.0, y = 0.0;
};

/// Dense output over one accepted slip step (or one exact stick segment).
struct SimSegment {
  double t0 = 0.0, t1 = 0.0;
  Phase phase = Phase::stick;
  std::function<void(double t, double& x, double& y)> at;  ///< state anywhere in [t0, t1]
};

/// Observers see every segment and every event, in time order; they compute the outputs.
class SimObserver {
 public:
  virtual ~SimObserver() = default;
  virtual void on_segment(const SimSegment&) {}
  virtual void on_event(const SimEvent&) {}
};

/// How a run ended (SimulationSummary::termination, SmoothedSummary::termination).
enum class SimTermination {
  completed,  ///< reached t_end
  max_steps,  ///< IntegratorOptions::max_steps (steps + rejected) ran out before t_end
  /// more than max_events_at_instant events within 1e-12 of one time (a Zeno sequence)
  zeno,
  /// the run could not go on: step size underflow, a non-finite state, a grazing reversal under
  /// variational equations, the stick-end search's evaluation bound (the message says which)
  failed,
};
template <>
struct EnumNames<SimTermination> {
  static constexpr std::array<std::pair<SimTermination, std::string_view>, 4> table{
      {{SimTermination::completed, "completed"}, {SimTermination::max_steps, "max_steps"}, {SimTermination::zeno, "zeno"},
       {SimTermination::failed, "failed"}}};
};

/// Work done on the mass, integrated alongside the motion; ΔE = W_damping + W_friction + W_dither
/// for E = ½(x'² + x²) (the balance closes to the integrator's tolerance).
struct EnergyBalance {
  double E0 = 0.0, E1 = 0.0;
  double damping = 0.0, friction = 0.0, dither = 0.0;
  double residual() const { return E1 - E0 - (damping + friction + dither); }
  double scale() const;  ///< |E0| + |E1| + |damping| + |friction| + |dither|
};

/// The state-transition matrix of a run, Φ = ∂(x, x')(t_end)/∂(x, x')(t_start), including the
/// saltation matrices of its events: slip → stick S = [[1, 0], [0, 0]]; reversal (slip direction
/// flips at v_r = 0) S = [[1, 0], [0, a₊/a₋]] with a₋, a₊ the accelerations arriving and leaving;
/// stick → slip S = I (the slip acceleration starts at zero because the static level is μ₊(0));
/// waveform jumps S = I (their times do not depend on the state).
struct VariationalSummary {
  std::array<double, 4> phi{1.0, 0.0, 0.0, 1.0};  ///< row-major Φ00, Φ01, Φ10, Φ11
  double trace_integral = 0.0;  ///< ∫ tr J dt over the slip phases = ∫ −(2ζ + F(t) μ'(v_r)) dt
};

/// A run's outcome and how it ended (the Summary contract of quench/core/summary.hpp).
struct SimulationSummary {
  SimTermination termination = SimTermination::completed;
  /// Why a run stopped early, naming the bound it hit and where (t); empty when completed.
  std::string message;
  SimState final_state;
  /// The method that integrated the slip phases: IntegratorOptions::method, except that taylor
  /// falls back to dop853 for a friction law or waveform without a Taylor kernel (method_note
  /// then says which).
  IntegrationMethod method = IntegrationMethod::dop853;
  std::string method_note;
  long steps = 0, rejected = 0;
  long stick_events = 0, unstick_events = 0, reversal_events = 0;
  double stick_time = 0.0;  ///< total time in stick
  std::optional<EnergyBalance> energy;  ///< only when IntegratorOptions::energy_balance
  std::optional<VariationalSummary> variational;  ///< only when IntegratorOptions::variational
  /// "simulation: <termination> — <message, or where it ended>; steps, rejected, events".
  std::string brief_report() const;
};

/// Integrates from `initial` to t_end. The initial phase is taken from x'(0): stick when
/// x'(0) = v0 exactly and the stick condition holds there, else slip.
SimulationSummary simulate(const SimulationModel& model, const SimState& initial, double t_end,
                           const IntegratorOptions& options = {}, SimObserver* observer = nullptr);

}  // namespace quench
