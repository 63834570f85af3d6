// The [pareto] job: the (G_max, <G^2>) front per K, with the exact shapes, each moment
// objective's certified optimum, and the K -> infinity limits marked.
#include <cmath>
#include <numbers>

#include "quench/studies/jobs.hpp"
#include "quench/optimize/certificate.hpp"
#include "quench/core/quadrature.hpp"

namespace quench::studies {

namespace {

constexpr int limit_front_points = 201;  ///< K -> infinity front: nodes in s (a smooth curve)

std::vector<std::pair<ObjectiveKind, double>> values_at(const std::vector<std::unique_ptr<Objective>>& fs, MomentPair m) {
  std::vector<std::pair<ObjectiveKind, double>> out;
  for (const auto& f : fs) out.emplace_back(f->kind(), *f->reported_for_moments(m.G_max, m.mean_G2));
  return out;
}

}  // namespace

ParetoOutput run_pareto(const Scene& scene, const ParetoSpec& spec, const FrictionLaw& law, const RunContext& ctx) {
  ParetoOutput out;
  const Normalisation n = spec.options.optimizer.constraints.normalisation;
  ObjectiveContext context;
  context.law = &law;
  context.system = scene.system;
  context.stability = scene.stability;
  out.objectives = {ObjectiveKind::gmax, ObjectiveKind::g2};
  if (dynamic_cast<const StribeckLaw*>(&law) != nullptr) {
    out.objectives.push_back(ObjectiveKind::stribeck_area);
    out.objectives.push_back(ObjectiveKind::full_quench);
  }
  std::vector<std::unique_ptr<Objective>> fs;
  for (ObjectiveKind k : out.objectives) fs.push_back(make_objective(k, context));

  for (const auto& [name, shape] : {std::pair{"sine", Waveform::sine()}, std::pair{"triangle", Waveform::triangle()},
                                    std::pair{"square", Waveform::square()}}) {
    const WaveformMoments m = shape.normalised(n).moments();
    out.shapes.push_back({name, {m.G_max, m.mean_G2}, values_at(fs, {m.G_max, m.mean_G2})});
  }

  for (int K : spec.harmonics) {
    const ScopedTiming timing(*ctx.stats, "pareto K=" + std::to_string(K));
    ParetoOptions options = spec.options;
    options.optimizer = ctx.checked(options.optimizer);
    out.fronts.push_back(pareto_front(K, options, ctx.progress_for("pareto K=" + std::to_string(K))));
  }

  if (spec.optima)
    for (std::size_t ik = 0; ik < out.objectives.size(); ++ik)
      for (std::size_t iK = 0; iK < spec.harmonics.size(); ++iK) {
        const ObjectiveKind k = out.objectives[ik];
        const int K = spec.harmonics[iK];
        ctx.stop.throw_if_stopped("pareto optima");
        OptimizerOptions o = ctx.checked(spec.options.optimizer);
        o.objective = k;
        o.harmonics = K;
        // under unit peak only gmax is a linear objective; the others get the seeded multistart
        if (n == Normalisation::unit_peak && k != ObjectiveKind::gmax) o.algorithm = NloptAlgorithm::multistart;
        ParetoOptimum p{k, K, measure_run(o.solver, optimize_waveform(o, context), o.constraints), 0.0, 0.0};
        const ParetoFront& front = out.fronts[iK];
        const Objective& f = *fs[ik];
        p.at_gmax_end = *f.reported_for_moments(front.points.back().moments.G_max, front.points.back().moments.mean_G2);
        p.at_g2_end = *f.reported_for_moments(front.points.front().moments.G_max, front.points.front().moments.mean_G2);
        CertificateOptions c;
        c.evidence_starts = 0;  // the multistart above is the evidence
        p.run.certificate = certify(o, context, p.run.result.b, p.run.result.objective, c);
        out.optima.push_back(std::move(p));
      }

  // K -> infinity. Unit rms (no extra bounds): the closed-form front and each objective's best
  // on it; unit peak: the square wave, which has the largest G_max and <G^2> of any 0 <= g <= 1.
  const WaveformConstraints& c = spec.options.optimizer.constraints;
  if (n == Normalisation::unit_rms && !c.slew_rate && !c.coefficient_bound) {
    for (int i = 0; i < limit_front_points; ++i)
      out.limit_front.push_back(rms_front_limit(1.0 - static_cast<double>(i) / (limit_front_points - 1)));
    for (const auto& f : fs) {
      const auto minimised = [&](double s) {  // reported() maps a value to its minimised sign and back
        const MomentPair m = rms_front_limit(s);
        return f->reported(*f->reported_for_moments(m.G_max, m.mean_G2));
      };
      const Extremum best = find_extremum(minimised, 0.0, 1.0, false, 2001);
      const MomentPair m = rms_front_limit(best.t);
      out.limits.push_back({std::string(to_string(f->kind())), m, values_at(fs, m)});
    }
  } else if (n == Normalisation::unit_peak && !c.slew_rate && !c.coefficient_bound) {
    const MomentPair sq{std::numbers::pi / 2, std::numbers::pi * std::numbers::pi / 12};
    out.limit_front.push_back(sq);
    for (const auto& f : fs) out.limits.push_back({std::string(to_string(f->kind())), sq, values_at(fs, sq)});
  }
  return out;
}

}  // namespace quench::studies
