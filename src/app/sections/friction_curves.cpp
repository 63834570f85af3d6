// [friction_curves]: the effective friction mu_bar(v) and its slope, one curve per waveform and
// dither strength a_T (friction_curves.csv, friction_curves.png).
#include <cmath>
#include <sstream>

#include "app/csv_builder.hpp"
#include "app/output_detail.hpp"
#include "app/scene_sections.hpp"

namespace quench::app {

namespace {

using nlohmann::json;

json curves_json(const FrictionCurvesOutput& c) {
  // The curves themselves are in friction_curves.csv (shortest round-trip numbers); the JSON
  // keeps one summary per curve so result.json stays small.
  json curves = json::array();
  for (const auto& curve : c.curves) {
    std::size_t crossing = 0;
    for (const auto& p : curve.points) crossing += p.sign_change ? 1 : 0;
    curves.push_back({{"waveform", curve.waveform}, {"a_T", json_number(curve.a_T)}, {"kernel", curve.kernel},
                      {"points", curve.points.size()}, {"points_with_sign_change", crossing}});
  }
  return {{"curves", curves}, {"file", "friction_curves.csv"},
          {"columns", {"waveform", "a_T", "v", "mu_bar", "slope"}},
          {"note", "mu_bar and slope are empty in the CSV where friction is set-valued (v = 0 with a_T = 0); slope is empty "
                   "where |v| = a_T G_max to rounding (a square-root singularity: no finite slope)"}};
}

void curves_csv(const FrictionCurvesOutput& out, const SceneResults& r, std::vector<OutputFile>& files) {
  Csv c("waveform,a_T,v,mu_bar,slope", data_digits(r.scene));
  for (const auto& curve : out.curves) {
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

PlotScript curves_script(const FrictionCurvesOutput& out, const SceneResults& r) {
  const auto& curves = out.curves;
  std::vector<std::string> waveforms;
  for (const auto& c : curves)
    if (waveforms.empty() || waveforms.back() != c.waveform) waveforms.push_back(c.waveform);
  const int n = static_cast<int>(waveforms.size());
  const int cols = n == 1 ? 1 : 2;
  const int rows = (n + cols - 1) / cols;
  const int height = rows <= 1 ? 600 : 380 * rows;
  std::ostringstream os;
  os << gnuplot_header(r, "Effective friction mu_bar(v) (13): one panel per waveform, one curve per a_T.",
                       "friction_curves.csv (waveform,a_T,v,mu_bar,slope)", "friction_curves.png", 900, height);
  os << "set xlabel 'slow slip velocity v'\nset ylabel 'effective friction {/:Italic μ̄}(v)'\n"
     << "set key top left font ',8'\n"
     << "set multiplot layout " << rows << "," << cols << " title " << gnuplot_quote(scene_title(r)) << " noenhanced\n";
  for (const auto& w : waveforms) {
    os << "set title " << gnuplot_quote(w) << " noenhanced\n";
    os << "plot ";
    bool first = true;
    int lt = 1;
    for (const auto& c : curves) {
      if (c.waveform != w) continue;
      if (!first) os << ", \\\n     ";
      first = false;
      const std::string a = csv_number(c.a_T);
      os << "'friction_curves.csv' using 3:((strcol(1) eq " << gnuplot_quote(w) << " && strcol(2) eq " << gnuplot_quote(a)
         << ") ? $4 : NaN) with lines lt " << lt++ << " lw 1.5 title " << gnuplot_quote("a_T = " + format_number(c.a_T, 6));
    }
    os << "\n";
  }
  os << "unset multiplot\n";
  return {"friction_curves.gp", "friction_curves.png", os.str()};
}

std::string curves_console(const FrictionCurvesOutput& out, const SceneResults& r) {
  std::ostringstream os;
  const std::size_t lw = label_width(r);
  const auto& c = out.curves;
  const auto g = [](double x) { return text_number(x, 6); };
  os << "\nfriction curves: " << c.size() << " curves (waveform x a_T)";
  if (!c.empty()) os << ", " << c.front().points.size() << " points each";
  os << "\n";
  for (const auto& curve : c) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& p : curve.points)
      if (p.defined && !p.singular) {  // a singular point's "slope" is a rounding artefact
        lo = std::min(lo, p.slope);
        hi = std::max(hi, p.slope);
      }
    os << "  " << pad(curve.waveform, lw) << "a_T = " << pad(g(curve.a_T), 10) << "kernel " << pad(curve.kernel, 24)
       << "slope in [" << g(lo) << ", " << g(hi) << "]\n";
  }
  return os.str();
}

KeyTable<FrictionCurvesSpec> curves_keys() {
  using F = FrictionCurvesSpec;
  return {custom_key<F>(
              "a_T_over_v_m", detail::KeyCodec<std::vector<double>>::type, "dither strengths a_T as multiples of the law's velocity scale v_m",
              "each a_T >= 0; exclusive with a_T; waveforms x a_T x points <= 10^7",
              [](const Section& s, F& f) {
                if (auto v = s.number_list("a_T_over_v_m")) f.a_T_over_v_m = *v;
              },
              [](const F& f) { return detail::KeyCodec<std::vector<double>>::text(f.a_T_over_v_m); }),
          custom_key<F>(
              "a_T", detail::KeyCodec<std::vector<double>>::type, "dither strengths a_T themselves", "each >= 0; exclusive with a_T_over_v_m; waveforms x a_T x points <= 10^7",
              [](const Section& s, F& f) {
                if (auto v = s.number_list("a_T")) {
                  f.a_T_given_over_v_m = false;
                  f.a_T_over_v_m.clear();
                  f.a_T = *v;
                }
              },
              [](const F& f) { return detail::KeyCodec<std::vector<double>>::text(f.a_T); }),
          scene_key<F>("v_range", [](F& f) -> auto& { return f.v_range; }, "slow slip velocities v of the curves",
                       checked_by_validation("lo < hi, finite")),
          scene_key<F>("points", [](F& f) -> auto& { return f.points; }, "points per curve, equally spaced on v_range",
                       checked_by_validation("in [2, 100000]"))};
}

}  // namespace

SectionModule friction_curves_section() {
  TypedSection<FrictionCurvesSpec, FrictionCurvesOutput> s;
  s.name = "friction_curves";
  s.example = "[friction_curves]\na_T_over_v_m = [0.5]\npoints = 11\n";
  s.summary = "The effective friction mu_bar(v) and its slope per waveform and dither strength. Writes friction_curves.csv "
              "and friction_curves.png.";
  s.keys = curves_keys();
  s.check = [](const Section& sec, FrictionCurvesSpec&) {
    if (sec.has("a_T_over_v_m") && sec.has("a_T")) sec.fail("a_T", "give exactly one of a_T_over_v_m and a_T");
  };
  s.validate = validate_friction_curves;
  s.slots = member_slots(&Scene::friction_curves, &SceneResults::friction_curves);
  s.run = [](const Scene& scene, const FrictionCurvesSpec& spec, BuiltScene& built, SceneResults&, const RunContext& ctx) {
    return run_curves(scene, spec, built, ctx);
  };
  s.inputs_json = [](const FrictionCurvesSpec& fc) {
    json j{{"a_T", json_numbers(fc.a_T)}, {"v_range", json_range(fc.v_range)}, {"points", fc.points}};
    if (fc.a_T_given_over_v_m) j["a_T_over_v_m"] = json_numbers(fc.a_T_over_v_m);
    return j;
  };
  s.outputs_json = [](const FrictionCurvesOutput& c, const SceneResults&) { return curves_json(c); };
  s.csv_files = curves_csv;
  s.plot_scripts = [](const FrictionCurvesOutput& c, const SceneResults& r, std::vector<PlotScript>& scripts) {
    if (!c.curves.empty()) scripts.push_back(curves_script(c, r));
  };
  s.console = curves_console;
  return make_section(std::move(s));
}

}  // namespace quench::app
