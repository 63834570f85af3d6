#include <algorithm>

#include "app/atomic_output.hpp"
#include "app/reports.hpp"

namespace quench::app {

WriteReport write_results(const SceneResults& results, const std::filesystem::path& directory, const WriteOptions& options,
                          const ProgressFactory& progress) {
  WriteReport report;
  report.directory = std::filesystem::absolute(directory).lexically_normal();
  const auto bar = [&](const std::string& label) { return progress ? progress(label) : ProgressCallback{}; };
  write_atomically(report.directory, [&](AtomicOutput& out) {
    out.write("result.json", results_json(results).dump(2) + "\n");
    report.files.emplace_back("result.json");
    const auto files = csv_files(results);
    std::size_t total = 0, done = 0;
    for (const auto& f : files) total += f.content.size();
    const ProgressCallback writing = bar("writing results");
    for (const auto& f : files) {
      out.write(f.name, f.content);
      report.files.push_back(f.name);
      if (writing) writing(done += f.content.size(), total);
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
    const ProgressCallback plotting = bar("plots");
    std::size_t plotted = 0;
    for (const auto& s : scripts) {
      const std::string problem = run_gnuplot(gnuplot, out.staging(), s.script_name);
      if (plotting) plotting(++plotted, scripts.size());
      if (problem.empty() && std::filesystem::exists(out.path(s.image_name)))
        report.files.push_back(s.image_name);
      else
        report.notes.push_back(problem.empty() ? "gnuplot wrote no " + s.image_name : problem);
    }
  });
  return report;
}

}  // namespace quench::app
