// [intervals]: the unstable belt-speed intervals at fixed a_T and the unstable a_T intervals at
// fixed v0, per waveform (intervals.csv).
#include <sstream>

#include "app/cost_model.hpp"
#include "app/csv_builder.hpp"
#include "app/scene_sections.hpp"

namespace quench::app {

namespace {

using nlohmann::json;

json intervals_json(const IntervalsOutput& iv) {
  json a = json::array(), v = json::array();
  for (const auto& x : iv.v0_at_a_T)
    a.push_back({{"waveform", x.waveform}, {"a_T", json_number(x.at)}, {"unstable_v0", json_intervals(x.intervals)}});
  for (const auto& x : iv.a_T_at_v0)
    v.push_back({{"waveform", x.waveform}, {"v0", json_number(x.at)}, {"unstable_a_T", json_intervals(x.intervals)}});
  return {{"at_a_T", a}, {"at_v0", v}, {"file", "intervals.csv"}};
}

void intervals_csv(const IntervalsOutput& out, const SceneResults&, std::vector<OutputFile>& files) {
  Csv c("waveform,fixed,fixed_value,lo,hi");
  for (const auto& x : out.v0_at_a_T)
    for (const auto& i : x.intervals) c.field(x.waveform).field("a_T").num(x.at).num(i.lo).num(i.hi).end();
  for (const auto& x : out.a_T_at_v0)
    for (const auto& i : x.intervals) c.field(x.waveform).field("v0").num(x.at).num(i.lo).num(i.hi).end();
  files.push_back({"intervals.csv", c.take()});
}

std::string intervals_console(const IntervalsOutput& out, const SceneResults& r) {
  std::ostringstream os;
  const std::size_t lw = label_width(r);
  os << "\nunstable intervals\n";
  for (const auto& x : out.v0_at_a_T)
    os << "  " << pad(x.waveform, lw) << "a_T = " << pad(text_number(x.at, 6), 10) << "v0 in " << intervals_text(x.intervals, 6) << "\n";
  for (const auto& x : out.a_T_at_v0)
    os << "  " << pad(x.waveform, lw) << "v0 = " << pad(text_number(x.at, 6), 11) << "a_T in " << intervals_text(x.intervals, 6) << "\n";
  return os.str();
}

}  // namespace

SectionModule intervals_section() {
  using I = IntervalsSpec;
  TypedSection<IntervalsSpec, IntervalsOutput> s;
  s.name = "intervals";
  s.example = "[intervals]\na_T = [0.05]\nv0 = [0.1]\n";
  s.summary = "Unstable v0 intervals at fixed a_T, and unstable a_T intervals at fixed v0. Writes intervals.csv.";
  s.keys = {scene_key<I>("a_T", [](I& i) -> auto& { return i.a_T; }, "dither strengths at which the unstable v0 intervals are listed",
                         checked_by_validation("each >= 0; a_T and/or v0 required")),
            scene_key<I>("v0", [](I& i) -> auto& { return i.v0; }, "belt speeds at which the unstable a_T intervals are listed",
                         checked_by_validation("finite")),
            scene_key<I>("v0_range", [](I& i) -> auto& { return i.v0_range; }, "v0 searched for the v0 intervals",
                         checked_by_validation("lo < hi, finite")),
            scene_key<I>("a_T_range", [](I& i) -> auto& { return i.a_T_range; }, "a_T searched for the a_T intervals",
                         checked_by_validation("0 <= lo < hi, finite"))};
  s.validate = validate_intervals;
  s.slots = member_slots(&Scene::intervals, &SceneResults::intervals);
  s.run = [](const Scene& scene, const IntervalsSpec& spec, BuiltScene& built, SceneResults&, const RunContext& ctx) {
    return run_intervals(scene, spec, built, ctx);
  };
  s.inputs_json = [](const IntervalsSpec& iv) {
    return json{{"a_T", json_numbers(iv.a_T)}, {"v0", json_numbers(iv.v0)}, {"v0_range", json_range(iv.v0_range)},
                {"a_T_range", json_range(iv.a_T_range)}};
  };
  s.outputs_json = [](const IntervalsOutput& iv, const SceneResults&) { return intervals_json(iv); };
  s.csv_files = intervals_csv;
  s.console = intervals_console;
  // one boundary search per waveform and listed a_T or v0; laws without a closed-form D take quadrature
  s.cost = [](const IntervalsSpec& spec, const Scene& scene, const CostContext&, CostEstimate& out) {
    using namespace cost_model;
    const double searches = static_cast<double>(scene.waveforms.size() * (spec.a_T.size() + spec.v0.size()));
    const double law = boundary_law_factor(scene);
    out.parts.push_back({"intervals: " + count_text(searches) + " boundary searches", searches * law * seconds_per_boundary, 0.0, ""});
  };
  return make_section(std::move(s));
}

}  // namespace quench::app
