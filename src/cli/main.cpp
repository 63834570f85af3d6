// quench: dither design for friction-induced vibration (Michaux, Ferri & Cunefare 2008): averaging
// analysis, waveform optimisation, event-driven simulation.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string_view>

#include "quench/core/gsl_errors.hpp"
#include "app/distributed.hpp"
#include "app/interrupt.hpp"
#include "quench/studies/notices.hpp"
#include "quench/studies/scene_errors.hpp"
#include "commands.hpp"
#include "quench/core/error.hpp"
#include "quench/core/version.hpp"
#include "signals.hpp"

namespace {
/// How a run ended: its exit code, and whether every rank ends the same way on its own (the scene
/// or command line is refused by every rank alike, before any work is shared out).
struct Outcome {
  int code = 0;
  bool on_every_rank = false;
};
Outcome run(int argc, char** argv);
}

// Under mpirun every rank runs the same command; only rank 0 talks to the user, and all ranks
// end with rank 0's status. An error or interrupt seen by some ranks only ends them all
// (MPI_Abort) once the rank's own clean-up (staging folders) has run, so none waits forever.
int main(int argc, char** argv) {
  quench::use_gsl_status_codes();
  quench::app::distributed::init(argc, argv);
  if (!quench::app::distributed::root()) std::freopen("/dev/null", "w", stdout);
  const Outcome outcome = run(argc, argv);
  int code = outcome.code;
  if (quench::app::distributed::size() > 1 && code != quench::app::exit_code::ok &&
      code != quench::app::exit_code::incomplete && !outcome.on_every_rank)
    quench::app::distributed::abort(code);
  code = quench::app::distributed::agree(code);
  quench::app::distributed::finalize();
  return code;
}

namespace {
Outcome run(int argc, char** argv) {
  // Line by line even into a pipe or file, so progress and summaries appear as they happen
  // (std::cout writes through stdout while synchronised with stdio, the default).
  std::setvbuf(stdout, nullptr, _IOLBF, BUFSIZ);
  quench::cli::install_interrupt_handlers();
  CLI::App app{"quench: designs dither waveforms that quench friction-induced vibration. It predicts the\n"
               "stability of steady sliding under tangential dither by the method of averaging (effective\n"
               "friction, thresholds, stability maps), optimises band-limited waveforms (NLopt, Ipopt) and\n"
               "checks the predictions by event-driven stick-slip simulation (verdicts, Floquet multipliers,\n"
               "basin stability). Scenes (TOML) say what to compute; results go to results/<scene name>/."};
  app.set_version_flag("--version", std::string(quench::version));
  app.require_subcommand(1);
  std::vector<quench::cli::Command> commands{
      quench::cli::add_run_command(app), quench::cli::add_check_command(app), quench::cli::add_table_command(app),
      quench::cli::add_friction_command(app), quench::cli::add_map_command(app),
      quench::cli::add_accuracy_command(app), quench::cli::add_scene_reference_command(app)};
  // CLI11 would answer an unknown first word with "A subcommand is required".
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const auto& c : commands) names.push_back(c.app->get_name());
    if (std::find(names.begin(), names.end(), std::string_view(argv[1])) == names.end()) {
      if (quench::app::distributed::root())
        std::cerr << "error: " << quench::app::unknown_name_message("command", argv[1], names) << "\n"
                  << "Run with --help for more information.\n";
      return {quench::app::exit_code::bad_input, true};
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = quench::app::distributed::root() ? app.exit(e) : e.get_exit_code();
    return {code == 0 ? quench::app::exit_code::ok : quench::app::exit_code::bad_input, true};
  }
  try {
    for (const auto& c : commands)
      if (c.app->parsed()) return {c.run(), false};
  } catch (const quench::app::Interrupted& e) {
    std::cout.flush();
    std::cerr << "interrupted" << (e.where.empty() ? "" : " during " + e.where)
              << ": stopped; nothing written, earlier results left as they were\n";
    return {quench::app::exit_code::interrupted, false};
  } catch (const quench::app::SceneError& e) {
    // Every rank reads the same scene and refuses it alike: rank 0 says so, once, and no rank aborts.
    if (quench::app::distributed::root()) std::cerr << "error: " << e.what() << "\n";
    return {quench::app::exit_code::bad_input, true};
  } catch (const quench::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return {quench::app::exit_code::bad_input, false};
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return {quench::app::exit_code::bad_input, false};
  }
  return {quench::app::exit_code::bad_input, true};
}
}  // namespace
