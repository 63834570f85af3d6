#include "app/sampled_data.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace quench::app {

namespace {
std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string current;
  bool has_comma = line.find_first_of(",;") != std::string::npos;
  auto flush = [&] {
    // trim
    const auto b = current.find_first_not_of(" \t\r");
    const auto e = current.find_last_not_of(" \t\r");
    fields.push_back(b == std::string::npos ? std::string() : current.substr(b, e - b + 1));
    current.clear();
  };
  for (char c : line) {
    const bool sep = has_comma ? (c == ',' || c == ';') : (c == ' ' || c == '\t');
    if (sep) {
      if (has_comma || !current.empty()) flush();
    } else {
      current += c;
    }
  }
  if (has_comma || !current.empty()) flush();
  return fields;
}

bool parse_double(const std::string& text, double& out) {
  if (text.empty()) return false;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (*begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end;
}
}  // namespace

std::vector<double> read_data_column(const std::filesystem::path& path, int column) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open data file");
  std::vector<double> values;
  std::string line;
  int line_no = 0;
  bool first_content = true;
  while (std::getline(in, line)) {
    ++line_no;
    const auto start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos || line[start] == '#') continue;
    const auto fields = split_fields(line);
    const std::string where = path.string() + ":" + std::to_string(line_no) + ": ";
    if (static_cast<int>(fields.size()) < column) {
      if (first_content) {
        first_content = false;
        continue;  // header with fewer fields: tolerate
      }
      throw std::runtime_error(where + "row has " + std::to_string(fields.size()) + " fields, column " +
                               std::to_string(column) + " requested");
    }
    double x = 0.0;
    if (!parse_double(fields[static_cast<std::size_t>(column - 1)], x)) {
      if (first_content) {
        first_content = false;
        continue;  // header
      }
      throw std::runtime_error(where + "not a number: '" + fields[static_cast<std::size_t>(column - 1)] + "'");
    }
    first_content = false;
    if (!std::isfinite(x)) throw std::runtime_error(where + "value is not finite");
    values.push_back(x);
  }
  if (values.empty()) throw std::runtime_error(path.string() + ": no numeric data in column " + std::to_string(column));
  return values;
}

}  // namespace quench::app
