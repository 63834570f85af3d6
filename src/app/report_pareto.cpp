// Reports of [pareto]: result.json pieces, the CSVs (the fronts, each point's coefficients, the
// marks: exact shapes, optima and K -> infinity limits), the gnuplot scripts (the fronts in the
// (G_max, <G^2>) plane; the trade-off scaled per K; the optima's approach to their limits) and
// console lines.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/csv_builder.hpp"
#include "app/reports.hpp"

namespace quench::app {

using nlohmann::json;

namespace {

std::string title(const SceneResults& r) { return r.scene.title.empty() ? r.scene.name : r.scene.title; }

double value_of(const std::vector<std::pair<ObjectiveKind, double>>& values, ObjectiveKind k) {
  for (const auto& [kind, v] : values)
    if (kind == k) return v;
  return std::nan("");
}

const ParetoMark* limit_of(const ParetoOutput& o, ObjectiveKind k) {
  for (const auto& m : o.limits)
    if (m.label == to_string(k)) return &m;
  return nullptr;
}

/// The best exact shape for objective k (largest for gmax/g2, smallest otherwise).
const ParetoMark& best_shape(const ParetoOutput& o, ObjectiveKind k) {
  const bool maximised = k == ObjectiveKind::gmax || k == ObjectiveKind::g2;
  const ParetoMark* best = &o.shapes.front();
  for (const auto& s : o.shapes) {
    const double v = value_of(s.values, k), b = value_of(best->values, k);
    if (maximised ? v > b : v < b) best = &s;
  }
  return *best;
}

json pair_json(MomentPair m) { return {{"G_max", json_number(m.G_max)}, {"mean_G2", json_number(m.mean_G2)}}; }

json values_json(const std::vector<std::pair<ObjectiveKind, double>>& values) {
  json j = json::object();
  for (const auto& [k, v] : values) j[std::string(to_string(k))] = json_number(v);
  return j;
}

json mark_json(const ParetoMark& m) { return {{"label", m.label}, {"moments", pair_json(m.moments)}, {"values", values_json(m.values)}}; }

json front_json(const ParetoFront& f) {
  json stretches = json::array();
  for (const auto& [a, b] : f.non_concave) stretches.push_back({json_number(a), json_number(b)});
  return {{"harmonics", f.harmonics},
          {"method", std::string(to_string(f.method))},
          {"points", f.points.size()},
          {"not_converged", f.not_converged},
          {"gaps", f.gaps},
          {"non_concave", stretches},
          {"G_max_range", {json_number(f.points.front().moments.G_max), json_number(f.points.back().moments.G_max)}},
          {"mean_G2_range", {json_number(f.points.back().moments.mean_G2), json_number(f.points.front().moments.mean_G2)}}};
}

}  // namespace

json pareto_inputs_json(const ParetoSpec& spec) {
  const OptimizerOptions& o = spec.options.optimizer;
  json h = json::array();
  for (int K : spec.harmonics) h.push_back(K);
  return {{"normalisation", std::string(to_string(o.constraints.normalisation))},
          {"harmonics", h},
          {"points", spec.options.points},
          {"starts", spec.options.starts},
          {"seed", o.seed},
          {"optima", spec.optima},
          {"slew_rate", o.constraints.slew_rate ? json_number(*o.constraints.slew_rate) : json(nullptr)},
          // not max_seconds: a time limit, kept out of result.json with the times it bounds
          {"coefficient_bound", o.constraints.coefficient_bound ? json_number(*o.constraints.coefficient_bound) : json(nullptr)}};
}

json pareto_json(const ParetoOutput& o) {
  json fronts = json::array(), optima = json::array(), shapes = json::array(), limits = json::array();
  for (const auto& f : o.fronts) fronts.push_back(front_json(f));
  for (const auto& p : o.optima) {
    const OptimizeRun& run = p.run;
    optima.push_back({{"objective", std::string(to_string(p.objective))},
                      {"harmonics", p.harmonics},
                      {"value", run.result.b.empty() ? json(nullptr) : json_number(run.result.objective)},
                      {"moments", pair_json({run.result.moments.G_max, run.result.moments.mean_G2})},
                      {"termination", std::string(to_string(run.result.summary.termination))},
                      {"optimal", run.optimal()},
                      {"certificate", std::string(to_string(run.certificate.kind()))},
                      {"bound", run.certificate.bound ? json_number(*run.certificate.bound) : json(nullptr)},
                      {"gap", run.certificate.gap ? json_number(*run.certificate.gap) : json(nullptr)},
                      {"at_gmax_end", json_number(p.at_gmax_end)},
                      {"at_g2_end", json_number(p.at_g2_end)},
                      {"b", json_numbers(run.result.b)}});
    // only when (32) fails, so the results of optima that satisfy it keep their bytes
    if (const auto& c = run.result.condition_32; c && !c->holds()) optima.back()["condition_32"] = condition_32_json(*c);
  }
  for (const auto& s : o.shapes) shapes.push_back(mark_json(s));
  for (const auto& l : o.limits) limits.push_back(mark_json(l));
  return {{"fronts", fronts},
          {"optima", optima},
          {"shapes", shapes},
          {"limits", limits},
          {"files", {"pareto.csv", "pareto_coefficients.csv", "pareto_marks.csv"}}};
}

void pareto_csv_files(const ParetoOutput& o, int digits, std::vector<OutputFile>& files) {
  // G_max_rel, mean_G2_rel: scaled by the front's own largest G_max and <G^2> (the trade-off plot)
  Csv front("K,point,parameter,G_max,mean_G2,G_max_rel,mean_G2_rel,worst_violation,termination,floor_active");
  // every front point's waveform, for a reader (no plot draws it): plot digits unless full_data
  Csv coefficients("K,point,k,b_k", digits);
  for (const auto& f : o.fronts) {
    const double top = f.points.back().moments.G_max, left = f.points.front().moments.mean_G2;
    for (std::size_t i = 0; i < f.points.size(); ++i) {
      const ParetoPoint& p = f.points[i];
      front.integer(f.harmonics).integer(static_cast<long long>(i)).num(p.parameter).num(p.moments.G_max).num(p.moments.mean_G2);
      front.num(p.moments.G_max / top).num(p.moments.mean_G2 / left).num(p.worst_violation);
      front.field(std::string(to_string(p.termination))).integer(p.floor_active ? 1 : 0).end();
      for (std::size_t j = 0; j < p.b.size(); ++j)
        coefficients.integer(f.harmonics).integer(static_cast<long long>(i)).integer(static_cast<long long>(2 * j + 1)).num(p.b[j]).end();
    }
  }
  files.push_back({"pareto.csv", front.take()});
  files.push_back({"pareto_coefficients.csv", coefficients.take()});
  // kind: shape | optimum | limit; K empty for shapes and limits; excess = |value - limit| / |limit|
  Csv marks("kind,label,K,G_max,mean_G2,value,limit,excess,certificate,gap");
  for (const auto& s : o.shapes) marks.field("shape").field(s.label).field("").num(s.moments.G_max).num(s.moments.mean_G2).field("").field("").field("").field("").field("").end();
  for (const auto& p : o.optima) {
    const ParetoMark* l = limit_of(o, p.objective);
    const double v = p.run.result.b.empty() ? std::nan("") : p.run.result.objective;
    const double lim = l ? value_of(l->values, p.objective) : std::nan("");
    marks.field("optimum").field(std::string(to_string(p.objective))).integer(p.harmonics);
    marks.num(p.run.result.moments.G_max).num(p.run.result.moments.mean_G2).num(v).num(lim).num(std::abs(v - lim) / std::abs(lim));
    marks.field(std::string(to_string(p.run.certificate.kind()))).num(p.run.certificate.gap ? *p.run.certificate.gap : std::nan("")).end();
  }
  for (const auto& l : o.limits) {
    const double lim = value_of(l.values, from_string<ObjectiveKind>(l.label));
    marks.field("limit").field(l.label).field("").num(l.moments.G_max).num(l.moments.mean_G2).num(lim).num(lim).num(0.0).field("").field("").end();
  }
  files.push_back({"pareto_marks.csv", marks.take()});
  if (!o.limit_front.empty()) {
    Csv limit("G_max,mean_G2");
    for (const auto& m : o.limit_front) limit.num(m.G_max).num(m.mean_G2).end();
    files.push_back({"pareto_limit.csv", limit.take()});
  }
}

void pareto_plot_scripts(const SceneResults& r, std::vector<PlotScript>& out) {
  const ParetoOutput& o = *r.pareto;
  const auto palette = [&](std::size_t i) {
    return csv_number(o.fronts.size() == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(o.fronts.size() - 1));
  };
  const char* point_types[] = {"5", "9", "11", "13"};
  {
    std::ostringstream os;
    os << gnuplot_header(r, "The (G_max, <G^2>) Pareto front per K, the exact shapes and each moment objective's optimum.",
                         "pareto.csv, pareto_marks.csv, pareto_limit.csv", "pareto_front.png", 1000, 650);
    os << "set title " << gnuplot_quote(title(r)) << " noenhanced\n"
       << "set xlabel '{/:Italic G}_{max}'\nset ylabel '<{/:Italic G}^2>'\nset key outside right noenhanced\n"
       << "set datafile separator ','\nset palette defined (0 '#1f3b99', 0.5 '#2ca02c', 1 '#d62728')\nunset colorbox\n"
       << "plot 'pareto_marks.csv' using (strcol(1) eq 'shape' ? $4 : NaN):5 with points pt 7 ps 1.5 lc rgb 'black' title 'exact shapes', \\\n"
       << "     '' using (strcol(1) eq 'shape' ? $4 : NaN):5:2 with labels offset 1.5,0.8 notitle";
    for (std::size_t i = 0; i < o.fronts.size(); ++i)
      os << ", \\\n     'pareto.csv' using ($1 == " << o.fronts[i].harmonics << " ? $4 : NaN):5 with lines lw 2 lc palette frac "
         << palette(i) << " title " << gnuplot_quote("front K = " + std::to_string(o.fronts[i].harmonics));
    if (o.limit_front.size() > 1)
      os << ", \\\n     'pareto_limit.csv' using 1:2 with lines lw 1.5 dt 2 lc rgb 'black' title 'front K = inf'";
    else if (o.limit_front.size() == 1)
      os << ", \\\n     'pareto_limit.csv' using 1:2 with points pt 6 ps 2 lc rgb 'black' title 'K = inf (square)'";
    for (std::size_t i = 0; i < o.objectives.size() && i < 4; ++i)
      os << ", \\\n     'pareto_marks.csv' using (strcol(1) eq 'optimum' && strcol(2) eq " << gnuplot_quote(std::string(to_string(o.objectives[i])))
         << " ? $4 : NaN):5 with points pt " << point_types[i] << " ps 1.3 lc rgb 'gray20' title "
         << gnuplot_quote("optimum " + std::string(to_string(o.objectives[i])));
    os << "\n";
    out.push_back({"pareto_front.gp", "pareto_front.png", os.str()});
  }
  {
    std::ostringstream os;
    os << gnuplot_header(r, "The trade-off along each front, G_max and <G^2> scaled by that front's largest values.",
                         "pareto.csv", "pareto_tradeoff.png", 900, 600);
    os << "set title " << gnuplot_quote(title(r) + ": trade-off per K") << " noenhanced\n"
       << "set xlabel '{/:Italic G}_{max} / its largest on the front'\nset ylabel '<{/:Italic G}^2> / its largest on the front'\n"
       << "set key outside right noenhanced\nset datafile separator ','\n"
       << "set palette defined (0 '#1f3b99', 0.5 '#2ca02c', 1 '#d62728')\nunset colorbox\nplot ";
    for (std::size_t i = 0; i < o.fronts.size(); ++i)
      os << (i ? ", \\\n     " : "") << "'pareto.csv' using ($1 == " << o.fronts[i].harmonics
         << " ? $6 : NaN):7 with linespoints lw 1.5 pt 7 ps 0.5 lc palette frac " << palette(i) << " title "
         << gnuplot_quote("K = " + std::to_string(o.fronts[i].harmonics));
    os << "\n";
    out.push_back({"pareto_tradeoff.gp", "pareto_tradeoff.png", os.str()});
  }
  if (!o.optima.empty() && !o.limits.empty()) {
    std::ostringstream os;
    os << gnuplot_header(r, "Each moment objective's optimum against K: its relative distance to the K -> infinity limit.",
                         "pareto_marks.csv (kind,label,K,...,excess)", "pareto_approach.png", 900, 600);
    os << "set title " << gnuplot_quote(title(r) + ": optima approach their K -> inf limits") << " noenhanced\n"
       << "set xlabel 'harmonics {/:Italic K}'\nset ylabel '|optimum - limit| / |limit|'\nset logscale xy\n"
       << "set key outside right noenhanced\nset datafile separator ','\nplot ";
    for (std::size_t i = 0; i < o.objectives.size(); ++i)
      os << (i ? ", \\\n     " : "") << "'pareto_marks.csv' using (strcol(1) eq 'optimum' && strcol(2) eq "
         << gnuplot_quote(std::string(to_string(o.objectives[i]))) << " && $8 > 0 ? $3 : NaN):8 with linespoints lw 1.5 pt "
         << point_types[i % 4] << " title " << gnuplot_quote(std::string(to_string(o.objectives[i])));
    os << "\n";
    out.push_back({"pareto_approach.gp", "pareto_approach.png", os.str()});
  }
}

std::string pareto_console(const SceneResults& r) {
  const ParetoOutput& o = *r.pareto;
  const ParetoSpec& spec = *r.scene.pareto;
  std::ostringstream os;
  os << "  pareto (" << to_string(spec.options.optimizer.constraints.normalisation) << "): the (G_max, <G^2>) front, "
     << spec.options.points << " points per K\n  " << pad("K", 6) << pad("method", 20) << pad("G_max", 26)
     << pad("<G^2>", 26) << pad("unconverged", 13) << pad("gaps", 6) << "shape\n";
  for (const auto& f : o.fronts) {
    const MomentPair lo = f.points.front().moments, hi = f.points.back().moments;
    os << "  " << pad(std::to_string(f.harmonics), 6) << pad(std::string(to_string(f.method)), 20)
       << pad(text_number(lo.G_max, 8) + " .. " + text_number(hi.G_max, 8), 26)
       << pad(text_number(hi.mean_G2, 8) + " .. " + text_number(lo.mean_G2, 8), 26) << pad(std::to_string(f.not_converged), 13)
       << pad(std::to_string(f.gaps), 6);
    if (f.non_concave.empty()) os << "concave\n";
    else {
      os << "not concave on G_max in";
      for (const auto& [a, b] : f.non_concave) os << " [" << text_number(a, 6) << ", " << text_number(b, 6) << "]";
      os << "\n";
    }
  }
  if (!o.optima.empty()) {
    os << "  optima on the front, against the best exact shape\n  " << pad("objective", 16) << pad("K", 5) << pad("optimum", 14)
       << pad("best shape", 22) << pad("better by", 11) << pad("vs gmax end", 13) << pad("vs g2 end", 13)
       << pad("certificate", 13) << "gap\n";
    for (const auto& p : o.optima) {
      const ParetoMark& shape = best_shape(o, p.objective);
      const double sv = value_of(shape.values, p.objective), v = p.run.result.objective;
      const bool has = !p.run.result.b.empty();
      const bool maximised = p.objective == ObjectiveKind::gmax || p.objective == ObjectiveKind::g2;
      // relative improvement of the optimum over a reference value (> 0: the optimum is better)
      const auto gain = [&](double ref) { return (maximised ? v - ref : ref - v) / std::abs(ref); };
      os << "  " << pad(std::string(to_string(p.objective)), 16) << pad(std::to_string(p.harmonics), 5)
         << pad(has ? text_number(v, 9) : "-", 14) << pad(shape.label + " " + text_number(sv, 7), 22)
         << pad(has ? text_number(100.0 * gain(sv), 3) + " %" : "-", 11)
         << pad(has ? text_number(100.0 * gain(p.at_gmax_end), 3) + " %" : "-", 13)
         << pad(has ? text_number(100.0 * gain(p.at_g2_end), 3) + " %" : "-", 13)
         << pad(std::string(to_string(p.run.certificate.kind())), 13)
         << (p.run.certificate.gap ? text_number(*p.run.certificate.gap, 2) : std::string("-"))
         << (p.run.optimal() ? "" : "  (" + std::string(to_string(p.run.result.summary.termination)) + ")") << "\n";
    }
  }
  for (const auto& l : o.limits)
    os << "  K -> inf: " << pad(l.label, 14) << text_number(value_of(l.values, from_string<ObjectiveKind>(l.label)), 9)
       << " at (G_max, <G^2>) = (" << text_number(l.moments.G_max, 9) << ", " << text_number(l.moments.mean_G2, 9) << ")\n";
  return os.str();
}

}  // namespace quench::app
