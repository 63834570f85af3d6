#include <cmath>
#include <limits>

#include "app/scene_sections.hpp"
#include "app/boundary_branches.hpp"
#include "app/csv_builder.hpp"
#include "app/output_detail.hpp"
#include "app/reports.hpp"
#include "quench/core/error.hpp"

namespace quench::app {

std::string csv_number(double x, int digits) { return std::isfinite(x) ? format_number(x, digits) : std::string(); }

namespace {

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

}  // namespace

std::vector<OutputFile> csv_files(const SceneResults& r) {
  std::vector<OutputFile> files;
  if (r.table) {
    Csv t("waveform,shape,normalisation,G_max,mean_G2,peak,rms");
    for (const auto& row : r.table->rows) {
      t.field(row.label).field(row.shape).field(std::string(to_string(row.normalisation)));
      t.num(row.moments.G_max).num(row.moments.mean_G2).num(row.moments.peak).num(row.moments.rms).end();
    }
    files.push_back({"table.csv", t.take()});
    if (!r.table->series.empty()) {
      Csv s("harmonics,normalisation,G_max,mean_G2,peak,rms");
      for (const auto& row : r.table->series) {
        s.integer(row.harmonics).field(std::string(to_string(row.normalisation)));
        s.num(row.moments.G_max).num(row.moments.mean_G2).num(row.moments.peak).num(row.moments.rms).end();
      }
      files.push_back({"series.csv", s.take()});
    }
  }
  if (r.friction_curves) {
    Csv c("waveform,a_T,v,mu_bar,slope", data_digits(r.scene));
    for (const auto& curve : r.friction_curves->curves) {
      // Reduced: every s-th point (s counts the intervals between points), both ends kept.
      const std::size_t n = curve.points.size();
      const std::size_t stride = r.scene.full_data || n < 2 ? 1 : grid_stride(n - 1, curve_points - 1);
      for (std::size_t k = 0; k < n; ++k) {
        if (!keep_point(k, n, stride)) continue;
        const auto& p = curve.points[k];
        c.field(curve.waveform).num(curve.a_T).num(p.v);
        c.num_if(p.defined, p.mu_bar).num_if(p.defined && !p.singular, p.slope).end();
      }
    }
    files.push_back({"friction_curves.csv", c.take()});
  }
  if (r.intervals) {
    Csv c("waveform,fixed,fixed_value,lo,hi");
    for (const auto& x : r.intervals->v0_at_a_T)
      for (const auto& i : x.intervals) c.field(x.waveform).field("a_T").num(x.at).num(i.lo).num(i.hi).end();
    for (const auto& x : r.intervals->a_T_at_v0)
      for (const auto& i : x.intervals) c.field(x.waveform).field("v0").num(x.at).num(i.lo).num(i.hi).end();
    files.push_back({"intervals.csv", c.take()});
  }
  if (r.points) {
    Csv c("waveform,a_T,v0,D,unstable");
    for (const auto& v : r.points->verdicts) c.field(v.waveform).num(v.a_T).num(v.v0).num(v.D).integer(v.unstable ? 1 : 0).end();
    files.push_back({"points.csv", c.take()});
  }
  if (r.map) {
    Csv m("waveform,a_T,v0,D,unstable", data_digits(r.scene));
    for (const auto& w : r.map->waveforms) {
      const std::size_t nv = w.map.v0.size();
      // Reduced: every s-th cell of each axis, computed values only (no resampling).
      const std::size_t cap = r.scene.full_data ? std::numeric_limits<std::size_t>::max() : map_cells_per_axis;
      const std::size_t si = grid_stride(w.map.a_T.size(), cap), sj = grid_stride(nv, cap);
      for (std::size_t i = 0; i < w.map.a_T.size(); i += si)
        for (std::size_t j = 0; j < nv; j += sj) {
          const double D = w.map.D[i * nv + j];
          m.field(w.waveform).num(w.map.a_T[i]).num(w.map.v0[j]).num(D).integer(D < 0.0 ? 1 : 0).end();
        }
    }
    files.push_back({"map.csv", m.take()});
    bool any_boundaries = false;
    for (const auto& w : r.map->waveforms) any_boundaries = any_boundaries || !w.boundaries.empty();
    if (any_boundaries) {
      // One block of rows per branch (boundary_branches.hpp), a_T ascending in each: a plot draws
      // each band as its own curve, never a zigzag between two bands at one a_T.
      Csv b("waveform,a_T,v_lo,v_hi,branch");
      for (const auto& w : r.map->waveforms) {
        const auto branches = boundary_branches(w.boundaries);
        for (int n = branch_count(branches), branch = 0; branch < n; ++branch)
          for (std::size_t c = 0; c < w.boundaries.size(); ++c)
            for (std::size_t k = 0; k < w.boundaries[c].unstable_v0.size(); ++k) {
              if (branches[c][k] != branch) continue;
              const Interval& i = w.boundaries[c].unstable_v0[k];
              b.field(w.waveform).num(w.boundaries[c].a_T).num(i.lo).num(i.hi).integer(branch).end();
            }
      }
      files.push_back({"boundaries.csv", b.take()});
    }
  }
  if (r.optimize) optimize_files(*r.optimize, data_digits(r.scene), files);
  if (r.optimize && !r.optimize->robust.empty()) robust_csv_file(*r.optimize, files);
  if (r.optimize && r.optimize->verify) files.push_back(convergence_csv(*r.optimize->verify, "optimize_verify.csv"));
  if (r.simulate) simulate_csv_files(r, files);
  if (r.verify) files.push_back(convergence_csv(*r.verify, "verify.csv"));
  if (r.pareto) pareto_csv_files(*r.pareto, data_digits(r.scene), files);
  if (r.basin) basin_csv_files(r, files);
  for (const auto& [name, output] : r.registered)
    if (const auto& f = find_section_module(name)->csv_files) f(output, files);
  return files;
}

}  // namespace quench::app
