#pragma once
// [finite_rt]: waveform design at the dither frequencies a user has (studies/finite_rt_design.hpp).
// The section's spec and output, shared by its registration (finite_rt.cpp) and its report
// (finite_rt_report.cpp).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/reports.hpp"
#include "quench/studies/finite_rt_design.hpp"

namespace quench::app {

struct FiniteRtSpec {
  // Out of line: GCC 12, inlining the default construction inside make_section's parser, warns
  // that the nested vectors may be used uninitialised (they are value-initialised).
  FiniteRtSpec();
  studies::FiniteRtDesignOptions design;  ///< objective, a_T_max, starts, checks, optimizer, evaluator
  std::vector<double> R_T;                ///< one design per (normalisation, R_T, K), required
  std::vector<int> harmonics{8};
  std::vector<Normalisation> normalisations{Normalisation::unit_peak};
  std::vector<double> belt_speeds;        ///< resolved (from belt_speeds or the range)
  Range belt_speed_range{0.0, 0.0};
  int belt_speed_points = 5;
  bool belt_speeds_from_range = false;
  bool waveforms = true;                  ///< write finite_rt_waveforms.csv and its plot
};

struct FiniteRtRow {
  Normalisation normalisation = Normalisation::unit_peak;
  studies::FiniteRtDesign design;
};
using FiniteRtOutput = std::vector<FiniteRtRow>;

nlohmann::json finite_rt_json(const FiniteRtOutput& out);
/// The scene's [finite_rt] spec (for the outputs it asks for).
const FiniteRtSpec& finite_rt_spec(const SceneResults& r);
/// finite_rt.csv (one row per design and candidate) and finite_rt_waveforms.csv (the optimum and
/// averaging's optimum over one period, at each normalisation's largest K).
void finite_rt_csv(const FiniteRtOutput& out, const SceneResults& r, std::vector<OutputFile>& files);
/// finite_rt.gp (objective against R_T per candidate) and finite_rt_waveforms.gp.
void finite_rt_plots(const FiniteRtOutput& out, const SceneResults& r, std::vector<PlotScript>& scripts);
std::string finite_rt_console(const FiniteRtOutput& out);

}  // namespace quench::app
