// What [finite_rt] writes: result.json's designs, finite_rt.csv, finite_rt_waveforms.csv, the two
// plots and the console table.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>
#include <tuple>

#include "app/csv_builder.hpp"
#include "app/output_detail.hpp"
#include "app/sections/finite_rt.hpp"

namespace quench::app {

namespace {

using nlohmann::json;
using studies::FiniteRtCandidate;
using studies::FiniteRtDesign;

json optional_number(const std::optional<double>& x) { return x ? json_number(*x) : json(nullptr); }

json candidate_json(const FiniteRtCandidate& c) {
  json j{{"name", c.name},
         {"objective", json_number(c.objective)},
         {"averaging_objective", json_number(c.averaging_objective)},
         {"v0", json_number(c.v0)},
         {"stable_at_top", c.stable_at_top},
         // orbit searches Newton lost in the deciding picture (counted unstable): > 0 means the
         // value may be an overstatement, never an understatement
         {"orbits_unfound", c.orbits_unfound},
         {"verified", c.verified()}};
  // The checks in brief (results/ is small): the orbit's max |λ| and the run's verdict.
  if (c.floquet_above)
    j["radius_above"] = c.floquet_above->converged() ? json_number(c.floquet_above->spectral_radius) : json(nullptr);
  if (c.verdict_above) j["verdict_above"] = std::string(to_string(c.verdict_above->state));
  // Coefficients for averaging's optimum (the design's own are its "b"; the shapes are exact).
  if (c.name == "averaging_optimum") j["b"] = json_numbers(c.b);
  return j;
}

json design_json(Normalisation n, const FiniteRtDesign& d) {
  const OptimizerSummary& s = d.optimum.summary;
  json candidates = json::array();
  for (const FiniteRtCandidate& c : d.candidates) candidates.push_back(candidate_json(c));
  return {{"normalisation", std::string(to_string(n))},
          {"R_T", json_number(d.R_T)},
          {"K", d.harmonics},
          {"accuracy", {{"edge", json_number(d.accuracy.edge)}, {"grid_spacing", json_number(d.accuracy.grid_spacing)},
                        {"integrator_rel_tol", json_number(d.accuracy.integrator_rel_tol)}}},
          {"optimal", d.optimal()},
          {"objective", json_number(d.optimum.objective)},
          {"b", json_numbers(d.optimum.b)},
          {"summary", {{"termination", std::string(to_string(s.termination))}, {"message", s.message},
                       {"evaluations", s.evaluations}}},
          {"evidence", {{"starts", d.starts}, {"starts_converged", d.starts_converged},
                        {"best_start", optional_number(d.best_start)}, {"worst_start", optional_number(d.worst_start)}}},
          // counts only: the wall times are in timings.json
          {"work", {{"evaluations", d.work.evaluations}, {"gradients", d.work.gradients},
                    {"orbit_solves", d.work.orbit_solves}, {"gradient_failures", d.work.gradient_failures},
                    {"unstable_at_top", d.work.unstable_at_top}}},
          {"candidates", candidates}};
}

const FiniteRtCandidate* find_candidate(const FiniteRtDesign& d, const std::string& name) {
  for (const FiniteRtCandidate& c : d.candidates)
    if (c.name == name) return &c;
  return nullptr;
}

const char* const candidate_names[] = {"optimum", "averaging_optimum", "square", "sine", "triangle"};
/// Line style per candidate: the optimum bold, averaging's optimum dashed over it.
const char* const candidate_styles[] = {"lw 3 pt 7 lc rgb 'black'", "lw 2 dt 4 pt 6 lc rgb '#1f77b4'",
                                        "lw 2 pt 5 lc rgb '#d62728'", "lw 2 pt 9 lc rgb '#2ca02c'",
                                        "lw 2 pt 11 lc rgb '#9467bd'"};

/// The R_T whose optimal waveforms are drawn: the smallest, the middle one and the largest.
std::vector<double> shown_R_T(const FiniteRtOutput& out) {
  std::set<double> all;
  for (const FiniteRtRow& r : out) all.insert(r.design.R_T);
  const std::vector<double> v(all.begin(), all.end());
  if (v.size() <= 3) return v;
  return {v.front(), v[v.size() / 2], v.back()};
}

int largest_K(const FiniteRtOutput& out) {
  int K = 0;
  for (const FiniteRtRow& r : out) K = std::max(K, r.design.harmonics);
  return K;
}

}  // namespace

json finite_rt_json(const FiniteRtOutput& out) {
  json designs = json::array();
  for (const FiniteRtRow& r : out) designs.push_back(design_json(r.normalisation, r.design));
  return {{"units", "objectives in a_T = D_T/R_T; averaging_objective: the same waveform scored by averaging (R_T -> inf)"},
          {"accuracy", "per design, in a_T: the deciding edge is bisected to `edge`, from orbits integrated at "
                       "`integrator_rel_tol`; an unstable set narrower than `grid_spacing` can be missed"},
          {"designs", designs}};
}

void finite_rt_csv(const FiniteRtOutput& out, const SceneResults& r, std::vector<OutputFile>& files) {
  Csv csv("normalisation,R_T,K,candidate,objective,averaging_objective,v0,stable_at_top,verified,optimal", data_digits(r.scene));
  // Grouped by normalisation, candidate and K, ascending R_T within: each curve of the plot is one
  // run of consecutive rows, which gnuplot joins.
  std::vector<const FiniteRtRow*> rows;
  for (const FiniteRtRow& row : out) rows.push_back(&row);
  std::stable_sort(rows.begin(), rows.end(), [](const FiniteRtRow* a, const FiniteRtRow* b) {
    return std::tuple(a->normalisation, a->design.harmonics, a->design.R_T) <
           std::tuple(b->normalisation, b->design.harmonics, b->design.R_T);
  });
  for (Normalisation n : {Normalisation::unit_peak, Normalisation::unit_rms})
    for (const char* name : candidate_names)
      for (const FiniteRtRow* row : rows) {
        const FiniteRtCandidate* c = row->normalisation == n ? find_candidate(row->design, name) : nullptr;
        if (!c) continue;
        csv.field(std::string(to_string(n))).num(row->design.R_T).integer(row->design.harmonics).field(c->name);
        csv.num(c->objective).num(c->averaging_objective).num(c->v0).integer(c->stable_at_top).integer(c->verified());
        csv.integer(row->design.optimal());
        csv.end();
      }
  files.push_back({"finite_rt.csv", csv.take()});
  if (!finite_rt_spec(r).waveforms) return;
  // One period of the optimum at the largest K at the smallest, a middle and the largest R_T, and
  // of averaging's optimum once per normalisation (it does not depend on R_T; written under the
  // largest R_T): 49 samples, enough for 8 harmonics on the plot.
  Csv wave("normalisation,R_T,candidate,t,g", data_digits(r.scene));
  const int K = largest_K(out);
  const std::vector<double> shown = shown_R_T(out);
  const auto samples = [&](const FiniteRtRow& row, const FiniteRtCandidate& c) {
    const Waveform w = Waveform::fourier(c.b);
    for (int i = 0; i <= 48; ++i) {
      const double t = 2 * std::numbers::pi * i / 48.0;
      wave.field(std::string(to_string(row.normalisation))).num(row.design.R_T).field(c.name).num(t).num(w.g(t));
      wave.end();
    }
  };
  for (const FiniteRtRow& row : out) {
    const bool shows = std::find(shown.begin(), shown.end(), row.design.R_T) != shown.end();
    if (const FiniteRtCandidate* c = find_candidate(row.design, "optimum"); shows && row.design.harmonics == K && c && !c->b.empty())
      samples(row, *c);
  }
  for (Normalisation n : {Normalisation::unit_peak, Normalisation::unit_rms}) {
    const FiniteRtRow* last = nullptr;
    for (const FiniteRtRow& row : out)
      if (row.normalisation == n && row.design.harmonics == K && (!last || row.design.R_T > last->design.R_T)) last = &row;
    if (const FiniteRtCandidate* c = last ? find_candidate(last->design, "averaging_optimum") : nullptr; c && !c->b.empty())
      samples(*last, *c);
  }
  files.push_back({"finite_rt_waveforms.csv", wave.take()});
}

void finite_rt_plots(const FiniteRtOutput& out, const SceneResults& r, std::vector<PlotScript>& scripts) {
  if (out.empty()) return;
  const int K = largest_K(out);
  std::set<std::string> norms;
  for (const FiniteRtRow& row : out) norms.insert(std::string(to_string(row.normalisation)));
  std::ostringstream os;
  os << gnuplot_header(r, "The finite-R_T objective against R_T at K = " + std::to_string(K) +
                              " for the optimum, averaging's optimum and the three shapes (dashed: averaging's value).",
                       "finite_rt.csv", "finite_rt.png", 1000, 420 * static_cast<int>(norms.size()))
     << "set datafile separator ','\nset logscale x\nset xlabel 'R_T'\nset ylabel 'objective (a_T)'\n"
     << "set key outside right noenhanced\nset multiplot layout " << norms.size() << ",1\n";
  for (const std::string& n : norms) {
    os << "set title " << gnuplot_quote(n + ", K = " + std::to_string(K)) << " noenhanced\nplot ";
    for (std::size_t i = 0; i < std::size(candidate_names); ++i) {
      const std::string filter =
          "(strcol(1) eq '" + n + "' && strcol(4) eq '" + candidate_names[i] + "' && $3 == " + std::to_string(K) + ")";
      os << (i == 0 ? "" : ", \\\n     ") << "'finite_rt.csv' every ::1 using 2:(" << filter << " ? $5 : NaN) with linespoints "
         << candidate_styles[i] << " title '" << candidate_names[i] << "', \\\n     'finite_rt.csv' every ::1 using 2:("
         << filter << " ? $6 : NaN) with lines dt 2 lc rgb 'gray' notitle";
    }
    os << "\n";
  }
  os << "unset multiplot\n";
  scripts.push_back({"finite_rt.gp", "finite_rt.png", os.str()});
  if (!finite_rt_spec(r).waveforms) return;
  std::ostringstream ws;
  ws << gnuplot_header(r, "The optimal waveforms at K = " + std::to_string(K) +
                              " over one period at each R_T (solid), beside averaging's optimum (black, dashed).",
                       "finite_rt_waveforms.csv", "finite_rt_waveforms.png", 1000, 420 * static_cast<int>(norms.size()))
     << "set datafile separator ','\nset xlabel 'phase R_T t'\nset ylabel 'g'\nset key outside right noenhanced\n"
     << "set multiplot layout " << norms.size() << ",1\n";
  const std::vector<double> rts = shown_R_T(out);
  for (const std::string& n : norms) {
    ws << "set title " << gnuplot_quote(n) << " noenhanced\nplot ";
    bool first = true;
    for (double R : rts) {
      const std::string filter = "(strcol(1) eq '" + n + "' && strcol(3) eq 'optimum' && abs($2 - " + scene_number(R) +
                                 ") < 1e-9)";
      ws << (first ? "" : ", \\\n     ") << "'finite_rt_waveforms.csv' every ::1 using 4:(" << filter
         << " ? $5 : NaN) with lines lw 2 title 'R_T = " << scene_number(R) << "'";
      first = false;
    }
    ws << ", \\\n     'finite_rt_waveforms.csv' every ::1 using 4:((strcol(1) eq '" << n << "' && strcol(3) eq "
       << "'averaging_optimum' && abs($2 - " << scene_number(rts.back()) << ") < 1e-9) ? $5 : NaN) with lines dt 2 lw 2 "
       << "lc 'black' title 'averaging optimum'\n";
  }
  ws << "unset multiplot\n";
  scripts.push_back({"finite_rt_waveforms.gp", "finite_rt_waveforms.png", ws.str()});
}

std::string finite_rt_console(const FiniteRtOutput& out) {
  std::ostringstream os;
  os << "\nfinite-R_T design (objectives in a_T = D_T/R_T; in brackets: by averaging)\n";
  for (const FiniteRtRow& row : out) {
    const FiniteRtDesign& d = row.design;
    os << "  " << pad(std::string(to_string(row.normalisation)), 10) << " R_T = " << pad(text_number(d.R_T, 4), 6)
       << " K = " << pad(std::to_string(d.harmonics), 3)
       << (d.optimal() ? "" : " NOT optimal (" + std::string(to_string(d.optimum.summary.termination)) + ")");
    for (const FiniteRtCandidate& c : d.candidates)
      os << "  " << c.name << " " << text_number(c.objective, 6) << " [" << text_number(c.averaging_objective, 6) << "]"
         << (c.floquet_above ? (c.verified() ? "" : " (NOT confirmed)") : "");
    os << "\n";
  }
  return os.str();
}

}  // namespace quench::app
