#pragma once
// Internal: the objectives evaluated numerically by the averaging evaluator.
#include <memory>

#include "quench/optimize/objectives.hpp"

namespace quench::detail {
std::unique_ptr<Objective> make_required_strength(const ObjectiveContext& context);
std::unique_ptr<Objective> make_window_area(const ObjectiveContext& context);
std::unique_ptr<Objective> make_unstable_width(const ObjectiveContext& context);
}  // namespace quench::detail
