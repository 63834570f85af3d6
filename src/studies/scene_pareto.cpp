// [pareto]: value checks, with the library's errors mapped to the scene's keys.
#include "quench/studies/scene.hpp"

namespace quench::studies {

void validate_pareto(Scene& s) {
  if (!s.pareto) return;
  ParetoSpec& spec = *s.pareto;
  if (spec.harmonics.empty()) scene_fail(s, "pareto.harmonics", "needs at least one K");
  for (int K : spec.harmonics)
    if (K < 1 || K > 256) scene_fail(s, "pareto.harmonics", "each K must be in 1..256, got " + std::to_string(K));
  try {
    spec.options.validate();
  } catch (const InputError& e) {
    rethrow_in_scene(s, "pareto", e);
  }
}

}  // namespace quench::studies
