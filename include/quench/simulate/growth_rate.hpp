#pragma once
// Stability verdict from simulation: the growth rate of a small perturbation of steady sliding,
// measured on the Poincaré map (one sample per dither period). The map is linear near its fixed
// point p*: p_{n+1} = M p_n + c. M and c are fitted by least squares to the section points while
// the perturbation stays small; σ = ln ρ(M) / T (T the dither period, ρ the spectral radius) is
// the growth rate, to be compared with averaging's −D/2 (the slow motion z'' + D z' + z = 0).
// The uncertainty is the spread of σ between the first and second halves of the fitted points.
// The perturbation is applied to the forced periodic orbit itself (found by Newton on the
// stroboscopic map, floquet.hpp; averaging's equilibrium only seeds it), so any perturbation size
// down to rounding measures the same linear rate. The fit uses the points after `skip` and before
// the motion first sticks or the deviation from the orbit exceeds twenty times the perturbation. A perturbation that grows so
// fast that this happens before `skip` (too few points left) is fitted from a shortened skip: a
// quarter of the linear window, measured on the same run (no second simulation is needed).
#include <string>

#include "quench/core/vocabulary.hpp"
#include "quench/simulate/simulate.hpp"

namespace quench {

/// How the growth-rate estimate ended (GrowthRate::termination).
enum class GrowthRateTermination {
  fitted,       ///< the section map was fitted: rate and uncertainty are set
  /// the perturbation run stopped before `duration` (run_termination says how): undecided, not
  /// a property of the motion
  run_stopped,
  /// too few section points in the linear window (the perturbation stuck or grew out of it at
  /// once, even with the shortened skip), or a degenerate fit
  no_fit,
};
template <>
struct EnumNames<GrowthRateTermination> {
  static constexpr std::array<std::pair<GrowthRateTermination, std::string_view>, 3> table{
      {{GrowthRateTermination::fitted, "fitted"},
       {GrowthRateTermination::run_stopped, "run_stopped"},
       {GrowthRateTermination::no_fit, "no_fit"}}};
};

struct GrowthRateOptions {
  double perturbation = 1e-3;  ///< initial displacement offset from the slow equilibrium (units of x), > 0
  double duration = 200.0;     ///< simulated time, > 0
  double skip = 10.0;          ///< initial transient left out of the fit, in [0, duration) (shortened for fast growth, see above)
  IntegratorOptions integrator{};
  /// Throws InputError naming the field ("skip", or "integrator.rel_tol" for the integrator's).
  void validate() const;
};

/// The growth rate and how its estimate ended (the Summary contract of quench/core/summary.hpp).
struct GrowthRate {
  double rate = 0.0;         ///< σ (1/time): < 0 stable, > 0 unstable
  double uncertainty = 0.0;  ///< |σ(first half) − σ(second half)|
  double fixed_point_x = 0.0;  ///< fitted fixed point of the section map (x)
  int points = 0;            ///< section points used
  GrowthRateTermination termination = GrowthRateTermination::no_fit;
  /// Of the perturbation run: anything but completed means it stopped before `duration`, so the
  /// missing rate is undecided (not a property of the motion).
  SimTermination run_termination = SimTermination::completed;
  /// What happened: notes on the fit (a shortened skip, where the linear window ends), or why
  /// there is none.
  std::string message;
  bool fitted() const { return termination == GrowthRateTermination::fitted; }
  /// "growth rate: <termination> — <message>; rate ± uncertainty when fitted".
  std::string brief_report() const;
};

/// `slow_equilibrium` is Z̄ = F μ̄(v0) from averaging (15): the start of the orbit's Newton search
/// (and the centre, with a note in the message, if that search fails).
GrowthRate estimate_growth_rate(const SimulationModel& model, double slow_equilibrium, const GrowthRateOptions& options = {});

}  // namespace quench
