#pragma once
// The long-run state of one simulated motion: what it settles to, judged on the tail of the run
// (its last late_fraction) by an observer attached to that very run, so the run that is reported
// is the run that is classified.
//
// "Steady" is meant in the slow sense of averaging: the Poincaré section, the state (x, x') once
// per dither period at R_T t = 2πn (without dither once per natural period, t = 2πn: the
// undithered system has no period of its own, and 2π is the period of its linear oscillation),
// is a fixed point. What the observer measures over the tail [t_tail, t_end], split at its middle:
//   spread     max(x range, x' range) of the section points: the size of the slow motion (the
//              stroboscopic section removes the forced fast motion). Without dither the motion
//              itself (x, x' at every step end) is included, because a 2π section samples a cycle
//              near the natural period almost stroboscopically and could look like a fixed point;
//   envelope   max(x range, x' range) of the motion itself in each half (forced motion included);
//   size       max |x|, |x'| over the tail: the scale the spread is judged against;
//   sticks     stick events and stuck time in the tail, and stick events per section period.
// The rules, in order (every verdict carries the message of the rule that decided it, with these
// numbers). The state is the verdict, what the motion does; the termination is how the classifier
// ended: decided, or why it could not decide (rules 1 and 2):
//   1. the run did not complete (max_steps, zeno, failed)            → undecided, run_stopped
//   2. a half of the tail holds fewer than 3 section points           → undecided, tail_too_short
//   3. spread ≤ spread_floor + steady_spread · size (converged section):
//        no stick in the tail → steady_sliding; sticking → dither_locked_stick (the motion is
//        periodic with the dither, so it sticks in every dither period)
//   4. spread of the second half < decay_ratio × that of the first → decaying (still converging;
//      a longer run decides)
//   5. otherwise a sustained slow oscillation: sticking → stick_slip_oscillation, else
//      pure_slip_oscillation.
// The test is relative to the motion's size (with an absolute floor), so scaling the whole
// problem (x, v0, v_m, F, D_T by the same factor) does not change a verdict, and a converged run
// keeps its verdict when it is run longer (tests/simulate/long_run_test.cpp).
#include <array>
#include <string>
#include <utility>

#include "quench/simulate/simulate.hpp"
#include "quench/core/vocabulary.hpp"

namespace quench {

enum class LongRunState {
  steady_sliding,          ///< section converged, no stick in the tail
  dither_locked_stick,     ///< section converged, and the mass sticks (in every dither period)
  pure_slip_oscillation,   ///< a sustained (or growing) slow oscillation without sticking
  stick_slip_oscillation,  ///< a sustained (or growing) slow oscillation with sticking
  decaying,                ///< not converged yet, but the slow motion is still shrinking
  undecided,               ///< no verdict: the run stopped early, or the tail is too short
};
template <>
struct EnumNames<LongRunState> {
  static constexpr std::array<std::pair<LongRunState, std::string_view>, 6> table{
      {{LongRunState::steady_sliding, "steady_sliding"},
       {LongRunState::dither_locked_stick, "dither_locked_stick"},
       {LongRunState::pure_slip_oscillation, "pure_slip_oscillation"},
       {LongRunState::stick_slip_oscillation, "stick_slip_oscillation"},
       {LongRunState::decaying, "decaying"},
       {LongRunState::undecided, "undecided"}}};
};

/// How the classifier ended (LongRun::termination): decided, or why there is no verdict. Rules 1
/// and 2 of the header; every other rule decides (decaying included: the verdict that the motion
/// is still converging).
enum class LongRunTermination {
  decided,         ///< a verdict: state is one of the five decided states
  run_stopped,     ///< the run stopped before t_end (run_termination says how): state undecided
  tail_too_short,  ///< a half of the tail holds fewer than 3 section points: state undecided
};
template <>
struct EnumNames<LongRunTermination> {
  static constexpr std::array<std::pair<LongRunTermination, std::string_view>, 3> table{
      {{LongRunTermination::decided, "decided"},
       {LongRunTermination::run_stopped, "run_stopped"},
       {LongRunTermination::tail_too_short, "tail_too_short"}}};
};

/// A sustained slow oscillation (pure slip or stick-slip): not steady, not decaying, decided.
bool oscillating(LongRunState state);
/// Steady in the slow sense: steady_sliding or dither_locked_stick.
bool slow_steady(LongRunState state);

struct LongRunOptions {
  double late_fraction = 0.2;  ///< the tail judged: the last late_fraction of the run, in (0, 1)
  /// The section is a fixed point when its spread ≤ spread_floor + steady_spread · size: a
  /// fraction of the motion's size, in [0, 1).
  double steady_spread = 1e-6;
  /// The absolute part of that test (units of x and x'), > 0: a motion of size ~0 still has a
  /// threshold. The default sits 1000× above the integrator's default abs_tol; converged runs
  /// show section spreads of 1e-11 … 1e-9 (rounding of the phase R_T t at t ~ 10³).
  double spread_floor = 1e-9;
  /// Not converged, and the spread of the tail's second half < decay_ratio × its first half's:
  /// decaying. In (0, 1]; 1 calls every shrinking motion decaying.
  double decay_ratio = 0.95;
  void validate() const;  ///< throws InputError naming the option
};

/// The verdict on a run and how the classifier ended (the Summary contract of
/// quench/core/summary.hpp).
struct LongRun {
  LongRunState state = LongRunState::undecided;  ///< the verdict
  LongRunTermination termination = LongRunTermination::run_stopped;
  std::string message;  ///< the rule that decided (or why none could), with the numbers it used
  SimTermination run_termination = SimTermination::completed;  ///< of the run
  double period = 0.0;                      ///< section period: 2π/R_T, or 2π without dither
  double t_tail = 0.0, t_end = 0.0;         ///< the tail judged
  long section_points = 0;                  ///< in the tail
  double spread = 0.0;                      ///< of the slow motion over the tail (see the header)
  double spread_first = 0.0, spread_second = 0.0;      ///< the same over each half of the tail
  double envelope_first = 0.0, envelope_second = 0.0;  ///< of the motion itself over each half
  double size = 0.0;       ///< max |x|, |x'| over the tail
  double threshold = 0.0;  ///< spread_floor + steady_spread · size
  long tail_sticks = 0;    ///< stick events in the tail
  double tail_stick_time = 0.0;    ///< time stuck in the tail
  double sticks_per_period = 0.0;  ///< tail_sticks per section period of the tail
  /// "long run: <termination> — <state>: <message>".
  std::string brief_report() const;
};

/// Lossless bytes of a LongRun and back (bytes.hpp), for results that cross processes.
std::string encode_long_run(const LongRun& r);
LongRun decode_long_run(const std::string& bytes);

/// The section period of a model: 2π/R_T with tangential dither, 2π without.
double section_period(const SimulationModel& model);

/// Attach to the run of `model` from t_start to t_end (the times given to simulate()); after the
/// run, verdict(summary) classifies what it saw. Keeps only the tail's section points; costs two
/// dense-output evaluations per step in the tail.
class LongRunObserver final : public SimObserver {
 public:
  /// Throws InputError for invalid options or t_end ≤ t_start.
  LongRunObserver(const SimulationModel& model, double t_start, double t_end, const LongRunOptions& options = {});
  void on_segment(const SimSegment& s) override;
  void on_event(const SimEvent& e) override;
  /// The long-run state of the observed run; `summary` is what simulate() returned for it.
  LongRun verdict(const SimulationSummary& summary) const;

 private:
  struct Box {
    double x_lo = 0.0, x_hi = 0.0, y_lo = 0.0, y_hi = 0.0;
    long n = 0;
    void add(double x, double y);
    double range() const;  ///< max(x range, x' range), 0 when empty
    static Box merged(Box a, const Box& b);
  };
  void add_motion(double t, double x, double y);
  LongRunOptions options_;
  bool dithered_;
  double period_, t_end_, t_tail_, t_mid_;
  long next_;  ///< index n of the next section time n·period
  Box section_[2]{}, motion_[2]{};  ///< per half of the tail
  double size_ = 0.0;
  long sticks_ = 0;
  double stick_time_ = 0.0;
};

/// Simulates from `initial` to t_end and classifies the run (one simulation).
LongRun classify_long_run(const SimulationModel& model, const SimState& initial, double t_end,
                          const LongRunOptions& options = {}, const IntegratorOptions& integrator = {});

}  // namespace quench
