// [damping_margin]: how much viscous damping steady sliding needs at given (a_T, v0) points.
// Steady sliding is stable when D = 2ζ + F μ̄'(v0) > 0 (model.md, eq. 20), so the critical damping
// ratio is ζ_c = −F μ̄'(v0) / 2 (≤ 0: stable without any damping) and the scene's ζ has the margin
// ζ − ζ_c = D / 2. One row per waveform and point, from one EffectiveFriction evaluation each.
//
// The whole section is this file plus one line in scene_sections.cpp (docs/extending.md).
#include <cmath>
#include <cstdio>

#include "app/csv_builder.hpp"
#include "app/scene_sections.hpp"
#include "quench/averaging/averaging.hpp"

namespace quench::app {

namespace {

struct DampingMarginSpec {
  std::vector<std::array<double, 2>> at;  ///< (a_T, v0) pairs, required
};

struct DampingMarginRow {
  std::string waveform;
  double a_T = 0.0, v0 = 0.0;
  double mu_bar = 0.0;     ///< μ̄(v0)
  double slope = 0.0;      ///< μ̄'(v0)
  double zeta_crit = 0.0;  ///< −F μ̄'(v0) / 2
  double margin = 0.0;     ///< ζ − ζ_c = D / 2
};
using DampingMarginOutput = std::vector<DampingMarginRow>;

DampingMarginOutput run(const Scene& scene, const DampingMarginSpec& spec, BuiltScene& built, SceneResults&, const RunContext&) {
  DampingMarginOutput out;
  for (std::size_t w = 0; w < built.waveforms.size(); ++w)
    for (const auto& [a_T, v0] : spec.at) {
      const EffectiveFriction column(*built.law, built.waveforms[w], a_T, scene.averaging);
      const EffectiveFrictionPoint p = column.evaluate(v0);
      DampingMarginRow row{scene.waveforms[w].label, a_T, v0, p.value, p.slope, 0.0, 0.0};
      row.zeta_crit = -0.5 * scene.system.F * p.slope;
      row.margin = scene.system.zeta - row.zeta_crit;
      out.push_back(row);
    }
  return out;
}

}  // namespace

SectionModule damping_margin_section() {
  TypedSection<DampingMarginSpec, DampingMarginOutput> s;
  s.name = "damping_margin";
  s.example = "[damping_margin]\nat = [[0.05, 0.1]]\n";
  s.summary =
      "The critical damping ratio zeta_c = -F mu_bar'(v0)/2 of steady sliding at each (a_T, v0) point, for every "
      "waveform, and the scene's margin zeta - zeta_c (= D/2; > 0 is stable). Writes damping_margin.csv.";
  s.keys = {scene_key<DampingMarginSpec>("at", [](DampingMarginSpec& d) -> auto& { return d.at; },
                                         "(a_T, v0) points: dither strength a_T >= 0 and belt speed v0 > 0")};
  s.check = [](const Section& sec, DampingMarginSpec& spec) {
    if (spec.at.empty()) sec.fail("at", "missing: give at least one [a_T, v0] point");
    for (const auto& [a_T, v0] : spec.at)
      if (!(a_T >= 0.0) || !(v0 > 0.0))
        sec.fail("at", "needs a_T >= 0 and v0 > 0, got [" + scene_number(a_T) + ", " + scene_number(v0) + "]");
  };
  s.slots = registered_slots<DampingMarginSpec, DampingMarginOutput>(s.name);
  s.run = run;
  s.outputs_json = [](const DampingMarginOutput& rows, const SceneResults&) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& r : rows)
      j.push_back({{"waveform", r.waveform}, {"a_T", r.a_T}, {"v0", r.v0}, {"mu_bar", r.mu_bar}, {"slope", r.slope},
                   {"zeta_crit", r.zeta_crit}, {"margin", r.margin}, {"stable", r.margin > 0.0}});
    return j;
  };
  s.csv_files = [](const DampingMarginOutput& rows, const SceneResults&, std::vector<OutputFile>& files) {
    Csv csv("waveform,a_T,v0,mu_bar,slope,zeta_crit,margin");
    for (const auto& r : rows) {
      csv.field(r.waveform).num(r.a_T).num(r.v0).num(r.mu_bar).num(r.slope).num(r.zeta_crit).num(r.margin);
      csv.end();
    }
    files.push_back({"damping_margin.csv", csv.take()});
  };
  s.console = [](const DampingMarginOutput& rows, const SceneResults&) {
    std::string text = "damping margin (zeta_c = -F mu_bar'/2; margin = zeta - zeta_c, > 0 stable):\n";
    char line[200];
    for (const auto& r : rows) {
      std::snprintf(line, sizeof line, "  %-22s a_T=%-8.4g v0=%-8.4g zeta_c=%-11.4g margin=%-11.4g %s\n",
                    r.waveform.c_str(), r.a_T, r.v0, r.zeta_crit, r.margin, r.margin > 0.0 ? "stable" : "unstable");
      text += line;
    }
    return text;
  };
  return make_section(std::move(s));
}

}  // namespace quench::app
