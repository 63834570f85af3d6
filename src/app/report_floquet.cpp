// Reports of [simulate.outputs] floquet: floquet.csv (one row per dithered run), the JSON block,
// floquet.gp/.png (max |multiplier| against D_T, next to the growth-rate fit and averaging, both
// as multipliers exp(rate·T)), and the console lines of each sweep's edges.
#include <cmath>
#include <sstream>

#include "app/csv_builder.hpp"
#include "app/incomplete.hpp"
#include "app/reports.hpp"
#include "quench/core/error.hpp"

namespace quench::app {

namespace {

std::string edge_name(FloquetEdge::Kind k) { return k == FloquetEdge::Kind::grazing ? "grazing" : "stability"; }

std::string edges_text(const FloquetSweep& sw) {
  if (sw.edges.empty()) return "none";
  std::string out;
  for (const auto& e : sw.edges) {
    if (!out.empty()) out += ", ";
    out += text_number(e.D_T, 6) + " (" + edge_name(e.kind) +
           (e.kind == FloquetEdge::Kind::stability ? (e.stable_below ? ": stable below" : ": unstable below") : "") +
           ", bracket " + text_number(e.bracket, 2) +
           (e.undecided_at ? ", undecided: no orbit at D_T = " + text_number(*e.undecided_at, 6) : std::string()) + ")";
  }
  return out;
}

}  // namespace

void floquet_csv_files(const SceneResults& r, std::vector<OutputFile>& files) {
  const SimulateOutput& out = *r.simulate;
  if (!out.floquet) return;
  Csv c("run,v0,waveform,D_T,a_T,status,orbit,sticks,reversals,max_abs_multiplier,multiplier0_re,multiplier0_im,"
        "multiplier1_re,multiplier1_im,floquet_rate,fit_rate,averaging_rate,period,min_slip,det,liouville,"
        "newton_iterations,residual,orbit_x,orbit_v");
  for (const FloquetRun& f : out.floquet->runs) {
    const SimRun& run = out.runs[f.run];
    const FloquetResult& q = f.result;
    c.integer(static_cast<long long>(f.run)).num(run.v0).field(run.waveform).num(run.D_T).num(run.a_T);
    c.field(std::string(to_string(q.termination)));
    if (q.converged()) {
      c.field(std::string(to_string(q.kind))).integer(q.sticks).integer(q.reversals).num(q.spectral_radius);
      c.num(q.multipliers[0].real()).num(q.multipliers[0].imag()).num(q.multipliers[1].real()).num(q.multipliers[1].imag());
      c.field(q.growth_rate ? csv_number(*q.growth_rate) : "");
    } else {
      for (int k = 0; k < 9; ++k) c.field("");
    }
    c.field(f.fit_valid ? csv_number(f.fit_rate) : "").num(f.averaging_rate).num(q.period);
    if (q.converged()) c.num(q.min_slip).num(q.det).num(q.liouville);
    else c.field("").field("").field("");
    c.integer(q.iterations).num(q.residual).num(q.orbit[0]).num(q.orbit[1]).end();
  }
  files.push_back({"floquet.csv", c.take()});
}

nlohmann::json floquet_json(const SceneResults& r) {
  using nlohmann::json;
  const SimulateOutput& out = *r.simulate;
  const SimFloquetSpec& spec = r.scene.simulate->floquet;
  json runs = json::array();
  for (const FloquetRun& f : out.floquet->runs) {
    const FloquetResult& q = f.result;
    json j{{"run", f.run},
           {"status", std::string(to_string(q.termination))},
           {"message", q.message},
           {"averaging_rate", json_number(f.averaging_rate)},
           {"fit_rate", f.fit_valid ? json_number(f.fit_rate) : json(nullptr)}};
    if (q.converged()) {
      j["orbit"] = std::string(to_string(q.kind));
      j["events_per_period"] = {{"stick", q.sticks}, {"reversal", q.reversals}, {"unstick", q.unsticks}};
      j["multipliers"] = json::array({json::array({json_number(q.multipliers[0].real()), json_number(q.multipliers[0].imag())}),
                                      json::array({json_number(q.multipliers[1].real()), json_number(q.multipliers[1].imag())})});
      j["max_abs_multiplier"] = json_number(q.spectral_radius);
      j["stable"] = q.stable;
      j["floquet_rate"] = q.growth_rate ? json_number(*q.growth_rate) : json(nullptr);
      j["min_slip"] = json_number(q.min_slip);
      j["det"] = json_number(q.det);
      j["liouville"] = json_number(q.liouville);
      j["section_state"] = json::array({json_number(q.orbit[0]), json_number(q.orbit[1])});
      j["newton_iterations"] = q.iterations;
      j["residual"] = json_number(q.residual);
    }
    runs.push_back(j);
  }
  json sweeps = json::array();
  for (const auto& sw : out.floquet->sweeps) {
    json edges = json::array();
    for (const auto& e : sw.edges)
      edges.push_back({{"kind", edge_name(e.kind)},
                       {"D_T", json_number(e.D_T)},
                       {"bracket", json_number(e.bracket)},
                       {"stable_below", e.stable_below},
                       {"evaluations", e.evaluations},
                       {"undecided_at", e.undecided_at ? json_number(*e.undecided_at) : json(nullptr)}});
    sweeps.push_back({{"v0", json_number(sw.v0)},
                      {"waveform", sw.waveform},
                      {"R_T", json_number(sw.R_T)},
                      {"edges", edges},
                      {"unstable_D_T", json_intervals(sw.unstable_D_T)},
                      {"averaging_unstable_D_T", json_intervals(sw.averaging_unstable_D_T)},
                      {"orbit_not_found_D_T", json_numbers(sw.unfound_D_T)},
                      {"complete", sw.complete()}});
  }
  return {{"options",
           {{"section_phase", json_number(spec.options.section_phase)},
            {"max_iterations", spec.options.max_iterations},
            {"tolerance", json_number(spec.options.tolerance)},
            {"bisection_tol", json_number(spec.bisection_tol)}}},
          {"runs", runs},
          {"sweeps", sweeps}};
}

void floquet_plot_scripts(const SceneResults& r, std::vector<PlotScript>& scripts) {
  const SimulateOutput& out = *r.simulate;
  if (!out.floquet || out.floquet->sweeps.empty()) return;
  std::ostringstream os;
  os << gnuplot_header(r,
                       "Floquet multipliers of the forced periodic orbit against D_T: max |lambda| (filled: sliding orbit, "
                       "open: sticking or reversing), the growth-rate fit and averaging as exp(rate T); dashed lines: bisected "
                       "stability edges, dotted: grazing.",
                       "floquet.csv (run,v0,waveform,D_T,a_T,status,orbit,...,max_abs_multiplier=10,fit_rate=16,"
                       "averaging_rate=17,period=18)",
                       "floquet.png", 1000, 600);
  os << "set datafile separator ','\n"
     << "set title " << gnuplot_quote(r.scene.title.empty() ? r.scene.name : r.scene.title) << " noenhanced\n"
     << "set xlabel 'tangential dither amplitude D_T'\nset ylabel 'max |Floquet multiplier| per dither period'\n"
     << "set key outside bottom center horizontal noenhanced\n";
  int arrow = 1;
  for (const auto& sw : out.floquet->sweeps)
    for (const auto& e : sw.edges)
      os << "set arrow " << arrow++ << " from " << csv_number(e.D_T) << ", graph 0 to " << csv_number(e.D_T)
         << ", graph 1 nohead lc rgb 'gray40' dt " << (e.kind == FloquetEdge::Kind::grazing ? 3 : 2) << "\n";
  os << "plot 1 with lines lt -1 lw 0.5 notitle";
  int lt = 1;
  for (const auto& sw : out.floquet->sweeps) {
    const std::string sel = "(strcol(3) eq " + gnuplot_quote(sw.waveform) + " && abs($2 - " + csv_number(sw.v0) + ") < 1e-12)";
    const std::string tag = sw.waveform + (out.floquet->sweeps.size() > 1 ? ", v0 = " + format_number(sw.v0, 4) : "");
    os << ", \\\n     'floquet.csv' using 4:(" << sel << " && strcol(7) eq 'sliding' ? $10 : NaN) with points pt 7 ps 0.9 lc "
       << lt << " title " << gnuplot_quote("Floquet, sliding orbit, " + tag)
       << ", \\\n     'floquet.csv' using 4:(" << sel << " && strcol(7) ne 'sliding' ? $10 : NaN) with points pt 6 ps 0.9 lc "
       << lt << " title " << gnuplot_quote("Floquet, sticking/reversing orbit, " + tag)
       << ", \\\n     'floquet.csv' using 4:(" << sel << " && strlen(strcol(16)) > 0 ? exp($16 * $18) : NaN) with points pt 2 ps 0.8 lc "
       << lt + 1 << " title " << gnuplot_quote("growth-rate fit, " + tag)
       << ", \\\n     'floquet.csv' using 4:(" << sel << " ? exp($17 * $18) : NaN) with lines dt 2 lw 1.2 lc " << lt + 2
       << " title " << gnuplot_quote("averaging exp(-D T/2), " + tag);
    lt += 3;
  }
  os << "\n";
  scripts.push_back({"floquet.gp", "floquet.png", os.str()});
}

std::string floquet_console(const SceneResults& r) {
  const SimulateOutput& out = *r.simulate;
  if (!out.floquet) return "";
  std::ostringstream os;
  int failed = 0;
  for (const auto& f : out.floquet->runs) failed += f.result.converged() ? 0 : 1;
  os << "\n  Floquet: " << out.floquet->runs.size() << " periodic orbits";
  if (failed > 0) os << " (" << failed << " not found: see floquet.csv)";
  os << "\n";
  for (const auto& sw : out.floquet->sweeps) {
    std::string unstable = intervals_text(sw.unstable_D_T, 6);
    if (!sw.complete()) unstable = unstable == "none" ? "undecided" : unstable + " (undecided where orbits were not found)";
    os << "    v0 = " << text_number(sw.v0, 4) << ", " << sw.waveform << ": edges at D_T = " << edges_text(sw) << "\n";
    if (!sw.unfound_D_T.empty())
      os << "      undecided: orbit not found at " << sw.unfound_D_T.size() << " of " << sw.runs.size() << " points, D_T = "
         << value_list_text(sw.unfound_D_T) << "\n";
    os << "      unstable orbit (max |lambda| > 1): D_T in " << unstable << "\n"
       << "      averaging unstable (D < 0):       D_T in " << intervals_text(sw.averaging_unstable_D_T, 6) << "\n";
  }
  return os.str();
}

}  // namespace quench::app
