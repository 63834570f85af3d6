#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "app/cost_estimate.hpp"
#include "app/distributed.hpp"
#include "app/interrupt.hpp"
#include "app/progress.hpp"
#include "app/reports.hpp"
#include "app/results_folder.hpp"
#include "quench/studies/scene_errors.hpp"
#include "commands.hpp"

namespace quench::cli {

namespace fs = std::filesystem;

void add_output_flags(CLI::App& app, OutputFlags& flags, const OutputFlagSet& set) {
  app.add_option("--out", flags.out, set.out_help);
  if (set.plots) app.add_flag("--no-plots", flags.no_plots, "write data and .gp scripts but do not run gnuplot");
  if (set.full_data)
    app.add_flag("--full-data", flags.full_data,
                 "write every row and digit of the data files (as [scene] full_data = true); by default long "
                 "series and maps are written at the resolution their plot needs");
  app.add_flag("--yes", flags.yes,
               "run even when the scene is estimated to take over " + std::to_string(static_cast<int>(app::cost_seconds_threshold)) +
                   " s or write over " + std::to_string(static_cast<int>(app::cost_bytes_threshold / 1e6)) + " MB");
  app.add_flag("-q,--quiet", flags.quiet, "print no progress lines on stderr");
}

ExecuteOptions execute_options(const OutputFlags& flags, std::optional<std::filesystem::path> default_out) {
  ExecuteOptions options;
  options.out_parent = flags.out.empty() ? std::move(default_out) : std::filesystem::path(flags.out);
  options.plots = !flags.no_plots;
  options.yes = flags.yes;
  options.quiet = flags.quiet;
  return options;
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
  const bool root = app::distributed::root();
  const bool progress = !options.quiet && root;  // other ranks' work is counted by rank 0
  // One context per run: the MPI distributor (if any), the signal handler's flag, the progress lines.
  studies::RunContext run;
  run.parallel = app::distributed::parallel_options();
  run.stop = app::interrupt_token();
  run.progress = app::stderr_progress(progress);
  // A scene error raised while the work is shared out may be one rank's alone: it must end every
  // rank (main's abort), unlike the refusals before this point, which every rank meets alike.
  const app::SceneResults results = [&] {
    try {
      return app::run_scene(scene, run);
    } catch (const app::SceneError& e) {
      throw std::runtime_error(e.what());
    }
  }();
  app::throw_if_interrupted("the computation");  // a phase without progress checks ran to its end
  if (options.summary) std::cout << app::console_summary(results);
  if (options.extra) std::cout << "\n" << options.extra(results);
  bool complete = results.notices.complete();
  if (options.out_parent && root) {
    const fs::path dir = *options.out_parent / scene.name;
    const app::WriteReport report = app::write_results(results, dir, {options.plots}, app::interruptible(app::stderr_progress(progress)));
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
  // No source path is compiled in: an installed or copied program finds the project from where
  // it runs, from QUENCH_HOME, or from where it lies (build/quench sits one level below).
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  if (!ec && fs::is_directory(cwd / "problems", ec)) return cwd;
  if (const char* home = std::getenv("QUENCH_HOME"); home != nullptr && *home != '\0') return fs::path(home);
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (fs::path p = exe.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
      if (fs::is_directory(p / "problems", ec)) return p;
  return cwd;
}

fs::path default_results_parent(const fs::path& scene_file) {
  const fs::path abs = fs::absolute(scene_file).lexically_normal();
  for (fs::path p = abs.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
    // keyed by the scene's folder below problems/: problems/a/x.toml and problems/b/x.toml
    // write results/a/x/ and results/b/x/, not both results/x/
    if (p.filename() == "problems") {
      const fs::path sub = abs.parent_path().lexically_relative(p);
      return sub == "." ? p.parent_path() / "results" : p.parent_path() / "results" / sub;
    }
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

namespace {
// The shapes a flag can describe (the scene's shape keywords but fourier and sampled, which need
// coefficient or sample lists).
const std::vector<std::string> cli_shapes = [] {
  std::vector<std::string> out;
  for (const auto& [shape, name] : EnumNames<app::ShapeKeyword>::table)
    if (shape != app::ShapeKeyword::fourier && shape != app::ShapeKeyword::sampled) out.emplace_back(name);
  return out;
}();
const std::string cli_shape_list = [] {
  std::string out;
  for (const auto& s : cli_shapes) out += (out.empty() ? "" : ", ") + s;
  return out;
}();
}  // namespace

void add_waveform_options(CLI::App& app, WaveformOptions& o) {
  app.add_option("--waveform", o.shapes, "waveform shape(s): " + cli_shape_list)->capture_default_str();
  app.add_option("--normalisation", o.normalisation, "waveform normalisation: " + enum_choices<Normalisation>())
      ->capture_default_str()
      ->check(CLI::IsMember(enum_names<Normalisation>()));
  app.add_option("--harmonics", o.harmonics, "K for --waveform square_series")
      ->capture_default_str()
      ->check(integer_option());
}

void apply_waveform_options(app::Scene& scene, const WaveformOptions& o) {
  const Normalisation n = from_string<Normalisation>(o.normalisation, "--normalisation");
  for (const auto& s : o.shapes) {
    app::WaveformSpec w;
    if (s == "fourier" || s == "sampled")
      throw InputError("--waveform", "'" + s + "' needs " + (s == "fourier" ? "coefficients b" : "samples") +
                                         ": write a scene file for it (valid here: " + cli_shape_list + ")");
    if (std::find(cli_shapes.begin(), cli_shapes.end(), s) == cli_shapes.end())
      throw InputError("--waveform", app::unknown_name_message("shape", s, cli_shapes));
    w.shape = from_string<app::ShapeKeyword>(s, "--waveform");
    w.normalisation = n;
    if (w.shape == app::ShapeKeyword::square_series) w.harmonics = o.harmonics;
    scene.waveforms.push_back(w);
  }
}

CLI::Validator integer_option(long long lo, long long hi) {
  const bool ranged = lo != std::numeric_limits<long long>::min() || hi != std::numeric_limits<long long>::max();
  const std::string what = ranged ? "an integer in " + std::to_string(lo) + ".." + std::to_string(hi) : "an integer";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        long long x = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
        if (ec != std::errc() || end != text.data() + text.size() || x < lo || x > hi)
          return "expects " + what + ", got '" + text + "'";
        return {};
      },
      ranged ? "INT in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]" : "INT");
}

FlagKeys law_and_waveform_flags() {
  return {{"system.zeta", "--zeta"},
          {"system.F", "--F"},
          {"friction.law", "--law"},
          {"friction", "--param"},  // a law parameter, "friction.v_m"
          {"waveform.harmonics", "--harmonics"},
          {"waveform.normalisation", "--normalisation"},
          {"waveform", "--waveform"}};
}

namespace {
std::string without_indices(const std::string& key) {  // "waveform[2].b" -> "waveform.b"
  std::string out;
  bool inside = false;
  for (char c : key) {
    if (c == '[') inside = true;
    if (!inside) out += c;
    if (c == ']') inside = false;
  }
  return out;
}

const std::string* flag_for(const FlagKeys& flags, const std::string& key) {
  for (const auto& [k, flag] : flags)
    if (k == key) return &flag;
  return nullptr;
}

int run_with_flags(const FlagKeys& flags, const std::function<int()>& action) {
  try {
    return action();
  } catch (const app::SceneError& e) {
    std::string key = without_indices(e.key());
    std::string problem = e.problem();
    // A library error keeps its own key in front ("system" + "zeta: must be >= 0").
    const auto colon = problem.find(": ");
    if (colon != std::string::npos && problem.find_first_of(" '") > colon &&
        flag_for(flags, key + "." + problem.substr(0, colon))) {
      key += "." + problem.substr(0, colon);
      problem.erase(0, colon + 2);
    }
    for (std::string k = key;; k.resize(k.rfind('.'))) {  // "map.cells", then "map"
      if (const std::string* flag = flag_for(flags, k)) throw InputError(*flag, problem);
      if (k.find('.') == std::string::npos) throw;
    }
  }
}
}  // namespace

std::function<int()> with_flags(FlagKeys flags, std::function<int()> action) {
  return [flags = std::move(flags), action = std::move(action)] { return run_with_flags(flags, action); };
}

}  // namespace quench::cli
