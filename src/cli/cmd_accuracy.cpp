// `quench accuracy`: the accuracy-vs-time studies (src/studies/accuracy*.cpp), written to
// results/accuracy/ by report_accuracy.cpp. With --only, the other layers' files stay as they are.
#include <chrono>
#include <iostream>
#include <map>
#include <memory>

#include "quench/studies/accuracy.hpp"
#include "app/distributed.hpp"
#include "app/interrupt.hpp"
#include "app/progress.hpp"
#include "app/report_accuracy.hpp"
#include "commands.hpp"

namespace quench::cli {

namespace {
struct AccuracyArgs {
  std::string out;
  std::string only;
  bool quick = false;
  bool no_plots = false;
};
}  // namespace

Command add_accuracy_command(CLI::App& parent) {
  auto args = std::make_shared<AccuracyArgs>();
  CLI::App* sub = parent.add_subcommand(
      "accuracy",
      "Accuracy against cost of every numerical knob (evaluator, optimizer, integrator, verifier): error against a much more "
      "accurate reference and wall time per setting. Writes <study>.csv, <study>.gp, <study>.png and summary.md.");
  sub->add_option("--out", args->out, "output directory (default: results/accuracy/ of the repository)");
  sub->add_option("--only", args->only, "run one layer only; the other layers' files in the directory are kept")
      ->check(CLI::IsMember(enum_names<studies::AccuracyLayer>()));
  sub->add_flag("--quick", args->quick, "a reduced set of settings (seconds instead of minutes)");
  sub->add_flag("--no-plots", args->no_plots, "write the data and .gp scripts but do not run gnuplot");
  return {sub, [args] {
            const std::filesystem::path dir =
                args->out.empty() ? default_root() / "results" / "accuracy" : std::filesystem::path(args->out);
            // One progress bar per study on stderr (a study asks for its callback at every item,
            // so the bars live here), drawn by rank 0.
            const bool tty = app::stderr_is_tty();
            auto bars = std::make_shared<std::map<std::string, std::shared_ptr<app::ProgressBar>>>();
            studies::RunContext run;
            run.parallel = app::distributed::parallel_options();
            run.stop = app::interrupt_token();
            if (app::distributed::root())
              run.progress = [bars, tty](const std::string& study) -> ProgressCallback {
                auto& bar = (*bars)[study];
                if (!bar) bar = std::make_shared<app::ProgressBar>(study, tty);
                return [bar](std::size_t done, std::size_t total) { bar->update(done, total); };
              };
            std::vector<studies::AccuracyStudy> studies;
            for (const auto& [layer, name] : EnumNames<studies::AccuracyLayer>::table) {
              if (!args->only.empty() && args->only != name) continue;
              const auto t0 = std::chrono::steady_clock::now();
              std::vector<studies::AccuracyStudy> part = studies::accuracy_studies(layer, args->quick, run);
              const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
              std::cerr << name << ": " << part.size() << " stud" << (part.size() == 1 ? "y" : "ies") << " in "
                        << format_number(s, 3) << " s\n";
              for (auto& st : part) studies.push_back(std::move(st));
            }
            for (const auto& s : studies) std::cout << s.name << ": " << s.verdict << "\n\n";
            // Under mpirun every rank ran the studies (they time one machine, so they are not
            // distributed); rank 0 alone writes.
            if (!app::distributed::root()) return 0;
            const app::AccuracyWriteReport report = app::write_accuracy_report(studies, dir, {!args->no_plots});
            std::cout << "results: " << report.directory.string() << "/ (";
            for (std::size_t i = 0; i < report.files.size(); ++i) std::cout << (i ? ", " : "") << report.files[i];
            std::cout << ")\n";
            for (const auto& note : report.notes) std::cout << "note: " << note << "\n";
            std::cout.flush();
            return 0;
          }};
}

}  // namespace quench::cli
