#include "quench/optimize/certificate.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

#include "quench/core/error.hpp"
#include "quench/optimize/moment_front.hpp"
#include "quench/core/quadrature.hpp"
#include "quench/core/summary.hpp"
#include "quench/model/waveform_constraints.hpp"

namespace quench {

namespace {

using std::numbers::pi;

// Nonnegative least squares min ‖M λ − c‖, λ ≥ 0, by Lawson and Hanson's active-set method
// ("Solving Least Squares Problems", 1974, ch. 23). Written here because neither Debian 12's
// Eigen (3.4.0; its NNLS module came later) nor GSL has one; each inner solve is Eigen's QR.
// Iterations bounded by 3 × columns; any λ ≥ 0 it returns gives a valid bound.
Eigen::VectorXd nnls(const Eigen::MatrixXd& M, const Eigen::VectorXd& c) {
  const Eigen::Index n = M.cols();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  std::vector<bool> in_p(static_cast<std::size_t>(n), false);
  const double tol = 1e-14 * std::max(1.0, c.norm()) * std::max(1.0, M.norm());
  for (int outer = 0; outer < 3 * n; ++outer) {
    const Eigen::VectorXd w = M.transpose() * (c - M * x);
    Eigen::Index j = -1;
    double best = tol;
    for (Eigen::Index i = 0; i < n; ++i)
      if (!in_p[static_cast<std::size_t>(i)] && w(i) > best) best = w(i), j = i;
    if (j < 0) break;
    in_p[static_cast<std::size_t>(j)] = true;
    for (int inner = 0; inner < 3 * n; ++inner) {
      std::vector<Eigen::Index> idx;
      for (Eigen::Index i = 0; i < n; ++i)
        if (in_p[static_cast<std::size_t>(i)]) idx.push_back(i);
      Eigen::MatrixXd MP(M.rows(), static_cast<Eigen::Index>(idx.size()));
      for (std::size_t k = 0; k < idx.size(); ++k) MP.col(static_cast<Eigen::Index>(k)) = M.col(idx[k]);
      const Eigen::VectorXd sP = MP.colPivHouseholderQr().solve(c);
      Eigen::VectorXd s = Eigen::VectorXd::Zero(n);
      for (std::size_t k = 0; k < idx.size(); ++k) s(idx[k]) = sP(static_cast<Eigen::Index>(k));
      double alpha = 1.0;
      bool feasible = true;
      for (Eigen::Index i : idx)
        if (s(i) <= 0.0) {
          feasible = false;
          alpha = std::min(alpha, x(i) / (x(i) - s(i)));
        }
      if (feasible) {
        x = s;
        break;
      }
      x += alpha * (s - x);
      for (Eigen::Index i : idx)
        if (x(i) <= 1e-300) {
          x(i) = 0.0;
          in_p[static_cast<std::size_t>(i)] = false;
        }
    }
  }
  return x.cwiseMax(0.0);
}

// Constraint points within this violation of active (−violation ≤ it) carry multipliers.
constexpr double kNearlyActive = 1e-6;

// The weak-duality bound Σ λ_i r_i + B Σ|ρ_k| (ρ = c − Σ λ_i a_i) with λ the nonnegative fit of c
// on the constraint points `points`; returns the bound, with its points and residual term in `dual_lp`.
double bound_on(const std::vector<ConstraintCut>& points, const std::vector<double>& c, double B,
                const WaveformConstraints& constraints, DualLpCertificate& dual_lp) {
  const std::size_t K = c.size(), n = points.size();
  Eigen::MatrixXd M(static_cast<Eigen::Index>(K), static_cast<Eigen::Index>(n));
  std::vector<double> rhs(n), row(K);
  for (std::size_t i = 0; i < n; ++i) {
    rhs[i] = constraint_row(points[i], constraints, row);
    for (std::size_t k = 0; k < K; ++k) M(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i)) = row[k];
  }
  const Eigen::Map<const Eigen::VectorXd> cv(c.data(), static_cast<Eigen::Index>(K));
  const Eigen::VectorXd lambda = n > 0 ? nnls(M, cv) : Eigen::VectorXd();
  const Eigen::VectorXd residual = n > 0 ? Eigen::VectorXd(cv - M * lambda) : Eigen::VectorXd(cv);
  double dual = 0.0;
  for (std::size_t i = 0; i < n; ++i) dual += lambda(static_cast<Eigen::Index>(i)) * rhs[i];
  dual_lp.residual_term = B * residual.lpNorm<1>();
  dual_lp.points = static_cast<int>(n);
  return dual + dual_lp.residual_term;
}

// A bound holds for the waveforms of the class; an optimum that breaks the constraints by the
// solver's tolerance is just outside it and may pass the bound by as much. Say so, rather than
// let "no waveform does better" stand beside one that seems to.
void explain_negative_gap(Certificate& cert, double violation) {
  if (!cert.gap || *cert.gap >= 0.0) return;
  cert.message += "; the optimum passes this bound by " + format_number(-*cert.gap, 2) +
                  " because it breaks the constraints by " + format_number(violation, 2) +
                  " (within feasibility_tol): it lies just outside the class the bound is for";
}

Certificate dual_lp(const OptimizerOptions& o, const std::vector<double>& b, double objective) {
  const std::size_t K = b.size();
  std::vector<double> c(K);
  for (std::size_t j = 0; j < K; ++j) c[j] = 1.0 / static_cast<double>(2 * j + 1);  // G_max = Σ b_k/k
  double B = 4.0 / pi;
  if (o.constraints.coefficient_bound) B = std::min(B, *o.constraints.coefficient_bound);
  // Candidate points: the continuum check's nearly active local maxima, each flanked by points
  // δ on either side, and the ends of [0, π/2] when nearly active (an optimum may touch a
  // constraint at an end). The flanks: a flat maximum is located only to ~√ε in t, and the
  // optimum's own touching points differ from the computed b's by more, so the exact direction
  // a(t*) lies in the cone of two flanks rather than at the computed point; a flank costs its
  // slack (∝ δ²) in the bound. The fit only minimises the residual, so each δ of a ladder is
  // tried and the lowest bound kept (all are valid).
  const ContinuumCheck check = check_continuum(b, o.constraints);
  Certificate best;
  best.termination = CertificateTermination::bounded;
  for (double delta : {0.0, 1e-7, 1e-6, 1e-5, 1e-4}) {
    std::vector<ConstraintCut> points;
    auto add = [&](ConstraintFamily f, double t) {
      const ConstraintCut cut{f, std::clamp(t, 0.0, 0.5 * pi)};
      if (constraint_violation(cut, o.constraints, b) >= -kNearlyActive) points.push_back(cut);
    };
    for (std::size_t i = 0; i < check.maxima.size(); ++i)
      if (check.maxima_violation[i] >= -kNearlyActive) {
        add(check.maxima[i].family, check.maxima[i].t);
        if (delta > 0.0)
          for (double dt : {-delta, delta}) add(check.maxima[i].family, check.maxima[i].t + dt);
      }
    for (ConstraintFamily f : constraint_families(o.constraints))
      for (double t : {0.0, 0.5 * pi}) add(f, t);
    DualLpCertificate cert;
    const double bound = bound_on(points, c, B, o.constraints, cert);
    if (!best.bound || bound < *best.bound) {
      best.bound = bound;
      best.detail = cert;
      best.message = "weak LP duality on " + std::to_string(cert.points) + " nearly active constraint points (flanks " +
                     format_number(delta, 1) + "); fit residual term " + format_number(cert.residual_term, 3);
    }
  }
  best.gap = *best.bound - objective;
  explain_negative_gap(best, check.worst);
  return best;
}

bool moment_objective(ObjectiveKind k) {
  return k == ObjectiveKind::gmax || k == ObjectiveKind::g2 || k == ObjectiveKind::stribeck_area ||
         k == ObjectiveKind::full_quench;
}

// The best of the unit-rms front family (moment_front.hpp) for the objective: its global optimum
// over the sphere, hence a bound with positivity, slew and coefficient bounds as well.
Certificate family_scan(const OptimizerOptions& o, const Objective& objective, const std::vector<double>& b,
                        const CertificateOptions& options) {
  const int K = static_cast<int>(b.size());
  const auto phi = [&](double s) { return objective.evaluate(rms_front_coefficients(K, s), {}); };
  const Extremum best = find_extremum(phi, 0.0, 1.0, false, options.scan_points);
  Certificate cert;
  cert.termination = CertificateTermination::bounded;
  FamilyScanCertificate scan;
  scan.s = best.t;
  cert.bound = objective.reported(best.value);
  cert.gap = objective.evaluate(b, {}) - best.value;  // both minimised: the gap in natural units
  explain_negative_gap(cert, std::max(check_continuum(b, o.constraints).worst, finite_constraint_violation(b, o.constraints)));
  const std::vector<double> member = rms_front_coefficients(K, best.t);
  const double violation =
      std::max(check_continuum(member, o.constraints).worst, finite_constraint_violation(member, o.constraints));
  scan.attained = violation <= o.feasibility_tol;
  cert.detail = scan;
  cert.message = "best of the unit-rms front family at s = " + format_number(best.t, 6) + " (" +
                 std::to_string(options.scan_points) + "-point scan refined by Brent); " +
                 (scan.attained ? "that member meets every constraint, so the bound is attained"
                                : "that member violates the constraints by " + format_number(violation, 3) +
                                      ": the bound is a relaxation's and may be loose");
  return cert;
}

// No bound: the optimum against solves from seeded random starts.
Certificate multistart_evidence(const OptimizerOptions& o, const ObjectiveContext& context, const Objective& objective,
                                const std::vector<double>& b, const CertificateOptions& options) {
  Certificate cert;
  LocalEvidence& ev = cert.detail.emplace<LocalEvidence>();
  const std::string why = "no global bound for " + std::string(to_string(o.objective)) + " under " +
                          std::string(to_string(o.constraints.normalisation)) + ": the optimum is local";
  if (options.evidence_starts == 0 || b.empty()) {
    cert.message = why + (b.empty() ? "" : " (no multistart evidence: evidence_starts = 0)");
    return cert;
  }
  const double at_b = objective.evaluate(b, {});
  double best = 0.0, worst = 0.0;
  for (int i = 1; i <= options.evidence_starts; ++i) {
    OptimizerOptions q = o;
    q.start = StartKind::random;
    q.start_coefficients.clear();
    q.seed = o.seed + 1000u + static_cast<unsigned>(i);
    if (q.algorithm == NloptAlgorithm::multistart) q.algorithm = NloptAlgorithm::slsqp;
    const OptimizationResult r = optimize_waveform(q, context);
    ++ev.starts;
    if (!r.optimal()) continue;
    const double v = objective.evaluate(r.b, {});
    if (ev.starts_converged++ == 0) best = worst = v;
    best = std::min(best, v);
    worst = std::max(worst, v);
  }
  cert.termination = CertificateTermination::evidence;
  std::string evidence = std::to_string(ev.starts) + " solves from random starts, " +
                         std::to_string(ev.starts_converged) + " converged";
  if (ev.starts_converged > 0) {
    ev.best_start = objective.reported(best);
    ev.worst_start = objective.reported(worst);
    ev.beaten = best < at_b - 1e-9 * (1.0 + std::abs(at_b));
    evidence += "; their optima span " + format_number(worst - best, 3) +
                (ev.beaten ? "; the best beats this optimum by " + format_number(at_b - best, 3) + ": it is not global"
                           : "; none beats this optimum by more than 1e-9 relative (the best differs by " +
                                 format_number(std::abs(best - at_b), 3) + ")");
  }
  cert.message = why + "; evidence: " + evidence;
  return cert;
}

}  // namespace

CertificateKind Certificate::kind() const {
  if (std::holds_alternative<DualLpCertificate>(detail)) return CertificateKind::dual_lp;
  if (std::holds_alternative<FamilyScanCertificate>(detail)) return CertificateKind::family_scan;
  return CertificateKind::local;
}

std::string Certificate::brief_report() const {
  return brief_line("certificate (" + std::string(to_string(kind())) + ")", termination, message);
}

void CertificateOptions::validate() const {
  require(evidence_starts >= 0 && evidence_starts <= 1000, "evidence_starts", "must be in 0..1000");
  require(scan_points >= 3 && scan_points <= 1000000, "scan_points", "must be in 3..1000000");
}

Certificate certify(const OptimizerOptions& o, const ObjectiveContext& context, const std::vector<double>& b,
                    double objective, const CertificateOptions& options) {
  options.validate();
  if (b.empty()) {
    Certificate none;
    none.message = "no optimum to certify: the optimisation ended without a point (see its termination)";
    return none;
  }
  const CertificateKind kind = certificate_kind(o);
  if (kind == CertificateKind::dual_lp) return dual_lp(o, b, objective);
  const auto f = make_objective(o.objective, context);
  if (kind == CertificateKind::family_scan) return family_scan(o, *f, b, options);
  return multistart_evidence(o, context, *f, b, options);
}

CertificateKind certificate_kind(const OptimizerOptions& o) {
  if (o.objective == ObjectiveKind::gmax && o.constraints.normalisation == Normalisation::unit_peak) return CertificateKind::dual_lp;
  if (moment_objective(o.objective) && o.constraints.normalisation == Normalisation::unit_rms) return CertificateKind::family_scan;
  return CertificateKind::local;
}

}  // namespace quench
