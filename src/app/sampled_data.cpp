#include "app/sampled_data.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "app/scene_parse.hpp"
#include "quench/model/waveform.hpp"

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

struct Row {
  int line = 0;
  std::vector<std::string> fields;
};

// Content rows: blank and '#' lines skipped. Only a regular file: a device or a pipe
// (/dev/zero, a FIFO) may never end, and reading one held `quench check` for minutes.
std::vector<Row> content_rows(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw std::runtime_error(path.string() + ": not a regular file (a directory, device or pipe); give a data file");
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open data file");
  std::vector<Row> rows;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const auto start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos || line[start] == '#') continue;
    rows.push_back({line_no, split_fields(line)});
  }
  return rows;
}

// A first row whose value field is missing or not numeric is a header.
void drop_header(std::vector<Row>& rows, int column) {
  if (rows.empty()) return;
  const auto& first = rows.front().fields;
  double x = 0.0;
  if (static_cast<int>(first.size()) < column || !parse_double(first[static_cast<std::size_t>(column - 1)], x))
    rows.erase(rows.begin());
}

std::vector<double> numbers(const std::filesystem::path& path, const std::vector<Row>& rows, int column) {
  std::vector<double> values;
  for (const Row& row : rows) {
    const std::string where = path.string() + ":" + std::to_string(row.line) + ": ";
    if (static_cast<int>(row.fields.size()) < column)
      throw std::runtime_error(where + "row has " + std::to_string(row.fields.size()) + " fields, column " +
                               std::to_string(column) + " requested");
    double x = 0.0;
    const std::string& text = row.fields[static_cast<std::size_t>(column - 1)];
    if (!parse_double(text, x)) throw std::runtime_error(where + "not a number: '" + text + "' (column " + std::to_string(column) + ")");
    if (!std::isfinite(x)) throw std::runtime_error(where + "value is not finite");
    values.push_back(x);
  }
  return values;
}

std::string number_text(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

// Times t_0 + i h, h = (t_last - t_0)/(n - 1) > 0, to 1e-3 h.
void check_equal_steps(const std::filesystem::path& path, const std::vector<Row>& rows, const std::vector<double>& t,
                       int column) {
  const std::size_t n = t.size();
  if (n < 2) return;
  const double h = (t.back() - t.front()) / static_cast<double>(n - 1);
  const std::string col = " (time column " + std::to_string(column) + "; set time_column = 0 to ignore the times)";
  if (!(h > 0.0))
    throw std::runtime_error(path.string() + ":" + std::to_string(rows.back().line) + ": times must increase" + col);
  for (std::size_t i = 0; i < n; ++i) {
    const double grid = t.front() + h * static_cast<double>(i);
    if (std::abs(t[i] - grid) > 1e-3 * h)
      throw std::runtime_error(path.string() + ":" + std::to_string(rows[i].line) + ": sample times are not equally spaced: t = " +
                               number_text(t[i]) + " where the equal step " + number_text(h) + " puts " + number_text(grid) +
                               "; resample the data to equal time steps" + col);
  }
}
}  // namespace

SampledFile read_sampled_file(const std::filesystem::path& path, std::optional<int> column, std::optional<int> time_column) {
  std::vector<Row> rows = content_rows(path);
  // The first content line (header or data) decides the defaults.
  const std::size_t width = rows.empty() ? 0 : rows.front().fields.size();
  SampledFile out;
  out.column = column.value_or(width >= 2 ? 2 : 1);
  out.time_column = time_column.value_or(width >= 2 && out.column != 1 ? 1 : 0);
  if (out.time_column == out.column)
    throw std::runtime_error(path.string() + ": column " + std::to_string(out.column) +
                             " cannot be both the values and the times (set column or time_column)");
  drop_header(rows, out.column);
  out.values = numbers(path, rows, out.column);
  if (out.values.empty())
    throw std::runtime_error(path.string() + ": no numeric data in column " + std::to_string(out.column));
  if (out.time_column > 0) check_equal_steps(path, rows, numbers(path, rows, out.time_column), out.time_column);
  return out;
}

std::optional<std::string> symmetrize_change(const WaveformSpec& spec) {
  if (spec.shape != ShapeKeyword::sampled || !spec.symmetrize || spec.samples.empty()) return std::nullopt;
  const std::vector<double>& y = spec.samples;
  const bool period = spec.span == SampleSpan::period;
  const std::vector<double> z = period ? Waveform::odd_antiperiodic_part(y) : Waveform::symmetrized_half(y);
  double peak = 0.0, change = 0.0, mean = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    peak = std::max(peak, std::abs(y[i]));
    change = std::max(change, std::abs(y[i] - z[i]));
    mean += y[i] / static_cast<double>(y.size());
  }
  const double rounding = 1e-12 * peak;  // what the averaging itself leaves
  if (!(change > rounding)) return std::nullopt;
  std::string what = "symmetrize = true changed the samples by up to " + number_text(change) + " (" +
                     number_text(100.0 * change / peak) + " % of their peak " + number_text(peak) + "): ";
  if (!period) return what + "averaged each pair g(t), g(pi - t)";
  what += "kept only the odd, antiperiodic part";
  if (std::abs(mean) > rounding) what += ", which removed a mean (DC offset) of " + number_text(mean);
  return what;
}

}  // namespace quench::app
