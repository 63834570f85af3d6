#include "quench/studies/accuracy_common.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "quench/core/bytes.hpp"
#include "quench/core/parallel.hpp"

namespace quench::studies {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string time_text(double s) {
  if (s >= 1.0) return short_number(s, 3) + " s";
  if (s >= 1e-3) return short_number(s * 1e3, 3) + " ms";
  return short_number(s * 1e6, 3) + " µs";
}
}  // namespace

std::string Timing::text() const {
  return "best of " + std::to_string(repeats) + (calls > 1 ? " x " + std::to_string(calls) + " calls" : std::string());
}

Timing time_best(const std::function<void()>& f, int repeats, double min_batch) {
  Timing t;
  const auto t0 = Clock::now();
  f();
  const double first = std::max(since(t0), 1e-9);
  if (first >= 2.0) {
    t.seconds = first;
    return t;
  }
  if (first >= 0.3) repeats = std::min(repeats, 2);
  t.calls = first >= min_batch ? 1 : static_cast<int>(std::min(1e6, std::ceil(min_batch / first)));
  double best = first >= min_batch ? first : HUGE_VAL;
  t.repeats = first >= min_batch ? 1 : 0;
  for (int r = t.repeats; r < repeats; ++r) {
    const auto b0 = Clock::now();
    for (int i = 0; i < t.calls; ++i) f();
    best = std::min(best, since(b0) / t.calls);
    ++t.repeats;
  }
  t.seconds = std::max(best, 1e-12);
  return t;
}

std::string short_number(double x, int digits) {
  if (!std::isfinite(x)) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

std::string point_label(const AccuracyPoint& p) { return p.label.empty() ? short_number(p.setting, 6) : p.label; }

std::vector<std::string> study_series(const AccuracyStudy& study) {
  std::vector<std::string> out;
  for (const auto& p : study.points)
    if (std::find(out.begin(), out.end(), p.series) == out.end()) out.push_back(p.series);
  return out;
}

SeriesTrend series_trend(const AccuracyStudy& study, const std::string& series, double factor, double noise) {
  SeriesTrend t;
  t.series = series;
  for (const auto& p : study.points)
    if (p.series == series) t.points.push_back(&p);
  if (study.tighter != 0)
    std::stable_sort(t.points.begin(), t.points.end(), [&](const AccuracyPoint* a, const AccuracyPoint* b) {
      return study.tighter > 0 ? a->setting < b->setting : a->setting > b->setting;
    });
  if (t.points.empty()) return t;
  t.floor = HUGE_VAL;
  for (const auto* p : t.points) t.floor = std::min(t.floor, p->error);
  t.level = std::max({t.floor, noise, 1e-17});
  const double limit = factor * t.level;
  for (std::size_t i = 0; i < t.points.size(); ++i)
    if (t.points[i]->error <= limit) {
      t.bend = t.points[i];
      t.bend_index = i;
      break;
    }
  for (std::size_t i = 0; i < t.points.size(); ++i)
    if (t.points[i]->setting == study.default_setting) {
      t.default_point = t.points[i];
      t.default_index = i;
      break;
    }
  return t;
}

std::string trend_sentence(const AccuracyStudy& study, const std::string& series, const std::string& floor_meaning,
                           double noise) {
  const SeriesTrend t = series_trend(study, series, 10.0, noise);
  if (t.points.empty() || t.bend == nullptr) return series + ": no points.";
  const AccuracyPoint& first = *t.points.front();
  const AccuracyPoint& bend = *t.bend;
  std::string s = series + ": ";
  const std::string floor_text = (t.level > t.floor ? short_number(t.floor) + ", at the noise level " + short_number(t.level)
                                                     : short_number(t.floor)) +
                                 (floor_meaning.empty() ? "" : " (" + floor_meaning + ")");
  if (t.bend_index == 0) {
    s += "the error is within 10x of its floor " + floor_text + " already at the loosest setting " + point_label(first) +
         ", so this knob does not limit the accuracy over the range studied";
  } else {
    s += "the error falls from " + short_number(first.error) + " at " + point_label(first) + " to a floor of " + floor_text +
         "; the curve bends (first setting within 10x of the floor) at " + point_label(bend) + " (" + time_text(bend.seconds) + ")";
  }
  if (t.default_point == nullptr) {
    s += "; the default " + short_number(study.default_setting, 6) + " is not among the settings.";
    return s;
  }
  const AccuracyPoint& d = *t.default_point;
  s += "; the default " + point_label(d) + " gives " + short_number(d.error) + " in " + time_text(d.seconds);
  if (t.default_index == t.bend_index) {
    s += t.bend_index == 0 ? "." : ", the first setting within 10x of the floor.";
  } else if (t.default_index > t.bend_index) {
    const std::size_t n = t.default_index - t.bend_index;
    s += ", " + std::to_string(n) + " setting" + (n > 1 ? "s" : "") + " past the bend at " +
         short_number(d.seconds / bend.seconds) + "x its time";
    s += d.error < bend.error ? " and " + short_number(bend.error / std::max(d.error, 1e-300)) + "x less error (margin)."
                              : " (margin; no gain in error).";
  } else {
    const AccuracyPoint& tight = *t.points.back();
    s += ", " + short_number(d.error / t.level) + "x above the floor; the bend (" + point_label(bend) +
         ") would cost " + short_number(bend.seconds / d.seconds) + "x its time, the tightest setting (" + point_label(tight) +
         ") " + short_number(tight.seconds / d.seconds) + "x.";
  }
  return s;
}

double log_log_slope(const AccuracyStudy& study, const std::string& series, double from) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& p : study.points) {
    if (p.series != series || p.setting < from || !(p.error > 0.0) || !(p.setting > 0.0)) continue;
    const double x = std::log(p.setting), y = std::log(p.error);
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  if (n < 2) return NAN;
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

AccuracyStudy retitled(const AccuracyStudy& base, std::string name, std::string title, std::string quantity,
                       std::string reference) {
  AccuracyStudy s = base;
  s.name = std::move(name);
  s.title = std::move(title);
  s.quantity = std::move(quantity);
  if (!reference.empty()) s.reference = std::move(reference);
  s.verdict.clear();
  s.points.clear();
  return s;
}

std::vector<std::string> collect_items(const std::vector<StudyItem>& items, AccuracyStudy& study) {
  std::vector<std::string> remarks;
  for (const StudyItem& item : items) {
    study.points.insert(study.points.end(), item.points.begin(), item.points.end());
    remarks.insert(remarks.end(), item.remarks.begin(), item.remarks.end());
  }
  return remarks;
}

void finish_study(AccuracyStudy& s, const std::vector<std::string>& extra, const std::string& floor_meaning) {
  std::string v;
  auto append = [&v](const std::string& sentence) {
    if (sentence.empty()) return;
    if (!v.empty()) v += ' ';
    v += sentence;
  };
  for (const auto& series : study_series(s)) append(trend_sentence(s, series, floor_meaning));
  for (const auto& e : extra) append(e);
  s.verdict = v;
}

namespace {

std::string encode_study_item(const StudyItem& item) {
  ByteWriter w;
  w.put(item.points.size());
  for (const AccuracyPoint& p : item.points)
    w.put(p.setting).put(p.error).put(p.seconds).put(p.value).put(p.series).put(p.note).put(p.label);
  w.put(item.remarks.size());
  for (const std::string& r : item.remarks) w.put(r);
  return w.take();
}

StudyItem decode_study_item(const std::string& bytes) {
  ByteReader r(bytes);
  StudyItem item;
  std::size_t n = 0;
  r.get(n);
  if (n > r.remaining()) throw InputError("bytes", "study item shorter than its points");
  item.points.resize(n);
  for (AccuracyPoint& p : item.points)
    r.get(p.setting), r.get(p.error), r.get(p.seconds), r.get(p.value), r.get(p.series), r.get(p.note), r.get(p.label);
  r.get(n);
  if (n > r.remaining()) throw InputError("bytes", "study item shorter than its remarks");
  item.remarks.resize(n);
  for (std::string& s : item.remarks) r.get(s);
  if (!r.done()) throw InputError("bytes", "study item longer than expected");
  return item;
}

}  // namespace

std::vector<StudyItem> study_items(std::size_t n, const std::function<StudyItem(std::size_t)>& f,
                                   const RunContext& ctx, const std::string& study) {
  ParallelOptions one = ctx.parallel;
  one.threads = 1;  // the items time themselves: one at a time per process
  const auto report = [&](std::size_t done, std::size_t total) { report_progress(ctx, study, done, total); };
  return distributed_map<StudyItem>(n, f, encode_study_item, decode_study_item, one, report);
}

std::vector<AccuracyStudy> accuracy_studies(AccuracyLayer layer, bool quick, const RunContext& ctx) {
  switch (layer) {
    case AccuracyLayer::evaluator: return evaluator_accuracy_studies(quick, ctx);
    case AccuracyLayer::optimizer: return optimizer_accuracy_studies(quick, ctx);
    case AccuracyLayer::integrator: return integrator_accuracy_studies(quick, ctx);
    case AccuracyLayer::verifier: return verifier_accuracy_studies(quick, ctx);
  }
  throw InputError("layer", "unknown accuracy layer");
}

}  // namespace quench::studies
