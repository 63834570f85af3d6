#include "app/staged_check.hpp"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace quench::app {

namespace fs = std::filesystem;

namespace {

std::string png_problem(const std::string& bytes) {
  static const std::string signature("\x89PNG\r\n\x1a\n", 8);
  // the last chunk: length 0, type IEND, its CRC (fixed, since the chunk has no data)
  static const std::string iend("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  if (bytes.compare(0, signature.size(), signature) != 0) return "not a PNG image";
  if (!bytes.ends_with(iend)) return "a truncated PNG image (no IEND chunk at its end)";
  return "";
}

/// Fields of one CSV record; `in_quotes` carries an open quote across a line break.
std::size_t csv_fields(const std::string& line) {
  std::size_t fields = 1;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) ++fields;
  }
  return fields;
}

std::string csv_problem(const std::string& text) {
  if (text.empty()) return "an empty CSV file (not even a header)";
  if (text.back() != '\n') return "a truncated CSV file (its last row has no newline)";
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const std::size_t header = csv_fields(line);
  for (std::size_t row = 2; std::getline(in, line); ++row)
    if (const std::size_t n = csv_fields(line); n != header)
      return "row " + std::to_string(row) + " has " + std::to_string(n) + " fields, the header " + std::to_string(header);
  return "";
}

}  // namespace

std::string staged_file_problem(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "cannot be read back";
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) return "cannot be read back";
  const std::string bytes = s.str();
  const std::string ext = file.extension().string();
  if (ext == ".png") return png_problem(bytes);
  if (ext == ".csv") return csv_problem(bytes);
  if (ext == ".json" && !nlohmann::json::accept(bytes)) return "a JSON file that does not parse (truncated?)";
  return "";
}

}  // namespace quench::app
