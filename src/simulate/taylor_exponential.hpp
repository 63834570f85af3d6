#pragma once
// The Taylor coefficients of a slip phase under the decreasing law, x and x' alone (no normal
// dither, no variational equations, no work integrals: the runs a verdict, a basin or a bench
// makes), with the order P fixed at compile time so that every loop unrolls into straight code.
//
// Why a kernel of its own: a run is one chain of dependent steps, and within a step one chain of
// orders. The generic loop (TaylorStepper::expand) spends ~2000 instructions a step at order 14
// on its bookkeeping and its run-time-length sums, and each of its orders waits on the whole
// Cauchy sum
//   E_n = (c1/n) Σ_{j<n} a_j E_{n−1−j},   E = span·exp(c0 + c1 x'),  a = x''.
// Here every loop has a compile-time length and unrolls; the newest two terms of the sum,
// a_{n−1} E_0 and a_0 E_{n−1}, are rewritten with a_j = C_j + E_j (C_j = g_j − x_j − 2ζ y_j holds
// no E_j) as B·E_{n−1} + C_{n−1}·E_0, B = a_0 + E_0 fixed for the step, so that order n waits on
// E_{n−1} for one product and one sum; the older terms are summed from the middle of the sum
// outwards, oldest first, while it waits. The step size, the state at the step's end and the
// event test's bound follow in the same straight code. The sums are the generic loop's in
// another order: the two agree to rounding (tests/simulate/taylor_stepper_test.cpp). What is
// left is arithmetic: ~1000 instructions a step at order 14, nearly all of them the series'
// ~450 products and sums (SSE2 has no fused multiply-add; the library is built for baseline
// x86-64, so that results do not depend on the machine).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

#include "taylor_step_size.hpp"

namespace quench::detail {

/// The decreasing law's friction f = base + span·exp(c0 + c1·y), folded for one slip direction.
struct ExponentialLaw {
  double c0, c1, base, span;
};

/// What a step needs: the forcing's coefficients g[0 … P−1] (zeros past its own terms), the
/// damping 2ζ, the law, the state, and for the step size the scale abs_tol/rel_tol, the safety
/// factor and the longest step allowed otherwise (t_end, the next kink, the step cap).
struct ExponentialStepInput {
  const double* g;
  double two_zeta;
  ExponentialLaw law;
  double x0, y0;
  double abs_scale, safety, limit;
};
/// allowed: the step the series allows (TaylorStepper::step_size); h = min(allowed, limit); the
/// state at h; y_tail = Σ_{k≥1} |y_k| h^k, how far x' can move within the step.
struct ExponentialStepResult {
  double allowed, h, x_end, y_end, y_tail;
};

/// One step of order P: the series (written to x_out[0 … P], y_out[0 … P]), its step and the state
/// at the step's end. The series are built in local arrays, which the compiler may keep in
/// registers (stores through the output pointers would have to be reloaded: they might alias).
template <std::size_t P>
ExponentialStepResult exponential_step(const ExponentialStepInput& in, double* x_out, double* y_out) {
  static_assert(P >= 2);
  // E = span·exp(c0 + c1 y), the friction's varying part (E' = c1 y' E, as for the exponential);
  // C_n = g_n − x_n − 2ζ y_n, so that a_n = C_n + E_n (n ≥ 1)
  std::array<double, P + 1> x, y;
  std::array<double, P> E, a, C;
  const double* g = in.g;
  const double two_zeta = in.two_zeta, x0 = in.x0, y0 = in.y0;
  const ExponentialLaw law = in.law;
  x[0] = x0;
  y[0] = y0;
  E[0] = law.span * std::exp(law.c0 + law.c1 * y0);
  C[0] = g[0] - x0 - two_zeta * y0;
  a[0] = (C[0] + law.base) + E[0];
  x[1] = y0;
  y[1] = a[0];
  const double B = a[0] + E[0];
  [&]<std::size_t... I>(std::index_sequence<I...>) __attribute__((always_inline)) {
    // order n = I + 1
    (
        [&]() __attribute__((always_inline)) {
          constexpr std::size_t n = I + 1;
          constexpr double q = 1.0 / static_cast<double>(n), inv_next = 1.0 / static_cast<double>(n + 1);
          if constexpr (n == 1) {
            E[1] = law.c1 * (a[0] * E[0]);
          } else {
            // Σ_{1≤j≤n−2} a_j E_{n−1−j}: the middle term first, then the pairs (j, n−1−j) outwards
            double older = 0.0;
            if constexpr (n % 2 == 1) older = a[(n - 1) / 2] * E[(n - 1) / 2];
            [&]<std::size_t... J>(std::index_sequence<J...>) __attribute__((always_inline)) {
              // J = 0 is the innermost pair: j = (n − 2)/2 − J, paired with n − 1 − j
              ((older += a[(n - 2) / 2 - J] * E[n - 1 - ((n - 2) / 2 - J)] +
                         a[n - 1 - ((n - 2) / 2 - J)] * E[(n - 2) / 2 - J]),
               ...);
            }(std::make_index_sequence<(n - 2) / 2>{});
            // c1/n folded into B's product: E_{n−1} → E_n is one product and one sum
            const double cq = law.c1 * q;
            E[n] = cq * (older + C[n - 1] * E[0]) + (cq * B) * E[n - 1];
          }
          C[n] = g[n] - x[n] - two_zeta * y[n];
          a[n] = C[n] + E[n];
          x[n + 1] = y[n] * inv_next;
          y[n + 1] = a[n] * inv_next;
        }(),
        ...);
  }(std::make_index_sequence<P - 1>{});
  std::copy(x.begin(), x.end(), x_out);
  std::copy(y.begin(), y.end(), y_out);
  ExponentialStepResult r{};
  const auto norm = [&](std::size_t k) { return std::max(std::abs(x[k]), std::abs(y[k])); };
  r.allowed = taylor_step_size(in.abs_scale + norm(0), norm(P - 1), norm(P), 1.0 / static_cast<double>(P - 1),
                               1.0 / static_cast<double>(P), in.safety);
  if (!(r.allowed > 0.0)) return r;  // the caller reports it
  r.h = std::min(r.allowed, in.limit);
  // the end state with h's powers by squaring and independent terms (Horner would be a chain of P
  // dependent multiply-adds), orders ≥ 1 summed first
  std::array<double, P + 1> power;
  power[0] = 1.0;
  power[1] = r.h;
  [&]<std::size_t... K>(std::index_sequence<K...>) __attribute__((always_inline)) {
    ((power[K + 2] = power[(K + 2) / 2] * power[K + 2 - (K + 2) / 2]), ...);
  }(std::make_index_sequence<P - 1>{});
  double sx[2] = {0.0, 0.0}, sy[2] = {0.0, 0.0}, tail[2] = {0.0, 0.0};
  [&]<std::size_t... K>(std::index_sequence<K...>) __attribute__((always_inline)) {
    ((sx[K % 2] += x[K + 1] * power[K + 1], sy[K % 2] += y[K + 1] * power[K + 1],
      tail[K % 2] += std::abs(y[K + 1]) * power[K + 1]),
     ...);
  }(std::make_index_sequence<P>{});
  r.x_end = x0 + (sx[0] + sx[1]);
  r.y_end = y0 + (sy[0] + sy[1]);
  r.y_tail = tail[0] + tail[1];
  return r;
}

/// exponential_step for a run-time order p ∈ [kFirst, kLast]: a table of the instantiations.
template <std::size_t kFirst, std::size_t kLast>
struct ExponentialKernels {
  using Kernel = ExponentialStepResult (*)(const ExponentialStepInput&, double*, double*);
  static constexpr auto table = []<std::size_t... I>(std::index_sequence<I...>) {
    return std::array<Kernel, sizeof...(I)>{&exponential_step<kFirst + I>...};
  }(std::make_index_sequence<kLast - kFirst + 1>{});
  static Kernel get(std::size_t p) { return table[p - kFirst]; }
};

}  // namespace quench::detail
