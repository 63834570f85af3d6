#include "app/sections/shared_tables.hpp"

namespace quench::app {

KeyTable<IntegratorOptions> integrator_keys() {
  using I = IntegratorOptions;
  return {scene_key<I>("method", [](I& i) -> auto& { return i.method; }, "how slip phases are integrated: an embedded Runge-Kutta pair (dopri5, dop853) or the Taylor series (taylor; dop853 where a law or waveform has no Taylor kernel)"),
          scene_key<I>("rel_tol", [](I& i) -> auto& { return i.rel_tol; }, "relative error tolerance per step",
                       checked_by_validation("in (0, 1e-2]")),
          scene_key<I>("abs_tol", [](I& i) -> auto& { return i.abs_tol; }, "absolute error tolerance per step",
                       checked_by_validation("> 0")),
          scene_key<I>("event_tol", [](I& i) -> auto& { return i.event_tol; },
                       "time tolerance of an event (stick, slip, reversal) located on the dense output",
                       checked_by_validation("in (0, 1e-3)")),
          scene_key<I>("h_max", [](I& i) -> auto& { return i.h_max; }, "largest step (0 = bounded by the dither period only)",
                       checked_by_validation(">= 0")),
          scene_key<I>("max_steps", [](I& i) -> auto& { return i.max_steps; },
                       "steps after which a run stops early (its outputs then end there, marked incomplete)",
                       checked_by_validation(">= 1"))};
}

KeyTable<ConvergenceSpec> convergence_keys(bool top_level) {
  using C = ConvergenceSpec;
  KeyTable<C> keys;
  if (top_level)
    keys.push_back(scene_key<C>("waveform", [](C& c) -> auto& { return c.waveforms; },
                                "[[waveform]] labels whose boundary is simulated (default: every waveform)"));
  else
    keys.push_back(scene_key<C>("references", [](C& c) -> auto& { return c.references; },
                                "also simulate the exact sine, triangle and square"));
  KeyTable<C> rest{
      required(scene_key<C>("v0", [](C& c) -> auto& { return c.v0; }, "belt speeds at which the boundary in a_T is found",
                            checked_by_validation("at least one, each > 0")),
               "name the belt speeds, v0 = [...] (the boundary in a_T is found at each)"),
      scene_key<C>("R_T", [](C& c) -> auto& { return c.R_T; }, "dither frequency ratios R_T (one search per value)",
                   checked_by_validation("at least one, each in (0, 1e4]")),
      scene_key<C>("a_T_range", [](C& c) -> auto& { return c.a_T_range; }, "dither strengths searched (both methods)",
                   checked_by_validation("0 <= lo < hi")),
      scene_key<C>("scan_points", [](C& c) -> auto& { return c.scan_points; },
                   "simulated scan nodes on a_T_range, each sign change then bisected", checked_by_validation("in [2, 10000]")),
      scene_key<C>("a_T_tol", [](C& c) -> auto& { return c.a_T_tol; }, "bisection tolerance of the simulated ends",
                   checked_by_validation("> 0, below the a_T_range width")),
      scene_key<C>("perturbation", [](C& c) -> auto& { return c.growth.perturbation; },
                   "initial offset from steady sliding of each growth-rate run", checked_by_validation("> 0")),
      scene_key<C>("duration", [](C& c) -> auto& { return c.growth.duration; }, "simulated time of each growth-rate run",
                   checked_by_validation("> 0")),
      scene_key<C>("skip", [](C& c) -> auto& { return c.growth.skip; }, "initial time left out of the growth-rate fit",
                   checked_by_validation("in [0, duration)")),
      sub_table_key<C, IntegratorOptions>("integrator", [](C& c) -> auto& { return c.growth.integrator; }, integrator_keys(),
                                          integrator_summary)};
  keys.insert(keys.end(), rest.begin(), rest.end());
  return keys;
}

}  // namespace quench::app
