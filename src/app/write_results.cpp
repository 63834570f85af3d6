#include <algorithm>

#include "app/atomic_output.hpp"
#include "app/reports.hpp"
#include "app/results_folder.hpp"

namespace quench::app {

namespace {

std::string stem(const std::string& name) { return name.substr(0, name.rfind('.')); }

/// timings.json: the run's wall times as its RunStats sink recorded them, in that order. They
/// differ on every run, so they have their own file (ignored by git) and the results stay the
/// same bytes when a scene is re-run.
std::string timings_json(const SceneResults& results) {
  nlohmann::json times = nlohmann::json::array();
  for (const auto& t : results.timings) times.push_back({{"name", t.name}, {"seconds", json_number(t.seconds)}});
  const nlohmann::json j{{"scene", results.scene.name},
                         {"about", "wall times of this run in seconds (\"cpu\": CPU time; \"projected\": estimates)"},
                         {"times", times}};
  return j.dump(0) + "\n";
}

/// Runs every script; a failed plot is a notice (incomplete) with gnuplot's full output kept
/// beside its script as STEM.gnuplot.log, and no image.
void make_plots(AtomicOutput& out, const std::vector<PlotScript>& scripts, const WriteOptions& options, WriteReport& report,
                const ProgressCallback& plotting) {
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
  std::size_t plotted = 0;
  for (const auto& s : scripts) {
    std::string log;
    const std::string problem = make_plot(gnuplot, out.staging(), s.script_name, s.image_name, &log);
    if (plotting) plotting(++plotted, scripts.size());
    if (problem.empty()) {
      report.files.push_back(s.image_name);
      continue;
    }
    std::string message = "plot failed: " + problem;
    if (!log.empty()) {
      const std::string log_name = stem(s.script_name) + ".gnuplot.log";
      out.write(log_name, log);
      report.files.push_back(log_name);
      message += " (all of gnuplot's output: " + log_name + ")";
    }
    report.notices.mark_incomplete(s.image_name, message);
  }
}

}  // namespace

WriteReport write_results(const SceneResults& results, const std::filesystem::path& directory, const WriteOptions& options,
                          const ProgressFactory& progress) {
  WriteReport report;
  const auto bar = [&](const std::string& label) { return progress ? progress(label) : ProgressCallback{}; };
  report.directory = std::filesystem::absolute(directory).lexically_normal();
  check_results_destination(report.directory);
  const auto stale = AtomicOutput::remove_stale_siblings(report.directory);
  if (!stale.empty()) {
    std::string names;
    for (const auto& n : stale) names += (names.empty() ? "" : ", ") + n;
    report.notes.push_back("removed " + std::to_string(stale.size()) + " staging folder" + (stale.size() == 1 ? "" : "s") +
                           " left by an interrupted run: " + names);
  }
  AtomicOutput out(report.directory);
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
  make_plots(out, scripts, options, report, scripts.empty() || !options.plots ? ProgressCallback{} : bar("plots"));
  // Written last, so that it records the plots that failed.
  nlohmann::json j = results_json(results);
  for (const auto& n : report.notices.incomplete) j["incomplete"].push_back({{"key", n.key}, {"message", n.message}});
  // dump(0): one value per line (readable, diffable) without indentation, which made up a third of
  // the committed result.json bytes at dump(2)
  out.write("result.json", j.dump(0) + "\n");
  report.files.insert(report.files.begin(), "result.json");
  out.write("timings.json", timings_json(results));
  report.files.insert(report.files.begin() + 1, "timings.json");
  for (auto& note : folder_commit_notes(commit_results(out, report.files))) report.notes.push_back(std::move(note));
  return report;
}

}  // namespace quench::app
