// Reports of [optimize.robust]: result.json pieces, robust.csv (every scenario's value at the
// nominal and at the robust optimum), robust.gp (the two optima across the scenarios) and the
// console table.
#include <cmath>
#include <sstream>

#include "app/csv_builder.hpp"
#include "app/reports.hpp"

namespace quench::app {

using nlohmann::json;

namespace {

json scenario_json(const Scenario& s) {
  json p = json::object();
  for (const auto& [k, v] : s.parameters) p[k] = json_number(v);
  return {{"law", s.law}, {"parameters", p}, {"zeta", json_number(s.zeta)}, {"label", scenario_label(s)}};
}

}  // namespace

json robust_inputs_json(const RobustSpec& spec) {
  json scenarios = json::array();
  for (const auto& s : spec.options.scenarios) scenarios.push_back(scenario_json(s));
  return {{"laws", spec.laws},
          {"v_m", json_numbers(spec.v_m)},
          {"delta_mu", json_numbers(spec.delta_mu)},
          {"zeta", json_numbers(spec.zeta)},
          {"smoothing", json_number(spec.options.smoothing)},
          {"stages", spec.options.stages},
          {"scenarios", scenarios}};
}

json robust_json(const OptimizeOutput& o) {
  json rows = json::array();
  for (const auto& r : o.robust) {
    const OptimizationResult& res = r.robust.result;
    rows.push_back({{"harmonics", r.harmonics},
                    {"worst_case", res.b.empty() ? json(nullptr) : json_number(res.objective)},
                    {"worst_scenario", r.robust.worst},
                    {"smoothing_bound", json_number(r.robust.smoothing_bound)},
                    {"stages_run", r.robust.stages_run},
                    {"termination", std::string(to_string(res.summary.termination))},
                    {"brief_report", res.summary.brief_report()},
                    {"b", json_numbers(res.b)},
                    {"scenario_values", json_numbers(r.robust.scenario_values)},
                    {"nominal_optimum", json_number(r.nominal_optimum)},
                    {"nominal_worst_case", json_number(r.nominal_worst_value)},
                    {"nominal_worst_scenario", r.nominal_worst},
                    {"nominal_scenario_values", json_numbers(r.nominal_values)},
                    {"robust_at_nominal", json_number(r.robust_at_nominal)},
                    {"price_of_robustness", json_number(r.price())},
                    // every optimisation result names its certificate: a worst case has no global bound
                    {"certificate", std::string(to_string(CertificateKind::local))},
                    {"bound", nullptr},
                    {"gap", nullptr},
                    {"certificate_detail",
                     {{"message", "no global bound for a worst case; the smooth maximum puts the reported worst case "
                                  "within smoothing_bound of the minimax optimum the local solve reaches"}}}});
  }
  json scenarios = json::array();
  for (const auto& s : o.scenarios) scenarios.push_back(scenario_json(s));
  return {{"scenarios", scenarios}, {"rows", rows}, {"verify_scenario", o.verify_scenario}};
}

void robust_csv_file(const OptimizeOutput& o, std::vector<OutputFile>& files) {
  Csv c("K,scenario,label,nominal_optimum,robust_optimum");
  for (const auto& r : o.robust)
    for (std::size_t i = 0; i < o.scenarios.size(); ++i) {
      c.integer(r.harmonics).integer(static_cast<long long>(i)).field(scenario_label(o.scenarios[i]));
      c.num(i < r.nominal_values.size() ? r.nominal_values[i] : std::nan(""));
      c.num(i < r.robust.scenario_values.size() ? r.robust.scenario_values[i] : std::nan("")).end();
    }
  files.push_back({"robust.csv", c.take()});
}

PlotScript robust_plot_script(const SceneResults& r) {
  const OptimizeOutput& o = *r.optimize;
  const int K = o.robust.back().harmonics;
  std::ostringstream os;
  os << gnuplot_header(r, "Every scenario's objective at the nominal and at the robust optimum (largest K): the robust one lowers the worst case.",
                       "robust.csv (K,scenario,label,nominal_optimum,robust_optimum)", "robust.png", 1000, 600);
  os << "set title " << gnuplot_quote((r.scene.title.empty() ? r.scene.name : r.scene.title) + ", K = " + std::to_string(K))
     << " noenhanced\nset datafile separator ','\nset xlabel 'scenario'\nset ylabel "
     << gnuplot_quote(std::string(to_string(r.scene.optimize->options.objective))) << " noenhanced\n"
     << "set key outside top center horizontal noenhanced\nset bmargin 8\nset xtics rotate by -20 noenhanced font ',7'\nset offsets 0.5,0.5,0,0\n"
     // x is the scenario index on every row (a NaN x breaks xticlabels); other K rows have no y
     << "plot 'robust.csv' using 2:($1 == " << K << " ? $4 : NaN):xticlabels(3) with linespoints lw 1.5 pt 7 title 'nominal optimum', \\\n"
     << "     '' using 2:($1 == " << K << " ? $5 : NaN) with linespoints lw 2 pt 5 title 'robust optimum'\n";
  return {"robust.gp", "robust.png", os.str()};
}

std::string robust_console(const OptimizeOutput& o) {
  std::ostringstream os;
  os << "\n  robust: worst case over " << o.scenarios.size() << " scenarios (smooth max, exact to the bound shown)\n  "
     << pad("K", 6) << pad("nominal opt.", 14) << pad("its worst case", 16) << pad("robust worst", 14) << pad("at nominal", 13)
     << pad("price", 11) << pad("bound", 9) << "status\n";
  for (const auto& r : o.robust) {
    const OptimizationResult& res = r.robust.result;
    os << "  " << pad(std::to_string(r.harmonics), 6) << pad(text_number(r.nominal_optimum, 8), 14)
       << pad(text_number(r.nominal_worst_value, 8), 16) << pad(res.b.empty() ? "-" : text_number(res.objective, 8), 14)
       << pad(text_number(r.robust_at_nominal, 8), 13) << pad(text_number(r.price(), 3), 11)
       << pad(text_number(r.robust.smoothing_bound, 2), 9) << to_string(res.summary.termination) << "\n";
    // scenarios within 1e-9 (relative) of a worst case share it
    const auto tied = [](const std::vector<double>& v, std::size_t worst) {
      std::size_t n = 0;
      for (double x : v) n += x >= v[worst] - 1e-9 * std::abs(v[worst]) ? 1 : 0;
      return n > 1 ? " (and " + std::to_string(n - 1) + " more within 1e-9)" : std::string();
    };
    if (!res.b.empty() && !r.nominal_values.empty())
      os << "  " << pad("", 6) << "worst scenario: nominal optimum " << scenario_label(o.scenarios[r.nominal_worst])
         << tied(r.nominal_values, r.nominal_worst) << "; robust optimum " << scenario_label(o.scenarios[r.robust.worst])
         << tied(r.robust.scenario_values, r.robust.worst) << "\n";
  }
  return os.str();
}

}  // namespace quench::app
