#include <memory>

#include "app/scene_sections.hpp"
#include "commands.hpp"

namespace quench::cli {

namespace {
struct TableArgs {
  int harmonics = 64;
  OutputFlags output;
};
}  // namespace

Command add_table_command(CLI::App& parent) {
  auto args = std::make_shared<TableArgs>();
  CLI::App* sub = parent.add_subcommand(
      "table",
      "Print the paper's Table 2 (G_max, <G^2> of sine, triangle, square; unit_peak and unit_rms) and the "
      "band-limited square-wave series K = 1, 2, 4, ..., HARMONICS in both normalisations.");
  sub->add_option("--harmonics", args->harmonics, "largest K of the square-wave series (>= 1)")
      ->capture_default_str()
      ->check(integer_option(1, 100000));
  add_output_flags(*sub, args->output, {"also write results to OUT/table/", false, false});
  return {sub, [args] {
            app::Scene scene = app::default_scene("table");
            scene.title = "Waveform moments (paper Table 2) and square-wave series convergence";
            for (Normalisation n : {Normalisation::unit_peak, Normalisation::unit_rms})
              for (app::ShapeKeyword s : {app::ShapeKeyword::sine, app::ShapeKeyword::triangle, app::ShapeKeyword::square}) {
                app::WaveformSpec w;
                w.shape = s;
                w.normalisation = n;
                w.label = std::string(to_string(s)) + " " + std::string(to_string(n));
                scene.waveforms.push_back(w);
              }
            app::TableSpec table;
            for (long long K = 1; K < args->harmonics; K *= 2) table.series_harmonics.push_back(static_cast<int>(K));
            table.series_harmonics.push_back(args->harmonics);  // K = 1, 2, 4, ..., harmonics
            scene.table = table;
            app::validate_scene(scene);
            return execute_scene(scene, execute_options(args->output));
          }};
}

}  // namespace quench::cli
