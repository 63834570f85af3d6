// gnuplot scripts of [simulate]: displacement histories on a grid, the Poincaré section, and the
// sweep (growth rate vs D_T against averaging's −D/2, long-run spread on the second axis).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/plot_data.hpp"
#include "app/reports.hpp"
#include "quench/core/error.hpp"

namespace quench::app {

namespace {

std::string quote(const std::string& s) { return gnuplot_quote(s); }

std::string header(const SceneResults& r, const std::string& what, const std::string& data, const std::string& image,
                   int width, int height) {
  return gnuplot_header(r, what, data, image, width, height);
}

std::string run_title(const SimRun& run) {
  return run.waveform.empty() ? "undithered, v0 = " + format_number(run.v0, 4)
                              : run_waveform(run) + ", D_T = " + format_number(run.D_T, 4) + ", v0 = " + format_number(run.v0, 4);
}

std::string grid(std::size_t n, int& width, int& height) {
  const std::size_t cols = n <= 1 ? 1 : 2;
  const std::size_t rows = (n + cols - 1) / cols;
  width = cols == 1 ? 900 : 1200;
  height = static_cast<int>(rows <= 1 ? 450 : 300 * rows);
  return std::to_string(rows) + "," + std::to_string(cols);
}

/// "[lo:hi]" around the values, 5 % margin, at least 1e-3 of the scale wide: a converged section
/// shows as a point, not as its rounding noise blown up to the panel.
std::string range_text(double lo, double hi) {
  const double pad = std::max(0.05 * (hi - lo), 1e-3 * std::max(1.0, std::max(std::abs(lo), std::abs(hi))));
  std::ostringstream os;
  os << "[" << csv_number(lo - pad) << ":" << csv_number(hi + pad) << "]";
  return os.str();
}

/// range_text over one coordinate of points ("[*:*]", autoscale, when there are none).
std::string fitted_range(const std::vector<SimPoint>& points, double SimPoint::*member) {
  if (points.empty()) return "[*:*]";
  const auto [lo, hi] = std::minmax_element(points.begin(), points.end(),
                                            [&](const SimPoint& a, const SimPoint& b) { return a.*member < b.*member; });
  return range_text((*lo).*member, (*hi).*member);
}

/// One x scale for every panel of the displacement plot: over all their series points.
std::string common_x_range(const SimulateOutput& out, const std::vector<std::size_t>& runs) {
  std::vector<SimPoint> extremes;  // each run's lowest and highest point (no copy of long series)
  for (std::size_t i : runs) {
    const auto& s = out.runs[i].series;
    if (s.empty()) continue;
    const auto [lo, hi] = std::minmax_element(s.begin(), s.end(), [](const SimPoint& a, const SimPoint& b) { return a.x < b.x; });
    extremes.push_back(*lo);
    extremes.push_back(*hi);
  }
  return fitted_range(extremes, &SimPoint::x);
}

PlotScript history_script(const SceneResults& r, const std::vector<std::size_t>& runs) {
  int w = 0, h = 0;
  const std::string layout = grid(runs.size(), w, h);
  const std::string data = series_plot_file(r);
  std::ostringstream os;
  os << header(r, "Displacement history x(t), one panel per run (as the paper's Fig. 10/11 top rows), all on one x scale" +
                      std::string(data == "time_series.csv" ? "." : "; reads a min/max decimation of time_series.csv."),
               data + " (run,v0,waveform,D_T,t,x,v)", "displacement.png", w, h);
  os << "set xlabel '{/:Italic t} (units of 1/{/Symbol w}_0)'\nset ylabel '{/:Italic x}'\nunset key\n"
     << "set yrange " << common_x_range(*r.simulate, runs) << "\nset autoscale xfix\n"
     << "set multiplot layout " << layout << " title "
     << quote((r.scene.title.empty() ? r.scene.name : r.scene.title) + " (one x scale for all panels)") << " noenhanced\n";
  for (std::size_t i : runs) {
    os << "set title " << quote(run_title(r.simulate->runs[i])) << " noenhanced\n"
       << "plot " << quote(data) << " using 5:($1 == " << i << " ? $6 : NaN) with lines lw 1 lc 1\n";
  }
  os << "unset multiplot\n";
  return {"displacement.gp", "displacement.png", os.str()};
}

PlotScript poincare_script(const SceneResults& r, const std::vector<std::size_t>& runs) {
  int w = 0, h = 0;
  const std::string layout = grid(runs.size(), w, h);
  const SimulateSpec& spec = *r.scene.simulate;
  const double from = poincare_plot_from(spec);
  const double R_T = spec.tangential ? spec.tangential->R_T : 10.0;
  const std::string data = poincare_plot_file(r);
  std::ostringstream os;
  os << header(r, "Poincare section R_T t = 2 pi n: x_n vs x'_n, one panel per run (a point: steady; a closed orbit: "
                  "oscillation), the transient skipped: only t >= " + format_number(from, 6) +
                  ", the tail the long-run verdict judges.",
               data + " (run,v0,waveform,D_T,t,x,v)", "poincare.png", w, h);
  os << "set xlabel '{/:Italic x}_n'\nset ylabel \"{/:Italic x}'_n\"\nunset key\n"
     << "set multiplot layout " << layout << " title "
     << quote((r.scene.title.empty() ? r.scene.name : r.scene.title) + ": section t = 2 pi n / R_T (R_T = " +
              format_number(R_T, 6) + "), t >= " + format_number(from, 6) + " (transient skipped)")
     << " noenhanced\n";
  for (std::size_t i : runs) {
    const std::string sel = "($1 == " + std::to_string(i) + " && $5 >= " + csv_number(from) + ")";
    const auto tail = tail_points(r.simulate->runs[i].poincare, from, r.simulate->runs[i].poincare.size());
    os << "set title " << quote(run_title(r.simulate->runs[i])) << " noenhanced\n"
       << "set xrange " << fitted_range(tail, &SimPoint::x) << "\nset yrange " << fitted_range(tail, &SimPoint::y) << "\n"
       << "plot " << quote(data) << " using (" << sel << " ? $6 : NaN):(" << sel << " ? $7 : NaN) with points pt 7 ps 0.3 lc 2\n";
  }
  os << "unset multiplot\n";
  return {"poincare.gp", "poincare.png", os.str()};
}

PlotScript simulate_sweep_script(const SceneResults& r) {
  const SimulateOutput& out = *r.simulate;
  std::ostringstream os;
  os << header(r, "D_T sweep: growth rate of steady sliding (simulation) against averaging's -D/2; long-run Poincare "
                  "spread from the initial condition on the right axis (log).",
               "sweep.csv (v0,waveform,D_T,a_T,rate,rate_uncertainty,averaging_rate,long_run_state,oscillating,long_run_spread,run,sticks_per_period)",
               "sweep.png", 1000, 600);
  os << "set title " << quote(r.scene.title.empty() ? r.scene.name : r.scene.title) << " noenhanced\n"
     << "set xlabel 'tangential dither amplitude D_T'\nset ylabel 'growth rate'\n"
     << "set y2label 'long-run Poincare spread'\nset logscale y2\nset y2tics\nset ytics nomirror\n"
     << "set key outside bottom center horizontal noenhanced\n"
     << "set xzeroaxis lt -1\n"
     << "plot ";
  int lt = 1;
  bool first = true;
  for (const auto& sw : out.sweeps) {
    const std::string sel = "(strcol(2) eq " + quote(sw.waveform) + " && abs($1 - " + csv_number(sw.v0) + ") < 1e-12)";
    const std::string tag = sw.waveform + (out.sweeps.size() > 1 ? ", v0 = " + format_number(sw.v0, 4) : "");
    if (!first) os << ", \\\n     ";
    first = false;
    os << "'sweep.csv' using 3:(" << sel << " ? $5 : NaN) with linespoints pt 7 ps 0.6 lw 1.5 lc " << lt
       << " title " << quote("simulated rate, " + tag) << ", \\\n     "
       << "'sweep.csv' using 3:(" << sel << " ? $7 : NaN) with lines dt 2 lw 1.5 lc " << lt
       << " title " << quote("averaging -D/2, " + tag) << ", \\\n     "
       << "'sweep.csv' using 3:(" << sel << " && $10 > 0 ? $10 : NaN) axes x1y2 with points pt 6 ps 0.8 lc " << lt + 1
       << " title " << quote("Poincare spread, " + tag);
    lt += 2;
  }
  os << "\n";
  return {"sweep.gp", "sweep.png", os.str()};
}

}  // namespace

void simulate_plot_scripts(const SceneResults& r, std::vector<PlotScript>& scripts) {
  const SimOutputsSpec& o = r.scene.simulate->outputs;
  if (o.series) {
    const auto runs = simulate_panel_runs(*r.simulate, true, false);
    if (!runs.empty()) scripts.push_back(history_script(r, runs));
  }
  if (o.poincare) {
    const auto runs = simulate_panel_runs(*r.simulate, false, true);
    if (!runs.empty()) scripts.push_back(poincare_script(r, runs));
  }
  if (!r.simulate->sweeps.empty()) scripts.push_back(simulate_sweep_script(r));
  floquet_plot_scripts(r, scripts);
}

}  // namespace quench::app
