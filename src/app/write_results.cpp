#include <algorithm>

#include "app/atomic_output.hpp"
#include "app/reports.hpp"
#include "app/timings.hpp"

namespace quench::app {

WriteReport write_results(const SceneResults& results, const std::filesystem::path& directory, const WriteOptions& options) {
  WriteReport report;
  report.directory = std::filesystem::absolute(directory).lexically_normal();
  write_atomically(report.directory, [&](AtomicOutput& out) {
    nlohmann::json result = results_json(results);
    const nlohmann::json timings = take_timings(result);  // wall-clock times: never the same twice
    out.write("result.json", result.dump(2) + "\n");
    report.files.emplace_back("result.json");
    if (!timings.is_null()) {
      out.write("timings.json", timings.dump(2) + "\n");
      report.files.emplace_back("timings.json");
    }
    for (const auto& f : csv_files(results)) {
      out.write(f.name, without_timing_columns(f.content));
      report.files.push_back(f.name);
    }
    const auto scripts = plot_scripts(results);
    for (const auto& s : scripts) {
      out.write(s.script_name, s.content);
      report.files.push_back(s.script_name);
    }
    if (scripts.empty()) return;
    if (!options.plots) {
      report.notes.emplace_back("--no-plots: wrote data and .gp scripts, no images");
      return;
    }
    const auto gnuplot = find_on_path("gnuplot");
    if (gnuplot.empty()) {
      report.notes.emplace_back("gnuplot not found: wrote data and .gp scripts, no images");
      return;
    }
    for (const auto& s : scripts) {
      const std::string problem = run_gnuplot(gnuplot, out.staging(), s.script_name);
      if (problem.empty() && std::filesystem::exists(out.path(s.image_name)))
        report.files.push_back(s.image_name);
      else
        report.notes.push_back(problem.empty() ? "gnuplot wrote no " + s.image_name : problem);
    }
  });
  return report;
}

}  // namespace quench::app
