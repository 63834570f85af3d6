#include "app/builtin_section_keys.hpp"

namespace quench::app {

const KeyTable<SystemParams>& system_keys() {
  using S = SystemParams;
  static const KeyTable<S> keys{
      scene_key<S>("zeta", [](S& s) -> auto& { return s.zeta; }, "damping ratio zeta of (1)",
                   checked_by_validation(">= 0")),
      scene_key<S>("F", [](S& s) -> auto& { return s.F; }, "normal-load factor F of (1) (friction force F mu)",
                   checked_by_validation("> 0"))};
  return keys;
}

const KeyTable<AveragingOptions>& averaging_keys() {
  using A = AveragingOptions;
  static const KeyTable<A> keys{
      scene_key<A>("method", [](A& a) -> auto& { return a.method; },
                   "automatic: closed forms or the structured panel kernel where the law has one; quadrature: always GSL QAG"),
      scene_key<A>("rel_tol", [](A& a) -> auto& { return a.quadrature.rel_tol; },
                   "relative tolerance of the general quadrature kernel", checked_by_validation("in [0, 1)")),
      scene_key<A>("panel_nodes", [](A& a) -> auto& { return a.panel_nodes; },
                   "Gauss-Legendre nodes per panel of the decreasing law's structured kernel", checked_by_validation("in [2, 64]"))};
  return keys;
}

const KeyTable<StabilityOptions>& stability_keys() {
  using S = StabilityOptions;
  static const KeyTable<S> keys{
      scene_key<S>("scan_points", [](S& s) -> auto& { return s.scan_points; },
                   "scan nodes per continuous piece when locating sign changes of D", checked_by_validation("in [8, 100000]")),
      scene_key<S>("area_rel_tol", [](S& s) -> auto& { return s.area_rel_tol; },
                   "relative tolerance of the unstable-area quadrature over a_T", checked_by_validation("in (0, 1)"))};
  return keys;
}

const KeyTable<TableSpec>& table_keys() {
  using T = TableSpec;
  static const KeyTable<T> keys{scene_key<T>("series_harmonics", [](T& t) -> auto& { return t.series_harmonics; },
                                             "K values of the band-limited square-wave series rows (unit peak and unit rms)",
                                             checked_by_validation("each in [1, 100000]"))};
  return keys;
}

const KeyTable<ThresholdsSpec>& thresholds_keys() {
  using T = ThresholdsSpec;
  static const KeyTable<T> keys{
      scene_key<T>("v0_range", [](T& t) -> auto& { return t.v0_range; }, "belt speeds searched for the thresholds",
                   checked_by_validation("lo < hi, finite")),
      scene_key<T>("a_T_max", [](T& t) -> auto& { return t.a_T_max; }, "largest dither strength searched (full quench)",
                   checked_by_validation("> 0"))};
  return keys;
}

const KeyTable<IntervalsSpec>& intervals_keys() {
  using I = IntervalsSpec;
  static const KeyTable<I> keys{
      scene_key<I>("a_T", [](I& i) -> auto& { return i.a_T; }, "dither strengths at which the unstable v0 intervals are listed",
                   checked_by_validation("each >= 0; a_T and/or v0 required")),
      scene_key<I>("v0", [](I& i) -> auto& { return i.v0; }, "belt speeds at which the unstable a_T intervals are listed",
                   checked_by_validation("finite")),
      scene_key<I>("v0_range", [](I& i) -> auto& { return i.v0_range; }, "v0 searched for the v0 intervals",
                   checked_by_validation("lo < hi, finite")),
      scene_key<I>("a_T_range", [](I& i) -> auto& { return i.a_T_range; }, "a_T searched for the a_T intervals",
                   checked_by_validation("0 <= lo < hi, finite"))};
  return keys;
}

const KeyTable<PointsSpec>& points_keys() {
  using P = PointsSpec;
  static const KeyTable<P> keys{scene_key<P>("at", [](P& p) -> auto& { return p.at; },
                                             "(a_T, v0) points at which D and the verdict are reported",
                                             checked_by_validation("at least one; a_T >= 0, v0 finite"))};
  return keys;
}

std::vector<SectionDoc> builtin_section_docs() {
  const Scene d = default_scene("reference");
  std::vector<SectionDoc> docs{
      {"system", "The mechanical system of (1): damping and normal load.", key_docs(system_keys(), d.system)},
      {"averaging", "How the effective friction is computed.", key_docs(averaging_keys(), d.averaging)},
      {"stability", "Boundary search and area of the unstable region.", key_docs(stability_keys(), d.stability)},
      {"table", "Waveform moments (G_max, <G^2>, peak, rms) of every [[waveform]], and the square-series rows.",
       key_docs(table_keys())},
      {"thresholds", "The named thresholds of every waveform (closed forms where the law has them, and by the general "
                     "machinery).",
       key_docs(thresholds_keys())},
      {"intervals", "Unstable v0 intervals at fixed a_T, and unstable a_T intervals at fixed v0.", key_docs(intervals_keys())},
      {"points", "The stability criterion D and the verdict at given (a_T, v0) points.", key_docs(points_keys())}};
  for (const auto& law : friction_laws()) {
    SectionDoc f{"friction", "law = \"" + law.name + "\": " + law.doc + ".", {}};
    f.keys.push_back({"law", "string: a registered law", "\"stribeck\"", "", "the friction law (registry: friction_registry.cpp)"});
    for (const auto& p : law.defaults) f.keys.push_back({p.name, "number", toml_number(p.value), "", p.doc});
    docs.push_back(std::move(f));
  }
  return docs;
}

}  // namespace quench::app
