// The report of [optimize]: result.json members, the CSV files, the gnuplot scripts and the
// console summary of the optimised waveforms, their certificates, [optimize.robust] and
// [optimize.verify] (sections/optimize.cpp wires them into the module).
#include "app/sections/optimize_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <variant>

#include "app/csv_builder.hpp"
#include "app/output_detail.hpp"
#include "quench/core/error.hpp"

namespace quench::app {

namespace {

using nlohmann::json;

std::string text6(double x) { return text_number(x, 6); }

json summary_json(const OptimizerSummary& s) {
  return {{"termination", std::string(to_string(s.termination))},
          {"message", s.message},
          {"solver", s.solver},
          {"exchange_rounds", s.exchange_rounds},
          {"evaluations", s.evaluations},
          {"cuts", s.cuts},
          {"worst_violation", json_number(s.worst_violation)},
          {"peak_rescale", json_number(s.peak_rescale)},
          {"gradient", s.gradient},
          // no wall times (seconds, objective_seconds): they go to timings.json, through the run's sink
          {"brief_report", s.brief_report()}};
}

json certificate_json(const Certificate& c) {
  const auto maybe = [](const std::optional<double>& x) { return x ? json_number(*x) : json(nullptr); };
  json j{{"message", c.message}};
  if (const auto* d = std::get_if<DualLpCertificate>(&c.detail)) {
    j["points"] = d->points;
    j["residual_term"] = json_number(d->residual_term);
  } else if (const auto* f = std::get_if<FamilyScanCertificate>(&c.detail)) {
    j["family_s"] = json_number(f->s);
    j["attained"] = f->attained;
  } else if (const auto* e = std::get_if<LocalEvidence>(&c.detail)) {
    j["evidence_starts"] = e->starts;
    j["evidence_converged"] = e->starts_converged;
    j["evidence_best"] = maybe(e->best_start);
    j["evidence_worst"] = maybe(e->worst_start);
    j["evidence_beats_optimum"] = e->beaten;
  }
  return j;
}

json optimize_run_json(const OptimizeRun& run) {
  const OptimizationResult& r = run.result;
  json j{{"solver", std::string(to_string(run.solver))},
          {"optimal", run.optimal()},
          {"worse_than_sine", run.worse_than_sine},
          {"below_unit_peak", run.below_unit_peak},
          {"objective", json_number(r.objective)},
          {"b", json_numbers(r.b)},
          {"moments", moments_json(r.moments)},
          {"l2_to_square", json_number(run.l2_to_square)},
          {"gap_pi_over_2_minus_G_max", json_number(run.gap)},
          {"worst_violation", json_number(run.worst_violation)},
          {"certificate", std::string(to_string(run.certificate.kind()))},
          {"bound", run.certificate.bound ? json_number(*run.certificate.bound) : json(nullptr)},
          {"gap", run.certificate.gap ? json_number(*run.certificate.gap) : json(nullptr)},
          {"certificate_detail", certificate_json(run.certificate)},
          {"summary", summary_json(r.summary)}};
  // only when (32) fails, so the results of optima that satisfy it keep their bytes
  if (r.condition_32 && !r.condition_32->holds()) j["condition_32"] = condition_32_json(*r.condition_32);
  return j;
}

json optimize_json(const OptimizeOutput& o) {
  json rows = json::array();
  for (const auto& row : o.rows) {
    json entry{{"harmonics", row.harmonics}, {"result", optimize_run_json(row.primary)}};
    if (row.other) {
      entry["compare"] = optimize_run_json(*row.other);
      entry["solver_difference"] = json_number(row.solver_difference);
    } else {
      entry["compare"] = nullptr;
      entry["compare_reason"] = row.other_reason;
    }
    rows.push_back(entry);
  }
  json refs = json::array();
  for (const auto& ref : o.references)
    refs.push_back({{"waveform", ref.waveform}, {"objective", json_number(ref.objective)}, {"moments", moments_json(ref.moments)}});
  json comparison = json::array();
  for (const auto& row : o.rows) {
    json c{{"harmonics", row.harmonics}, {"optimum", row.primary.result.b.empty() ? json(nullptr) : json_number(row.primary.result.objective)}};
    for (const auto& ref : o.references) c[ref.waveform] = json_number(ref.objective);
    comparison.push_back(c);
  }
  json j{{"runs", rows}, {"references", refs}, {"comparison", comparison},
         {"files", {"optimize.csv", "coefficients.csv", "waveforms.csv", "comparison.csv"}}};
  j["map_waveform"] = o.map_waveform.empty() ? json(nullptr) : json(o.map_waveform);
  if (!o.robust.empty()) {
    j["robust"] = robust_json(o);
    j["files"].push_back("robust.csv");
  }
  if (o.verify) {
    j["verify"] = convergence_json(*o.verify, "optimize_verify.csv");
    j["files"].push_back("optimize_verify.csv");
  } else if (!o.verify_reason.empty()) {
    j["verify"] = nullptr;
    j["verify_reason"] = o.verify_reason;
  }
  return j;
}

json optimize_inputs_json(const OptimizeSpec& spec) {
  const OptimizerOptions& o = spec.options;
  json h = json::array();
  for (int K : spec.harmonics) h.push_back(K);
  json j{{"objective", std::string(to_string(o.objective))},
         {"harmonics", h},
         {"normalisation", std::string(to_string(o.constraints.normalisation))},
         {"solver", std::string(to_string(o.solver))},
         {"algorithm", std::string(to_string(o.algorithm))},
         {"compare_solver", spec.compare_solver},
         {"compare_max_harmonics", spec.compare_max_harmonics},
         {"start", std::string(to_string(o.start))},
         {"seed", o.seed},
         {"starts", o.starts},
         {"x_tol_rel", json_number(o.x_tol_rel)},
         {"f_tol_rel", json_number(o.f_tol_rel)},
         {"max_evaluations", o.max_evaluations},
         {"feasibility_tol", json_number(o.feasibility_tol)},
         {"max_exchange_rounds", o.max_exchange_rounds},
         // not max_seconds: a time limit, kept out of result.json with the times it bounds
         {"evidence_starts", spec.certificate.evidence_starts},
         {"initial_cuts", o.initial_cuts},
         {"slew_rate", o.constraints.slew_rate ? json_number(*o.constraints.slew_rate) : json(nullptr)},
         {"coefficient_bound", o.constraints.coefficient_bound ? json_number(*o.constraints.coefficient_bound) : json(nullptr)},
         {"belt_speeds", json_numbers(spec.belt_speeds)},
         {"a_T_max", json_number(spec.a_T_max)},
         {"window_a_T", json_range(spec.window_a_T)},
         {"window_v0", json_range(spec.window_v0)},
         {"window_nodes", spec.window_nodes}};
  if (spec.belt_speeds_from_range) {
    j["belt_speed_range"] = json_range(spec.belt_speed_range);
    j["belt_speed_points"] = spec.belt_speed_points;
  }
  if (spec.verify) j["verify"] = convergence_inputs_json(*spec.verify, false);
  if (spec.robust) j["robust"] = robust_inputs_json(*spec.robust);
  return j;
}

/// waveforms.csv: points over [0, 2 pi]. The plot is 900 px wide; 257 points (~3 px apart) draw
/// even the K = 64 optimum without visible corners (checked on opt_a_peak_gmax/optimum_g.png:
/// its ripple is under a pixel), at half the file of 513
constexpr int optimum_samples = 257;


void optimize_row(Csv& c, int K, const OptimizeRun& run) {
  const OptimizationResult& r = run.result;
  const OptimizerSummary& s = r.summary;
  // No point produced (e.g. infeasible): empty fields, not zeros.
  const double none = std::nan("");
  const bool has = !r.b.empty();
  c.integer(K).field(std::string(to_string(run.solver))).num(has ? r.objective : none);
  c.num(has ? r.moments.G_max : none).num(has ? r.moments.mean_G2 : none);
  c.num(has ? r.moments.peak : none).num(has ? r.moments.rms : none).num(run.l2_to_square).num(run.gap).num(run.worst_violation);
  c.field(std::string(to_string(s.termination))).integer(s.exchange_rounds);  // the times: timings.json
  c.integer(s.evaluations).end();
}

void optimize_files(const OptimizeOutput& o, int digits, std::vector<OutputFile>& files) {
  Csv runs("K,solver,objective,G_max,mean_G2,peak,rms,l2_to_square,gap,worst_violation,termination,rounds,evaluations");
  for (const auto& row : o.rows) {
    optimize_row(runs, row.harmonics, row.primary);
    if (row.other) optimize_row(runs, row.harmonics, *row.other);
  }
  files.push_back({"optimize.csv", runs.take()});
  Csv coefficients("K,k,b_k");
  for (const auto& row : o.rows)
    for (std::size_t j = 0; j < row.primary.result.b.size(); ++j)
      coefficients.integer(row.harmonics).integer(static_cast<long long>(2 * j + 1)).num(row.primary.result.b[j]).end();
  files.push_back({"coefficients.csv", coefficients.take()});
  // Drawn only (the exact optimum is in coefficients.csv); the plot draws g, so the reduced file
  // leaves out G, which full_data (digits 0) keeps.
  const bool with_G = digits == 0;
  Csv waves(with_G ? "K,t,g,G" : "K,t,g", digits);
  const std::vector<double> t = linspace(0.0, 2.0 * M_PI, optimum_samples);
  for (const auto& row : o.rows) {
    if (row.primary.result.b.empty()) continue;
    const Waveform w = Waveform::fourier(row.primary.result.b);
    for (double x : t) {
      waves.integer(row.harmonics).num(x).num(w.g(x));
      if (with_G) waves.num(w.G(x));
      waves.end();
    }
  }
  files.push_back({"waveforms.csv", waves.take()});
  std::string header = "K,optimum";
  for (const auto& ref : o.references) header += "," + ref.waveform;
  Csv comparison(header);
  for (const auto& row : o.rows) {
    comparison.integer(row.harmonics).field(row.primary.result.b.empty() ? std::string() : csv_number(row.primary.result.objective));
    for (const auto& ref : o.references) comparison.num(ref.objective);
    comparison.end();
  }
  files.push_back({"comparison.csv", comparison.take()});
}

/// K values drawn in optimum_g.png: every K that produced coefficients, ascending.
std::vector<int> plotted_harmonics(const OptimizeOutput& o) {
  std::vector<int> ks;
  for (const auto& row : o.rows)
    if (!row.primary.result.b.empty() && std::find(ks.begin(), ks.end(), row.harmonics) == ks.end())
      ks.push_back(row.harmonics);
  std::sort(ks.begin(), ks.end());
  return ks;
}

double reference_peak(const OptimizeOutput& o, const std::string& name) {
  for (const auto& ref : o.references)
    if (ref.waveform == name) return ref.moments.peak;
  return 1.0;
}

/// The objective in the paper's symbols (gnuplot enhanced text), for axis labels.
std::string objective_label(ObjectiveKind k) {
  switch (k) {
    case ObjectiveKind::gmax: return "{/:Italic G}_{max}";
    case ObjectiveKind::g2: return "⟨{/:Italic G}^2⟩";
    case ObjectiveKind::stribeck_area: return "Stribeck unstable area {/:Italic A}";
    case ObjectiveKind::full_quench: return "full-quench strength {/:Italic a}_T^L";
    case ObjectiveKind::required_strength: return "required strength max_{v_0} {/:Italic a}*(v_0)";
    case ObjectiveKind::window_area: return "unstable area in the window";
    case ObjectiveKind::unstable_width: return "unstable width of {/:Italic a}_T at {/:Italic v}_0";
  }
  return std::string(to_string(k));
}

PlotScript optimum_g_script(const SceneResults& r) {
  const OptimizeOutput& o = *r.optimize;
  const Normalisation n = r.scene.optimize->options.constraints.normalisation;
  std::ostringstream os;
  os << gnuplot_header(r, "Optimal waveforms g(t) over one period, one curve per K, against the exact square and sine of the same normalisation.",
               "waveforms.csv (K,t,g; G as well with full_data)", "optimum_g.png", 900, 600);
  os << "set title " << gnuplot_quote(scene_title(r) + " (" + std::string(to_string(n)) + ")") << " noenhanced\n"
     << "set xlabel '{/:Italic t}'\nset ylabel '{/:Italic g}({/:Italic t})'\nset xrange [0:2*pi]\nset samples 2001\n"
     << "set key outside right noenhanced\n"
     << "set palette defined (0 '#1f3b99', 0.5 '#2ca02c', 1 '#d62728')\nunset colorbox\n"
     << "plot " << csv_number(reference_peak(o, "square")) << "*sgn(sin(x)) with lines lw 1 lc rgb 'gray40' dt 2 title 'square', \\\n"
     << "     " << csv_number(reference_peak(o, "sine")) << "*sin(x) with lines lw 1 lc rgb 'gray60' dt 3 title 'sine'";
  // Every K, coloured along one palette from the smallest K to the largest (a colour cycle would
  // repeat after eight curves).
  const std::vector<int> ks = plotted_harmonics(o);
  for (std::size_t i = 0; i < ks.size(); ++i)
    os << ", \\\n     'waveforms.csv' using 2:($1 == " << ks[i] << " ? $3 : NaN) with lines lw 1.5 lc palette frac "
       << csv_number(ks.size() == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(ks.size() - 1))
       << " title " << gnuplot_quote("optimum K = " + std::to_string(ks[i]));
  os << "\n";
  return {"optimum_g.gp", "optimum_g.png", os.str()};
}

PlotScript convergence_script(const SceneResults& r) {
  const OptimizeOutput& o = *r.optimize;
  const OptimizerOptions& opt = r.scene.optimize->options;
  const bool gmax = opt.objective == ObjectiveKind::gmax;
  // Draw only curves with points: gnuplot refuses a log axis whose every value is undefined (an
  // infeasible bound leaves no optimum, so no gap either).
  bool any_optimum = false, any_gap = false;
  for (const auto& row : o.rows)
    if (!row.primary.result.b.empty()) {
      any_optimum = true;
      any_gap = any_gap || (gmax && row.primary.gap > 0.0);
    }
  std::ostringstream os;
  os << gnuplot_header(r, "Optimal objective against the bandwidth K (log x), with the exact shapes' values" +
                      std::string(any_gap ? " and the gap pi/2 - G_max (right axis)." : "."),
               "comparison.csv (K,optimum,sine,triangle,square)", "optimize_convergence.png", 900, 600);
  os << "set title " << gnuplot_quote(scene_title(r) + (any_optimum ? "" : " (no K produced an optimum)")) << " noenhanced\n"
     << "set xlabel 'harmonics {/:Italic K}'\nset ylabel " << gnuplot_quote(objective_label(opt.objective)) << "\n"
     << "set logscale x\nset key outside right top noenhanced\n";
  if (any_gap) os << "set logscale y2\nset y2label 'gap {/Symbol p}/2 - {/:Italic G}_{max}'\nset y2tics\nset ytics nomirror\n";
  os << "plot ";
  bool first = true;
  if (any_optimum) {
    os << "'comparison.csv' using 1:2 with linespoints lw 2 pt 7 title 'optimum'";
    first = false;
  }
  const char* styles[] = {"dt 2", "dt 3", "dt 4"};
  for (std::size_t i = 0; i < o.references.size() && i < 3; ++i) {
    os << (first ? "" : ", \\\n     ") << "'comparison.csv' using 1:" << i + 3 << " with lines " << styles[i]
       << " lw 1 title " << gnuplot_quote("exact " + o.references[i].waveform);
    first = false;
  }
  if (any_gap)
    os << ", \\\n     'comparison.csv' using 1:((pi/2 - $2) > 0 ? pi/2 - $2 : NaN) axes x1y2 with linespoints lw 1.5 pt 6 "
          "title 'gap pi/2 - G_max'";
  os << "\n";
  return {"optimize_convergence.gp", "optimize_convergence.png", os.str()};
}

std::string run_status(const OptimizeRun& run) {
  const OptimizerSummary& s = run.result.summary;
  if (run.optimal()) return "converged";
  if (run.below_unit_peak)
    return std::string(to_string(s.termination)) + " by the solver, but NOT unit peak: peak " + text6(run.result.moments.peak) +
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
    os << "  " << pad(std::to_string(row.harmonics), 6) << pad(p.result.b.empty() ? "-" : general_text(10, p.result.objective), 15)
       << pad(text6(p.gap), 16) << pad(sci_text(1, p.worst_violation), 11) << pad(fixed_text(2, p.result.summary.seconds) + " s", 9);
    if (spec.compare_solver) os << pad(row.other ? sci_text(1, row.solver_difference) : "-", 10);
    os << run_status(p) << "\n";
    if (row.other && !row.other->optimal())
      os << "  " << pad("", 6) << to_string(row.other->solver) << " comparison " << run_status(*row.other) << "\n";
    const Certificate& c = p.certificate;
    if (c.bound) {
      const auto* scan = std::get_if<FamilyScanCertificate>(&c.detail);
      os << "  " << pad("", 6) << "certificate (" << to_string(c.kind()) << "): no waveform of the class does better than "
         << general_text(12, *c.bound) << ", gap " << sci_text(1, *c.gap) << (scan && scan->attained ? " (attained)" : "");
      // a point just outside the class (the solver's tolerance) may pass a bound for the class
      if (*c.gap < 0.0)
        os << " (the optimum breaks the constraints by " << sci_text(1, p.worst_violation) << ", within feasibility_tol, and passes the bound)";
      os << "\n";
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
       << pad(row.primary.result.b.empty() ? "-" : general_text(8, row.primary.result.objective), 14);
    for (const auto& ref : out.references) os << pad(general_text(8, ref.objective), 14);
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

nlohmann::json optimize_inputs(const OptimizeSpec& spec) { return optimize_inputs_json(spec); }
nlohmann::json optimize_outputs(const OptimizeOutput& output) { return optimize_json(output); }

void optimize_csv(const OptimizeOutput& o, const SceneResults& r, std::vector<OutputFile>& files) {
  optimize_files(o, data_digits(r.scene), files);
  if (!o.robust.empty()) robust_csv_file(o, files);
  if (o.verify) files.push_back(convergence_csv(*o.verify, "optimize_verify.csv"));
}

void optimize_plots(const OptimizeOutput& o, const SceneResults& r, std::vector<PlotScript>& scripts) {
  if (!o.rows.empty()) {
    if (!plotted_harmonics(o).empty()) scripts.push_back(optimum_g_script(r));
    scripts.push_back(convergence_script(r));
  }
  if (!o.robust.empty()) scripts.push_back(robust_plot_script(r));
  if (o.verify) convergence_plot(r, *o.verify, "optimize_verify", "simulated boundary vs averaging", scripts);
}

std::string optimize_console(const OptimizeOutput&, const SceneResults& r) {
  std::ostringstream os;
  optimize_summary(os, r);
  return os.str();
}

}  // namespace quench::app
