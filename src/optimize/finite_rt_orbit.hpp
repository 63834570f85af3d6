#pragma once
// The periodic orbit of one (waveform, v0, D_T) at the context's R_T, and the two smooth edge
// functions the finite-R_T gradients differentiate (finite_rt.hpp).
#include <array>
#include <optional>

#include "quench/optimize/finite_rt.hpp"

namespace quench::detail {

using OrbitStart = std::optional<std::array<double, 2>>;

/// The forced orbit, Newton from `start` when given (continuation), else from averaging's
/// equilibrium; a start that fails is retried from averaging's. Bad input becomes a failed result.
FloquetResult solve_orbit(const FiniteRtContext& c, const Waveform& w, double v0, double D_T, const OrbitStart& start);

/// 1 stable, 0 unstable or not found (never called stable without an orbit).
inline int stable_flag(const FloquetResult& r) { return r.converged() && r.stable ? 1 : 0; }
/// 1 a sliding orbit, 0 one that sticks or reverses, −1 none found.
inline int sliding_flag(const FloquetResult& r) {
  return r.converged() ? (r.kind == OrbitKind::sliding ? 1 : 0) : -1;
}

/// The least |v0 − x'| over one period of a found orbit, its minimum located on the dense output
/// (Brent on each step around its smallest of 9 samples), so it is smooth in the parameters;
/// empty when the period's run fails.
std::optional<double> least_slip(const FiniteRtContext& c, const Waveform& w, double v0, double D_T,
                                 const FloquetResult& orbit);

/// φ at a stability edge (max|λ| − 1, on orbits of the edge's branch) or a grazing edge (least
/// slip velocity of the sliding orbit), at (w, D_T), Newton continued from `near`; empty when the
/// orbit is not found or is of another kind than φ is defined on.
std::optional<double> edge_function(const FiniteRtContext& c, const FiniteRtEdge& edge, const Waveform& w, double v0,
                                    double D_T, const FloquetResult& near);

}  // namespace quench::detail
