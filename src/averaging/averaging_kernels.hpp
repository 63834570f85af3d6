#pragma once
// Internal: the kernels behind EffectiveFriction, one file each. Every factory may assume a_T > 0.
#include <memory>

#include "quench/averaging/averaging.hpp"

namespace quench::detail {

std::unique_ptr<AveragingKernel> make_quadrature_kernel(const FrictionLaw& law, const Waveform& w, double a_T,
                                                        const AveragingOptions& options);
/// nullptr unless the law is a StribeckLaw.
std::unique_ptr<AveragingKernel> make_stribeck_kernel(const FrictionLaw& law, const Waveform& w, double a_T);
/// nullptr unless the law is a DecreasingLaw.
std::unique_ptr<AveragingKernel> make_decreasing_kernel(const FrictionLaw& law, const Waveform& w, double a_T,
                                                        const AveragingOptions& options);

/// The jump term 2 μ(0+) / (π a_T g(τ1)) of μ̄'.
double jump_term(double static_level, double a_T, double g_at_tau1);

}  // namespace quench::detail
