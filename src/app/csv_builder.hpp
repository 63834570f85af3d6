#pragma once
// The CSV text builder shared by every report: one row at a time, numbers in shortest
// round-trip form (or `digits` significant digits, output_detail.hpp), empty fields for values
// that do not exist (never nan/inf).
#include <string>

#include "app/reports.hpp"

namespace quench::app {

class Csv {
 public:
  explicit Csv(const std::string& header, int digits = 0) : digits_(digits) { text_ = header + "\n"; }
  Csv& field(const std::string& s) {
    if (!first_) text_ += ",";
    first_ = false;
    text_ += s;  // labels are validated free of commas and quotes
    return *this;
  }
  Csv& num(double x) { return field(csv_number(x, digits_)); }
  Csv& num_if(bool defined, double x) { return defined ? num(x) : field(""); }
  Csv& integer(long long x) { return field(std::to_string(x)); }
  void end() {
    text_ += "\n";
    first_ = true;
  }
  std::string take() { return std::move(text_); }

 private:
  std::string text_;
  int digits_;
  bool first_ = true;
};

}  // namespace quench::app
