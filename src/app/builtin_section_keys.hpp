#pragma once
// Key tables of the built-in sections whose keys map one to one onto spec members ([system],
// [averaging], [stability], [table], [thresholds], [intervals], [points]): the parser reads them
// through read_keys and the scene reference documents them from the same rows. Their value rules
// stay in validate_scene and the library's validate() (the tables only document them), so the
// messages are those of the checks that existed before. Sections with keys that depend on each
// other ([map], [optimize], [simulate], ...) are still read by hand in scene_parse.cpp.
#include <string>
#include <vector>

#include "app/scene_keys.hpp"

namespace quench::app {

const KeyTable<SystemParams>& system_keys();
const KeyTable<AveragingOptions>& averaging_keys();
const KeyTable<StabilityOptions>& stability_keys();
const KeyTable<TableSpec>& table_keys();
const KeyTable<ThresholdsSpec>& thresholds_keys();
const KeyTable<IntervalsSpec>& intervals_keys();
const KeyTable<PointsSpec>& points_keys();

/// One section of the scene reference.
struct SectionDoc {
  std::string name, summary;
  std::vector<KeyDoc> keys;
};
/// The built-in sections above, with the defaults of a scene that leaves them out, followed by
/// [friction] (one block per registered law, from the law registry).
std::vector<SectionDoc> builtin_section_docs();

}  // namespace quench::app
