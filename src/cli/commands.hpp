#pragma once
// The subcommands of `quench`. Each one registers itself on the CLI11 app and returns the action
// to run when it was chosen; every action builds or reads a Scene and goes through the same
// run_scene → report path (execute_scene).
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/run_scene.hpp"

namespace quench::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_run_command(CLI::App& parent);
Command add_check_command(CLI::App& parent);
Command add_table_command(CLI::App& parent);
Command add_friction_command(CLI::App& parent);
Command add_map_command(CLI::App& parent);
Command add_accuracy_command(CLI::App& parent);
Command add_scene_reference_command(CLI::App& parent);

/// How a scene's results are reported.
struct ExecuteOptions {
  std::optional<std::filesystem::path> out_parent;  ///< write to <out_parent>/<scene name>/ (none: print only)
  bool plots = true;
  bool summary = true;  ///< print the console summary
  bool yes = false;     ///< run even when the cost estimate is above its thresholds (--yes)
  bool quiet = false;   ///< no progress lines on stderr (--quiet)
  /// Extra text printed after the summary (e.g. the v, mu_bar, slope table of `quench friction`).
  std::function<std::string(const app::SceneResults&)> extra;
};
/// Runs the scene with progress on stderr, prints, writes (under MPI: rank 0 alone prints, draws progress and writes); returns the exit status (app::exit_code). A scene whose
/// cost estimate (cost_estimate.hpp) is above a threshold is refused (exit 2, nothing run or
/// written) unless options.yes.
int execute_scene(const app::Scene& scene, const ExecuteOptions& options);
/// The output flags of the commands that run a scene, registered once for all of them.
struct OutputFlags {
  std::string out;         ///< --out: parent directory of the results
  bool no_plots = false;   ///< --no-plots
  bool full_data = false;  ///< --full-data
  bool yes = false;        ///< --yes: run past the cost thresholds
  bool quiet = false;      ///< -q, --quiet: no progress lines
};
/// Which of the output flags a command takes (--out, --yes and --quiet always).
struct OutputFlagSet {
  std::string out_help;  ///< what --out writes where
  bool plots = true;     ///< --no-plots
  bool full_data = true;  ///< --full-data
};
void add_output_flags(CLI::App& app, OutputFlags& flags, const OutputFlagSet& set);
/// ExecuteOptions from the flags: results under --out when given, else under `default_out` (none:
/// print only).
ExecuteOptions execute_options(const OutputFlags& flags, std::optional<std::filesystem::path> default_out = std::nullopt);

/// The project root for defaults (problems/default.toml, results/): the current directory if it
/// has problems/, else $QUENCH_HOME, else the nearest directory above the executable with
/// problems/, else the current directory.
std::filesystem::path default_root();
/// Default parent of results for a scene file: the results/ directory beside the nearest
/// enclosing problems/ directory, with the scene's subfolder below problems/ (so scenes of the
/// same name in different subfolders do not collide), else results/ beside the scene file.
std::filesystem::path default_results_parent(const std::filesystem::path& scene_file);

/// Law options shared by subcommands: --law and repeated --param KEY=VALUE, plus --zeta and --F.
struct LawOptions {
  std::string law = "stribeck";
  std::vector<std::string> params;
  double zeta = 0.005;
  double F = 1.0;
};
void add_law_options(CLI::App& app, LawOptions& options);
/// Applies LawOptions to a scene (throws quench::InputError for a malformed --param).
void apply_law_options(app::Scene& scene, const LawOptions& options);

/// Waveform options shared by subcommands: --waveform (repeatable), --normalisation, --harmonics.
struct WaveformOptions {
  std::vector<std::string> shapes{"sine"};
  std::string normalisation = "unit_peak";
  int harmonics = 8;  ///< for square_series
};
void add_waveform_options(CLI::App& app, WaveformOptions& options);
void apply_waveform_options(app::Scene& scene, const WaveformOptions& options);

/// CLI11 check for an integer option: "--points: expects an integer, got 'abc'" (with the range
/// when one is given) instead of CLI11's "Value abc not in range".
CLI::Validator integer_option(long long lo = std::numeric_limits<long long>::min(),
                              long long hi = std::numeric_limits<long long>::max());

/// Scene key (or key prefix, indices dropped: "waveform.harmonics") -> the flag that sets it.
using FlagKeys = std::vector<std::pair<std::string, std::string>>;
/// The keys set by add_law_options and add_waveform_options.
FlagKeys law_and_waveform_flags();
/// `action`, except that a SceneError about a key one of `flags` sets is rethrown as an InputError
/// that names the flag ("--a-T: dither strength a_T must be >= 0, got -1"): the user of a
/// subcommand never wrote the scene, so its keys mean nothing to them.
std::function<int()> with_flags(FlagKeys flags, std::function<int()> action);

}  // namespace quench::cli
