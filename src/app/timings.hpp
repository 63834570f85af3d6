#pragma once
// Wall-clock times differ on every run, so the files a scene commits leave them out and a re-run
// reproduces them byte for byte; the times go to timings.json beside them (ignored by git).
#include <string>

#include <nlohmann/json.hpp>

namespace quench::app {

/// True for the members and CSV columns that hold wall-clock times: "seconds", "*_seconds".
bool is_timing_name(const std::string& name);

/// Removes every timing member of `j`, at any depth, and returns them in an object that mirrors
/// their paths (arrays element by element, null where an element has none); null when none.
nlohmann::json take_timings(nlohmann::json& j);

/// `csv` without its timing columns (header names as is_timing_name).
std::string without_timing_columns(const std::string& csv);

}  // namespace quench::app
