// Accuracy-vs-time studies of the averaging evaluator: the decreasing law with the
// paper's parameters, the 32-harmonic unit-peak square-wave series (served by the structured panel
// kernel) and the exact sine, triangle and square (closed forms). Every error is measured against
// an independent brute-force reference written here (see Reference), never against quench itself.
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>

#include "quench/studies/accuracy.hpp"
#include "quench/studies/accuracy_common.hpp"
#include "quench/averaging/averaging.hpp"
#include "quench/model/friction.hpp"
#include "quench/core/quadrature.hpp"
#include "quench/core/roots.hpp"
#include "quench/averaging/stability.hpp"
#include "quench/model/waveform.hpp"

namespace quench::studies {

namespace {

using std::numbers::pi;

// The paper's system and law (docs/model.md section 1; tests/support/paper_params.hpp).
const SystemParams kSystem{0.005, 1.0};
const DecreasingLaw& decreasing_law() {
  static const DecreasingLaw law(0.4, 0.29, 0.2);
  return law;
}

// The evaluation points: a_T = 0.5 with v = 0.3 below a_T G_max for every waveform here (u changes
// sign: jump term + partial integrals) and v = 1.2 above it (one sign: the fast-time integral I),
// and a strong dither a_T = 2 (a_T/v_m = 10) with v = 1 below a_T G_max; the boundary is the upper
// end of the unstable belt speeds at a_T = 0.5 in v0 ∈ [0, 3]; the area is the unstable area in
// a_T ∈ [0, 1.5], v0 ∈ [0, 1] (as in Fig. 9a at v0 = 1): {a_T G_max < v0 < min(v*(a_T), 1)}, whose
// length in v0 has kinks where v* crosses the window's top and where a_T G_max reaches it.
constexpr double kAT = 0.5, kVLow = 0.3, kVHigh = 1.2, kATStrong = 2.0, kVStrong = 1.0;
const Window kWindow{0.0, 1.5, 0.0, 1.0};
constexpr double kBoundaryVMax = 3.0;

struct NamedWaveform {
  std::string name;
  Waveform waveform;
};
NamedWaveform sq32() { return {"sq32", Waveform::square_series(32).normalised(Normalisation::unit_peak)}; }
NamedWaveform sine() { return {"sine", Waveform::sine()}; }
NamedWaveform triangle() { return {"triangle", Waveform::triangle()}; }
NamedWaveform square() { return {"square", Waveform::square()}; }

// Independent reference for the decreasing law μ₊(w) = μ_m + Δ e^{−w/v_m}: composite Gauss–Legendre
// with `nodes` nodes on panels of length ≤ π/`panels`, split at the waveform's breakpoints and at
// τ1, summed in long double, from Waveform::G and g only (no kernel, no H, no solve_H); τ1 by
// bisection on u = v + a_T G. Boundaries of the one-sign branch follow exactly from
// D = 2ζ − F(Δ/(π v_m)) e^{−v/v_m} I = 0: v* = v_m [ln I + ln(FΔ/(2πζ v_m))]; the area is
// ∫ (v*(a_T) − a_T G_max) da_T by composite Gauss–Legendre over a_T.
class Reference {
 public:
  Reference(const DecreasingLaw& law, const Waveform& w, int nodes, int panels)
      : law_(law), w_(w), rule_(gauss_legendre(nodes)), h_(pi / panels), breaks_(w.shape().breakpoints()) {}

  long double integrate(const std::function<double(double)>& f, double a, double b) const {
    std::vector<double> cuts{a};
    for (double x : breaks_)
      if (x > a && x < b) cuts.push_back(x);
    cuts.push_back(b);
    long double total = 0.0L;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      const double lo = cuts[i], len = cuts[i + 1] - cuts[i];
      const int m = std::max(1, static_cast<int>(std::ceil(len / h_)));
      for (int j = 0; j < m; ++j) {
        const double p0 = lo + len * j / m, p1 = j + 1 == m ? cuts[i + 1] : lo + len * (j + 1) / m;
        const double c = 0.5 * (p0 + p1), r = 0.5 * (p1 - p0);
        long double s = 0.0L;
        for (std::size_t q = 0; q < rule_.nodes.size(); ++q)
          s += static_cast<long double>(rule_.weights[q]) * static_cast<long double>(f(c + r * rule_.nodes[q]));
        total += s * static_cast<long double>(r);
      }
    }
    return total;
  }

  /// ln ∫_0^π exp(−a_T G/v_m) dτ.
  double log_I(double a_T) const {
    const double kappa = a_T / law_.v_m(), gm = w_.G_max();
    const long double J = integrate([&](double t) { return std::exp(-kappa * (w_.G(t) + gm)); }, 0.0, pi);
    return kappa * gm + static_cast<double>(std::log(J));
  }

  struct Slope {
    double slope = 0.0;
    double size = 0.0;  ///< |jump term| + |smooth part|: what relative errors are measured against
  };
  Slope slope(double a_T, double v) const {
    const double delta = law_.mu_s() - law_.mu_m(), v_m = law_.v_m();
    Slope s;
    if (v >= a_T * w_.G_max()) {
      s.slope = -delta / (pi * v_m) * std::exp(-v / v_m + log_I(a_T));
      s.size = std::abs(s.slope);
      return s;
    }
    auto u = [&](double t) { return v + a_T * w_.G(t); };
    double lo = 0.0, hi = 0.5 * pi;  // u(0) < 0 ≤ u(π/2) = v
    for (int i = 0; i < 200 && hi - lo > 0.0; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      (u(mid) < 0.0 ? lo : hi) = mid;
    }
    const double tau1 = 0.5 * (lo + hi);
    auto dmu = [&](double t) { return law_.dmu_plus(std::abs(u(t))); };  // μ'(u) is even
    const long double smooth = (integrate(dmu, 0.0, tau1) + integrate(dmu, tau1, pi)) / static_cast<long double>(pi);
    const double jump = 2.0 * law_.mu_s() / (pi * a_T * w_.g_half(tau1));
    s.slope = jump + static_cast<double>(smooth);
    s.size = std::abs(jump) + std::abs(static_cast<double>(smooth));
    return s;
  }

  /// Upper end of the unstable belt speeds at a_T (one-sign branch): D(v*) = 0.
  double upper_boundary(double a_T, const SystemParams& sys) const {
    const double delta = law_.mu_s() - law_.mu_m(), v_m = law_.v_m();
    const double v = v_m * (log_I(a_T) + std::log(sys.F * delta / (2.0 * pi * sys.zeta * v_m)));
    return v;
  }

  /// Unstable area in a window [0, a_hi] × [0, v_hi] with v*(0) < v_hi and a_hi G_max ≥ v_hi:
  /// ∫_0^{a1} (v* − a G_max) + ∫_{a1}^{a2} (v_hi − a G_max), where v*(a1) = v_hi (Brent; v* rises
  /// with a_T) and a2 G_max = v_hi; the first part by composite Gauss–Legendre, the second exactly.
  double area(const Window& win, const SystemParams& sys, int a_panels, int a_nodes) const {
    const double gm = w_.G_max(), a2 = win.v_hi / gm;
    if (win.a_lo != 0.0 || win.v_lo != 0.0 || !(a2 <= win.a_hi) || !(upper_boundary(0.0, sys) < win.v_hi))
      throw std::logic_error("reference area: the window does not clip the region as assumed");
    RootOptions tight;
    tight.x_abs_tol = 1e-16;
    tight.x_rel_tol = 4e-16;
    const double a1 = find_root([&](double a) { return upper_boundary(a, sys) - win.v_hi; }, 0.0, a2, tight).root;
    const GaussLegendreRule r = gauss_legendre(a_nodes);
    long double total = 0.0L;
    for (int j = 0; j < a_panels; ++j) {
      const double p0 = a1 * j / a_panels, p1 = a1 * (j + 1) / a_panels;
      const double c = 0.5 * (p0 + p1), h = 0.5 * (p1 - p0);
      for (std::size_t q = 0; q < r.nodes.size(); ++q) {
        const double a = c + h * r.nodes[q];
        total += static_cast<long double>(r.weights[q]) * h * (upper_boundary(a, sys) - a * gm);
      }
    }
    total += static_cast<long double>(win.v_hi) * (a2 - a1) - 0.5L * gm * (static_cast<long double>(a2) * a2 - static_cast<long double>(a1) * a1);
    return static_cast<double>(total);
  }

 private:
  const DecreasingLaw& law_;
  Waveform w_;
  GaussLegendreRule rule_;
  double h_;
  std::vector<double> breaks_;
};

// Reference resolutions: the second one (finer) is the reference, the first estimates its error.
struct ReferencePair {
  Reference coarse, fine;
  ReferencePair(const Waveform& w, bool quick)
      : coarse(decreasing_law(), w, quick ? 12 : 16, quick ? 128 : 256),
        fine(decreasing_law(), w, quick ? 16 : 24, quick ? 256 : 512) {}
};

// What a series measures, evaluated by quench under the given options, and its reference.
enum class Quantity { slope_low, slope_high, slope_strong, boundary, area };

std::string quantity_label(Quantity q) {
  switch (q) {
    case Quantity::slope_low: return "slope a=0.5 v=0.3";
    case Quantity::slope_high: return "slope a=0.5 v=1.2";
    case Quantity::slope_strong: return "slope a=2 v=1";
    case Quantity::boundary: return "boundary";
    case Quantity::area: return "area";
  }
  return "";
}

std::pair<double, double> slope_point(Quantity q) {
  if (q == Quantity::slope_low) return {kAT, kVLow};
  if (q == Quantity::slope_high) return {kAT, kVHigh};
  return {kATStrong, kVStrong};
}

struct Measured {
  double value = 0.0;
  double seconds = 0.0;
  std::string note;
};

Measured measure(Quantity q, const Waveform& w, const StabilityOptions& options) {
  const DecreasingLaw& law = decreasing_law();
  Measured m;
  int area_evaluations = 0;
  std::function<double()> run;
  switch (q) {
    case Quantity::slope_low:
    case Quantity::slope_high:
    case Quantity::slope_strong: {
      const auto [a, v] = slope_point(q);
      run = [&, a, v] { return EffectiveFriction(law, w, a, options.averaging).slope(v); };
      m.note = std::string("kernel ") + EffectiveFriction(law, w, a, options.averaging).kernel_name() +
               "; time includes the per-a_T set-up";
      break;
    }
    case Quantity::boundary:
      run = [&] {
        const StabilityProblem p(law, w, kSystem, options);
        const auto iv = p.unstable_v0(kAT, 0.0, kBoundaryVMax);
        if (iv.empty()) throw std::logic_error("accuracy study: no unstable belt speeds at a_T = 0.5");
        return iv.back().hi;
      };
      m.note = std::string("upper end of unstable_v0(0.5; 0..3), kernel ") +
               EffectiveFriction(law, w, kAT, options.averaging).kernel_name();
      break;
    case Quantity::area:
      run = [&] {
        const StabilityProblem p(law, w, kSystem, options);
        const AreaResult r = p.unstable_area(kWindow);
        area_evaluations = r.evaluations;
        return r.area;
      };
      break;
  }
  // A volatile sink keeps the timed calls from being optimised away; local, so that measurements
  // on different threads share nothing.
  volatile double sink = 0.0;
  const Timing t = time_best([&] { m.value = run(); sink = sink + m.value; });
  m.seconds = t.seconds;
  if (q == Quantity::area) m.note = "unstable_area over a_T 0..1.5 and v0 0..1: " + std::to_string(area_evaluations) + " length evaluations";
  m.note += "; " + t.text();
  return m;
}

// Reference value and the relative error of a measured value against it.
struct QuantityReference {
  double value = 0.0;
  double size = 0.0;       ///< what the error is relative to
  double own_error = 0.0;  ///< |fine − coarse| / size: the reference's own accuracy
};

QuantityReference reference_value(Quantity q, const ReferencePair& r, const Waveform& w, bool quick) {
  QuantityReference out;
  switch (q) {
    case Quantity::slope_low:
    case Quantity::slope_high:
    case Quantity::slope_strong: {
      const auto [a, v] = slope_point(q);
      const auto f = r.fine.slope(a, v), c = r.coarse.slope(a, v);
      out.value = f.slope;
      out.size = f.size;
      out.own_error = std::abs(f.slope - c.slope) / f.size;
      break;
    }
    case Quantity::boundary: {
      out.value = r.fine.upper_boundary(kAT, kSystem);
      out.size = out.value;
      out.own_error = std::abs(out.value - r.coarse.upper_boundary(kAT, kSystem)) / out.value;
      break;
    }
    case Quantity::area: {
      out.value = r.fine.area(kWindow, kSystem, quick ? 4 : 8, 16);
      out.size = out.value;
      out.own_error = std::abs(out.value - r.coarse.area(kWindow, kSystem, quick ? 3 : 6, 12)) / out.value;
      break;
    }
  }
  (void)w;
  return out;
}

// Caches references per (waveform, quantity): each costs up to a second for the area.
class References {
 public:
  explicit References(bool quick) : quick_(quick) {}
  const QuantityReference& get(const NamedWaveform& w, Quantity q) {
    const std::string key = w.name + "/" + quantity_label(q);
    for (const auto& [k, v] : cache_)
      if (k == key) return v;
    auto it = pairs_.begin();
    for (; it != pairs_.end(); ++it)
      if (it->first == w.name) break;
    if (it == pairs_.end()) {
      pairs_.emplace_back(w.name, std::make_shared<ReferencePair>(w.waveform, quick_));
      it = std::prev(pairs_.end());
    }
    cache_.emplace_back(key, reference_value(q, *it->second, w.waveform, quick_));
    worst_own_ = std::max(worst_own_, cache_.back().second.own_error);
    return cache_.back().second;
  }
  double worst_own_error() const { return worst_own_; }

 private:
  bool quick_;
  std::vector<std::pair<std::string, std::shared_ptr<ReferencePair>>> pairs_;
  std::vector<std::pair<std::string, QuantityReference>> cache_;
  double worst_own_ = 0.0;
};

std::string reference_text(bool quick) {
  return std::string("independent brute force written for these studies (src/studies/accuracy_evaluator.cpp, class Reference): ") +
         "composite Gauss-Legendre over [0, pi], " + (quick ? "16 nodes x 256" : "24 nodes x 512") +
         " panels split at tau1 and the waveform's breakpoints, long double sums, from Waveform::G and g only, tau1 by "
         "bisection; boundary v* = v_m [ln I + ln(F Delta / (2 pi zeta v_m))] from the same I (the one-sign branch, "
         "exact given I); area = integral of min(v*, 1) - a_T G_max, split where v* = 1 (Brent), by composite "
         "Gauss-Legendre over a_T (" + (quick ? "4 x 16" : "8 x 16") + " nodes) and exactly beyond. Errors are relative: slopes to |jump term| + |smooth part| (mu_bar' "
         "crosses zero on every boundary), boundaries to v*, areas to the area";
}

struct SeriesSpec {
  NamedWaveform waveform;
  Quantity quantity;
};

std::string series_name(const SeriesSpec& s) { return s.waveform.name + " " + quantity_label(s.quantity); }

// One knob swept over `settings` for every series; `apply` sets the knob in the options.
// The reference's own accuracy per series name, for the verdicts.
using OwnErrors = std::vector<std::pair<std::string, double>>;

AccuracyStudy sweep(AccuracyStudy study, const std::vector<SeriesSpec>& series, const std::vector<double>& settings,
                    const std::function<void(StabilityOptions&, double)>& apply, References& refs,
                    const RunContext& ctx, OwnErrors& own) {
  const std::size_t total = series.size() * settings.size();
  std::size_t done = 0;
  report_progress(ctx, study.name, 0, total);
  for (const auto& s : series) {
    const QuantityReference ref = refs.get(s.waveform, s.quantity);
    own.emplace_back(series_name(s), ref.own_error);
    for (double x : settings) {
      StabilityOptions o;
      apply(o, x);
      const Measured m = measure(s.quantity, s.waveform.waveform, o);
      AccuracyPoint p;
      p.setting = x;
      p.series = series_name(s);
      p.value = m.value;
      p.error = std::abs(m.value - ref.value) / ref.size;
      p.seconds = m.seconds;
      p.note = m.note;
      study.points.push_back(p);
      report_progress(ctx, study.name, ++done, total);
    }
  }
  return study;
}

// Errors below this (one unit of double rounding) count as exact when verdicts place the floor.
constexpr double kRounding = 2.220446049250313e-16;

std::string floor_meaning(double own_error) { return "reference accurate to " + short_number(std::max(own_error, 1e-17)); }

std::string verdict_for(const AccuracyStudy& s, const OwnErrors& own, const std::string& lead) {
  std::string v = lead;
  for (const auto& name : study_series(s)) {
    double e = 0.0;
    for (const auto& [n, x] : own)
      if (n == name) e = x;
    if (!v.empty()) v += ' ';
    v += trend_sentence(s, name, floor_meaning(e), std::max(e, kRounding));
  }
  return v;
}

/// A study that sweeps one evaluator option over settings for a set of series, as data: the
/// table below is every such study, and run_knob_sweep runs any row.
struct KnobSweep {
  std::string name, title, knob, quantity;
  double default_setting = 0.0;
  int tighter = -1;  ///< +1: larger settings are more accurate; -1: smaller
  std::vector<double> quick_settings, full_settings;
  std::vector<SeriesSpec> series, full_only_series;  ///< the latter only in the full set
  std::function<void(StabilityOptions&, double)> apply;
  std::string lead;  ///< the verdict's first sentence, when the knob needs one
};

std::vector<KnobSweep> knob_sweeps() {
  const AveragingOptions avg{};
  const StabilityOptions stab{};
  const std::string slope_and_boundary = "relative error of mu_bar'(v) and of the boundary v* at a_T = 0.5";
  const std::vector<SeriesSpec> panel_series{{sq32(), Quantity::slope_low}, {sq32(), Quantity::slope_high},
                                             {sq32(), Quantity::slope_strong}, {sq32(), Quantity::boundary},
                                             {sine(), Quantity::slope_low}, {sine(), Quantity::slope_strong}};
  const auto quadrature = [](auto set) {
    return [set](StabilityOptions& o, double x) {
      o.averaging.method = AveragingMethod::quadrature;
      set(o.averaging.quadrature, x);
    };
  };
  return {
      {"evaluator_panel_nodes",
       "Averaging evaluator: Gauss-Legendre nodes per panel (decreasing law; sq32 = 32-harmonic unit-peak square series)",
       "panel_nodes (AveragingOptions), panel_resolution at its default " + short_number(avg.panel_resolution), slope_and_boundary,
       static_cast<double>(avg.panel_nodes), +1, {2, 4, 10, 16}, {2, 3, 4, 5, 6, 8, 10, 12, 16, 24, 32}, panel_series, {},
       [](StabilityOptions& o, double x) { o.averaging.panel_nodes = static_cast<int>(x); }, ""},
      {"evaluator_panel_resolution",
       "Averaging evaluator: panel length bound h <= resolution/(rate + 1) (decreasing law; sq32 = 32-harmonic unit-peak square "
       "series)",
       "panel_resolution (AveragingOptions), panel_nodes at its default " + std::to_string(avg.panel_nodes), slope_and_boundary,
       avg.panel_resolution, -1, {4.0, 2.0, 0.5}, {4.0, 3.0, 2.5, 2.0, 1.5, 1.0, 0.5, 0.25}, panel_series, {},
       [](StabilityOptions& o, double x) { o.averaging.panel_resolution = x; }, ""},
      {"evaluator_quadrature_rel_tol",
       "Averaging evaluator: relative tolerance of the general quadrature kernel (GSL QAG; decreasing law)",
       "quadrature.rel_tol (AveragingOptions, method = quadrature), abs_tol at its default " + short_number(avg.quadrature.abs_tol),
       slope_and_boundary, avg.quadrature.rel_tol, -1, {1e-1, 1e-8, 1e-13}, {1e-1, 1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-13, 1e-14},
       {{sq32(), Quantity::slope_low}, {sq32(), Quantity::slope_high}, {sq32(), Quantity::slope_strong},
        {sine(), Quantity::slope_strong}, {triangle(), Quantity::slope_low}, {triangle(), Quantity::boundary}},
       {{sq32(), Quantity::boundary}}, quadrature([](QuadratureOptions& q, double x) { q.rel_tol = x; }), ""},
      {"evaluator_quadrature_abs_tol",
       "Averaging evaluator: absolute tolerance of the general quadrature kernel (GSL QAG; decreasing law)",
       "quadrature.abs_tol (AveragingOptions, method = quadrature), rel_tol at its default " + short_number(avg.quadrature.rel_tol),
       "relative error of mu_bar'(v)", avg.quadrature.abs_tol, -1, {1e-1, 1e-9, 1e-15},
       {1e-1, 1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-13, 1e-14, 1e-15},
       {{sq32(), Quantity::slope_low}, {sq32(), Quantity::slope_strong}, {triangle(), Quantity::slope_low}}, {},
       quadrature([](QuadratureOptions& q, double x) { q.abs_tol = x; }),
       "The kernel raises abs_tol to at least rel_tol x |mu(0+)| = " + short_number(avg.quadrature.rel_tol * decreasing_law().mu_s()) +
           " (value) and rel_tol x |mu'(0+)| (slope), so settings below that are inactive."},
      {"evaluator_area_tolerance", "Stability: relative tolerance of the unstable-area quadrature over a_T (decreasing law)",
       "area_rel_tol (StabilityOptions); evaluator at its defaults", "relative error of the unstable area in a_T 0..1.5, v0 0..1",
       stab.area_rel_tol, -1, {1e-3, 1e-7}, {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11},
       {{sq32(), Quantity::area}, {triangle(), Quantity::area}}, {{sine(), Quantity::area}, {square(), Quantity::area}},
       [](StabilityOptions& o, double x) { o.area_rel_tol = x; }, ""}};
}

AccuracyStudy run_knob_sweep(const KnobSweep& k, bool quick, References& refs, const RunContext& ctx) {
  AccuracyStudy s{.name = k.name,
                  .title = k.title,
                  .knob = k.knob,
                  .quantity = k.quantity,
                  .default_setting = k.default_setting,
                  .tighter = k.tighter};
  std::vector<SeriesSpec> series = k.series;
  if (!quick) series.insert(series.end(), k.full_only_series.begin(), k.full_only_series.end());
  OwnErrors own;
  s = sweep(s, series, quick ? k.quick_settings : k.full_settings, k.apply, refs, ctx, own);
  s.reference = reference_text(quick);
  s.verdict = verdict_for(s, own, k.lead);
  return s;
}

AccuracyStudy closed_form_study(bool quick, References& refs, const RunContext& ctx) {
  const AveragingOptions defaults{};
  OwnErrors own;
  AccuracyStudy s{
      .name = "evaluator_closed_form_vs_quadrature",
      .title = "Averaging evaluator: closed forms (sine, triangle, square) and panels (sq32) against the general quadrature",
      .knob = "method: 0 = automatic (closed form, or panels for a series), 1 = general quadrature at its default rel_tol " +
              short_number(defaults.quadrature.rel_tol),
      .quantity = "relative error of mu_bar'(v) and of the boundary v* at a_T = 0.5",
      .default_setting = static_cast<double>(defaults.method),
      .tighter = 0};
  std::vector<SeriesSpec> series{{sine(), Quantity::slope_high},     {triangle(), Quantity::slope_low},
                                 {triangle(), Quantity::slope_high}, {square(), Quantity::slope_low},
                                 {square(), Quantity::slope_high},   {sine(), Quantity::boundary},
                                 {triangle(), Quantity::boundary},   {square(), Quantity::boundary},
                                 {sine(), Quantity::slope_strong},   {sq32(), Quantity::slope_low},
                                 {sq32(), Quantity::slope_strong}};
  if (!quick) series.push_back({sq32(), Quantity::boundary});
  const std::vector<double> methods{static_cast<double>(AveragingMethod::automatic), static_cast<double>(AveragingMethod::quadrature)};
  s = sweep(s, series, methods,
            [](StabilityOptions& o, double x) { o.averaging.method = static_cast<AveragingMethod>(static_cast<int>(x)); }, refs,
            ctx, own);
  for (auto& p : s.points) {
    const bool automatic = p.setting == static_cast<double>(AveragingMethod::automatic);
    const bool closed = p.note.find("closed_form") != std::string::npos;
    const bool mixed = p.note.find("closed_form+panels") != std::string::npos;  // sine: I0 above a_T G_max, panels below
    const bool one_sign = p.series.find("v=1.2") != std::string::npos;
    p.label = !automatic ? "quadrature"
              : !closed  ? "panels"
              : !mixed || one_sign ? "closed form"
              : p.series.find("boundary") != std::string::npos ? "closed form + panels"
                                                               : "panels";
  }
  // Verdict: the cost ratio and both errors per series, computed.
  std::string v;
  double worst_closed = 0.0, worst_own = 0.0, min_ratio = HUGE_VAL, max_ratio = 0.0;
  for (const auto& name : study_series(s)) {
    const AccuracyPoint *a = nullptr, *q = nullptr;
    for (const auto& p : s.points)
      if (p.series == name) (p.setting == 0.0 ? a : q) = &p;
    if (a == nullptr || q == nullptr) continue;
    const double ratio = q->seconds / a->seconds;
    min_ratio = std::min(min_ratio, ratio);
    max_ratio = std::max(max_ratio, ratio);
    if (a->label == "closed form") worst_closed = std::max(worst_closed, a->error);
    for (const auto& [n, x] : own)
      if (n == name) worst_own = std::max(worst_own, x);
    v += name + ": " + a->label + " " + short_number(a->error) + " in " + short_number(a->seconds * 1e6, 3) + " µs, quadrature " +
         short_number(q->error) + " in " + short_number(q->seconds * 1e6, 3) + " µs (" + short_number(ratio, 3) + "x). ";
  }
  s.verdict = "The default (automatic) uses the closed form or the panels: the general quadrature costs " + short_number(min_ratio, 2) +
              "x to " + short_number(max_ratio, 3) + "x as much for the same quantity, and the closed forms' worst error is " +
              short_number(worst_closed) + " (" + floor_meaning(worst_own) + "). " + v;
  s.reference = reference_text(quick);
  return s;
}

}  // namespace

std::vector<AccuracyStudy> evaluator_accuracy_studies(bool quick, const RunContext& ctx) {
  References refs(quick);
  std::vector<AccuracyStudy> out;
  for (const KnobSweep& k : knob_sweeps()) out.push_back(run_knob_sweep(k, quick, refs, ctx));
  // the closed forms against the quadrature: not a knob but a choice of method, with its own verdict
  out.insert(out.end() - 1, closed_form_study(quick, refs, ctx));
  // Every study states the worst own accuracy of the references it used.
  for (auto& s : out) s.reference += "; own accuracy (difference to the coarser brute force) <= " + short_number(refs.worst_own_error(), 2);
  return out;
}

}  // namespace quench::studies
