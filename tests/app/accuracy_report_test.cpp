// The accuracy-vs-time studies (src/app/accuracy*.cpp) and their report (report_accuracy.cpp):
// the quick sets run, every point is finite with a positive time, errors fall as each knob
// tightens (a mathematical fact, not a timing), defaults come from the library's options, and
// the report writes every file without touching other layers'. No timing assertions.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>

#include "quench/studies/accuracy.hpp"
#include "quench/studies/accuracy_common.hpp"
#include "app/report_accuracy.hpp"
#include "app/reports.hpp"
#include "accuracy_test_util.hpp"
#include "app_test_util.hpp"
#include "quench/averaging/averaging.hpp"
#include "quench/optimize/optimize.hpp"
#include "quench/averaging/stability.hpp"

using namespace quench;
using namespace quench::app;
using namespace quench::studies;
namespace fs = std::filesystem;

namespace {

const std::vector<AccuracyStudy>& evaluator_quick() { return studies::test::quick_studies<AccuracyLayer::evaluator>(); }
const std::vector<AccuracyStudy>& optimizer_quick() { return studies::test::quick_studies<AccuracyLayer::optimizer>(); }
using studies::test::find_study;

// The shared checks, and the report's own layer of every study.
void check_well_formed(const std::vector<AccuracyStudy>& all, AccuracyLayer layer) {
  studies::test::check_well_formed(all, layer, studies::test::DefaultPoint::required);
  for (const auto& s : all) CHECK(accuracy_layer(s) == to_string(layer));
}

// For ordered knobs: in every series the tightest setting's error is at most the loosest's, up to
// `slack` for curves that are flat at their floor (rounding for the evaluator; the optimizer's
// optima are converged to ~1e-11, its default feasibility_tol).
void check_tightening(const std::vector<AccuracyStudy>& all, double slack) {
  for (const auto& s : all) {
    if (s.tighter == 0) continue;
    for (const auto& name : study_series(s)) {
      const SeriesTrend t = series_trend(s, name);
      if (t.points.size() < 2) continue;
      INFO(s.name << " / " << name << ": loosest " << t.points.front()->error << ", tightest " << t.points.back()->error);
      CHECK(t.points.back()->error <= t.points.front()->error + slack);
    }
  }
}

// The error of `series` at its tightest setting is below `factor` × its loosest.
void check_falls(const AccuracyStudy& s, const std::string& series, double factor) {
  const SeriesTrend t = series_trend(s, series);
  REQUIRE(t.points.size() >= 2);
  INFO(s.name << " / " << series << ": loosest " << t.points.front()->error << ", tightest " << t.points.back()->error);
  CHECK(t.points.back()->error < factor * t.points.front()->error);
}

AccuracyStudy synthetic(const std::string& name, double default_setting) {
  AccuracyStudy s;
  s.name = name;
  s.title = "synthetic " + name;
  s.knob = "tolerance";
  s.quantity = "relative error";
  s.reference = "exact";
  s.default_setting = default_setting;
  s.tighter = -1;
  for (double tol : {1e-2, 1e-6, 1e-10}) {
    AccuracyPoint p;
    p.setting = tol;
    p.series = "a, with comma";  // must not break the CSV
    p.error = tol == 1e-10 ? 0.0 : tol;  // an exact zero must be plotted (clamped), never NaN
    p.seconds = 1e-3 / std::sqrt(tol);
    p.value = 1.0 + p.error;
    p.note = "note | with pipe";
    s.points.push_back(p);
  }
  s.verdict = trend_sentence(s, "a, with comma");
  return s;
}

}  // namespace

TEST_CASE("quick evaluator accuracy studies: finite points, library defaults, errors fall as the knob tightens",
          "[accuracy][app]") {
  const auto& all = evaluator_quick();
  check_well_formed(all, AccuracyLayer::evaluator);
  check_tightening(all, 1e-14);
  const AveragingOptions a{};
  const StabilityOptions st{};
  CHECK(find_study(all, "evaluator_panel_nodes").default_setting == a.panel_nodes);
  CHECK(find_study(all, "evaluator_panel_resolution").default_setting == a.panel_resolution);
  CHECK(find_study(all, "evaluator_quadrature_rel_tol").default_setting == a.quadrature.rel_tol);
  CHECK(find_study(all, "evaluator_quadrature_abs_tol").default_setting == a.quadrature.abs_tol);
  CHECK(find_study(all, "evaluator_closed_form_vs_quadrature").default_setting == static_cast<double>(a.method));
  CHECK(find_study(all, "evaluator_area_tolerance").default_setting == st.area_rel_tol);
  // Where the knob matters, it matters by orders of magnitude.
  check_falls(find_study(all, "evaluator_panel_nodes"), "sq32 slope a=0.5 v=0.3", 1e-6);
  check_falls(find_study(all, "evaluator_panel_nodes"), "sine slope a=2 v=1", 1e-6);
  check_falls(find_study(all, "evaluator_panel_resolution"), "sq32 slope a=0.5 v=0.3", 1e-1);
  check_falls(find_study(all, "evaluator_area_tolerance"), "sq32 area", 1e-2);
  // The closed forms are exact to rounding against the independent reference.
  for (const auto& p : find_study(all, "evaluator_closed_form_vs_quadrature").points)
    if (p.label == "closed form") CHECK(p.error < 1e-14);
}

TEST_CASE("quick optimizer accuracy studies: finite points, library defaults, errors fall as the knob tightens",
          "[accuracy][app]") {
  const auto& all = optimizer_quick();
  check_well_formed(all, AccuracyLayer::optimizer);
  check_tightening(all, 1e-10);
  const OptimizerOptions o{};
  CHECK(find_study(all, "optimizer_harmonics").default_setting == o.harmonics);
  CHECK(find_study(all, "optimizer_exchange_tol").default_setting == o.feasibility_tol);
  CHECK(find_study(all, "optimizer_solver_tol").default_setting == o.x_tol_rel);
  CHECK(find_study(all, "optimizer_grid").default_setting == 4 * o.harmonics + 16);
  // The gap to π/2 shrinks with every doubling of K, for both solvers; the solvers agree.
  const AccuracyStudy& h = find_study(all, "optimizer_harmonics");
  for (const std::string series : {"nlopt_slsqp (a) peak gmax", "ipopt (a) peak gmax", "nlopt_slsqp (c) rms gmax"}) {
    const SeriesTrend t = series_trend(h, series);
    REQUIRE(t.points.size() >= 2);
    for (std::size_t i = 1; i < t.points.size(); ++i) CHECK(t.points[i]->error < t.points[i - 1]->error);
  }
  for (const auto& p : h.points)
    if (p.setting == 2 && p.series.find("(a)") != std::string::npos) CHECK(p.value == Approx(std::sqrt(1.5)).epsilon(1e-9));
  check_falls(find_study(all, "optimizer_exchange_tol"), "nlopt_slsqp", 1e-6);
  check_falls(find_study(all, "optimizer_exchange_tol_violation"), "nlopt_slsqp", 1e-6);
  check_falls(find_study(all, "optimizer_grid"), "nlopt_slsqp grid only", 1e-1);
  check_falls(find_study(all, "optimizer_solver_tol"), "nlopt_slsqp (e) rms full_quench", 1e-6);
  // The exchange loop keeps its promise on the independent dense scan.
  for (const auto& p : find_study(all, "optimizer_exchange_tol_violation").points) CHECK(p.error <= 1.5 * p.setting);
  // The certified gap closes as the exchange tolerance tightens, and is within 1e-8 at the default.
  const AccuracyStudy& c = find_study(all, "optimizer_certificate_gap");
  CHECK(c.default_setting == o.feasibility_tol);
  const auto gaps = series_trend(c, "K = 8").points;  // loose -> tight
  REQUIRE(gaps.size() == 2);
  CHECK(gaps.back()->error <= gaps.front()->error);
  CHECK(gaps.back()->error <= 1e-8);
  // Against the solver tolerance: the gap closes too; the family scan's is the solver's error
  // alone (SLSQP to x_tol_rel 1e-12 leaves ~1e-15 in a_T^L).
  const AccuracyStudy& st = find_study(all, "optimizer_certificate_gap_solver_tol");
  for (const std::string series : {"(a) peak gmax", "(e) rms full_quench"}) {
    const auto g = series_trend(st, series).points;
    REQUIRE(g.size() == 2);
    CHECK(g.back()->error <= g.front()->error);
  }
  CHECK(series_trend(st, "(e) rms full_quench").points.back()->error <= 1e-13);
  // Against K: every point certified, the family scan's gap at rounding at every K.
  const AccuracyStudy& sk = find_study(all, "optimizer_certificate_gap_harmonics");
  REQUIRE(sk.points.size() == 4);
  for (const auto& p : sk.points) {
    CHECK(std::isfinite(p.error));
    if (p.series == "(e) rms full_quench") CHECK(p.error <= 1e-13);
    else CHECK(p.error <= 1e-8);
  }
}

TEST_CASE("the accuracy report writes csv, gp, png and summary.md per layer and keeps the other layers",
          "[accuracy][app]") {
  app::test::TempDir tmp;
  const fs::path dir = tmp / "accuracy";
  const bool gnuplot = !find_on_path("gnuplot").empty();
  const AccuracyWriteReport first = write_accuracy_report({synthetic("alpha_one", 1e-6), synthetic("alpha_two", 1e-2)}, dir);
  CHECK(first.directory == fs::absolute(dir).lexically_normal());
  for (const std::string f : {"alpha_one.csv", "alpha_one.gp", "alpha_two.csv", "alpha_two.gp", "summary.md"})
    CHECK(fs::exists(dir / f));
  if (gnuplot) {
    CHECK(fs::exists(dir / "alpha_one.png"));
    CHECK(first.notes.empty());
  }
  // CSV: the header, one row per point, commas in free text replaced, the zero error kept as 0.
  const std::string csv = app::test::read_file(dir / "alpha_one.csv");
  CHECK(csv.rfind("setting,series,value,error,seconds,note,label\n", 0) == 0);
  std::size_t rows = 0;
  for (char c : csv) rows += c == '\n';
  CHECK(rows == 4);
  CHECK(csv.find("a; with comma") != std::string::npos);
  CHECK(csv.find("nan") == std::string::npos);
  CHECK(csv.find("inf") == std::string::npos);
  // The script clamps errors for the log axis and says so, marks the default and labels points.
  const std::string gp = app::test::read_file(dir / "alpha_one.gp");
  CHECK(gp.find("set logscale xy") != std::string::npos);
  CHECK(gp.find("err(e) = (e > floor ? e : floor)") != std::string::npos);
  CHECK(gp.find("drawn at 1e-17") != std::string::npos);
  CHECK(gp.find("quench default (1e-06)") != std::string::npos);
  CHECK(gp.find("with labels") != std::string::npos);

  // A second layer merges in: the first layer's files and section stay.
  write_accuracy_report({synthetic("beta_one", 1e-10)}, dir, {false});
  CHECK(fs::exists(dir / "alpha_one.csv"));
  CHECK(fs::exists(dir / "beta_one.csv"));
  if (gnuplot) CHECK(fs::exists(dir / "alpha_one.png"));
  std::string md = app::test::read_file(dir / "summary.md");
  CHECK(md.find("### synthetic alpha_one") != std::string::npos);
  CHECK(md.find("### synthetic beta_one") != std::string::npos);
  CHECK(md.find("note \\| with pipe") != std::string::npos);
  CHECK(md.find("**1e-10** ◀") != std::string::npos);

  // Rewriting a layer replaces its section (no duplicate, a dropped study disappears from it).
  write_accuracy_report({synthetic("alpha_one", 1e-6)}, dir, {false});
  md = app::test::read_file(dir / "summary.md");
  CHECK(md.find("### synthetic alpha_one") == md.rfind("### synthetic alpha_one"));
  CHECK(md.find("### synthetic alpha_two") == std::string::npos);
  CHECK(md.find("### synthetic beta_one") != std::string::npos);
  CHECK(md.find("## Alpha") < md.find("## Beta"));
  // Nothing half-written is left beside the directory.
  for (const auto& e : fs::directory_iterator(tmp.path())) CHECK(e.path().filename().string().rfind(".accuracy", 0) != 0);
}

TEST_CASE("trend sentences are computed from the points: floor, bend and the default's place", "[accuracy][app]") {
  AccuracyStudy s = synthetic("alpha_one", 1e-6);
  const SeriesTrend t = series_trend(s, "a, with comma");
  REQUIRE(t.points.size() == 3);
  CHECK(t.points.front()->setting == 1e-2);  // loosest first for a tolerance
  CHECK(t.floor == 0.0);
  REQUIRE(t.bend != nullptr);
  CHECK(t.bend->setting == 1e-10);
  REQUIRE(t.default_point != nullptr);
  CHECK(t.default_index == 1);
  const std::string v = trend_sentence(s, "a, with comma");
  CHECK(v.find("the default 1e-06 gives 1e-06") != std::string::npos);
  CHECK(v.find("bends") != std::string::npos);
  // With a noise level of 1e-5 the default is already at the floor.
  const std::string w = trend_sentence(s, "a, with comma", "", 1e-5);
  CHECK(w.find("the first setting within 10x of the floor") != std::string::npos);
}

TEST_CASE("quench accuracy --only evaluator --quick --no-plots writes the evaluator layer only", "[accuracy][app][cli]") {
  app::test::TempDir tmp;
  const fs::path dir = tmp / "acc";
  fs::create_directories(dir);
  app::test::write_file(dir / "integrator_keep.csv", "kept\n");
  const auto r = app::test::run_quench("accuracy --only evaluator --quick --no-plots --out " + app::test::shell_quote(dir.string()), tmp.path());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(fs::exists(dir / "evaluator_panel_nodes.csv"));
  CHECK(fs::exists(dir / "evaluator_panel_nodes.gp"));
  CHECK(fs::exists(dir / "summary.md"));
  CHECK(!fs::exists(dir / "optimizer_harmonics.csv"));
  CHECK(app::test::read_file(dir / "integrator_keep.csv") == "kept\n");
  CHECK(r.output.find("evaluator_panel_nodes:") != std::string::npos);
  const auto bad = app::test::run_quench("accuracy --only nothing", tmp.path());
  CHECK(bad.status == 2);
}
