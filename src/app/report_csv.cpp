#include <cmath>
#include <limits>

#include "app/scene_sections.hpp"
#include "app/boundary_branches.hpp"
#include "app/csv_builder.hpp"
#include "app/output_detail.hpp"
#include "app/reports.hpp"
#include "quench/core/error.hpp"

namespace quench::app {

std::string csv_number(double x, int digits) { return std::isfinite(x) ? format_number(x, digits) : std::string(); }

std::vector<OutputFile> csv_files(const SceneResults& r) {
  std::vector<OutputFile> files;
  for (const auto& m : section_modules()) m.csv_files(r, files);
  return files;
}

}  // namespace quench::app
