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
// family_scan (gmax, g2, stribeck_area, full_quench under unit rms): each is a function of
// (G_max, ⟨G²⟩) that improves when either grows, so its optimum over the sphere ½Σb² = 1 lies
// on the one-parameter front of moment_front.hpp; the bound is the objective's best over that
// family (a scan of s ∈ [0, 1] refined by Brent). Dropping positivity, slew and coefficient
// bounds makes this a relaxation, so the bound holds with them; it is `attained` when the
// family's best member meets every constraint of the problem (then it is the class's optimum).
//
// local (every other objective or normalisation): no bound, but evidence: `evidence_starts`
// further solves from seeded random starts, their spread, and whether any beat the optimum.
#include <optional>
#include <string>
#include <vector>

#include "quench/optimize/optimize.hpp"
#include "quench/core/vocabulary.hpp"

namespace quench {

enum class CertificateKind { dual_lp, family_scan, local };
template <>
struct EnumNames<CertificateKind> {
  static constexpr std::array<std::pair<CertificateKind, std::string_view>, 3> table{
      {{CertificateKind::dual_lp, "dual LP"}, {CertificateKind::family_scan, "family scan"}, {CertificateKind::local, "local"}}};
};

struct CertificateOptions {
  /// local: solves from seeded random starts (seed = the optimisation's seed + 1000 + i) run as
  /// evidence, 0…1000; each costs one optimisation (milliseconds for moment objectives, seconds
  /// for required_strength).
  int evidence_starts = 8;
  /// family_scan: nodes of the scan of s ∈ [0, 1] before Brent refines the best, ≥ 3.
  int scan_points = 2001;
  void validate() const;  ///< throws InputError
};

struct Certificate {
  CertificateKind kind = CertificateKind::local;
  /// In the objective's natural sign: no waveform of the class does better (exceeds it for a
  /// maximised objective such as gmax, falls below it for a minimised one). Absent for `local`.
  std::optional<double> bound;
  /// How far the optimum can be from the best of the class: |objective − bound| in the
  /// objective's units, ≥ 0 up to rounding; absent for `local`.
  std::optional<double> gap;
  int points = 0;               ///< dual_lp: constraint points carrying multipliers
  double residual_term = 0.0;   ///< dual_lp: B Σ|ρ_k|, the part of the bound the fit leaves
  std::optional<double> family_s;  ///< family_scan: the s of the family's best member
  bool attained = false;        ///< family_scan: that member meets every constraint of the problem
  int starts = 0;               ///< local: evidence solves run
  int starts_converged = 0;     ///< local: of which converged to a feasible point
  std::optional<double> best_start, worst_start;  ///< local: best and worst of those optima (natural sign)
  bool beaten = false;          ///< local: an evidence start beat the optimum by more than 1e-9 relative
  std::string message;          ///< how the bound was obtained, or why there is none
};

/// The certificate of an optimum b (its reported objective `objective`) of the problem `o`;
/// `context` is the objective's (objectives.hpp). Throws InputError for bad options.
Certificate certify(const OptimizerOptions& o, const ObjectiveContext& context, const std::vector<double>& b,
                    double objective, const CertificateOptions& options = {});

}  // namespace quench
