// Reports of the convergence study ([verify] and [optimize.verify]): result.json pieces, the CSV,
// the log-log gnuplot script of |simulated − averaging| against R_T, and console lines. One set of
// writers for both sections; they differ only in file names and headings.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "app/csv_builder.hpp"
#include "app/incomplete.hpp"
#include "app/reports.hpp"
#include "quench/core/error.hpp"

namespace quench::app {

using nlohmann::json;

namespace {


std::string end_name(const ConvergenceEnd& e) {
  return std::string(e.upper ? "upper" : "lower") + " end of interval " + std::to_string(e.interval + 1);
}

}  // namespace

json convergence_inputs_json(const ConvergenceSpec& spec, bool top_level) {
  json j{{"v0", json_numbers(spec.v0)},
         {"R_T", json_numbers(spec.R_T)},
         {"a_T_range", json::array({json_number(spec.a_T_range[0]), json_number(spec.a_T_range[1])})},
         {"scan_points", spec.scan_points},
         {"a_T_tol", json_number(spec.a_T_tol)},
         {"perturbation", json_number(spec.growth.perturbation)},
         {"duration", json_number(spec.growth.duration)},
         {"skip", json_number(spec.growth.skip)},
         {"integrator", integrator_json(spec.growth.integrator)}};
  if (top_level) {
    json w = json::array();
    for (const auto& l : spec.waveforms) w.push_back(l);
    j["waveform"] = w;
  } else {
    j["references"] = spec.references;
  }
  return j;
}

json convergence_json(const ConvergenceOutput& out, const std::string& csv_name) {
  json points = json::array();
  for (const auto& p : out.points) {
    json match = json::array();
    for (int m : p.match) match.push_back(m < 0 ? json(nullptr) : json(m + 1));
    points.push_back({{"waveform", p.waveform},
                      {"v0", json_number(p.v0)},
                      {"R_T", json_number(p.R_T)},
                      {"simulated_unstable_a_T", json_intervals(p.simulated)},
                      {"simulated_end_uncertainty", json_intervals(p.uncertainty)},
                      {"averaging_unstable_a_T", json_intervals(p.averaging)},
                      {"simulated_interval_of_each_averaging_interval", match},
                      {"stopped_a_T", json_numbers(p.stopped_a_T)}});
  }
  json ends = json::array();
  for (const auto& e : out.ends) {
    json end{{"waveform", e.waveform},
             {"v0", json_number(e.v0)},
             {"interval", e.interval + 1},
             {"end", e.upper ? "upper" : "lower"},
             {"averaging", json_number(e.averaging)},
             {"R_T", json_numbers(e.R_T)},
             {"simulated", json_numbers(e.simulated)},
             {"error", json_numbers(e.error)},
             {"uncertainty", json_numbers(e.uncertainty)},
             {"order", e.order.value ? json_number(*e.order.value) : json(nullptr)}};
    if (!e.order.value) end["order_reason"] = e.order.reason;
    ends.push_back(end);
  }
  return {{"points", points},
          {"ends", ends},
          {"resolution", json_number(out.resolution)},
          {"error", "simulated - averaging, per interval end (intervals numbered from 1, lowest first)"},
          {"uncertainty", "of a simulated end: growth-rate uncertainty there / slope of averaging's -D/2 in a_T "
                          "(null: fit invalid, D not smooth, or a range edge)"},
          {"files", json::array({csv_name})}};
}

OutputFile convergence_csv(const ConvergenceOutput& out, const std::string& csv_name) {
  Csv c("waveform,v0,R_T,interval,sim_lo,sim_hi,avg_lo,avg_hi,error_lo,error_hi,sim_lo_uncertainty,sim_hi_uncertainty");
  const double none = std::nan("");  // an empty field
  for (const auto& p : out.points) {
    const auto row = [&](const std::string& interval, int sim_index, const Interval* avg) {
      const Interval* sim = sim_index >= 0 ? &p.simulated[static_cast<std::size_t>(sim_index)] : nullptr;
      const Interval* u = sim_index >= 0 ? &p.uncertainty[static_cast<std::size_t>(sim_index)] : nullptr;
      c.field(p.waveform).num(p.v0).num(p.R_T).field(interval);
      c.num(sim ? sim->lo : none).num(sim ? sim->hi : none).num(avg ? avg->lo : none).num(avg ? avg->hi : none);
      c.num(sim && avg ? sim->lo - avg->lo : none).num(sim && avg ? sim->hi - avg->hi : none);
      c.num(u ? u->lo : none).num(u ? u->hi : none).end();  // each search's time: timings.json
    };
    std::set<int> matched;
    for (std::size_t i = 0; i < p.averaging.size(); ++i) {
      if (p.match[i] >= 0) matched.insert(p.match[i]);
      row(std::to_string(i + 1), p.match[i], &p.averaging[i]);
    }
    for (std::size_t j = 0; j < p.simulated.size(); ++j)
      if (matched.count(static_cast<int>(j)) == 0) row("", static_cast<int>(j), nullptr);
    if (p.averaging.empty() && p.simulated.empty()) row("", -1, nullptr);
  }
  return {csv_name, c.take()};
}

void convergence_plot(const SceneResults& r, const ConvergenceOutput& out, const std::string& stem, const std::string& title,
                      std::vector<PlotScript>& scripts) {
  const auto has_error = [](const ConvergenceEnd& e) {
    return std::any_of(e.error.begin(), e.error.end(), [](double x) { return x != 0.0; });
  };
  std::vector<const ConvergenceEnd*> ends;
  for (const auto& e : out.ends)
    if (has_error(e)) ends.push_back(&e);
  if (ends.empty()) return;
  std::set<double> speeds, R_T;
  for (const auto* e : ends) {
    speeds.insert(e->v0);
    R_T.insert(e->R_T.begin(), e->R_T.end());
  }
  std::string tics;
  for (double R : R_T) tics += (tics.empty() ? "" : ", ") + csv_number(R);
  // The slope −2 reference goes through the geometric mean of |error| R_T² of the lower ends (of
  // the upper ends when there are none), read from the CSV.
  const bool lower = std::any_of(ends.begin(), ends.end(), [](const ConvergenceEnd* e) { return !e->upper; });
  const std::string anchor = lower ? "9" : "10";
  const std::string csv = stem + ".csv";
  std::ostringstream os;
  const std::string scene_title = r.scene.title.empty() ? r.scene.name : r.scene.title;
  os << gnuplot_header(r, "Convergence of the simulated stability boundary in a_T to averaging's as R_T grows: |simulated - "
                          "averaging| per interval end against R_T (log-log), error bars from the growth-rate fit, and a "
                          "reference slope -2 (error ~ 1/R_T^2).",
                       csv + " (waveform,v0,R_T,interval,sim_lo,sim_hi,avg_lo,avg_hi,error_lo,error_hi,sim_lo_uncertainty,"
                             "sim_hi_uncertainty; the seconds column goes to timings.json)",
                       stem + ".png", 900, 600);
  os << "set title " << gnuplot_quote(title.empty() ? scene_title : scene_title + ": " + title) << " noenhanced\n"
     << "set xlabel 'dither frequency ratio R_T'\nset ylabel '|simulated - averaging| boundary in a_T'\n"
     << "set logscale xy\nset format y '10^{%L}'\nset key top right noenhanced box opaque\n"
     << "set xrange [" << csv_number(*R_T.begin() / 1.25) << ":" << csv_number(*R_T.rbegin() * 1.25) << "]\n"
     << "set xtics (" << tics << ")\n"
     << "stats " << gnuplot_quote(csv) << " using ($" << anchor << " != 0 ? log(abs($" << anchor << ")) + 2*log($3) : NaN) nooutput\n"
     << "C = exp(STATS_mean)\n"
     << "plot ";
  int lt = 1;
  for (const auto* e : ends) {
    const std::string sel = "(strcol(1) eq " + gnuplot_quote(e->waveform) + " && abs($2 - " + csv_number(e->v0) +
                            ") < 1e-12 && $4 == " + std::to_string(e->interval + 1) + ")";
    const std::string column = e->upper ? "10" : "9", bar = e->upper ? "12" : "11";
    std::string label = e->waveform + (speeds.size() > 1 ? ", v0 = " + format_number(e->v0, 4) : "") + ", " +
                        (e->upper ? "upper" : "lower") + " end a_T = " + format_number(e->averaging, 6);
    const std::string y = "(" + sel + " && $" + column + " != 0 ? abs($" + column + ") : NaN)";
    // every point on the line; error bars where the fit gives an uncertainty
    os << gnuplot_quote(csv) << " using 3:" << y << " with linespoints lw 1.5 pt " << (e->upper ? 6 : 7) << " lc " << lt
       << " title " << gnuplot_quote(label) << ", \\\n     " << gnuplot_quote(csv) << " using 3:" << y << ":" << bar
       << " with yerrorbars pt " << (e->upper ? 6 : 7) << " lc " << lt << " notitle, \\\n     ";
    ++lt;
  }
  os << "C*x**-2 with lines dt 2 lw 1 lc rgb 'gray30' title 'slope -2'\n";
  scripts.push_back({stem + ".gp", stem + ".png", os.str()});
}

std::string convergence_console(const ConvergenceOutput& out, const std::string& heading) {
  std::ostringstream os;
  os << "\n" << heading << " (simulated: growth rate of perturbed steady sliding > 0, bisected to "
     << text_number(out.resolution, 3) << " in a_T; averaging: D < 0)\n";
  std::size_t lw = 10;
  for (const auto& p : out.points) lw = std::max(lw, p.waveform.size() + 2);
  os << "  " << pad("waveform", lw) << pad("v0", 7) << pad("R_T", 7) << pad("simulated unstable a_T", 34)
     << pad("averaging unstable a_T", 34) << "time\n";
  for (const auto& p : out.points) {
    // growth-rate runs that stopped early count as "not unstable": the set is undecided there
    const std::string simulated = p.stopped_a_T.empty() ? intervals_text(p.simulated, 6) : "undecided";
    os << "  " << pad(p.waveform, lw) << pad(text_number(p.v0, 4), 7) << pad(text_number(p.R_T, 4), 7) << pad(simulated, 34)
       << pad(intervals_text(p.averaging, 6), 34) << text_number(p.seconds, 2) << " s";
    if (!p.stopped_a_T.empty())
      os << "  (" << p.stopped_a_T.size() << " growth-rate runs stopped early, at a_T = " << value_list_text(p.stopped_a_T)
         << "; found " << intervals_text(p.simulated, 6) << ")";
    os << "\n";
  }
  if (out.ends.empty()) return os.str();
  std::set<double> all_R;
  for (const auto& e : out.ends) all_R.insert(e.R_T.begin(), e.R_T.end());
  os << "\n  simulated - averaging per interval end (+- the growth-rate fit's resolution), against R_T; order = slope of "
        "log|error| vs log R_T\n  "
     << pad("waveform", lw) << pad("v0", 7) << pad("end", 28) << pad("averaging", 11);
  for (double R : all_R) os << pad("R_T = " + text_number(R, 4), 20);
  os << "order\n";
  for (const auto& e : out.ends) {
    os << "  " << pad(e.waveform, lw) << pad(text_number(e.v0, 4), 7) << pad(end_name(e), 28) << pad(text_number(e.averaging, 6), 11);
    for (double R : all_R) {
      const auto it = std::find(e.R_T.begin(), e.R_T.end(), R);
      std::string cell = "-";
      if (it != e.R_T.end()) {
        const auto k = static_cast<std::size_t>(it - e.R_T.begin());
        cell = text_number(e.error[k], 3) + (std::isfinite(e.uncertainty[k]) ? " +- " + text_number(e.uncertainty[k], 1) : "");
      }
      os << pad(cell, 20);
    }
    os << (e.order.value ? text_number(*e.order.value, 3) : "-") << "\n";
  }
  return os.str();
}

/// `section` is "verify" or "optimize.verify".
void convergence_incomplete(const ConvergenceOutput& out, const std::string& section, Notices& notices) {
  std::size_t points = 0, probes = 0;
  std::vector<double> R_T;
  for (const auto& p : out.points)
    if (!p.stopped_a_T.empty()) {
      ++points;
      probes += p.stopped_a_T.size();
      R_T.push_back(p.R_T);
    }
  if (points == 0) return;
  std::sort(R_T.begin(), R_T.end());
  R_T.erase(std::unique(R_T.begin(), R_T.end()), R_T.end());
  notices.mark_incomplete(section + ".integrator",
                          std::to_string(probes) + " growth-rate runs stopped before their duration in " + std::to_string(points) +
                              " of " + std::to_string(out.points.size()) + " searches (R_T = " + value_list_text(R_T) +
                              "): their simulated unstable a_T sets, and the errors and orders built on them, are undecided");
}

}  // namespace quench::app
