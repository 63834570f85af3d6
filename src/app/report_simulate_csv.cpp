// CSV files of [simulate]: runs.csv (one row per run), time_series.csv, poincare.csv,
// envelope.csv (requested outputs only) and sweep.csv (D_T sweeps).
#include <algorithm>
#include <cmath>

#include "app/csv_builder.hpp"
#include "app/output_detail.hpp"
#include "app/plot_data.hpp"
#include "app/reports.hpp"
#include "quench/core/error.hpp"

namespace quench::app {

namespace {


std::string maybe_field(const std::optional<MaybeValue>& m) {
  return m && m->value ? csv_number(*m->value) : std::string();
}
std::string opt(const std::optional<double>& x) { return x ? csv_number(*x) : std::string(); }

void run_prefix(Csv& c, std::size_t i, const SimRun& r) {
  c.integer(static_cast<long long>(i)).num(r.v0).field(run_waveform(r)).num(r.D_T);
}

/// One file of points, all runs or `panels` only; `reduce` maps a run's points to those written.
template <class Reduce>
void points_file(const SimulateOutput& out, const std::vector<std::size_t>& panels, std::vector<SimPoint> SimRun::*member,
                 const std::string& name, const std::string& columns, bool with_y, int digits, Reduce reduce,
                 std::vector<OutputFile>& files) {
  Csv c("run,v0,waveform,D_T," + columns, digits);
  for (std::size_t i = 0; i < out.runs.size(); ++i) {
    if (!panels.empty() && std::find(panels.begin(), panels.end(), i) == panels.end()) continue;
    for (const auto& p : reduce(out.runs[i].*member)) {
      run_prefix(c, i, out.runs[i]);
      c.num(p.t).num(p.x);
      if (with_y) c.num(p.y);
      c.end();
    }
  }
  files.push_back({name, c.take()});
}

}  // namespace

void simulate_csv_files(const SceneResults& r, std::vector<OutputFile>& files) {
  const SimOutputsSpec& o = r.scene.simulate->outputs;
  const SimulateOutput& out = *r.simulate;
  Csv runs("run,v0,waveform,D_T,a_T,status,steps,rejected,stick_events,unstick_events,reversal_events,stick_time,"
           "stick_fraction,frequency,frequency_unstick,dither_power,E0,E1,W_damping,W_friction,W_dither,energy_residual,"
           "energy_scale,rate,rate_uncertainty,averaging_rate,averaging_D,long_run_state,long_run_spread,long_run_threshold,"
           "sticks_per_period");  // each run's time: timings.json
  for (std::size_t i = 0; i < out.runs.size(); ++i) {
    const SimRun& run = out.runs[i];
    const SimulationSummary& s = run.summary;
    run_prefix(runs, i, run);
    runs.num(run.a_T).field(std::string(to_string(s.termination))).integer(s.steps).integer(s.rejected);
    runs.integer(s.stick_events).integer(s.unstick_events).integer(s.reversal_events).num(s.stick_time);
    runs.field(opt(run.stick_fraction)).field(maybe_field(run.frequency)).field(maybe_field(run.frequency_unstick));
    runs.field(opt(run.dither_power));
    if (o.energy) {
      const EnergyBalance& e = s.energy.value();
      runs.num(e.E0).num(e.E1).num(e.damping).num(e.friction).num(e.dither).num(e.residual()).num(e.scale());
    } else {
      for (int k = 0; k < 7; ++k) runs.field("");
    }
    if (run.verdict) {
      const SimVerdict& v = *run.verdict;
      runs.field(v.growth.fitted() ? csv_number(v.growth.rate) : "").field(v.growth.fitted() ? csv_number(v.growth.uncertainty) : "");
      runs.num(v.averaging_rate).num(v.averaging_D).field(std::string(to_string(v.long_run.state)));
      runs.num(v.long_run.spread).num(v.long_run.threshold).num(v.long_run.sticks_per_period);
    } else {
      for (int k = 0; k < 8; ++k) runs.field("");
    }
    runs.end();
  }
  files.push_back({"runs.csv", runs.take()});
  // time_series.csv, not series.csv: [table] already writes series.csv (band-limited square series).
  // Reduced by default (output_detail.hpp): the series of the runs drawn as panels, min/max
  // decimated (extremes kept); the Poincare tail the plot and the long-run verdict use.
  const int digits = data_digits(r.scene);
  const bool full = r.scene.full_data;
  const auto all = [](const std::vector<SimPoint>& p) { return p; };
  const auto series = [](const std::vector<SimPoint>& p) { return decimate_min_max(p, series_rows_per_run); };
  const double from = poincare_plot_from(*r.scene.simulate);
  const auto tail = [from](const std::vector<SimPoint>& p) { return tail_points(p, from, plot_points_per_run); };
  const std::vector<std::size_t> every, panels = full ? every : simulate_panel_runs(out, true, false);
  if (o.series) {
    if (full) points_file(out, every, &SimRun::series, "time_series.csv", "t,x,v", true, 0, all, files);
    else points_file(out, panels, &SimRun::series, "time_series.csv", "t,x,v", true, digits, series, files);
  }
  if (o.poincare) {
    if (full) points_file(out, every, &SimRun::poincare, "poincare.csv", "t,x,v", true, 0, all, files);
    else points_file(out, every, &SimRun::poincare, "poincare.csv", "t,x,v", true, digits, tail, files);
  }
  if (o.envelope) points_file(out, every, &SimRun::envelope, "envelope.csv", "t,x_mean", false, digits, all, files);
  if (!out.sweeps.empty()) {
    Csv c("v0,waveform,D_T,a_T,rate,rate_uncertainty,averaging_rate,long_run_state,oscillating,long_run_spread,run,"
          "sticks_per_period");
    for (const auto& sw : out.sweeps)
      for (std::size_t i : sw.runs) {
        const SimRun& run = out.runs[i];
        const SimVerdict& v = *run.verdict;
        c.num(sw.v0).field(sw.waveform).num(run.D_T).num(run.a_T);
        c.field(v.growth.fitted() ? csv_number(v.growth.rate) : "").field(v.growth.fitted() ? csv_number(v.growth.uncertainty) : "");
        c.num(v.averaging_rate).field(std::string(to_string(v.long_run.state)));
        // undecided (e.g. stopped early) is neither oscillating nor not: empty
        if (v.long_run.state == LongRunState::undecided) c.field("");
        else c.integer(oscillating(v.long_run.state) ? 1 : 0);
        c.num(v.long_run.spread).integer(static_cast<long long>(i));
        c.num(v.long_run.sticks_per_period).end();
      }
    files.push_back({"sweep.csv", c.take()});
  }
  simulate_plot_data_files(r, files);
  floquet_csv_files(r, files);
}

}  // namespace quench::app
