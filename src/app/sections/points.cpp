// [points]: the stability criterion D = 2 zeta + F mu_bar'(v0) and its verdict at given
// (a_T, v0) points, per waveform (points.csv).
#include <sstream>

#include "app/csv_builder.hpp"
#include "app/scene_sections.hpp"

namespace quench::app {

namespace {

using nlohmann::json;

json points_json(const PointsOutput& p) {
  json list = json::array();
  for (const auto& v : p.verdicts)
    list.push_back({{"waveform", v.waveform}, {"a_T", json_number(v.a_T)}, {"v0", json_number(v.v0)}, {"D", json_number(v.D)},
                    {"verdict", v.unstable ? "unstable" : "stable"}});
  return {{"verdicts", list}};
}

void points_csv(const PointsOutput& out, const SceneResults&, std::vector<OutputFile>& files) {
  Csv c("waveform,a_T,v0,D,unstable");
  for (const auto& v : out.verdicts) c.field(v.waveform).num(v.a_T).num(v.v0).num(v.D).integer(v.unstable ? 1 : 0).end();
  files.push_back({"points.csv", c.take()});
}

std::string points_console(const PointsOutput& out, const SceneResults& r) {
  std::ostringstream os;
  const std::size_t lw = label_width(r);
  const auto g = [](double x) { return text_number(x, 6); };
  os << "\nstability verdicts (D = 2 zeta + F mu_bar'(v0); unstable where D < 0)\n";
  for (const auto& v : out.verdicts)
    os << "  " << pad(v.waveform, lw) << "a_T = " << pad(g(v.a_T), 10) << "v0 = " << pad(g(v.v0), 10) << "D = " << pad(g(v.D), 14)
       << (v.unstable ? "UNSTABLE" : "stable") << "\n";
  return os.str();
}

}  // namespace

SectionModule points_section() {
  using P = PointsSpec;
  TypedSection<PointsSpec, PointsOutput> s;
  s.name = "points";
  s.example = "[points]\nat = [[0.05, 0.1]]\n";
  s.summary = "The stability criterion D and the verdict at given (a_T, v0) points. Writes points.csv.";
  s.keys = {scene_key<P>("at", [](P& p) -> auto& { return p.at; }, "(a_T, v0) points at which D and the verdict are reported",
                         checked_by_validation("at least one; a_T >= 0, v0 finite"))};
  s.validate = validate_points;
  s.slots = member_slots(&Scene::points, &SceneResults::points);
  s.run = [](const Scene& scene, const PointsSpec& spec, BuiltScene& built, SceneResults&, const RunContext& ctx) {
    return run_points(scene, spec, built, ctx);
  };
  s.inputs_json = [](const PointsSpec& p) {
    json at = json::array();
    for (const auto& [a_T, v0] : p.at) at.push_back(json::array({json_number(a_T), json_number(v0)}));
    return json{{"at", at}};
  };
  s.outputs_json = [](const PointsOutput& p, const SceneResults&) { return points_json(p); };
  s.csv_files = points_csv;
  s.console = points_console;
  return make_section(std::move(s));
}

}  // namespace quench::app
