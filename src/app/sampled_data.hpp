#pragma once
// Reads one numeric column of a small CSV / whitespace-separated data file (sampled waveforms).
#include <filesystem>
#include <string>
#include <vector>

namespace quench::app {

/// Values of 1-based `column` of `path`. Blank lines and lines starting with '#' are skipped, and so
/// is a first line that is not numeric (a header). Separators: comma, semicolon, tab or spaces.
/// Throws std::runtime_error("PATH:LINE: ...") for a missing file, a short row or a bad number.
std::vector<double> read_data_column(const std::filesystem::path& path, int column);

}  // namespace quench::app
