// [map]: the stability criterion D on an (a_T, v0) grid per waveform — with the optimum of
// [optimize] drawn beside the scene's waveforms — its traced boundaries and the unstable area
// (map.csv, boundaries.csv, map.png).
#include <limits>
#include <sstream>

#include "app/boundary_branches.hpp"
#include "app/cost_model.hpp"
#include "app/csv_builder.hpp"
#include "app/output_detail.hpp"
#include "app/scene_sections.hpp"

namespace quench::app {

namespace {

using nlohmann::json;

json map_json(const MapOutput& m) {
  json list = json::array();
  for (const auto& w : m.waveforms) {
    json entry{{"waveform", w.waveform},
               {"cells", json::array({w.map.a_T.size(), w.map.v0.size()})},
               {"cell_area", json_number(w.map.cell_area())},
               {"unstable_fraction", json_number(w.map.unstable_fraction)},
               {"boundary_columns", w.boundaries.size()}};
    if (w.area) {
      entry["area"] = {{"value", json_number(w.area->area)}, {"abs_error", json_number(w.area->abs_error)},
                       {"evaluations", w.area->evaluations}, {"status", std::string(to_string(w.area->termination))}};
    } else {
      entry["area"] = nullptr;
      entry["area_reason"] = "area = false";
    }
    list.push_back(entry);
  }
  return {{"waveforms", list}, {"files", {"map.csv", "boundaries.csv"}}};
}

void boundaries_csv(const MapOutput& map, std::vector<OutputFile>& files) {
  bool any_boundaries = false;
  for (const auto& w : map.waveforms) any_boundaries = any_boundaries || !w.boundaries.empty();
  if (!any_boundaries) return;
  // One block of rows per branch (boundary_branches.hpp), a_T ascending in each: a plot draws
  // each band as its own curve, never a zigzag between two bands at one a_T.
  Csv b("waveform,a_T,v_lo,v_hi,branch");
  for (const auto& w : map.waveforms) {
    const auto branches = boundary_branches(w.boundaries);
    for (int n = branch_count(branches), branch = 0; branch < n; ++branch)
      for (std::size_t c = 0; c < w.boundaries.size(); ++c)
        for (std::size_t k = 0; k < w.boundaries[c].unstable_v0.size(); ++k) {
          if (branches[c][k] != branch) continue;
          const Interval& i = w.boundaries[c].unstable_v0[k];
          b.field(w.waveform).num(w.boundaries[c].a_T).num(i.lo).num(i.hi).integer(branch).end();
        }
  }
  files.push_back({"boundaries.csv", b.take()});
}

void map_csv(const MapOutput& map, const SceneResults& r, std::vector<OutputFile>& files) {
  Csv m("waveform,a_T,v0,D,unstable", data_digits(r.scene));
  for (const auto& w : map.waveforms) {
    const std::size_t nv = w.map.v0.size();
    // Reduced: every s-th cell of each axis, computed values only (no resampling).
    const std::size_t cap = r.scene.full_data ? std::numeric_limits<std::size_t>::max() : map_cells_per_axis;
    const std::size_t si = grid_stride(w.map.a_T.size(), cap), sj = grid_stride(nv, cap);
    for (std::size_t i = 0; i < w.map.a_T.size(); i += si)
      for (std::size_t j = 0; j < nv; j += sj) {
        const double D = w.map.D[i * nv + j];
        m.field(w.waveform).num(w.map.a_T[i]).num(w.map.v0[j]).num(D).integer(D < 0.0 ? 1 : 0).end();
      }
  }
  files.push_back({"map.csv", m.take()});
  boundaries_csv(map, files);
}

/// One waveform's curves: each boundary branch a shaded band, or its unstable cells.
void map_waveform_plot(std::ostream& os, const WaveformMap& w, int lt, bool boundaries, const std::function<void()>& next) {
  const std::string is_w = "strcol(1) eq " + gnuplot_quote(w.waveform);
  const std::string key = gnuplot_quote("unstable, " + w.waveform);
  if (boundaries) {
    // Each branch its own band (boundaries.csv holds a block of rows per branch, so the filter
    // leaves each band contiguous), shaded in the waveform's colour and edged by its dash type;
    // the first band carries the key.
    const int n = branch_count(boundary_branches(w.boundaries));
    for (int b = 0; b < n; ++b) {
      const std::string sel = "(" + is_w + " && $5 == " + std::to_string(b) + ")";
      next();
      os << "'boundaries.csv' using 2:(" << sel << " ? $3 : NaN):4 with filledcurves fs transparent solid 0.15 lc " << lt
         << (b == 0 ? " title " + key : std::string(" notitle")) << ", \\\n     "
         << "'boundaries.csv' using 2:(" << sel << " ? $3 : NaN) with lines lw 2 dt " << lt << " lc " << lt << " notitle, \\\n     "
         << "'boundaries.csv' using 2:(" << sel << " ? $4 : NaN) with lines lw 2 dt " << lt << " lc " << lt << " notitle";
    }
    return;
  }
  // Later waveforms drawn smaller, so overlapping cells of earlier ones stay visible.
  const char* sizes[] = {"0.6", "0.45", "0.3", "0.2"};
  next();
  os << "'map.csv' using 2:((" << is_w << " && $5 == 1) ? $3 : NaN) with points pt 5 ps " << sizes[std::min(lt - 1, 3)] << " lc "
     << lt << " title " << key;
}

PlotScript map_script(const MapOutput& map, const SceneResults& r) {
  const MapSpec& spec = *r.scene.map;
  bool boundaries = false;
  for (const auto& w : map.waveforms) boundaries = boundaries || !w.boundaries.empty();
  std::ostringstream os;
  os << gnuplot_header(r,
                       boundaries ? "Unstable region {D < 0} of steady sliding: each band between its traced boundaries v_lo, "
                                    "v_hi (one curve per branch), shaded and keyed per waveform."
                                  : "Unstable region {D < 0} of steady sliding: unstable map cells, keyed per waveform.",
                       boundaries ? "boundaries.csv (waveform,a_T,v_lo,v_hi,branch)" : "map.csv (waveform,a_T,v0,D,unstable)",
                       "map.png", 1000, 600);
  os << "set title " << gnuplot_quote(scene_title(r)) << " noenhanced\n"
     << "set xlabel 'dither strength {/:Italic a_T}'\nset ylabel 'belt speed {/:Italic v}_0'\n"
     << "set xrange [" << csv_number(spec.a_T_range[0]) << ":" << csv_number(spec.a_T_range[1]) << "]\n"
     << "set yrange [" << csv_number(spec.v0_range[0]) << ":" << csv_number(spec.v0_range[1]) << "]\n"
     << "set key outside right top noenhanced\n"
     << "plot ";
  bool first = true;
  const std::function<void()> next = [&] {
    if (!first) os << ", \\\n     ";
    first = false;
  };
  int lt = 1;
  for (const auto& w : map.waveforms) map_waveform_plot(os, w, lt++, boundaries, next);
  os << "\n";
  return {"map.gp", "map.png", os.str()};
}

std::string map_console(const MapOutput& map, const SceneResults& r) {
  std::ostringstream os;
  const MapSpec& m = *r.scene.map;
  const std::size_t lw = label_width(r);
  const auto g = [](double x) { return text_number(x, 6); };
  os << "\nstability map a_T in [" << g(m.a_T_range[0]) << ", " << g(m.a_T_range[1]) << "], v0 in [" << g(m.v0_range[0]) << ", "
     << g(m.v0_range[1]) << "], " << m.cells[0] << " x " << m.cells[1] << " cells\n";
  for (const auto& w : map.waveforms) {
    os << "  " << pad(w.waveform, lw) << "unstable cells " << pad(fixed_text(2, 100.0 * w.map.unstable_fraction) + "%", 9);
    if (w.area)
      os << "area = " << g(w.area->area) << " (+- " << sci_text(1, w.area->abs_error) << ", " << to_string(w.area->termination) << ")";
    os << "\n";
  }
  return os.str();
}

void map_cost(const MapSpec& m, const Scene& scene, const CostContext& ctx, CostEstimate& out) {
  using namespace cost_model;
  const double waveforms = static_cast<double>(scene.waveforms.size() + (scene.optimize ? 1 : 0));
  const double cells = waveforms * m.cells[0] * m.cells[1];
  // Rows written: every cell with full data, else the reduced grid (output_detail.hpp).
  const auto written = [&](int n) {
    const auto count = static_cast<std::size_t>(n);
    const std::size_t stride = scene.full_data ? 1 : grid_stride(count, map_cells_per_axis);
    return static_cast<double>((count + stride - 1) / stride);
  };
  const double rows = waveforms * written(m.cells[0]) * written(m.cells[1]);
  const double row = bytes_per_label + 3 * (scene.full_data ? bytes_per_number : bytes_per_reduced_number) + 2;
  // any other law, or the method asked for, is the adaptive quadrature
  const double per_cell = structured_law(scene) && scene.averaging.method == AveragingMethod::automatic
                              ? seconds_per_map_cell
                              : quadrature_cell_seconds(scene.averaging.quadrature.rel_tol);
  out.parts.push_back({"map: " + count_text(waveforms) + " waveform(s) x " + count_text(1.0 * m.cells[0] * m.cells[1]) + " cells",
                       cells * per_cell / ctx.threads, rows * row, "map.csv"});
  if (m.boundary_points > 0)
    out.parts.push_back({"map boundaries: " + count_text(waveforms * m.boundary_points) + " a_T values",
                         waveforms * m.boundary_points * seconds_per_boundary, 0.0, ""});
}

/// The optimum of [optimize]'s largest K joins the waveforms the map draws (laws with a map kernel).
void add_optimum(const Scene& scene, BuiltScene& built, SceneResults& r) {
  if (!r.optimize || !has_structured_kernel(*built.law)) return;
  auto w = optimum_waveform(r.scene, *r.optimize);
  if (!w) return;
  r.optimize->map_waveform = w->label;
  try {
    built.waveforms.push_back(build_waveform(*w));
  } catch (const InputError& e) {
    rethrow_in_scene(scene, "optimize", e);
  }
  r.waveforms.push_back(describe(*w, built.waveforms.back()));
  r.scene.waveforms.push_back(std::move(*w));
}

KeyTable<MapSpec> map_keys() {
  using M = MapSpec;
  return {required(scene_key<M>("a_T_range", [](M& m) -> auto& { return m.a_T_range; }, "dither strengths of the grid",
                                checked_by_validation("0 <= lo < hi, finite")),
                   "a map needs a_T_range = [lo, hi]"),
          required(scene_key<M>("v0_range", [](M& m) -> auto& { return m.v0_range; }, "belt speeds of the grid",
                                checked_by_validation("lo < hi, finite")),
                   "a map needs v0_range = [lo, hi]"),
          scene_key<M>("cells", [](M& m) -> auto& { return m.cells; }, "grid cells [n_a, n_v] along a_T and v0",
                       checked_by_validation("each in [2, 4000]")),
          scene_key<M>("boundary_points", [](M& m) -> auto& { return m.boundary_points; },
                       "a_T values at which the boundaries v0(a_T) are traced (0 = none)",
                       checked_by_validation("0, or in [2, 100000]")),
          scene_key<M>("area", [](M& m) -> auto& { return m.area; }, "also integrate the unstable area (adaptive quadrature)")};
}

}  // namespace

SectionModule map_section() {
  TypedSection<MapSpec, MapOutput> s;
  s.name = "map";
  s.example = "[map]\na_T_range = [0.0, 0.2]\nv0_range = [0.0, 0.3]\ncells = [4, 4]\nboundary_points = 3\n";
  s.summary = "The stability criterion D on an (a_T, v0) grid per waveform (and [optimize]'s optimum), its traced boundaries "
              "and the unstable area. Writes map.csv, boundaries.csv and map.png.";
  s.keys = map_keys();
  s.validate = validate_map;
  s.slots = member_slots(&Scene::map, &SceneResults::map);
  s.stage = RunStage::after_designs;
  s.run = [](const Scene& scene, const MapSpec&, BuiltScene& built, SceneResults& r, const RunContext& ctx) {
    add_optimum(scene, built, r);
    return run_map(r.scene, *r.scene.map, built, ctx);
  };
  s.inputs_json = [](const MapSpec& m) {
    return json{{"a_T_range", json_range(m.a_T_range)}, {"v0_range", json_range(m.v0_range)},
                {"cells", json::array({m.cells[0], m.cells[1]})}, {"boundary_points", m.boundary_points}, {"area", m.area}};
  };
  s.outputs_json = [](const MapOutput& m, const SceneResults&) { return map_json(m); };
  s.csv_files = map_csv;
  s.plot_scripts = [](const MapOutput& m, const SceneResults& r, std::vector<PlotScript>& scripts) {
    if (!m.waveforms.empty()) scripts.push_back(map_script(m, r));
  };
  s.console = map_console;
  s.cost = map_cost;
  return make_section(std::move(s));
}

}  // namespace quench::app
