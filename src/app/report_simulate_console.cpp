// Console summary of [simulate]: one line per run, then each sweep's ranges against averaging.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/incomplete.hpp"
#include "app/reports.hpp"

namespace quench::app {

namespace {

std::string g(double x, int precision = 4) { return text_number(x, precision); }

std::string maybe_text(const std::optional<MaybeValue>& m) {
  if (!m) return "";
  return m->value ? g(*m->value) : std::string("-");
}
/// A result built on runs of which some stopped early: "undecided" when nothing was found, else
/// what was found with the caveat ("none" would read as a physical answer).
std::string caveat(const std::string& found, bool undecided) {
  if (!undecided) return found;
  return found == "none" ? std::string("undecided") : found + " (undecided where runs stopped early)";
}
std::string list_text(const std::vector<double>& v) {
  if (v.empty()) return "none";
  std::string out;
  for (double x : v) out += (out.empty() ? "" : ", ") + g(x, 5);
  return out;
}

}  // namespace

std::string simulate_console(const SceneResults& r) {
  std::ostringstream os;
  const SimulateSpec& spec = *r.scene.simulate;
  const SimOutputsSpec& o = spec.outputs;
  const SimulateOutput& out = *r.simulate;
  std::size_t lw = 10;
  for (const auto& run : out.runs) lw = std::max(lw, run_waveform(run).size() + 2);
  os << "\nsimulation: " << out.runs.size() << " runs, t_end = " << g(spec.t_end) << " from " << to_string(spec.initial)
     << ", effects";
  for (SimEffect e : spec.effects) os << " " << to_string(e);
  os << "\n  " << pad("v0", 8) << pad("D_T", 8) << pad("waveform", lw) << pad("status", 11);
  if (o.stick_fraction) os << pad("stick", 8);
  if (o.frequency) os << pad("freq", 8);
  if (o.dither_power) os << pad("P_dither", 10);
  if (o.energy) os << pad("E resid", 10);
  if (o.verdict) os << pad("rate", 11) << pad("-D/2", 11) << "long run";
  os << "\n";
  for (const auto& run : out.runs) {
    os << "  " << pad(g(run.v0), 8) << pad(g(run.D_T), 8) << pad(run_waveform(run), lw) << pad(std::string(to_string(run.summary.termination)), 11);
    if (run.stick_fraction) os << pad(g(*run.stick_fraction, 3), 8);
    if (o.frequency) os << pad(maybe_text(run.frequency), 8);
    if (run.dither_power) os << pad(g(*run.dither_power, 3), 10);
    if (o.energy) {
      const EnergyBalance& e = run.summary.energy.value();
      const double scale = e.scale();
      os << pad(g(scale > 0.0 ? std::abs(e.residual()) / scale : 0.0, 2), 10);
    }
    if (run.verdict) {
      const SimVerdict& v = *run.verdict;
      os << pad(v.growth.fitted() ? g(v.growth.rate, 3) : "-", 11) << pad(g(v.averaging_rate, 3), 11) << to_string(v.long_run.state);
      if (v.long_run.state == LongRunState::undecided && run.summary.termination == SimTermination::completed)
        os << " (" << to_string(v.long_run.termination) << ")";
    }
    if (run.summary.termination != SimTermination::completed) os << "  (" << run.summary.message << ")";
    os << "\n";
  }
  for (const auto& sw : out.sweeps) {
    const bool rate_open = std::any_of(sw.stopped.begin(), sw.stopped.end(), [](const StoppedRun& s) { return s.growth; });
    const bool state_open = std::any_of(sw.stopped.begin(), sw.stopped.end(), [](const StoppedRun& s) { return !s.growth; });
    os << "\n  D_T sweep, v0 = " << g(sw.v0) << ", " << sw.waveform << ", R_T = " << g(sw.R_T) << " ("
       << sw.runs.size() << " points + " << sw.bisection_runs << " bisection runs, tol " << g(spec.verdict.bisection_tol)
       << ")\n";
    for (bool growth : {false, true})
      if (const std::string s = stopped_grid_text(sw, growth); !s.empty()) os << "    undecided: " << s << "\n";
    for (const auto& s : stopped_bisection_texts(sw)) os << "    undecided: " << s << "\n";
    os << "    growth rate of steady sliding changes sign at D_T = " << caveat(list_text(sw.rate_changes), rate_open) << "\n"
       << "    linearly unstable (rate > 0):          D_T in " << caveat(intervals_text(sw.unstable_D_T, 5), rate_open) << "\n"
       << "    averaging unstable (D < 0), R_T a_T:   D_T in " << intervals_text(sw.averaging_unstable_D_T, 5) << "\n"
       << "    long run from " << to_string(spec.initial) << " changes at D_T = " << caveat(list_text(sw.state_changes), state_open)
       << "\n"
       << "    oscillating from " << to_string(spec.initial) << ":              D_T in "
       << caveat(intervals_text(sw.oscillating_D_T, 5), state_open) << "\n";
  }
  os << floquet_console(r);
  return os.str();
}

}  // namespace quench::app
