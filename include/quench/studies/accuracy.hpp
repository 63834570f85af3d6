#pragma once
// Accuracy-vs-time studies: for each numerical knob of quench, the error of a quantity
// against a reference computed at much higher accuracy, and the wall time, over a range of
// settings. `quench accuracy` runs them and writes results/accuracy/ (one CSV and one log-log
// plot per study, and summary.md). The studies are grouped by layer, one file each:
//   accuracy_evaluator.cpp   averaging evaluator (panel nodes/resolution, quadrature tolerance,
//                            closed form vs general quadrature)
//   accuracy_optimizer.cpp   optimizer (harmonics K, exchange grid/tolerance, solver tolerance,
//                            per solver)
//   accuracy_integrator.cpp  integrator (step and event tolerances, R_T = 10/100/1000, smoothed
//                            friction tanh(v/ε) against exact stick-slip)
//   accuracy_verifier.cpp    verifier (Floquet multipliers against step and event tolerances,
//                            basin fraction against N)
// The library stays free of I/O: studies return data, report_accuracy.cpp writes it.
#include <array>
#include <functional>
#include <string_view>
#include <utility>
#include <string>
#include <vector>

#include "quench/core/vocabulary.hpp"
#include "quench/studies/run_context.hpp"

namespace quench::studies {

/// One setting of a knob: the error it gives and what it costs.
struct AccuracyPoint {
  double setting = 0.0;  ///< the knob's value (tolerance, node count, K, ε, R_T, …)
  double error = 0.0;    ///< |value − reference| (or the measure the study names), ≥ 0, finite
  double seconds = 0.0;  ///< wall time of computing the value at this setting (best of repeats)
  double value = 0.0;    ///< the computed quantity itself
  std::string series;    ///< a curve within the study (e.g. "nlopt_slsqp", "ipopt", "exact")
  std::string note;      ///< anything a reader needs for this point (status, counts)
  std::string label;     ///< how the setting is shown in plot and table ("" = the number itself)
};

/// One knob and one quantity: a curve (or a few, one per `series`) of error against time.
/// Members have default initializers so a study can be declared as one designated-initializer row.
struct AccuracyStudy {
  std::string name{};         ///< file stem, e.g. "evaluator_panel_nodes"
  std::string title{};        ///< plot title / table heading
  std::string knob{};         ///< what `setting` is, with unit
  std::string quantity{};     ///< what `error` measures, with unit
  std::string reference{};    ///< where the reference value comes from, and its own accuracy
  double default_setting = 0.0;  ///< quench's default for this knob (marked in plot and table)
  std::string verdict{};      ///< why the default sits where it does (where the curve bends)
  std::vector<AccuracyPoint> points{};
  /// Which way the knob tightens: +1 when larger settings are more accurate (nodes, K), −1 when
  /// smaller ones are (tolerances), 0 when the settings are not ordered (e.g. a choice of method).
  int tighter = 0;
};


/// The layers the studies are grouped by (one source file each; `quench accuracy --only`).
enum class AccuracyLayer { evaluator, optimizer, integrator, verifier };

/// `quick` runs a reduced set of settings (for tests); the full set is what results/ holds. Each
/// study reports its progress under its name through ctx (progress_for), which also stops it.
std::vector<AccuracyStudy> evaluator_accuracy_studies(bool quick, const RunContext& ctx);
std::vector<AccuracyStudy> optimizer_accuracy_studies(bool quick, const RunContext& ctx);
std::vector<AccuracyStudy> integrator_accuracy_studies(bool quick, const RunContext& ctx);
std::vector<AccuracyStudy> verifier_accuracy_studies(bool quick, const RunContext& ctx);
/// The studies of one layer (one of the four functions above).
std::vector<AccuracyStudy> accuracy_studies(AccuracyLayer layer, bool quick, const RunContext& ctx);

}  // namespace quench::studies

namespace quench {
template <>
struct EnumNames<studies::AccuracyLayer> {
  static constexpr std::array<std::pair<studies::AccuracyLayer, std::string_view>, 4> table{
      {{studies::AccuracyLayer::evaluator, "evaluator"},
       {studies::AccuracyLayer::optimizer, "optimizer"},
       {studies::AccuracyLayer::integrator, "integrator"},
       {studies::AccuracyLayer::verifier, "verifier"}}};
};
}  // namespace quench

namespace quench::studies {

}  // namespace quench::studies
