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
// points (Lawson and Hanson's active-set NNLS, certificate.cpp), so the bound is rigorous
// whatever the fit's quality: a poor fit only loosens it. No continuum check of dual feasibility is needed, since every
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
#include <variant>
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

/// How certify ended (Certificate::termination).
enum class CertificateTermination {
  bounded,      ///< a rigorous bound on the best of the class (dual LP, family scan): bound and gap are set
  /// no bound, but multistart evidence ran (LocalEvidence: how many converged, whether one beat
  /// the optimum)
  evidence,
  /// no bound and no evidence: no optimum to certify (b empty) or evidence_starts = 0
  no_evidence,
};
template <>
struct EnumNames<CertificateTermination> {
  static constexpr std::array<std::pair<CertificateTermination, std::string_view>, 3> table{
      {{CertificateTermination::bounded, "bounded"},
       {CertificateTermination::evidence, "evidence"},
       {CertificateTermination::no_evidence, "no_evidence"}}};
};

/// dual_lp: weak LP duality on the optimum's nearly active constraint points.
struct DualLpCertificate {
  int points = 0;              ///< constraint points carrying multipliers
  double residual_term = 0.0;  ///< B Σ|ρ_k|, the part of the bound the fit leaves
};
/// family_scan: the best member of the unit-rms front family.
struct FamilyScanCertificate {
  double s = 0.0;         ///< the s of the family's best member
  bool attained = false;  ///< that member meets every constraint of the problem
};
/// local: no bound; solves from seeded random starts as evidence.
struct LocalEvidence {
  int starts = 0;            ///< evidence solves run
  int starts_converged = 0;  ///< of which converged to a feasible point
  std::optional<double> best_start, worst_start;  ///< best and worst of those optima (natural sign)
  bool beaten = false;       ///< an evidence start beat the optimum by more than 1e-9 relative
};

/// A certificate: the fields every kind has, and the kind's own in `detail` (the Summary
/// contract of quench/core/summary.hpp: termination, message, brief_report()).
struct Certificate {
  /// In the objective's natural sign: no waveform of the class does better (exceeds it for a
  /// maximised objective such as gmax, falls below it for a minimised one). Absent for `local`.
  std::optional<double> bound;
  /// How far the optimum can be from the best of the class: |objective − bound| in the
  /// objective's units, ≥ 0 up to rounding; absent for `local`.
  std::optional<double> gap;
  CertificateTermination termination = CertificateTermination::no_evidence;
  std::string message;  ///< how the bound was obtained, or why there is none
  std::variant<DualLpCertificate, FamilyScanCertificate, LocalEvidence> detail{LocalEvidence{}};
  CertificateKind kind() const;  ///< which alternative `detail` holds
  /// "certificate (<kind>): <termination> — <message>".
  std::string brief_report() const;
};

/// The certificate of an optimum b (its reported objective `objective`) of the problem `o`;
/// `context` is the objective's (objectives.hpp). Throws InputError for bad options.
Certificate certify(const OptimizerOptions& o, const ObjectiveContext& context, const std::vector<double>& b,
                    double objective, const CertificateOptions& options = {});
/// The kind of certificate certify() gives an optimum of the problem `o` (local: the evidence
/// starts, which cost one optimisation each).
CertificateKind certificate_kind(const OptimizerOptions& o);

}  // namespace quench
