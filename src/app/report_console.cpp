#include <cmath>
#include <cstdio>
#include <sstream>
#include <variant>

#include "app/scene_sections.hpp"
#include "app/reports.hpp"

namespace quench::app {

namespace {

std::string fixed(int precision, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", precision, x);
  return buf;
}
std::string general(int precision, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, x);
  return buf;
}
std::string sci(int precision, double x) {
  if (!std::isfinite(x)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*e", precision, x);
  return buf;
}
std::string g(double x) { return text_number(x, 6); }
std::string f4(double x) { return std::isfinite(x) ? fixed(4, x) : std::string("-"); }


std::string maybe(const MaybeValue& m) { return m.value ? g(*m.value) : std::string("none"); }


std::size_t label_width(const SceneResults& r) {
  std::size_t w = 8;
  for (const auto& info : r.waveforms) w = std::max(w, info.spec.label.size() + 2);
  return w;
}

std::string run_status(const OptimizeRun& run) {
  const OptimizerSummary& s = run.result.summary;
  if (run.optimal()) return "converged";
  if (run.below_unit_peak)
    return std::string(to_string(s.termination)) + " by the solver, but NOT unit peak: peak " + g(run.result.moments.peak) +
           " < 1 (a slew_rate or coefficient_bound holds it below 1 at this K)";
  if (run.worse_than_sine)
    return "NOT converged: " + std::string(to_string(s.termination)) + " by the solver (" + s.message +
           "), but worse than the exact sine, a feasible point";
  return "NOT converged: " + std::string(to_string(s.termination)) + ": " + s.message;
}

void optimize_summary(std::ostream& os, const SceneResults& r) {
  const OptimizeSpec& spec = *r.scene.optimize;
  const OptimizerOptions& o = spec.options;
  const OptimizeOutput& out = *r.optimize;
  os << "\noptimal waveforms: objective " << to_string(o.objective) << ", " << to_string(o.constraints.normalisation)
     << ", " << to_string(o.solver);
  if (o.solver == SolverKind::nlopt) os << " " << to_string(o.algorithm);
  if (spec.compare_solver) os << " (compared with " << (o.solver == SolverKind::nlopt ? "ipopt" : "nlopt") << ")";
  os << "\n  " << pad("K", 6) << pad("objective", 15) << pad("gap pi/2-G_max", 16) << pad("violation", 11)
     << pad("time", 9) << (spec.compare_solver ? pad("|diff|", 10) : "") << "status\n";
  for (const auto& row : out.rows) {
    const OptimizeRun& p = row.primary;
    os << "  " << pad(std::to_string(row.harmonics), 6) << pad(p.result.b.empty() ? "-" : general(10, p.result.objective), 15)
       << pad(g(p.gap), 16) << pad(sci(1, p.worst_violation), 11) << pad(fixed(2, p.result.summary.seconds) + " s", 9);
    if (spec.compare_solver) os << pad(row.other ? sci(1, row.solver_difference) : "-", 10);
    os << run_status(p) << "\n";
    if (row.other && !row.other->optimal())
      os << "  " << pad("", 6) << to_string(row.other->solver) << " comparison " << run_status(*row.other) << "\n";
    const Certificate& c = p.certificate;
    if (c.bound) {
      const auto* scan = std::get_if<FamilyScanCertificate>(&c.detail);
      os << "  " << pad("", 6) << "certificate (" << to_string(c.kind()) << "): no waveform of the class does better than "
         << general(12, *c.bound) << ", gap " << sci(1, *c.gap) << (scan && scan->attained ? " (attained)" : "") << "\n";
    } else {
      os << "  " << pad("", 6) << "certificate: " << c.message << "\n";
    }
  }
  os << "\n  comparison: " << to_string(o.objective) << " of the exact shapes (" << to_string(o.constraints.normalisation)
     << ") and the optimum\n  " << pad("K", 6) << pad("optimum", 14);
  for (const auto& ref : out.references) os << pad(ref.waveform, 14);
  os << "\n";
  for (const auto& row : out.rows) {
    os << "  " << pad(std::to_string(row.harmonics), 6)
       << pad(row.primary.result.b.empty() ? "-" : general(8, row.primary.result.objective), 14);
    for (const auto& ref : out.references) os << pad(general(8, ref.objective), 14);
    os << (row.primary.optimal() ? "" : "(optimum NOT converged)") << "\n";
  }
  if (!out.map_waveform.empty()) os << "  the map includes '" << out.map_waveform << "'\n";
  if (!out.robust.empty()) os << robust_console(out);
  if (out.verify)
    os << convergence_console(*out.verify, out.verify_scenario.empty() ? "optimum verified by simulation"
                                                                        : "robust and nominal optima verified by simulation at the "
                                                                          "robust optimum's worst scenario, " + out.verify_scenario);
  else if (!out.verify_reason.empty()) os << "\n  optimum not verified: " << out.verify_reason << "\n";
}

}  // namespace

std::string console_summary(const SceneResults& r) {
  std::ostringstream os;
  const Scene& s = r.scene;
  const std::size_t lw = label_width(r);
  os << "scene " << s.name << (s.title.empty() ? "" : ": " + s.title) << "\n";
  os << "  system zeta = " << g(s.system.zeta) << ", F = " << g(s.system.F) << "; friction " << s.friction.law;
  for (const auto& p : s.friction.parameters) os << " " << p.name << " = " << g(p.value);
  os << "\n  computed: ";
  const auto sections = s.output_sections();
  for (std::size_t i = 0; i < sections.size(); ++i) os << (i ? ", " : "") << sections[i];
  os << " (" << fixed(2, r.seconds) << " s)\n";

  if (r.table) {
    os << "\nwaveform moments (Table 2)\n  " << pad("waveform", lw) << pad("normalisation", 14) << pad("G_max", 10)
       << pad("<G^2>", 10) << pad("peak", 10) << "rms\n";
    for (const auto& row : r.table->rows)
      os << "  " << pad(row.label, lw) << pad(std::string(to_string(row.normalisation)), 14) << pad(f4(row.moments.G_max), 10)
         << pad(f4(row.moments.mean_G2), 10) << pad(f4(row.moments.peak), 10) << f4(row.moments.rms) << "\n";
    if (!r.table->series.empty()) {
      os << "\nband-limited square-wave series b_k = 4/(pi k), K harmonics (exact square: G_max = pi/2 = "
         << f4(M_PI / 2) << ", <G^2> = pi^2/12 = " << f4(M_PI * M_PI / 12) << ")\n"
         << "  " << pad("K", 7) << pad("unit_peak: G_max", 18) << pad("<G^2>", 10) << pad("peak*", 10)
         << pad("| unit_rms: G_max", 19) << pad("<G^2>", 10) << "peak\n";
      for (std::size_t i = 0; i + 1 < r.table->series.size(); i += 2) {
        const SeriesRow& p = r.table->series[i];
        const SeriesRow& q = r.table->series[i + 1];
        os << "  " << pad(std::to_string(p.harmonics), 7) << pad(f4(p.moments.G_max), 18) << pad(f4(p.moments.mean_G2), 10)
           << pad(f4(p.moments.peak), 10) << pad("| " + f4(q.moments.G_max), 19) << pad(f4(q.moments.mean_G2), 10)
           << f4(q.moments.peak) << "\n";
      }
      os << "  (*unit_peak scales the Gibbs overshoot to 1, so it does not converge to the square wave;"
            " unit_rms does)\n";
    }
  }
  if (r.friction_curves) {
    const auto& c = r.friction_curves->curves;
    os << "\nfriction curves: " << c.size() << " curves (waveform x a_T)";
    if (!c.empty()) os << ", " << c.front().points.size() << " points each";
    os << "\n";
    for (const auto& curve : c) {
      double lo = INFINITY, hi = -INFINITY;
      for (const auto& p : curve.points)
        if (p.defined && !p.singular) {  // a singular point's "slope" is a rounding artefact
          lo = std::min(lo, p.slope);
          hi = std::max(hi, p.slope);
        }
      os << "  " << pad(curve.waveform, lw) << "a_T = " << pad(g(curve.a_T), 10) << "kernel " << pad(curve.kernel, 24)
         << "slope in [" << g(lo) << ", " << g(hi) << "]\n";
    }
  }
  if (r.thresholds) {
    os << "\nthresholds\n";
    for (const auto& t : r.thresholds->waveforms) {
      os << "  " << pad(t.waveform, lw);
      // The paper's symbols on both lines (JSON keys: docs/guide/results.md): v_2 upper undithered
      // boundary, a_T^L full-quench strength, v_1 belt speed at the nose of the unstable region.
      const std::string law = t.closed_form_law == "stribeck" ? "^S" : t.closed_form_law == "decreasing" ? "^D" : "";
      if (t.closed_form_law == "stribeck")
        os << "closed form: v_2^S = " << maybe(t.v2S) << ", a_T^L = " << maybe(t.aL) << ", v_1^S = " << maybe(t.v1S)
           << "\n  " << pad("", lw);
      else if (t.closed_form_law == "decreasing")
        os << "closed form: v_2^D = " << maybe(t.v2D) << "\n  " << pad("", lw);
      os << "numerical:   v_2" << law << " = " << maybe(t.v_upper_undithered) << ", a_T^L = " << maybe(t.a_full_quench)
         << ", v_1" << law << " = " << maybe(t.v_nose) << "\n";
    }
  }
  if (r.intervals) {
    os << "\nunstable intervals\n";
    for (const auto& x : r.intervals->v0_at_a_T)
      os << "  " << pad(x.waveform, lw) << "a_T = " << pad(g(x.at), 10) << "v0 in " << intervals_text(x.intervals, 6) << "\n";
    for (const auto& x : r.intervals->a_T_at_v0)
      os << "  " << pad(x.waveform, lw) << "v0 = " << pad(g(x.at), 11) << "a_T in " << intervals_text(x.intervals, 6) << "\n";
  }
  if (r.points) {
    os << "\nstability verdicts (D = 2 zeta + F mu_bar'(v0); unstable where D < 0)\n";
    for (const auto& v : r.points->verdicts)
      os << "  " << pad(v.waveform, lw) << "a_T = " << pad(g(v.a_T), 10) << "v0 = " << pad(g(v.v0), 10)
         << "D = " << pad(g(v.D), 14) << (v.unstable ? "UNSTABLE" : "stable") << "\n";
  }
  if (r.map) {
    const MapSpec& m = *s.map;
    os << "\nstability map a_T in [" << g(m.a_T_range[0]) << ", " << g(m.a_T_range[1]) << "], v0 in [" << g(m.v0_range[0])
       << ", " << g(m.v0_range[1]) << "], " << m.cells[0] << " x " << m.cells[1] << " cells\n";
    for (const auto& w : r.map->waveforms) {
      os << "  " << pad(w.waveform, lw) << "unstable cells " << pad(fixed(2, 100.0 * w.map.unstable_fraction) + "%", 9);
      if (w.area)
        os << "area = " << g(w.area->area) << " (+- " << sci(1, w.area->abs_error) << ", "
           << to_string(w.area->termination) << ")";
      os << "\n";
    }
  }
  if (r.optimize) optimize_summary(os, r);
  if (r.simulate) os << simulate_console(r);
  if (r.verify) os << convergence_console(*r.verify, "stability boundary in a_T by simulation against averaging");
  if (r.pareto) os << pareto_console(r);
  if (r.basin) os << basin_console(r);
  for (const auto& [name, output] : r.registered)
    if (const auto& f = find_section_module(name)->console) os << f(output);
  os << notices_console(r.notices);
  return os.str();
}

std::string notices_console(const Notices& n) {
  std::ostringstream os;
  if (!n.warnings.empty()) {
    os << "\nwarnings (" << n.warnings.size() << ")\n";
    for (const auto& w : n.warnings) os << "  " << w.key << ": " << w.message << "\n";
  }
  if (!n.incomplete.empty()) {
    os << "\nINCOMPLETE (" << n.incomplete.size() << "): these parts are not a complete answer\n";
    for (const auto& w : n.incomplete) os << "  " << w.key << ": " << w.message << "\n";
  }
  return os.str();
}

std::string friction_table(const SceneResults& r) {
  std::ostringstream os;
  if (!r.friction_curves) return {};
  for (const auto& c : r.friction_curves->curves) {
    os << "# " << c.waveform << ", a_T = " << g(c.a_T) << ", law " << r.scene.friction.law << " (kernel " << c.kernel
       << ")\n"
       << pad("v", 16) << pad("mu_bar", 22) << "slope\n";
    for (const auto& p : c.points)
      os << pad(fixed(6, p.v), 16) << pad(p.defined ? general(15, p.mu_bar) : "set-valued", 22)
         << (!p.defined ? "-" : p.singular ? "singular (|v| = a_T G_max)" : general(15, p.slope)) << "\n";
  }
  return os.str();
}

}  // namespace quench::app
