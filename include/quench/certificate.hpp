#pragma once
// Certificates of optimality: a bound on the best value any waveform of an optimisation's class
// (the same K, normalisation and constraints) can reach, so that the gap between an optimum and
// that bound says how far from the global optimum the optimum can be.
//
// dual_lp (gmax under unit peak: a linear objective c·b, c_k = 1/k, under the semi-infinite
// linear constraints a(t)·b ≤ r(t)): weak duality. For multipliers λ_i ≥ 0 on any constraint
// points t_i and the residual ρ = c − Σ λ_i a(t_i), every feasible b has
//   c·b = Σ λ_i a(t_i)·b + ρ·b ≤ Σ λ_i r(t_i) + B Σ|ρ_k|,
// with B a bound on |b_k| over the class (unit peak and positivity: 0 ≤ g ≤ 1, so
// |b_k| = |(2/π)∫₀^π g sin kt dt| ≤ 4/π; a coefficient bound c tightens it to min(4/π, c)).
// The λ_i are the nonnegative least-squares fit of c on the optimum's nearly active constraint
// points (NLopt L-BFGS with bounds λ ≥ 0), so the bound is rigorous whatever the fit's quality:
// a poor fit only loosens it. No continuum check of dual feasibility is needed, since every
// t_i is a constraint of the continuum problem.
//
// local: no bound yet for the objective and normalisation (issue 12 plans a family scan for
// the unit-rms moment objectives); the optimum is reported as a local one.
#include <optional>
#include <string>
#include <vector>

#include "quench/optimize.hpp"
#include "quench/vocabulary.hpp"

namespace quench {

enum class CertificateKind { dual_lp, local };
template <>
struct EnumNames<CertificateKind> {
  static constexpr std::array<std::pair<CertificateKind, std::string_view>, 2> table{
      {{CertificateKind::dual_lp, "dual LP"}, {CertificateKind::local, "local"}}};
};

struct Certificate {
  CertificateKind kind = CertificateKind::local;
  /// In the objective's natural sign: for a maximised objective (gmax) no waveform of the class
  /// exceeds it. Absent for `local`.
  std::optional<double> bound;
  /// bound − objective for maximised objectives (≥ 0 up to rounding); absent for `local`.
  std::optional<double> gap;
  int points = 0;               ///< dual_lp: constraint points carrying multipliers
  double residual_term = 0.0;   ///< dual_lp: B Σ|ρ_k|, the part of the bound the fit leaves
  std::string message;          ///< how the bound was obtained, or why there is none
};

/// The certificate of an optimum b (its reported objective `objective`) of the problem `o`.
Certificate certify(const OptimizerOptions& o, const std::vector<double>& b, double objective);

}  // namespace quench
