#pragma once
// An independent reference for the event-driven integrator (simulate.hpp): the same model,
// equation (1) with exact stick-slip, integrated by a different method in extended precision, so
// that quench's runs, benches and accuracy studies can be measured against something that is not
// quench's own tightest run (docs/guide/accuracy.md, "The independent reference").
//
// Method (src/simulate/reference.cpp), sharing no code with simulate.cpp's integrator (no
// Runge–Kutta, no dense-output root finder, no PiecewiseWave, no law kernel, no double time):
//   * slip: a Taylor series of high order (28 in long double, 44 in __float128) of
//       x'' = −2ζ x' − x + s F μ₊(s (v0 − x')) + D g(R t),
//     its coefficients by recurrences (the decreasing law's exponential by e' = e u', the
//     Stribeck cubic by Cauchy products, the forcing by its exact coefficients), the step from the
//     decay of the last two coefficients (Jorba–Zou);
//   * time is (piece index k, offset τ from the piece's start): the forcing's pieces (the
//     triangle's kinks at kπ/(2R), the square's jumps at kπ/R, one period 2π/R for a series, unit
//     pieces without forcing) start at k·Δ with Δ in the working precision, and no step crosses
//     one, so the forcing is one polynomial (or one sine series) of τ on a step and the time of
//     every state is exact to the working precision, whatever the length of the run;
//   * the slip velocity reaching 0 is the first root of its Taylor polynomial on the step, isolated
//     by a curvature bound on sub-intervals (no crossing is skipped, however short), refined by
//     safeguarded Newton to full precision; then stick if |f_req| ≤ μ_s F, else a reversal, as
//     simulate() decides;
//   * stick: x = x_s + v0 (t − t_s) in closed form; its end, |f_req| = μ_s F with
//     f_req = 2ζ v0 + x − D g(R t), is the root of a linear function on each piece for the
//     triangle and the square (exact), and for a sine series the first crossing found with the
//     same curvature-bound isolation as the slip events, then Newton.
// Supported: the built-in laws (decreasing, stribeck); tangential dither with the sine, triangle,
// square and Fourier (odd-harmonic sine series) waveforms, or none; no normal dither. Anything
// else is refused with InputError.
#include <array>
#include <string>
#include <vector>

#include "quench/core/vocabulary.hpp"
#include "quench/simulate/simulate.hpp"

namespace quench {

/// The working precision of a reference run.
enum class ReferencePrecision {
  extended,  ///< long double: x87 80-bit, 64-bit significand, ε = 1.1e-19
  quad,      ///< __float128 (libquadmath): 113-bit significand, ε = 1.9e-34
};
template <>
struct EnumNames<ReferencePrecision> {
  static constexpr std::array<std::pair<ReferencePrecision, std::string_view>, 2> table{
      {{ReferencePrecision::extended, "extended"}, {ReferencePrecision::quad, "quad"}}};
};

enum class ReferenceTermination {
  completed,  ///< reached t_end
  max_steps,  ///< ReferenceOptions::max_steps slip steps ran out before t_end
  zeno,       ///< more than 16 events within 1e-12 of one time
  failed,     ///< a state the method cannot continue from (the message says which)
};
template <>
struct EnumNames<ReferenceTermination> {
  static constexpr std::array<std::pair<ReferenceTermination, std::string_view>, 4> table{
      {{ReferenceTermination::completed, "completed"}, {ReferenceTermination::max_steps, "max_steps"},
       {ReferenceTermination::zeno, "zeno"}, {ReferenceTermination::failed, "failed"}}};
};

struct ReferenceOptions {
  int order = 0;               ///< Taylor order, 8 … 80; 0: 28 for extended, 44 for quad
  long max_steps = 50000000;   ///< bound on slip steps over the run
};

/// An event of a reference run. Its time is t + t_lo (a double-double: at t = 2000 one ulp of a
/// double is 2.3e-13, far coarser than the reference), the state rounded to double.
struct ReferenceEvent {
  double t = 0.0, t_lo = 0.0;
  SimEventKind kind = SimEventKind::stick;
  double x = 0.0, y = 0.0;
};

/// A reference run's outcome (the Summary contract of quench/core/summary.hpp).
struct ReferenceRun {
  ReferenceTermination termination = ReferenceTermination::completed;
  std::string message;  ///< why it stopped early; empty when completed
  ReferencePrecision precision = ReferencePrecision::quad;
  int order = 0;                     ///< the Taylor order used
  SimState final_state;              ///< at t_end (or where it stopped), rounded to double
  double final_acceleration = 0.0;   ///< x'' at the end (0 in stick): converts a time offset into a state error
  std::vector<ReferenceEvent> events;
  long steps = 0;  ///< slip steps
  long stick_events = 0, unstick_events = 0, reversal_events = 0;
  double stick_time = 0.0;
  /// "reference (<precision>, order N): <termination> — <message or where it ended>; steps, events".
  std::string brief_report() const;
};

/// Integrates the model from `initial` to t_end in the given precision. The initial phase is
/// simulate()'s: slip in the direction of v0 − x'(0) when x'(0) ≠ v0; at x'(0) = v0 stick when
/// |f_req| ≤ μ_s F (the forcing just after t0), else slip the way f_req pushes. Throws InputError
/// for what it does not support (see the header comment) and for an invalid model or time span.
ReferenceRun reference_simulate(const SimulationModel& model, const SimState& initial, double t_end,
                                ReferencePrecision precision = ReferencePrecision::quad,
                                const ReferenceOptions& options = {});

/// The reference in both precisions and how far apart they are: the size of the extended run's
/// own error, as far as the quad run can tell (the quad run's is ~1e15 times smaller).
struct ReferenceAgreement {
  ReferenceRun extended, quad;
  double final_x = 0.0, final_y = 0.0;  ///< |Δx|, |Δx'| of the final states
  double event_t = 0.0;                 ///< max |Δt| over events matched by index (same kinds)
  bool events_match = false;            ///< same number of events, of the same kinds in order
};
ReferenceAgreement reference_self_agreement(const SimulationModel& model, const SimState& initial, double t_end,
                                            const ReferenceOptions& options = {});

}  // namespace quench
