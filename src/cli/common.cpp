#include <cstdio>
#include <iostream>

#include "app/cost_estimate.hpp"
#include "app/interrupt.hpp"
#include "app/progress.hpp"
#include "app/reports.hpp"
#include "app/results_folder.hpp"
#include "commands.hpp"

namespace quench::cli {

namespace fs = std::filesystem;

void add_yes_flag(CLI::App& app, bool& yes) {
  app.add_flag("--yes", yes,
               "run even when the scene is estimated to take over " + std::to_string(static_cast<int>(app::cost_seconds_threshold)) +
                   " s or write over " + std::to_string(static_cast<int>(app::cost_bytes_threshold / 1e6)) + " MB");
}

int execute_scene(const app::Scene& scene, const ExecuteOptions& options) {
  const app::CostEstimate cost = app::estimate_cost(scene);
  const app::CostThresholds limits = app::cost_thresholds();
  if (cost.above(limits)) {
    const std::string where = scene.file.empty() ? "this run" : scene.file + ": this scene";
    const std::string text = where + " is estimated at " + app::cost_text(cost, limits);
    if (!options.yes) {
      std::cerr << "error: " << text << "; rerun with --yes to proceed\n";
      return app::exit_code::bad_input;
    }
    std::cerr << "note: " << text << " (--yes given)\n";
  }
  // Refused before minutes of computing, not after.
  if (options.out_parent) app::check_results_destination(*options.out_parent / scene.name);
  const app::SceneResults results =
      app::run_scene(app::interruptible_scene(scene), app::interruptible(app::stderr_progress()));
  app::throw_if_interrupted("the computation");  // a phase without progress checks ran to its end
  if (options.summary) std::cout << app::console_summary(results);
  if (options.extra) std::cout << "\n" << options.extra(results);
  bool complete = results.notices.complete();
  if (options.out_parent) {
    const fs::path dir = *options.out_parent / scene.name;
    const app::WriteReport report = app::write_results(results, dir, {options.plots}, app::interruptible(app::stderr_progress()));
    std::cout << "\nresults: " << report.directory.string() << "/ (";
    for (std::size_t i = 0; i < report.files.size(); ++i) std::cout << (i ? ", " : "") << report.files[i];
    std::cout << ")\n";
    for (const auto& note : report.notes) std::cout << "note: " << note << "\n";
    std::cout << app::notices_console(report.notices);
    if (!report.notices.complete()) complete = false;
  }
  std::cout.flush();
  return complete ? app::exit_code::ok : app::exit_code::incomplete;
}

fs::path default_root() {
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  if (!ec && fs::is_directory(cwd / "problems", ec)) return cwd;
  return fs::path(QUENCH_SOURCE_DIR);
}

fs::path default_results_parent(const fs::path& scene_file) {
  const fs::path abs = fs::absolute(scene_file).lexically_normal();
  for (fs::path p = abs.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
    if (p.filename() == "problems") return p.parent_path() / "results";
  return abs.parent_path() / "results";
}

void add_law_options(CLI::App& app, LawOptions& o) {
  std::string laws;
  for (const auto& l : friction_laws()) laws += (laws.empty() ? "" : ", ") + l.name;
  app.add_option("--law", o.law, "friction law (" + laws + ")")->capture_default_str();
  app.add_option("-p,--param", o.params, "law parameter KEY=VALUE, repeatable (e.g. -p v_m=0.2 -p mu_s=0.4)");
  app.add_option("--zeta", o.zeta, "damping ratio zeta >= 0")->capture_default_str();
  app.add_option("--F", o.F, "scaled normal force F > 0")->capture_default_str();
}

void apply_law_options(app::Scene& scene, const LawOptions& o) {
  scene.system.zeta = o.zeta;
  scene.system.F = o.F;
  scene.friction.law = o.law;
  scene.friction.parameters.clear();
  for (const auto& kv : o.params) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--param", "expected KEY=VALUE, got '" + kv + "'");
    const std::string key = kv.substr(0, eq);
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(kv.substr(eq + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != kv.size() - eq - 1) throw InputError("--param", "not a number in '" + kv + "'");
    scene.friction.parameters.push_back({key, value, ""});
  }
}

void add_waveform_options(CLI::App& app, WaveformOptions& o) {
  app.add_option("--waveform", o.shapes, "waveform shape(s): sine, triangle, square, square_series")
      ->capture_default_str();
  app.add_option("--normalisation", o.normalisation, "as_given, unit_peak or unit_rms")->capture_default_str();
  app.add_option("--harmonics", o.harmonics, "K for --waveform square_series")->capture_default_str();
}

void apply_waveform_options(app::Scene& scene, const WaveformOptions& o) {
  const Normalisation n = from_string<Normalisation>(o.normalisation, "--normalisation");
  for (const auto& s : o.shapes) {
    app::WaveformSpec w;
    w.shape = from_string<app::ShapeKeyword>(s, "--waveform");
    if (w.shape == app::ShapeKeyword::fourier || w.shape == app::ShapeKeyword::sampled)
      throw InputError("--waveform", "'" + s + "' needs coefficients or samples: write a scene file for it");
    w.normalisation = n;
    if (w.shape == app::ShapeKeyword::square_series) w.harmonics = o.harmonics;
    scene.waveforms.push_back(w);
  }
}

}  // namespace quench::cli
