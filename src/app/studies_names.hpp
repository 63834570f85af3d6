#pragma once
// The studies layer's names the app uses unqualified (Scene, MapSpec, run_map, ...): explicit
// using-declarations instead of a using-directive, so an app header brings in exactly these and
// nothing else the studies layer may add later.
#include "quench/studies/accuracy.hpp"
#include "quench/studies/accuracy_common.hpp"
#include "quench/studies/jobs.hpp"
#include "quench/studies/notices.hpp"
#include "quench/studies/observers.hpp"
#include "quench/studies/run_context.hpp"
#include "quench/studies/scene.hpp"
#include "quench/studies/scene_errors.hpp"

namespace quench::app {

namespace exit_code = studies::exit_code;
using studies::AccuracyLayer, studies::AccuracyPoint, studies::AccuracyStudy, studies::BasinMapCell;
using studies::BasinMapOutput, studies::BasinMapSpec, studies::BasinOutput, studies::BasinParameter;
using studies::BasinSpec, studies::BasinSweepPoint, studies::BasinSweepSpec, studies::BoundaryColumn;
using studies::BuiltScene, studies::ConvergenceEnd, studies::ConvergenceOutput, studies::ConvergencePoint;
using studies::ConvergenceSpec, studies::CurvePoint, studies::FloquetEdge, studies::FloquetOutput;
using studies::FloquetRun, studies::FloquetSweep, studies::FrictionCurve, studies::FrictionCurvesOutput;
using studies::FrictionCurvesSpec, studies::FrictionSpec, studies::Interrupted, studies::IntervalsAt;
using studies::IntervalsOutput, studies::IntervalsSpec, studies::LabelledWaveform, studies::MapOutput;
using studies::MapSpec, studies::MaybeValue, studies::Notice, studies::Notices, studies::OptimizeOutput;
using studies::OptimizeRow, studies::OptimizeRun, studies::OptimizeSpec, studies::ParetoMark, studies::ParetoOptimum;
using studies::ParetoOutput, studies::ParetoSpec, studies::PointVerdict, studies::PointsOutput, studies::PointsSpec;
using studies::ProgressFactory, studies::Range, studies::ReferenceValue, studies::RobustRow, studies::RobustSpec;
using studies::RunContext, studies::RunStats, studies::SampleSpan, studies::Scene, studies::SceneError;
using studies::ScopedTiming, studies::SeriesRow, studies::SeriesTrend, studies::ShapeKeyword, studies::SimEffect;
using studies::SimFloquetSpec, studies::SimInitial, studies::SimNormalSpec, studies::SimOutputsSpec;
using studies::SimPoint, studies::SimRun, studies::SimSweep, studies::SimTangentialSpec, studies::SimVerdict;
using studies::SimVerdictSpec, studies::SimulateOutput, studies::SimulateSpec, studies::SourceRef;
using studies::StopSource, studies::StopToken, studies::StoppedRun, studies::StudyItem, studies::SweepRuns;
using studies::TableOutput, studies::TableRow, studies::TableSpec, studies::ThresholdsOutput, studies::ThresholdsSpec;
using studies::Timing, studies::WallTime, studies::WaveformInfo, studies::WaveformMap, studies::WaveformSpec;
using studies::WaveformThresholds, studies::accuracy_studies, studies::averaging_unstable_D_T, studies::bisect_flag;
using studies::build_waveform, studies::check_waveform_label, studies::closest_match, studies::default_label;
using studies::default_scene, studies::describe, studies::edit_distance, studies::evaluator_accuracy_studies;
using studies::finish_study, studies::integrator_accuracy_studies, studies::linspace, studies::log_log_slope;
using studies::measure_run, studies::objective_context, studies::optimizer_accuracy_studies;
using studies::optimum_waveform, studies::point_label, studies::projected_seconds, studies::publication_map_cells;
using studies::publication_map_points, studies::publication_map_runs, studies::report_progress;
using studies::resolved_range, studies::rethrow_in_optimize, studies::rethrow_in_scene, studies::run_basin;
using studies::run_convergence, studies::run_curves, studies::run_floquet, studies::run_intervals, studies::run_map;
using studies::run_optimize, studies::run_pareto, studies::run_points, studies::run_simulate, studies::run_table;
using studies::run_thresholds, studies::scenario_label, studies::scene_fail, studies::scene_number;
using studies::seconds_since, studies::series_trend, studies::study_items;
using studies::study_series, studies::sweep_runs, studies::time_best, studies::trend_sentence;
using studies::unknown_name_message, studies::validate_basin, studies::validate_convergence;
using studies::validate_long_run, studies::validate_optimize, studies::validate_pareto, studies::validate_scene_inputs;
using studies::validate_simulate, studies::verifier_accuracy_studies;
using studies::publication_projected_cores, studies::validate_table, studies::validate_friction_curves;
using studies::validate_thresholds, studies::validate_intervals, studies::validate_points, studies::validate_map;
using studies::validate_verify;

}  // namespace quench::app
