// The independent reference integrator (reference.hpp): Taylor series in long double or
// __float128, time kept as (piece of the forcing, offset in it), stick phases in closed form.
// Nothing here comes from the event-driven integrator (simulate.cpp) or its helpers: the forcing,
// the friction, the step-size rule, the root isolation and the time are all written anew.
#include "quench/simulate/reference.hpp"

#include <quadmath.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "quench/core/error.hpp"
#include "quench/core/summary.hpp"
#include "quench/model/friction.hpp"
#include "quench/model/waveform.hpp"

namespace quench {

namespace {

__extension__ typedef __float128 Quad;

// ---- the scalar types ------------------------------------------------------------------------
template <class T>
struct Real;
template <>
struct Real<long double> {
  static long double pi() { return 3.141592653589793238462643383279502884L; }
  static long double eps() { return LDBL_EPSILON; }
  static long double exp(long double x) { return std::exp(x); }
  static long double sin(long double x) { return std::sin(x); }
  static long double cos(long double x) { return std::cos(x); }
  static long double floor(long double x) { return std::floor(x); }
  static long double abs(long double x) { return std::fabs(x); }
};
template <>
struct Real<Quad> {
  static Quad pi() {
    static const Quad p = strtoflt128("3.14159265358979323846264338327950288419716939937510582", nullptr);
    return p;
  }
  static Quad eps() { return ldexpq(1, -112); }
  static Quad exp(Quad x) { return expq(x); }
  static Quad sin(Quad x) { return sinq(x); }
  static Quad cos(Quad x) { return cosq(x); }
  static Quad floor(Quad x) { return floorq(x); }
  static Quad abs(Quad x) { return fabsq(x); }
};
template <class T>
double to_double(T x) {
  return static_cast<double>(x);
}

// ---- the model in the working precision --------------------------------------------------------
// The forcing D g(R t) is described one piece at a time: piece k covers [k Δ, (k+1) Δ), and on it
// g is a function of the offset τ from k Δ alone:
//   triangle (Δ = π/(2R)): g = c (α_j + β_j κ τ), κ = 2R/π, j = k mod 4, the four quarter periods
//     0 → 1, 1 → 0, 0 → −1, −1 → 0 of (7)–(9);
//   square (Δ = π/R): g = c on even pieces, −c on odd ones;
//   series (Δ = 2π/R): g = Σ b_i sin(ω_i τ), ω_i = (2i+1) R (a whole number of periods fits in
//     k Δ, so the phase at a piece's start is 0 for every harmonic);
//   none (Δ = 1): g = 0 (the pieces only keep the time exact).
template <class T>
struct Model {
  enum class Law { decreasing, stribeck };
  enum class Wave { none, triangle, square, series };
  Law law = Law::decreasing;
  Wave wave = Wave::none;
  T mu_s = 0, mu_m = 0, v_m = 1, zeta = 0, F = 1, v0 = 0;
  T D = 0, c = 0, kappa = 0, width = 1;
  T curvature = 0;  // series: D Σ |b_i| ω_i², a bound on |d²/dτ² D g|
  T amplitude = 0;  // a bound on |D g|
  std::vector<T> b, omega;

  static int quarter(long long k, int n) { return static_cast<int>(((k % n) + n) % n); }
  /// D g on piece k at offset τ.
  T dither(long long k, T tau) const {
    switch (wave) {
      case Wave::none: return 0;
      case Wave::triangle: {
        static constexpr int alpha[4] = {0, 1, 0, -1}, beta[4] = {1, -1, -1, 1};
        const int j = quarter(k, 4);
        return D * c * (T(alpha[j]) + T(beta[j]) * kappa * tau);
      }
      case Wave::square: return quarter(k, 2) == 0 ? D * c : -D * c;
      case Wave::series: {
        T s = 0;
        for (std::size_t i = 0; i < b.size(); ++i) s += b[i] * Real<T>::sin(omega[i] * tau);
        return D * s;
      }
    }
    return 0;
  }
  /// d/dτ of D g on piece k at offset τ.
  T dither_slope(long long k, T tau) const {
    switch (wave) {
      case Wave::none:
      case Wave::square: return 0;
      case Wave::triangle: {
        static constexpr int beta[4] = {1, -1, -1, 1};
        return D * c * T(beta[quarter(k, 4)]) * kappa;
      }
      case Wave::series: {
        T s = 0;
        for (std::size_t i = 0; i < b.size(); ++i) s += b[i] * omega[i] * Real<T>::cos(omega[i] * tau);
        return D * s;
      }
    }
    return 0;
  }
  /// Taylor coefficients of D g(τ0 + σ) in σ, orders 0 … n−1.
  void dither_series(long long k, T tau0, int n, std::vector<T>& out) const {
    std::fill(out.begin(), out.begin() + n, T(0));
    switch (wave) {
      case Wave::none: return;
      case Wave::square: out[0] = dither(k, tau0); return;
      case Wave::triangle:
        out[0] = dither(k, tau0);
        if (n > 1) out[1] = dither_slope(k, tau0);
        return;
      case Wave::series:
        for (std::size_t i = 0; i < b.size(); ++i) {
          const T s = Real<T>::sin(omega[i] * tau0), co = Real<T>::cos(omega[i] * tau0);
          const T cycle[4] = {s, co, -s, -co};  // d^n/dθ^n sin θ
          T p = D * b[i];                        // D b ω^n / n!
          for (int j = 0; j < n; ++j) {
            if (j > 0) p *= omega[i] / T(j);
            out[j] += p * cycle[j % 4];
          }
        }
        return;
    }
  }
  T static_force() const { return mu_s * F; }
  /// μ₊(w), the slip-positive branch of the law (w ≥ 0).
  T mu_plus(T w) const {
    if (law == Law::decreasing) return mu_m + (mu_s - mu_m) * Real<T>::exp(-w / v_m);
    const T z = w / v_m;
    return mu_s - T(1.5) * (mu_s - mu_m) * (z - z * z * z / T(3));
  }
};

template <class T>
Model<T> make_model(const SimulationModel& m) {
  Model<T> out;
  if (const auto* d = dynamic_cast<const DecreasingLaw*>(m.law)) {
    out.law = Model<T>::Law::decreasing;
    out.mu_s = d->mu_s();
    out.mu_m = d->mu_m();
    out.v_m = d->v_m();
  } else if (const auto* s = dynamic_cast<const StribeckLaw*>(m.law)) {
    out.law = Model<T>::Law::stribeck;
    out.mu_s = s->mu_s();
    out.mu_m = s->mu_m();
    out.v_m = s->v_m();
  }
  out.zeta = m.zeta;
  out.F = m.F;
  out.v0 = m.v0;
  const T pi = Real<T>::pi();
  if (!m.tangential || !(m.tangential->amplitude > 0.0)) return out;
  const Waveform& w = m.tangential->waveform;
  const T R = m.tangential->frequency;
  out.D = m.tangential->amplitude;
  out.c = w.scale();
  switch (w.kind()) {
    case WaveformKind::triangle:
      out.wave = Model<T>::Wave::triangle;
      out.width = pi / (T(2) * R);
      out.kappa = T(2) * R / pi;
      out.amplitude = out.D * Real<T>::abs(out.c);
      break;
    case WaveformKind::square:
      out.wave = Model<T>::Wave::square;
      out.width = pi / R;
      out.amplitude = out.D * Real<T>::abs(out.c);
      break;
    case WaveformKind::sine:
    case WaveformKind::fourier: {
      out.wave = Model<T>::Wave::series;
      out.width = T(2) * pi / R;
      const std::vector<double> coefficients = w.sine_coefficients();
      for (std::size_t i = 0; i < coefficients.size(); ++i) {
        out.b.push_back(coefficients[i]);
        out.omega.push_back(T(2 * i + 1) * R);
        out.curvature += out.D * Real<T>::abs(out.b.back()) * out.omega.back() * out.omega.back();
        out.amplitude += out.D * Real<T>::abs(out.b.back());
      }
      break;
    }
    case WaveformKind::sampled: break;  // refused before
  }
  return out;
}

void require_supported(const SimulationModel& m) {
  m.validate();
  require(dynamic_cast<const DecreasingLaw*>(m.law) != nullptr || dynamic_cast<const StribeckLaw*>(m.law) != nullptr,
          "friction.law", "the reference integrator supports the decreasing and stribeck laws, not '" + m.law->name() + "'");
  require(!(m.normal && m.normal->amplitude > 0.0), "normal",
          "the reference integrator does not support a normal dither (a_N > 0)");
  if (m.tangential && m.tangential->amplitude > 0.0) {
    const WaveformKind k = m.tangential->waveform.kind();
    require(k != WaveformKind::sampled, "waveform",
            "the reference integrator supports the sine, triangle, square and fourier waveforms, not a sampled one");
  }
}

// ---- root isolation --------------------------------------------------------------------------
// The first point of [a, b] where fn turns positive, given fn(a) ≤ 0 and a bound `curvature` on
// |fn''| over [a, b]; fn(τ) returns (value, derivative), each good to `margin`. Depth-first
// bisection, left half first: a piece is cleared when its end values and the curvature bound keep
// fn below zero throughout, or when fn is monotone on it (|fn'| > curvature · width) with both ends
// ≤ 0; a monotone piece that ends above zero holds the root alone. Excursions above zero lower than
// curvature · min_width² / 8 + margin are not resolved (min_width = 16 ε (b − a)).
template <class T>
struct Sample {
  T value, slope;
};
template <class T, class Fn>
T refine_root(const Fn& fn, T a, T b, T tol) {
  // fn(a) ≤ 0 < fn(b), fn monotone (or the bracket at its least width): safeguarded Newton
  T x = a + (b - a) / T(2);
  for (int it = 0; it < 400; ++it) {
    const Sample<T> s = fn(x);
    if (s.value > T(0)) b = x;
    else a = x;
    if (b - a <= tol) return s.value > T(0) ? b : a;
    T next = s.slope != T(0) ? x - s.value / s.slope : a + (b - a) / T(2);
    if (!(next > a && next < b)) next = a + (b - a) / T(2);
    if (Real<T>::abs(next - x) <= tol / T(4)) return next;
    x = next;
  }
  return a + (b - a) / T(2);
}

template <class T, class Fn>
std::optional<T> first_positive(const Fn& fn, T a, T b, T curvature, T margin) {
  struct Node {
    T a;
    Sample<T> fa;
    T b;
    Sample<T> fb;
  };
  const Sample<T> fa = fn(a);
  if (fa.value > T(0)) return a;
  const T min_width = T(16) * Real<T>::eps() * (b - a);
  const T tol = T(4) * Real<T>::eps() * std::max(b - a, Real<T>::abs(b));
  std::vector<Node> stack{{a, fa, b, fn(b)}};
  while (!stack.empty()) {
    const Node n = stack.back();
    stack.pop_back();
    const T d = n.b - n.a;
    if (std::max(n.fa.value, n.fb.value) + curvature * d * d / T(8) + margin < T(0)) continue;
    const bool monotone = n.fa.slope - curvature * d > T(0) || n.fa.slope + curvature * d < T(0);
    if (monotone || d <= min_width) {
      if (n.fb.value > T(0)) return refine_root(fn, n.a, n.b, tol);
      continue;  // monotone with both ends ≤ 0, or a graze below resolution
    }
    const T mid = n.a + d / T(2);
    const Sample<T> fm = fn(mid);
    stack.push_back({mid, fm, n.b, n.fb});
    stack.push_back({n.a, n.fa, mid, fm});
  }
  return std::nullopt;
}

template <class T>
T horner(const std::vector<T>& c, int degree, T x) {
  T s = c[static_cast<std::size_t>(degree)];
  for (int j = degree - 1; j >= 0; --j) s = s * x + c[static_cast<std::size_t>(j)];
  return s;
}

// ---- the run ---------------------------------------------------------------------------------
template <class T>
class Runner {
 public:
  Runner(const Model<T>& m, int order, long max_steps)
      : m_(m), N_(order), max_steps_(max_steps), xs_(order + 2), ys_(order + 2), as_(order + 1), gs_(order + 1),
        e_(order + 1), z_(order + 1), z2_(order + 1), z3_(order + 1), q_(order + 2) {}

  ReferenceRun run(const SimState& initial, double t_end) {
    place(initial.t, k_, tau_);
    place(t_end, k_end_, tau_end_);
    if (k_ > k_end_ || (k_ == k_end_ && tau_ > tau_end_)) {  // t0 = t_end rounded into one piece
      k_end_ = k_;
      tau_end_ = tau_;
    }
    x_ = initial.x;
    y_ = initial.y;
    initial_phase(initial.y);
    while (out_.termination == ReferenceTermination::completed && before_end()) {
      if (phase_ == Phase::stick) stick_phase();
      else slip_step();
    }
    finish();
    return out_;
  }

 private:
  // time = k Δ + τ, τ ∈ [0, Δ): the piece holding t (its start for a break itself)
  void place(double t, long long& k, T& tau) const {
    const T tt = t;
    k = static_cast<long long>(to_double(Real<T>::floor(tt / m_.width)));
    tau = tt - T(k) * m_.width;
    if (tau < T(0)) {
      --k;
      tau = tt - T(k) * m_.width;
    } else if (tau >= m_.width) {
      ++k;
      tau = tt - T(k) * m_.width;
    }
    if (tau < T(0)) tau = 0;
  }
  bool before_end() const { return k_ < k_end_ || (k_ == k_end_ && tau_ < tau_end_); }
  T piece_end() const { return k_ == k_end_ ? tau_end_ : m_.width; }
  T time_now() const { return T(k_) * m_.width + tau_; }
  T required_force(T x) const { return T(2) * m_.zeta * m_.v0 + x - m_.dither(k_, tau_); }
  /// The scale of the terms of f_req (for telling a rounding-level value from a real one).
  T force_scale(T x) const {
    return m_.static_force() + Real<T>::abs(T(2) * m_.zeta * m_.v0) + Real<T>::abs(x) + m_.amplitude;
  }

  void initial_phase(double y0) {
    if (y0 != to_double(m_.v0)) {
      phase_ = m_.v0 - y_ > T(0) ? Phase::slip_positive : Phase::slip_negative;
      from_belt_ = false;
      return;
    }
    const T f = required_force(x_);
    if (Real<T>::abs(f) <= m_.static_force()) begin_stick();
    else {
      phase_ = f > T(0) ? Phase::slip_positive : Phase::slip_negative;
      from_belt_ = true;
    }
  }
  void begin_stick() {
    phase_ = Phase::stick;
    k_s_ = k_;
    tau_s_ = tau_;
    x_s_ = x_;
    y_ = m_.v0;
  }
  /// x on the stick that began at (k_s, τ_s, x_s), at (k, τ).
  T stick_x(long long k, T tau) const { return x_s_ + m_.v0 * (T(k - k_s_) * m_.width + (tau - tau_s_)); }

  void event(SimEventKind kind) {
    const T t = time_now();
    const double hi = to_double(t);
    if (Real<T>::abs(t - last_event_t_) <= T(1e-12) * std::max(T(1), Real<T>::abs(t))) ++events_here_;
    else events_here_ = 1;
    last_event_t_ = t;
    out_.events.push_back({hi, to_double(t - T(hi)), kind, to_double(x_), to_double(y_)});
    if (kind == SimEventKind::stick) ++out_.stick_events;
    else if (kind == SimEventKind::unstick) ++out_.unstick_events;
    else ++out_.reversal_events;
    if (events_here_ > 16)
      stop(ReferenceTermination::zeno, std::to_string(events_here_) + " events within 1e-12 of t = " + format_number(hi, 12));
  }
  void stop(ReferenceTermination termination, std::string message) {
    out_.termination = termination;
    out_.message = std::move(message);
  }

  // ---- stick ---------------------------------------------------------------------------------
  // Piece by piece from the stick's start: the first τ where |f_req| passes μ_s F. The forcing's
  // value at a piece's start is its right-hand limit, so a jump that throws f_req out of the
  // band unsticks the mass at the break itself.
  void stick_phase() {
    while (before_end()) {
      const std::optional<std::pair<T, int>> end = unstick_on_piece(tau_, piece_end());
      if (end) {
        out_.stick_time += to_double(T(k_ - k_s_) * m_.width + (end->first - tau_s_));
        tau_ = end->first;
        x_ = stick_x(k_, tau_);
        y_ = m_.v0;
        phase_ = end->second > 0 ? Phase::slip_positive : Phase::slip_negative;
        from_belt_ = true;
        event(SimEventKind::unstick);
        return;
      }
      if (k_ == k_end_) {
        tau_ = tau_end_;
      } else {
        ++k_;
        tau_ = 0;
      }
    }
    x_ = stick_x(k_, tau_);
    out_.stick_time += to_double(T(k_ - k_s_) * m_.width + (tau_ - tau_s_));
  }
  std::optional<std::pair<T, int>> unstick_on_piece(T a, T b) const {
    const T level = m_.static_force();
    const auto f = [&](T tau) { return T(2) * m_.zeta * m_.v0 + stick_x(k_, tau) - m_.dither(k_, tau); };
    const T fa = f(a);
    if (Real<T>::abs(fa) > level) return std::make_pair(a, fa > T(0) ? 1 : -1);
    if (m_.wave != Model<T>::Wave::series) {
      // f_req is linear on the piece: f(τ) = f(a) + B (τ − a)
      const T B = m_.v0 - m_.dither_slope(k_, a);
      if (B > T(0)) {
        const T t = a + (level - fa) / B;
        if (t < b) return std::make_pair(std::max(t, a), 1);
      } else if (B < T(0)) {
        const T t = a + (-level - fa) / B;
        if (t < b) return std::make_pair(std::max(t, a), -1);
      }
      return std::nullopt;
    }
    // a sine series: the two excesses ±f_req − μ_s F, each with |e''| ≤ D Σ |b| ω²
    const T margin = T(16) * Real<T>::eps() * force_scale(stick_x(k_, b));
    std::optional<std::pair<T, int>> best;
    for (int side : {1, -1}) {
      const T limit = best ? best->first : b;
      const auto excess = [&](T tau) {
        const T value = T(side) * f(tau) - level;
        const T slope = T(side) * (m_.v0 - m_.dither_slope(k_, tau));
        return Sample<T>{value, slope};
      };
      if (const std::optional<T> t = first_positive<T>(excess, a, limit, m_.curvature, margin))
        if (!best || *t < best->first) best = std::make_pair(*t, side);
    }
    return best;
  }

  // ---- slip ----------------------------------------------------------------------------------
  /// Taylor coefficients of x, y = x' at the current state, orders 0 … N.
  void series(T sign) {
    xs_[0] = x_;
    ys_[0] = y_;
    m_.dither_series(k_, tau_, N_, gs_);
    const T span = m_.mu_s - m_.mu_m;
    for (int k = 0; k < N_; ++k) {
      const auto K = static_cast<std::size_t>(k);
      T mu = 0;
      if (m_.law == Model<T>::Law::decreasing) {
        // e = exp(u), u = −w/v_m = s (y − v0)/v_m; e' = e u' gives k e_k = Σ_{j=1..k} j u_j e_{k−j}
        // (ju_j is kept in z_: j u_j = j s y_j / v_m)
        if (k == 0) {
          e_[0] = Real<T>::exp(sign * (ys_[0] - m_.v0) / m_.v_m);
        } else {
          z_[K] = T(k) * sign * ys_[K] / m_.v_m;
          T s = 0;
          for (int j = 1; j <= k; ++j) s += z_[static_cast<std::size_t>(j)] * e_[static_cast<std::size_t>(k - j)];
          e_[K] = s / T(k);
        }
        mu = span * e_[K] + (k == 0 ? m_.mu_m : T(0));
      } else {
        // z = w/v_m, μ₊ = μ_s − 1.5 (μ_s − μ_m)(z − z³/3), z² and z³ by Cauchy products
        z_[K] = k == 0 ? sign * (m_.v0 - ys_[0]) / m_.v_m : -sign * ys_[K] / m_.v_m;
        T s2 = 0, s3 = 0;
        for (int j = 0; j <= k; ++j) s2 += z_[static_cast<std::size_t>(j)] * z_[static_cast<std::size_t>(k - j)];
        z2_[K] = s2;
        for (int j = 0; j <= k; ++j) s3 += z2_[static_cast<std::size_t>(j)] * z_[static_cast<std::size_t>(k - j)];
        z3_[K] = s3;
        mu = -T(1.5) * span * (z_[K] - z3_[K] / T(3)) + (k == 0 ? m_.mu_s : T(0));
      }
      as_[K] = -T(2) * m_.zeta * ys_[K] - xs_[K] + sign * m_.F * mu + gs_[K];
      xs_[K + 1] = ys_[K] / T(k + 1);
      ys_[K + 1] = as_[K] / T(k + 1);
    }
  }
  /// The step from the last two coefficients: each term below ε max(1, |x|, |x'|) (Jorba–Zou).
  double step_size() const {
    const double tol = to_double(Real<T>::eps()) * std::max({1.0, std::abs(to_double(x_)), std::abs(to_double(y_))});
    double h = HUGE_VAL;
    for (int k : {N_ - 1, N_}) {
      const auto K = static_cast<std::size_t>(k);
      const double c = std::max(std::abs(to_double(xs_[K])), std::abs(to_double(ys_[K])));
      if (c > 0.0) h = std::min(h, std::pow(tol / c, 1.0 / k));
    }
    return 0.9 * h;
  }

  // The slip velocity w = s (v0 − y) on the step, as a polynomial of σ ∈ [0, h]: its first zero
  // after the step's start, or none. A slip that starts at belt speed (w(0) = 0 exactly: after an
  // unstick or a reversal) divides out its known zero: w = σ^m q(σ), m = 1 when w'(0) is clearly
  // positive (a reversal, an unstick at a jump), m = 2 when w'(0) is zero but for rounding (an
  // unstick at a crossing, where x'' = 0): then w''(0) > 0 must hold, or the slip start is a graze.
  std::optional<T> slip_event(T sign, T h) {
    std::vector<T>& w = q_;
    for (int j = 0; j <= N_; ++j) w[static_cast<std::size_t>(j)] = -sign * ys_[static_cast<std::size_t>(j)];
    w[0] += sign * m_.v0;
    int m = 0;
    if (from_belt_) {
      const T threshold = T(64) * Real<T>::eps() * force_scale(x_);
      m = w[1] > threshold ? 1 : 2;
      if (m == 2 && !(w[2] > T(0))) {
        stop(ReferenceTermination::failed, "a grazing slip start at t = " + format_number(to_double(time_now()), 15) +
                                               " (the slip velocity does not rise): cannot continue");
        return std::nullopt;
      }
    } else if (!(w[0] > T(0))) {
      return T(0);  // already at belt speed
    }
    const int degree = N_ - m;
    for (int j = 0; j <= degree; ++j) w[static_cast<std::size_t>(j)] = w[static_cast<std::size_t>(j + m)];
    T curvature = 0, size = 0, hp = 1;
    for (int j = 0; j <= degree; ++j) {
      const T c = Real<T>::abs(w[static_cast<std::size_t>(j)]);
      size += c * hp;
      if (j >= 2) curvature += T(j * (j - 1)) * c * (hp / (h * h));
      hp *= h;
    }
    const auto minus_q = [&](T s) {
      T v = w[static_cast<std::size_t>(degree)], d = 0;
      for (int j = degree - 1; j >= 0; --j) {
        d = d * s + v;
        v = v * s + w[static_cast<std::size_t>(j)];
      }
      return Sample<T>{-v, -d};
    };
    const T margin = T(16) * Real<T>::eps() * size;
    return first_positive<T>(minus_q, T(0), h, curvature, margin);
  }

  void slip_step() {
    if (out_.steps >= max_steps_) {
      stop(ReferenceTermination::max_steps,
           "the step bound " + std::to_string(max_steps_) + " ran out at t = " + format_number(to_double(time_now()), 12));
      return;
    }
    const T room = piece_end() - tau_;
    if (!(room > T(0))) {
      ++k_;
      tau_ = 0;
      return;
    }
    const T sign = phase_ == Phase::slip_positive ? T(1) : T(-1);
    series(sign);
    T h = step_size();
    bool to_piece_end = false;
    if (!(h < room)) {
      h = room;
      to_piece_end = true;
    }
    if (!(h > T(1e-30) * std::max(T(1), m_.width))) {
      stop(ReferenceTermination::failed, "step size underflow at t = " + format_number(to_double(time_now()), 15));
      return;
    }
    ++out_.steps;
    const std::optional<T> sigma = slip_event(sign, h);
    if (out_.termination != ReferenceTermination::completed) return;
    if (sigma) {
      x_ = horner(xs_, N_, *sigma);
      y_ = m_.v0;
      advance(*sigma, to_piece_end && *sigma == h);
      land_on_belt_speed();
      return;
    }
    x_ = horner(xs_, N_, h);
    y_ = horner(ys_, N_, h);
    from_belt_ = false;
    advance(h, to_piece_end);
  }
  void advance(T sigma, bool onto_piece_end) {
    if (!onto_piece_end) {
      tau_ += sigma;
    } else if (k_ == k_end_) {
      tau_ = tau_end_;
    } else {
      ++k_;
      tau_ = 0;
    }
  }
  /// At belt speed after a slip: stick if |f_req| ≤ μ_s F, else slip the way f_req pushes.
  void land_on_belt_speed() {
    const T f = required_force(x_);
    if (Real<T>::abs(f) <= m_.static_force()) {
      begin_stick();
      event(SimEventKind::stick);
      return;
    }
    phase_ = f > T(0) ? Phase::slip_positive : Phase::slip_negative;
    from_belt_ = true;
    event(SimEventKind::reversal);
  }

  void finish() {
    if (phase_ == Phase::stick) x_ = stick_x(k_, tau_);
    const T t = time_now();
    out_.final_state = {to_double(t), to_double(x_), to_double(y_), phase_};
    out_.final_acceleration = 0.0;
    if (phase_ != Phase::stick) {
      const T sign = phase_ == Phase::slip_positive ? T(1) : T(-1);
      const T w = sign * (m_.v0 - y_);
      out_.final_acceleration =
          to_double(-T(2) * m_.zeta * y_ - x_ + sign * m_.F * m_.mu_plus(w) + m_.dither(k_, tau_));
    }
  }

  const Model<T>& m_;
  const int N_;
  const long max_steps_;
  std::vector<T> xs_, ys_, as_, gs_, e_, z_, z2_, z3_, q_;
  long long k_ = 0, k_end_ = 0, k_s_ = 0;
  T tau_ = 0, tau_end_ = 0, tau_s_ = 0;
  T x_ = 0, y_ = 0, x_s_ = 0;
  Phase phase_ = Phase::stick;
  bool from_belt_ = false;  // the slip started at belt speed at the current point
  T last_event_t_ = -1e300;
  int events_here_ = 0;
  ReferenceRun out_;
};

template <class T>
ReferenceRun run_in(const SimulationModel& model, const SimState& initial, double t_end, int order, long max_steps) {
  const Model<T> m = make_model<T>(model);
  Runner<T> runner(m, order, max_steps);
  return runner.run(initial, t_end);
}

}  // namespace

std::string ReferenceRun::brief_report() const {
  const std::string solver = "reference (" + std::string(to_string(precision)) + ", order " + std::to_string(order) + ")";
  const std::string what = !message.empty() || termination != ReferenceTermination::completed
                               ? message
                               : "reached t = " + format_number(final_state.t, 10);
  return brief_line(solver, termination, what) + "; " + std::to_string(steps) + " steps, " + std::to_string(stick_events) +
         " sticks, " + std::to_string(unstick_events) + " unsticks, " + std::to_string(reversal_events) + " reversals";
}

ReferenceRun reference_simulate(const SimulationModel& model, const SimState& initial, double t_end,
                                ReferencePrecision precision, const ReferenceOptions& options) {
  require_supported(model);
  require_finite(initial.x, "x0");
  require_finite(initial.y, "y0");
  require_finite(initial.t, "t0");
  require_finite(t_end, "t_end");
  require(t_end >= initial.t, "t_end", "must not be before the initial time");
  require(options.order == 0 || (options.order >= 8 && options.order <= 80), "order",
          "must be 0 (by precision) or in [8, 80], got " + std::to_string(options.order));
  require(options.max_steps >= 1, "max_steps", "must be >= 1, got " + std::to_string(options.max_steps));
  const int order = options.order != 0 ? options.order : (precision == ReferencePrecision::extended ? 28 : 44);
  ReferenceRun run = precision == ReferencePrecision::extended
                         ? run_in<long double>(model, initial, t_end, order, options.max_steps)
                         : run_in<Quad>(model, initial, t_end, order, options.max_steps);
  run.precision = precision;
  run.order = order;
  return run;
}

ReferenceAgreement reference_self_agreement(const SimulationModel& model, const SimState& initial, double t_end,
                                            const ReferenceOptions& options) {
  ReferenceAgreement a;
  a.extended = reference_simulate(model, initial, t_end, ReferencePrecision::extended, options);
  a.quad = reference_simulate(model, initial, t_end, ReferencePrecision::quad, options);
  a.final_x = std::abs(a.extended.final_state.x - a.quad.final_state.x);
  a.final_y = std::abs(a.extended.final_state.y - a.quad.final_state.y);
  a.events_match = a.extended.events.size() == a.quad.events.size();
  for (std::size_t i = 0; a.events_match && i < a.quad.events.size(); ++i) {
    const ReferenceEvent &e = a.extended.events[i], &q = a.quad.events[i];
    if (e.kind != q.kind) {
      a.events_match = false;
      break;
    }
    const long double dt = (static_cast<long double>(e.t) - q.t) + (static_cast<long double>(e.t_lo) - q.t_lo);
    a.event_t = std::max(a.event_t, static_cast<double>(std::fabs(dt)));
  }
  return a;
}

}  // namespace quench
