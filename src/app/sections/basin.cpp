// [basin]: basin stability of steady sliding — the fraction of initial conditions in a region
// whose motion reaches the chosen long-run states — at one belt speed, swept over a parameter
// ([basin.sweep]) or mapped over (D_T, v0) ([basin.map]) (report_basin.cpp).
#include "app/cost_model.hpp"
#include "app/incomplete.hpp"
#include "app/scene_sections.hpp"
#include "app/sections/shared_tables.hpp"

namespace quench::app {

namespace {

/// A [lo, hi] key setting two members of the region.
SceneKey<BasinSpec> region_key(const std::string& name, double BasinRegion::*lo, double BasinRegion::*hi, const std::string& doc,
                               const std::string& why) {
  return required(custom_key<BasinSpec>(
                      name, "[lo, hi]", doc, "finite lo < hi",
                      [name, lo, hi](const Section& s, BasinSpec& b) {
                        if (auto r = s.range(name)) {
                          b.options.region.*lo = (*r)[0];
                          b.options.region.*hi = (*r)[1];
                        }
                      },
                      [lo, hi](const BasinSpec& b) {
                        return detail::KeyCodec<Range>::text({b.options.region.*lo, b.options.region.*hi});
                      }),
                  why);
}

KeyTable<BasinSpec> basin_tangential_keys() {
  using B = BasinSpec;
  return {required(custom_key<B>(
                       "waveform", "string", "[[waveform]] label of the tangential dither", "a label of the scene",
                       [](const Section& s, B& b) {
                         if (auto w = s.string("waveform")) b.waveform = *w;
                       },
                       [](const B& b) { return b.waveform ? "\"" + *b.waveform + "\"" : std::string("none"); }),
                   "name a [[waveform]] label"),
          scene_key<B>("D_T", [](B& b) -> auto& { return b.D_T; }, "dither amplitude D_T", checked_by_validation(">= 0")),
          scene_key<B>("R_T", [](B& b) -> auto& { return b.R_T; }, "dither frequency ratio R_T", checked_by_validation("> 0"))};
}

KeyTable<BasinSweepSpec> sweep_keys() {
  using W = BasinSweepSpec;
  return {required(scene_key<W>("parameter", [](W& w) -> auto& { return w.parameter; }, "the swept parameter"),
                   "the swept parameter, " + enum_choices<BasinParameter>()),
          scene_key<W>("values", [](W& w) -> auto& { return w.values; }, "its values (exclusive with range)",
                       checked_by_validation("finite; D_T >= 0")),
          custom_key<W>(
              "range", "[lo, hi]", "its values equally spaced on [lo, hi]", "lo < hi",
              [](const Section& s, W& w) {
                if (auto r = s.range("range")) {
                  w.from_range = true;
                  w.range = *r;
                }
              },
              [](const W& w) { return detail::KeyCodec<Range>::text(w.range); }),
          scene_key<W>("range_points", [](W& w) -> auto& { return w.range_points; }, "values on range",
                       checked_by_validation("in [2, 1000]"))};
}

void sweep_check(const Section& s, BasinSweepSpec&) {
  if (s.has("values") == s.has("range")) s.fail("range", "give exactly one of values = [...] and range = [lo, hi]");
  if (s.has("range_points") && !s.has("range")) s.fail("range_points", "only applies with range = [lo, hi]");
}

KeyTable<BasinMapSpec> basin_map_keys() {
  using M = BasinMapSpec;
  return {required(scene_key<M>("D_T_range", [](M& m) -> auto& { return m.D_T_range; }, "dither amplitudes of the map",
                                checked_by_validation("0 <= lo < hi")),
                   "the dither amplitudes of the map, D_T_range = [lo, hi]"),
          scene_key<M>("D_T_points", [](M& m) -> auto& { return m.D_T_points; }, "amplitudes on D_T_range",
                       checked_by_validation("in [2, 1000]")),
          required(scene_key<M>("v0_range", [](M& m) -> auto& { return m.v0_range; }, "belt speeds of the map",
                                checked_by_validation("lo < hi")),
                   "the belt speeds of the map, v0_range = [lo, hi]"),
          scene_key<M>("v0_points", [](M& m) -> auto& { return m.v0_points; }, "belt speeds on v0_range",
                       checked_by_validation("in [2, 1000]"))};
}

KeyTable<BasinSpec> basin_keys() {
  using B = BasinSpec;
  return {
      scene_key<B>("v0", [](B& b) -> auto& { return b.v0; }, "belt speed"),
      scene_key<B>("t_end", [](B& b) -> auto& { return b.options.t_end; }, "simulated time of each run", checked_by_validation("> 0")),
      region_key("x_range", &BasinRegion::x_lo, &BasinRegion::x_hi, "initial displacements of the region",
                 "the region of initial displacements, x_range = [lo, hi]"),
      region_key("v_range", &BasinRegion::v_lo, &BasinRegion::v_hi, "initial velocities of the region",
                 "the region of initial velocities, v_range = [lo, hi]"),
      scene_key<B>("sampling", [](B& b) -> auto& { return b.options.sampling; }, "random points or a grid of cell centres"),
      scene_key<B>("points", [](B& b) -> auto& { return b.options.points; }, "random initial conditions (sampling = \"random\")",
                   checked_by_validation("in [1, 10^7]")),
      scene_key<B>("seed", [](B& b) -> auto& { return b.options.seed; }, "seed of the random points (sampling = \"random\")",
                   at_least(0)),
      custom_key<B>(
          "cells", "[nx, ny] (2 integers)", "grid cells along x and v (sampling = \"grid\")", "each in [1, 2000]",
          [](const Section& s, B& b) {
            if (auto c = s.integers("cells")) {
              if (c->size() != 2) s.fail("cells", "expected [nx, ny], got " + std::to_string(c->size()) + " integers");
              b.options.nx = (*c)[0];
              b.options.ny = (*c)[1];
            }
          },
          [](const B& b) { return "[" + std::to_string(b.options.nx) + ", " + std::to_string(b.options.ny) + "]"; }),
      scene_key<B>("reached", [](B& b) -> auto& { return b.options.reached; }, "the long-run states that count as reached",
                   checked_by_validation("at least one; not undecided")),
      sub_table_key<B, BasinSpec>("tangential", [](B& b) -> B& { return b; }, basin_tangential_keys(),
                                  "The tangential dither of every run (none: undithered)."),
      sub_table_key<B, LongRunOptions>("verdict", [](B& b) -> auto& { return b.options.long_run; },
                                       long_run_rows<LongRunOptions>([](LongRunOptions& o) -> LongRunOptions& { return o; }),
                                       "The long-run classifier (long_run.hpp)."),
      sub_table_key<B, IntegratorOptions>("integrator", [](B& b) -> auto& { return b.options.integrator; }, integrator_keys(),
                                          integrator_summary),
      sub_table_key<B, BasinSweepSpec>("sweep", [](B& b) -> auto& { return b.sweep; }, sweep_keys(),
                                       "The basin at each value of one parameter, the same initial conditions at each. Writes "
                                       "basin_sweep.csv and basin_sweep.png.",
                                       sweep_check),
      sub_table_key<B, BasinMapSpec>("map", [](B& b) -> auto& { return b.map; }, basin_map_keys(),
                                     "The basin at every (D_T, v0) of a grid (needs [basin.tangential]). Writes basin_map.csv and "
                                     "basin_map.png.")};
}

void basin_check(const Section& s, BasinSpec& b) {
  const bool grid = b.options.sampling == BasinSampling::grid;
  for (const char* k : {"points", "seed"})
    if (grid && s.has(k)) s.fail(k, "only applies with sampling = \"random\" (a grid takes cells = [nx, ny])");
  if (!grid && s.has("cells")) s.fail("cells", "only applies with sampling = \"grid\" (random sampling takes points and seed)");
}

void basin_cost(const BasinSpec& b, const Scene&, const CostContext& ctx, CostEstimate& out) {
  using namespace cost_model;
  const BasinOptions& o = b.options;
  const double points = o.sampling == BasinSampling::grid ? 1.0 * o.nx * o.ny : static_cast<double>(o.points);
  const double values = b.sweep ? 1.0 + static_cast<double>(b.sweep->values.size()) : 1.0;
  const double steps = values * points * run_steps(o.t_end, b.waveform ? b.R_T : 0.0, o.integrator);
  out.parts.push_back({"basin: " + count_text(values * points) + " runs to t = " + count_text(o.t_end),
                       steps * seconds_per_basin_step / ctx.threads, points * (bytes_per_label + 3 * bytes_per_number), "basin.csv"});
  if (!b.map) return;
  // The map's D_T = 0 cells are undithered, but a map is mostly dithered cells: count them all so.
  const double cells = static_cast<double>(b.map->D_T.size() * b.map->v0.size());
  const double map_steps = cells * points * run_steps(o.t_end, b.R_T, o.integrator);
  out.parts.push_back({"basin map: " + count_text(cells) + " cells x " + count_text(points) + " runs to t = " + count_text(o.t_end),
                       map_steps * seconds_per_basin_step / ctx.threads, cells * (2 * bytes_per_label + 12 * bytes_per_number),
                       "basin_map.csv"});
}

}  // namespace

SectionModule basin_section() {
  TypedSection<BasinSpec, BasinOutput> s;
  s.name = "basin";
  s.example = "[basin]\nv0 = 0.3\nt_end = 20.0\nx_range = [-0.1, 0.1]\nv_range = [-0.1, 0.1]\npoints = 4\n";
  s.summary = "Basin stability: the fraction of initial conditions in a region whose motion reaches the chosen long-run "
              "states, with its standard error. Writes basin.csv and basin.png.";
  s.keys = basin_keys();
  s.check = basin_check;
  s.validate = validate_basin;
  s.works_without_waveforms = true;
  s.slots = member_slots(&Scene::basin, &SceneResults::basin);
  s.run = [](const Scene& scene, const BasinSpec& spec, BuiltScene& built, SceneResults&, const RunContext& ctx) {
    return run_basin(scene, spec, *built.law, ctx);
  };
  s.inputs_json = basin_inputs_json;
  s.outputs_json = [](const BasinOutput&, const SceneResults& r) { return basin_json(r); };
  s.csv_files = [](const BasinOutput&, const SceneResults& r, std::vector<OutputFile>& files) { basin_csv_files(r, files); };
  s.plot_scripts = [](const BasinOutput&, const SceneResults& r, std::vector<PlotScript>& scripts) { basin_plot_scripts(r, scripts); };
  s.console = [](const BasinOutput&, const SceneResults& r) { return basin_console(r); };
  s.cost = basin_cost;
  s.incomplete = [](const BasinOutput&, const SceneResults& r, Notices& notices) { basin_notices(r, notices); };
  return make_section(std::move(s));
}

}  // namespace quench::app
