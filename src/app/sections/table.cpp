// [table]: the moments (G_max, <G^2>, peak, rms) of every [[waveform]], and the band-limited
// square-wave series rows (the paper's Table 2).
#include <cmath>
#include <sstream>

#include "app/cost_model.hpp"
#include "app/csv_builder.hpp"
#include "app/scene_sections.hpp"

namespace quench::app {

namespace {

using nlohmann::json;

json table_json(const TableOutput& t) {
  json rows = json::array();
  for (const auto& r : t.rows)
    rows.push_back({{"waveform", r.label}, {"shape", r.shape},
                    {"normalisation", std::string(to_string(r.normalisation))}, {"moments", moments_json(r.moments)}});
  json series = json::array();
  for (const auto& s : t.series)
    series.push_back({{"harmonics", s.harmonics}, {"normalisation", std::string(to_string(s.normalisation))},
                      {"moments", moments_json(s.moments)}});
  return {{"rows", rows}, {"square_series", series}};
}

void table_csv(const TableOutput& table, std::vector<OutputFile>& files) {
  Csv t("waveform,shape,normalisation,G_max,mean_G2,peak,rms");
  for (const auto& row : table.rows) {
    t.field(row.label).field(row.shape).field(std::string(to_string(row.normalisation)));
    t.num(row.moments.G_max).num(row.moments.mean_G2).num(row.moments.peak).num(row.moments.rms).end();
  }
  files.push_back({"table.csv", t.take()});
  if (table.series.empty()) return;
  Csv s("harmonics,normalisation,G_max,mean_G2,peak,rms");
  for (const auto& row : table.series) {
    s.integer(row.harmonics).field(std::string(to_string(row.normalisation)));
    s.num(row.moments.G_max).num(row.moments.mean_G2).num(row.moments.peak).num(row.moments.rms).end();
  }
  files.push_back({"series.csv", s.take()});
}

std::string f4(double x) { return std::isfinite(x) ? fixed_text(4, x) : std::string("-"); }

std::string series_console(const TableOutput& table) {
  std::ostringstream os;
  os << "\nband-limited square-wave series b_k = 4/(pi k), K harmonics (exact square: G_max = pi/2 = " << f4(M_PI / 2)
     << ", <G^2> = pi^2/12 = " << f4(M_PI * M_PI / 12) << ")\n"
     << "  " << pad("K", 7) << pad("unit_peak: G_max", 18) << pad("<G^2>", 10) << pad("peak*", 10) << pad("| unit_rms: G_max", 19)
     << pad("<G^2>", 10) << "peak\n";
  for (std::size_t i = 0; i + 1 < table.series.size(); i += 2) {
    const SeriesRow& p = table.series[i];
    const SeriesRow& q = table.series[i + 1];
    os << "  " << pad(std::to_string(p.harmonics), 7) << pad(f4(p.moments.G_max), 18) << pad(f4(p.moments.mean_G2), 10)
       << pad(f4(p.moments.peak), 10) << pad("| " + f4(q.moments.G_max), 19) << pad(f4(q.moments.mean_G2), 10)
       << f4(q.moments.peak) << "\n";
  }
  os << "  (*unit_peak scales the Gibbs overshoot to 1, so it does not converge to the square wave; unit_rms does)\n";
  return os.str();
}

std::string table_console(const TableOutput& table, const SceneResults& r) {
  std::ostringstream os;
  const std::size_t lw = label_width(r);
  os << "\nwaveform moments (Table 2)\n  " << pad("waveform", lw) << pad("normalisation", 14) << pad("G_max", 10)
     << pad("<G^2>", 10) << pad("peak", 10) << "rms\n";
  for (const auto& row : table.rows)
    os << "  " << pad(row.label, lw) << pad(std::string(to_string(row.normalisation)), 14) << pad(f4(row.moments.G_max), 10)
       << pad(f4(row.moments.mean_G2), 10) << pad(f4(row.moments.peak), 10) << f4(row.moments.rms) << "\n";
  if (!table.series.empty()) os << series_console(table);
  return os.str();
}

}  // namespace

SectionModule table_section() {
  using T = TableSpec;
  TypedSection<TableSpec, TableOutput> s;
  s.name = "table";
  s.example = "[table]\nseries_harmonics = [3]\n";
  s.summary = "Waveform moments (G_max, <G^2>, peak, rms) of every [[waveform]], and the square-series rows. Writes "
              "table.csv (and series.csv).";
  s.keys = {scene_key<T>("series_harmonics", [](T& t) -> auto& { return t.series_harmonics; },
                         "K values of the band-limited square-wave series rows (unit peak and unit rms)",
                         checked_by_validation("each in [1, 100000]"))};
  s.validate = validate_table;
  s.slots = member_slots(&Scene::table, &SceneResults::table);
  s.run = [](const Scene& scene, const TableSpec& spec, BuiltScene&, SceneResults& r, const RunContext& ctx) {
    return run_table(scene, spec, r.waveforms, ctx);
  };
  s.inputs_json = [](const TableSpec& t) {
    json h = json::array();
    for (int K : t.series_harmonics) h.push_back(K);
    return json{{"series_harmonics", h}};
  };
  s.outputs_json = [](const TableOutput& t, const SceneResults&) { return table_json(t); };
  s.csv_files = [](const TableOutput& t, const SceneResults&, std::vector<OutputFile>& files) { table_csv(t, files); };
  s.console = table_console;
  s.cost = [](const TableSpec& t, const Scene&, const CostContext&, CostEstimate& out) {
    for (int K : t.series_harmonics)
      out.parts.push_back({"table series: K = " + std::to_string(K), 2.0 * cost_model::seconds_per_harmonic2 * K * K, 0.0, ""});
  };
  return make_section(std::move(s));
}

}  // namespace quench::app
