// Incomplete parts of a scene's results, found from the computed outputs (never recomputed).
#include "app/incomplete.hpp"

#include <algorithm>
#include <map>

#include "app/reports.hpp"

namespace quench::app {

namespace {

std::string g5(double x) { return text_number(x, 5); }

/// "max_steps" or "max_steps/zeno": the distinct statuses, in enum order.
template <class Range, class Status>
std::string statuses_text(const Range& items, Status status_of) {
  std::string out;
  for (SimTermination s : {SimTermination::max_steps, SimTermination::zeno, SimTermination::failed})
    if (std::any_of(items.begin(), items.end(), [&](const auto& i) { return status_of(i) == s; }))
      out.append(out.empty() ? "" : "/").append(to_string(s));
  return out;
}

/// The scene key a stop points at: the integrator bound it hit, else the section.
std::string stop_key(SimTermination s) {
  switch (s) {
    case SimTermination::max_steps: return "simulate.integrator.max_steps";
    case SimTermination::zeno: return "simulate.integrator.max_events_at_instant";
    default: return "simulate";
  }
}

}  // namespace

void simulate_notices(const SceneResults& r, Notices& notices) {
  const SimulateOutput& out = *r.simulate;
  // the runs themselves, one notice per status
  std::map<SimTermination, std::vector<const SimRun*>> by_status;
  for (const auto& run : out.runs)
    if (run.summary.termination != SimTermination::completed) by_status[run.summary.termination].push_back(&run);
  for (const auto& [status, runs] : by_status) {
    std::vector<double> t, v0, D_T;
    for (const SimRun* run : runs) {
      t.push_back(run->summary.final_state.t);
      v0.push_back(run->v0);
      D_T.push_back(run->D_T);
    }
    std::sort(t.begin(), t.end());
    for (auto* v : {&v0, &D_T}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
    notices.mark_incomplete(stop_key(status),
                            std::to_string(runs.size()) + " of " + std::to_string(out.runs.size()) + " runs stopped before t_end = " +
                                g5(r.scene.simulate->t_end) + " (" + std::string(to_string(status)) + ", at t = " + value_list_text(t) +
                                ") at v0 = " + value_list_text(v0) + ", D_T = " + value_list_text(D_T) +
                                ": their outputs end there and their long-run states are undecided");
  }
  // runs that reached t_end without a long-run verdict: the reason of each
  std::vector<std::string> undecided;
  for (const auto& run : out.runs) {
    if (!run.verdict || run.summary.termination != SimTermination::completed) continue;
    const SimVerdict& v = *run.verdict;
    const std::string at = "v0 = " + g5(run.v0) + ", D_T = " + g5(run.D_T) + ": ";
    if (v.long_run.state == LongRunState::undecided) undecided.push_back(at + "long-run state undecided (" + v.long_run.message + ")");
  }
  if (!undecided.empty()) {
    std::string text;
    for (const std::string& u : undecided) text.append(text.empty() ? "" : "; ").append(u);
    notices.mark_incomplete("simulate.verdict", text);
  }
  for (const auto& sw : out.sweeps) {
    if (sw.complete()) continue;
    std::string parts;
    for (bool growth : {false, true})
      if (const std::string s = stopped_grid_text(sw, growth); !s.empty()) parts.append(parts.empty() ? "" : "; ").append(s);
    for (const auto& s : stopped_bisection_texts(sw)) parts.append(parts.empty() ? "" : "; ").append(s);
    notices.mark_incomplete("simulate.tangential", "D_T sweep at v0 = " + g5(sw.v0) + ", " + sw.waveform + ": " + parts +
                                                       "; its changes and ranges are undecided there");
  }
}

void floquet_notices(const SimulateOutput& out, Notices& notices) {
  if (!out.floquet) return;
  const FloquetOutput& f = *out.floquet;
  std::vector<double> D;
  std::vector<FloquetTermination> statuses;
  for (const auto& run : f.runs)
    if (!run.result.converged()) {
      D.push_back(out.runs[run.run].D_T);
      statuses.push_back(run.result.termination);
    }
  if (!D.empty()) {
    std::string why;
    for (FloquetTermination s : {FloquetTermination::no_convergence, FloquetTermination::integration_failed})
      if (std::find(statuses.begin(), statuses.end(), s) != statuses.end()) why.append(why.empty() ? "" : "/").append(to_string(s));
    notices.mark_incomplete("simulate.floquet", std::to_string(D.size()) + " of " + std::to_string(f.runs.size()) +
                                                    " periodic orbits not found (" + why + ") at D_T = " + value_list_text(D) +
                                                    ": their stability is undecided (floquet.csv says why)");
  }
  for (const auto& sw : f.sweeps)
    for (const auto& e : sw.edges)
      if (e.undecided_at)
        notices.mark_incomplete("simulate.floquet.bisection_tol",
                                "v0 = " + g5(sw.v0) + ", " + sw.waveform + ": the bisection of the edge near D_T = " + g5(e.D_T) +
                                    " met an orbit not found (" + std::string(to_string(e.undecided_termination)) + ") at D_T = " +
                                    g5(*e.undecided_at) + ": bracket " + g5(e.bracket) + ", not refined to bisection_tol");
}

void basin_notices(const SceneResults& r, Notices& notices) {
  const BasinOutput& out = *r.basin;
  // The key to change: max_steps when runs stopped early, t_end when their tails were too short.
  const auto key = [](const char* part, long stopped) {
    return std::string("basin") + part + (stopped > 0 ? ".integrator" : ".t_end");
  };
  if (out.basin.undecided > 0)
    notices.mark_incomplete(key("", out.basin.stopped),
                            out.basin.undecided_text() + (out.basin.decided() ? ": the fractions are over the decided runs"
                                                                              : ": too few verdicts for a fraction"));
  std::vector<double> values;
  long undecided = 0, stopped = 0;
  for (const auto& p : out.sweep)
    if (p.basin.undecided > 0) {
      values.push_back(p.value);
      undecided += p.basin.undecided;
      stopped += p.basin.stopped;
    }
  if (!values.empty())
    notices.mark_incomplete(key(".sweep", stopped),
                            std::to_string(undecided) + " runs undecided (" + std::to_string(stopped) +
                                " stopped before t_end, the others too short for the long-run classifier) at " +
                                std::string(to_string(r.scene.basin->sweep->parameter)) + " = " + value_list_text(values) +
                                ": the fractions are over the decided runs, blank where most runs are undecided");
  if (!out.map) return;
  long map_undecided = 0, map_stopped = 0, map_cells = 0, no_fraction = 0;
  for (const auto& c : out.map->cells)
    if (c.basin.undecided > 0) {
      map_undecided += c.basin.undecided;
      map_stopped += c.basin.stopped;
      ++map_cells;
      if (!c.basin.decided()) ++no_fraction;
    }
  if (map_undecided > 0)
    notices.mark_incomplete(key(".map", map_stopped),
                            std::to_string(map_undecided) + " runs undecided (" + std::to_string(map_stopped) +
                                " stopped before t_end, the others too short for the long-run classifier) in " +
                                std::to_string(map_cells) + " of " + std::to_string(out.map->cells.size()) + " cells; " +
                                std::to_string(no_fraction) +
                                " cells have too few verdicts for a fraction (blank in basin_map.csv, grey in the plot)");
}


std::string value_list_text(const std::vector<double>& v) {
  if (v.size() > 4) return g5(v.front()) + " … " + g5(v.back());
  std::string out;
  for (double x : v) out.append(out.empty() ? "" : ", ").append(g5(x));
  return out;
}

std::string stopped_grid_text(const SimSweep& sweep, bool growth) {
  std::vector<StoppedRun> grid;
  for (const auto& s : sweep.stopped)
    if (!s.bisection && s.growth == growth) grid.push_back(s);
  if (grid.empty()) return "";
  std::vector<double> D;
  for (const auto& s : grid) D.push_back(s.D_T);
  return std::to_string(grid.size()) + " of " + std::to_string(sweep.runs.size()) + (growth ? " growth-rate runs" : " runs") +
         " stopped early (" + statuses_text(grid, [](const StoppedRun& s) { return s.termination; }) + ") at D_T = " + value_list_text(D);
}

std::vector<std::string> stopped_bisection_texts(const SimSweep& sweep) {
  std::vector<std::string> out;
  for (const auto& s : sweep.stopped)
    if (s.bisection)
      out.push_back(std::string(s.growth ? "growth-rate" : "long-run") + " bisection met a run stopped early (" +
                    std::string(to_string(s.termination)) + ") at D_T = " + g5(s.D_T) + ": the change lies in " +
                    intervals_text({s.bracket}, 5));
  return out;
}

}  // namespace quench::app
