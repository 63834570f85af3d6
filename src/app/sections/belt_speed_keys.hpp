#pragma once
// The belt speeds of a section that scores waveforms over several speeds ([optimize],
// [finite_rt]): `belt_speeds = [...]`, or `belt_speed_range = [lo, hi]` with `belt_speed_points`.
// One set of keys and one check, so that every such section reads them alike. The spec keeps
// them in members of these names (belt_speeds, belt_speed_range, belt_speed_points,
// belt_speeds_from_range); the section resolves the range into belt_speeds where it validates.
#include <string>

#include "app/scene_keys.hpp"

namespace quench::app {

/// The three keys, documented with what the section does with its speeds; `points_bounds` is
/// the allowed range of belt_speed_points, which the section's validation checks.
template <class Spec>
KeyTable<Spec> belt_speed_keys(const std::string& speeds_doc, const std::string& range_doc, const std::string& points_bounds) {
  return {scene_key<Spec>("belt_speeds", [](Spec& s) -> auto& { return s.belt_speeds; }, speeds_doc,
                          checked_by_validation("exclusive with belt_speed_range; each > 0")),
          custom_key<Spec>(
              "belt_speed_range", "[lo, hi]", range_doc, "lo < hi",
              [](const Section& sec, Spec& s) {
                if (auto r = sec.range("belt_speed_range")) {
                  s.belt_speeds_from_range = true;
                  s.belt_speed_range = *r;
                }
              },
              [](const Spec& s) { return detail::KeyCodec<Range>::text(s.belt_speed_range); }),
          scene_key<Spec>("belt_speed_points", [](Spec& s) -> auto& { return s.belt_speed_points; },
                          "belt speeds on belt_speed_range", checked_by_validation(points_bounds))};
}

/// The keys' combinations: exactly one of belt_speeds and belt_speed_range, and
/// belt_speed_points only with a range.
inline void check_belt_speed_keys(const Section& sec) {
  if (sec.has("belt_speeds") && sec.has("belt_speed_range"))
    sec.fail("belt_speed_range", "give exactly one of belt_speeds and belt_speed_range");
  if (sec.has("belt_speed_points") && !sec.has("belt_speed_range"))
    sec.fail("belt_speed_points", "only applies with belt_speed_range = [lo, hi]");
}

}  // namespace quench::app
