#pragma once
// The clock of a run (simulate.cpp, smoothed_friction.cpp).

namespace quench::detail {

// The run's time as a compensated sum of its steps (Kahan/Møller two-sum): t advanced by
// t += h rounds at ulp(t) every step (2.3e-13 at t = 2000), and over 10⁵ steps that random walk
// moved the end of a Fig. 11 run by ~3e-11 in time, 3e-10 in x', whatever the tolerance. The
// forcing's phases are computed from this clock (PiecewiseWave::move_to), not summed on their own:
// a phase summed step by step drifted from the clock by 1.6e-11 in time over a Fig. 11 run (615
// stick ends at absolute times, rounded at ulp(t) each), which biased its final x' by 1.5e-11
// at every tolerance (tests/simulate/simulate_time_test.cpp pins it).
struct RunTime {
  double t = 0.0, lo = 0.0;  // the time is t + lo, |lo| ≤ ulp(t)/2
  double remaining(double t_end) const { return (t_end - t) - lo; }
  void advance(double dt) {
    const double sum = t + dt, b = sum - t;
    lo += (t - (sum - b)) + (dt - b);
    t = sum + lo;  // fold the compensation back in
    lo -= t - sum;
  }
  void set(double value) {
    t = value;
    lo = 0.0;
  }
};

}  // namespace quench::detail
