// [thresholds]: the named thresholds of every waveform — closed forms where the law has them
// (Stribeck: v_2^S, a_T^L, v_1^S; decreasing: v_2^D) beside the general machinery's numbers.
#include <sstream>

#include "app/scene_sections.hpp"

namespace quench::app {

namespace {

using nlohmann::json;

/// (32) fails for the waveform: the closed forms a_T^L and v_1^S are not its thresholds.
bool condition_32_fails(const WaveformThresholds& w) { return w.condition_32 && !w.condition_32->holds(); }

std::string condition_32_text(const WaveformThresholds& w) {
  return "(32) fails for a_T >= a_T^L: " + condition_32_failure_text(*w.condition_32) +
         ", unstable below a_T G_max, so the closed-form a_T^L and v_1^S do not hold; the numerical ones do";
}

json thresholds_json(const ThresholdsOutput& t) {
  json list = json::array();
  for (const auto& w : t.waveforms) {
    json closed = json::object();
    if (w.closed_form_law == "stribeck") {
      put_maybe(closed, "v2S", w.v2S);
      put_maybe(closed, "aL", w.aL);
      put_maybe(closed, "v1S", w.v1S);
      // only when it fails, so the results of waveforms that satisfy (32) keep their bytes
      if (condition_32_fails(w)) {
        closed["condition_32"] = condition_32_json(*w.condition_32);
        closed["condition_32"]["note"] = condition_32_text(w);
      }
    } else if (w.closed_form_law == "decreasing") {
      put_maybe(closed, "v2D", w.v2D);
    }
    json numerical = json::object();
    put_maybe(numerical, "v_upper_undithered", w.v_upper_undithered);
    put_maybe(numerical, "a_full_quench", w.a_full_quench);
    put_maybe(numerical, "v_nose", w.v_nose);
    json entry{{"waveform", w.waveform}, {"numerical", numerical}};
    if (w.closed_form_law.empty()) {
      entry["closed_form"] = nullptr;
      entry["closed_form_reason"] = "no closed forms for this friction law";
    } else {
      entry["closed_form"] = closed;
    }
    list.push_back(entry);
  }
  return {{"waveforms", list}};
}

std::string thresholds_console(const ThresholdsOutput& out, const SceneResults& r) {
  std::ostringstream os;
  const std::size_t lw = label_width(r);
  const auto maybe = [](const MaybeValue& m) { return m.value ? text_number(*m.value, 6) : std::string("none"); };
  os << "\nthresholds\n";
  for (const auto& t : out.waveforms) {
    os << "  " << pad(t.waveform, lw);
    // The paper's symbols on both lines (JSON keys: docs/guide/results.md): v_2 upper undithered
    // boundary, a_T^L full-quench strength, v_1 belt speed at the nose of the unstable region.
    const std::string law = t.closed_form_law == "stribeck" ? "^S" : t.closed_form_law == "decreasing" ? "^D" : "";
    if (t.closed_form_law == "stribeck") {
      os << "closed form: v_2^S = " << maybe(t.v2S) << ", a_T^L = " << maybe(t.aL) << ", v_1^S = " << maybe(t.v1S) << "\n  "
         << pad("", lw);
      if (condition_32_fails(t)) os << "             " << condition_32_text(t) << "\n  " << pad("", lw);
    }
    else if (t.closed_form_law == "decreasing")
      os << "closed form: v_2^D = " << maybe(t.v2D) << "\n  " << pad("", lw);
    os << "numerical:   v_2" << law << " = " << maybe(t.v_upper_undithered) << ", a_T^L = " << maybe(t.a_full_quench) << ", v_1"
       << law << " = " << maybe(t.v_nose) << "\n";
  }
  return os.str();
}

void thresholds_notices(const ThresholdsOutput& out, const SceneResults&, Notices& notices) {
  for (const auto& t : out.waveforms)
    if (condition_32_fails(t)) notices.warn("thresholds", t.waveform + ": " + condition_32_text(t));
}

}  // namespace

SectionModule thresholds_section() {
  using T = ThresholdsSpec;
  TypedSection<ThresholdsSpec, ThresholdsOutput> s;
  s.name = "thresholds";
  s.example = "[thresholds]\n";
  s.summary = "The named thresholds of every waveform (closed forms where the law has them, and by the general machinery); "
              "in result.json.";
  s.keys = {scene_key<T>("v0_range", [](T& t) -> auto& { return t.v0_range; }, "belt speeds searched for the thresholds",
                         checked_by_validation("lo < hi, finite")),
            scene_key<T>("a_T_max", [](T& t) -> auto& { return t.a_T_max; }, "largest dither strength searched (full quench)",
                         checked_by_validation("> 0"))};
  s.validate = validate_thresholds;
  s.slots = member_slots(&Scene::thresholds, &SceneResults::thresholds);
  s.run = [](const Scene& scene, const ThresholdsSpec& spec, BuiltScene& built, SceneResults&, const RunContext& ctx) {
    return run_thresholds(scene, spec, built, ctx);
  };
  s.inputs_json = [](const ThresholdsSpec& t) { return json{{"v0_range", json_range(t.v0_range)}, {"a_T_max", json_number(t.a_T_max)}}; };
  s.outputs_json = [](const ThresholdsOutput& t, const SceneResults&) { return thresholds_json(t); };
  s.console = thresholds_console;
  s.incomplete = thresholds_notices;
  return make_section(std::move(s));
}

}  // namespace quench::app
