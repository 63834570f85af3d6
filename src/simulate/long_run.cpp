#include "quench/simulate/long_run.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quench/core/bytes.hpp"
#include "quench/core/error.hpp"
#include "quench/core/summary.hpp"

namespace quench {

namespace {

constexpr long min_half_points = 3;  ///< section points each half of the tail needs for a verdict

std::string num(double x) { return format_number(x, 3); }


}  // namespace

bool oscillating(LongRunState s) {
  return s == LongRunState::pure_slip_oscillation || s == LongRunState::stick_slip_oscillation;
}
bool slow_steady(LongRunState s) { return s == LongRunState::steady_sliding || s == LongRunState::dither_locked_stick; }

void LongRunOptions::validate() const {
  require(std::isfinite(late_fraction) && late_fraction > 0.0 && late_fraction < 1.0, "late_fraction",
          "must be in (0, 1), got " + format_number(late_fraction));
  require(std::isfinite(steady_spread) && steady_spread >= 0.0 && steady_spread < 1.0, "steady_spread",
          "must be in [0, 1) (a fraction of the motion's size), got " + format_number(steady_spread));
  require(std::isfinite(spread_floor) && spread_floor > 0.0, "spread_floor",
          "must be > 0 (units of x and x'), got " + format_number(spread_floor));
  require(std::isfinite(decay_ratio) && decay_ratio > 0.0 && decay_ratio <= 1.0, "decay_ratio",
          "must be in (0, 1], got " + format_number(decay_ratio));
}

double section_period(const SimulationModel& model) {
  return 2.0 * std::numbers::pi / (model.tangential ? model.tangential->frequency : 1.0);
}

void LongRunObserver::Box::add(double x, double y) {
  if (n++ == 0) {
    x_lo = x_hi = x;
    y_lo = y_hi = y;
    return;
  }
  x_lo = std::min(x_lo, x);
  x_hi = std::max(x_hi, x);
  y_lo = std::min(y_lo, y);
  y_hi = std::max(y_hi, y);
}

LongRunObserver::Box LongRunObserver::Box::merged(Box a, const Box& b) {
  if (b.n > 0) {
    a.add(b.x_lo, b.y_lo);
    a.add(b.x_hi, b.y_hi);
  }
  return a;
}

double LongRunObserver::Box::range() const { return n == 0 ? 0.0 : std::max(x_hi - x_lo, y_hi - y_lo); }

LongRunObserver::LongRunObserver(const SimulationModel& model, double t_start, double t_end, const LongRunOptions& o)
    : options_(o), dithered_(model.tangential.has_value()), period_(section_period(model)), t_end_(t_end) {
  o.validate();
  require(std::isfinite(t_start) && std::isfinite(t_end) && t_end > t_start, "t_end", "must be > the start time");
  require(std::isfinite(period_) && period_ > 0.0, "R_T", "the section period must be finite and > 0");
  t_tail_ = t_start + (1.0 - o.late_fraction) * (t_end - t_start);
  t_mid_ = 0.5 * (t_tail_ + t_end);
  next_ = static_cast<long>(std::ceil(t_tail_ / period_));
}

void LongRunObserver::add_motion(double t, double x, double y) {
  motion_[t >= t_mid_ ? 1 : 0].add(x, y);
  size_ = std::max({size_, std::abs(x), std::abs(y)});
}

void LongRunObserver::on_segment(const SimSegment& s) {
  if (s.t1 < t_tail_) return;
  const double a = std::max(s.t0, t_tail_);
  double x = 0.0, y = 0.0;
  // The motion itself, at the step ends (steps are a fraction of the shortest period).
  s.at(a, x, y);
  add_motion(a, x, y);
  s.at(s.t1, x, y);
  add_motion(s.t1, x, y);
  if (s.phase == Phase::stick) stick_time_ += s.t1 - a;
  // Section points t_n = n·period in [a, t1] (one segment's end is the next one's start: n advances).
  for (;;) {
    const double t = static_cast<double>(next_) * period_;
    if (t > s.t1) break;
    if (t >= a) {
      s.at(t, x, y);
      section_[t >= t_mid_ ? 1 : 0].add(x, y);
      size_ = std::max({size_, std::abs(x), std::abs(y)});
    }
    ++next_;
  }
}

void LongRunObserver::on_event(const SimEvent& e) {
  if (e.kind == SimEventKind::stick && e.t >= t_tail_) ++sticks_;
}

LongRun LongRunObserver::verdict(const SimulationSummary& summary) const {
  LongRun r;
  r.run_termination = summary.termination;
  r.period = period_;
  r.t_tail = t_tail_;
  r.t_end = t_end_;
  r.section_points = section_[0].n + section_[1].n;
  r.spread = Box::merged(section_[0], section_[1]).range();
  r.spread_first = section_[0].range();
  r.spread_second = section_[1].range();
  r.envelope_first = motion_[0].range();
  r.envelope_second = motion_[1].range();
  if (!dithered_) {
    // Without dither there is no forced motion to remove: the motion's own spread counts too.
    r.spread = std::max(r.spread, Box::merged(motion_[0], motion_[1]).range());
    r.spread_first = std::max(r.spread_first, r.envelope_first);
    r.spread_second = std::max(r.spread_second, r.envelope_second);
  }
  r.size = size_;
  r.threshold = options_.spread_floor + options_.steady_spread * size_;
  r.tail_sticks = sticks_;
  r.tail_stick_time = stick_time_;
  r.sticks_per_period = static_cast<double>(sticks_) * period_ / (t_end_ - t_tail_);

  if (summary.termination != SimTermination::completed) {
    r.state = LongRunState::undecided;
    r.termination = LongRunTermination::run_stopped;
    r.message = "the run stopped at t = " + num(summary.final_state.t) + " of " + num(t_end_) + " (" +
                std::string(to_string(summary.termination)) + (summary.message.empty() ? "" : ": " + summary.message) +
                "): no long-run verdict";
    return r;
  }
  if (section_[0].n < min_half_points || section_[1].n < min_half_points) {
    r.state = LongRunState::undecided;
    r.termination = LongRunTermination::tail_too_short;
    r.message = "the tail [" + num(t_tail_) + ", " + num(t_end_) + "] holds " + std::to_string(section_[0].n) + " + " +
                std::to_string(section_[1].n) + " section points (period " + num(period_) + "); each half needs " +
                std::to_string(min_half_points) + ": lengthen t_end or late_fraction";
    return r;
  }
  r.termination = LongRunTermination::decided;
  const bool sticking = sticks_ > 0 || stick_time_ > 0.0;
  const std::string stick_text = sticking ? std::to_string(sticks_) + " stick events in the tail (" +
                                                num(r.sticks_per_period) + " per period)"
                                          : "no stick in the tail";
  if (r.spread <= r.threshold) {
    r.state = sticking ? LongRunState::dither_locked_stick : LongRunState::steady_sliding;
    r.message = "section converged: spread " + num(r.spread) + " <= " + num(r.threshold) + " (floor + " +
                num(options_.steady_spread) + " x size " + num(size_) + "); " + stick_text;
    return r;
  }
  if (r.spread_second < options_.decay_ratio * r.spread_first) {
    r.state = LongRunState::decaying;
    r.message = "still decaying: spread " + num(r.spread_first) + " then " + num(r.spread_second) +
                " over the halves of the tail (ratio " + num(r.spread_second / r.spread_first) + " < decay_ratio " +
                num(options_.decay_ratio) + "), above the threshold " + num(r.threshold) + ": a longer run decides";
    return r;
  }
  r.state = sticking ? LongRunState::stick_slip_oscillation : LongRunState::pure_slip_oscillation;
  r.message = "sustained oscillation: spread " + num(r.spread_first) + " then " + num(r.spread_second) +
              " over the halves of the tail (threshold " + num(r.threshold) + "); " + stick_text;
  return r;
}

std::string LongRun::brief_report() const {
  return brief_line("long run", termination, std::string(to_string(state)) + ": " + message);
}

LongRun classify_long_run(const SimulationModel& model, const SimState& initial, double t_end, const LongRunOptions& o,
                          const IntegratorOptions& integrator) {
  LongRunObserver observer(model, initial.t, t_end, o);
  const SimulationSummary s = simulate(model, initial, t_end, integrator, &observer);
  return observer.verdict(s);
}

std::string encode_long_run(const LongRun& r) {
  ByteWriter w;
  w.put(r.state).put(r.termination).put(r.message).put(r.run_termination).put(r.period).put(r.t_tail).put(r.t_end).put(r.section_points);
  w.put(r.spread).put(r.spread_first).put(r.spread_second).put(r.envelope_first).put(r.envelope_second);
  w.put(r.size).put(r.threshold).put(r.tail_sticks).put(r.tail_stick_time).put(r.sticks_per_period);
  return w.take();
}

LongRun decode_long_run(const std::string& bytes) {
  LongRun r;
  ByteReader in(bytes);
  in.get(r.state), in.get(r.termination), in.get(r.message), in.get(r.run_termination), in.get(r.period), in.get(r.t_tail), in.get(r.t_end);
  in.get(r.section_points), in.get(r.spread), in.get(r.spread_first), in.get(r.spread_second);
  in.get(r.envelope_first), in.get(r.envelope_second), in.get(r.size), in.get(r.threshold), in.get(r.tail_sticks);
  in.get(r.tail_stick_time), in.get(r.sticks_per_period);
  if (!in.done()) throw InputError("bytes", "LongRun record longer than expected");
  return r;
}

}  // namespace quench
