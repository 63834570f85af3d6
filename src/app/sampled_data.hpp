#pragma once
// Sampled waveforms: reading a small CSV / whitespace-separated data file, and what
// `symmetrize = true` did to the samples (so the run can say so).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace quench::studies {
struct WaveformSpec;  // quench/studies/scene.hpp
}  // namespace quench::studies

namespace quench::app {

using studies::WaveformSpec;

/// The samples of a data file and the columns they came from (1-based; time_column 0 = none).
struct SampledFile {
  std::vector<double> values;
  int column = 1;
  int time_column = 0;
};

/// Reads `path`. Blank lines and lines starting with '#' are skipped, and so is a first line that
/// is not numeric (a header). Separators: comma, semicolon, tab or spaces. A file of two or more
/// columns is `time, value, ...`: by default the values come from column 2 and the times from
/// column 1; a one-column file holds values only. `time_column = 0` ignores the times. The times
/// must increase in equal steps (to 1e-3 of a step, so times written with few digits pass): the
/// waveform model samples at equal steps, and resampling quietly would hide what was measured.
/// Throws std::runtime_error("PATH:LINE: ...") for a missing file, a short row, a bad number or
/// unequal times.
SampledFile read_sampled_file(const std::filesystem::path& path, std::optional<int> column,
                              std::optional<int> time_column);

/// What `symmetrize = true` changes in a sampled waveform's samples, as a sentence with the
/// numbers ("removed a mean of 0.3, changed the samples by up to ... of the peak"), or nothing
/// when it changes nothing beyond rounding (or the spec is not symmetrized samples).
std::optional<std::string> symmetrize_change(const WaveformSpec& spec);

}  // namespace quench::app
