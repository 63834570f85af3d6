#pragma once
// Whether a staged result file is complete, checked before a results folder is replaced: a full
// disk or a killed tool can leave a truncated file that looks like a result.
#include <filesystem>
#include <string>

namespace quench::app {

/// "" when `file` is complete for its kind, else what is wrong with it. PNG: the signature and a
/// final IEND chunk; CSV: a header, a final newline and as many fields in every row as in the
/// header (RFC 4180 quoting); JSON: it parses; any other file: readable.
std::string staged_file_problem(const std::filesystem::path& file);

}  // namespace quench::app
