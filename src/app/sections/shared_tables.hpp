#pragma once
// Key tables several sections share: the integrator ([simulate.integrator], [verify.integrator],
// [basin.integrator], ...), the long-run classifier ([simulate.verdict], [basin.verdict]) and the
// simulated-boundary study ([verify] and [optimize.verify]).
#include <string>

#include "app/scene_keys.hpp"

namespace quench::app {

/// [*.integrator]: the library's IntegratorOptions (checked by IntegratorOptions::validate).
KeyTable<IntegratorOptions> integrator_keys();
inline constexpr const char* integrator_summary =
    "The event-driven integrator: Runge-Kutta pair, tolerances and bounds (simulate.hpp).";

/// The long-run classifier's keys (long_run.hpp), in a table whose spec holds LongRunOptions at
/// `options(spec)`.
template <class Spec, class Get>
KeyTable<Spec> long_run_rows(Get options) {
  return {scene_key<Spec>("late_fraction", [options](Spec& s) -> auto& { return options(s).late_fraction; },
                          "fraction of the run, at its end, the verdict looks at", checked_by_validation("in (0, 1)")),
          scene_key<Spec>("steady_spread", [options](Spec& s) -> auto& { return options(s).steady_spread; },
                          "largest spread of the late motion, relative to its size, that counts as steady",
                          checked_by_validation("in [0, 1)")),
          scene_key<Spec>("spread_floor", [options](Spec& s) -> auto& { return options(s).spread_floor; },
                          "absolute spread (units of x and x') below which the motion counts as steady",
                          checked_by_validation("> 0")),
          scene_key<Spec>("decay_ratio", [options](Spec& s) -> auto& { return options(s).decay_ratio; },
                          "late/early amplitude ratio below which an oscillation counts as decaying",
                          checked_by_validation("in (0, 1]"))};
}

/// [verify] (top_level: waveform labels) or [optimize.verify] (references): the simulated
/// stability boundary in a_T against averaging's as R_T grows.
KeyTable<ConvergenceSpec> convergence_keys(bool top_level);

}  // namespace quench::app
