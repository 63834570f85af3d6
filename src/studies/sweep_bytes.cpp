#include "sweep_bytes.hpp"

#include "quench/core/bytes.hpp"
#include "quench/core/error.hpp"

namespace quench::studies {

namespace {

// Every field in declaration order; PODs (Interval, arrays, enums) as their bytes.
void finish(const ByteReader& r, const char* what) {
  if (!r.done()) throw InputError("bytes", std::string(what) + " record longer than expected");
}

void put_floquet_result(ByteWriter& w, const FloquetResult& f) {
  w.put(f.termination).put(f.message).put(f.period).put(f.t0).put(f.orbit).put(f.monodromy).put(f.multipliers);
  w.put(f.spectral_radius);
  put_optional(w, f.growth_rate, [&](double g) { w.put(g); });
  w.put(f.stable).put(f.kind).put(f.sticks).put(f.reversals).put(f.unsticks).put(f.min_slip).put(f.det);
  w.put(f.liouville).put(f.iterations).put(f.residual);
}
void get_floquet_result(ByteReader& r, FloquetResult& f) {
  r.get(f.termination), r.get(f.message), r.get(f.period), r.get(f.t0), r.get(f.orbit), r.get(f.monodromy);
  r.get(f.multipliers), r.get(f.spectral_radius);
  get_optional(r, f.growth_rate, [&](double& g) { r.get(g); });
  r.get(f.stable), r.get(f.kind), r.get(f.sticks), r.get(f.reversals), r.get(f.unsticks), r.get(f.min_slip);
  r.get(f.det), r.get(f.liouville), r.get(f.iterations), r.get(f.residual);
}

}  // namespace

std::string encode_bisection_outcome(const BisectionOutcome& b) {
  ByteWriter w;
  w.put(b.D_T).put(b.evaluations);
  put_optional(w, b.stopped, [&](const StoppedRun& s) {
    w.put(s.D_T).put(s.growth).put(s.bisection).put(s.termination).put(s.message).put(s.bracket);
  });
  return w.take();
}

BisectionOutcome decode_bisection_outcome(const std::string& bytes) {
  BisectionOutcome b;
  ByteReader r(bytes);
  r.get(b.D_T), r.get(b.evaluations);
  get_optional(r, b.stopped, [&](StoppedRun& s) {
    r.get(s.D_T), r.get(s.growth), r.get(s.bisection), r.get(s.termination), r.get(s.message), r.get(s.bracket);
  });
  finish(r, "bisection");
  return b;
}

std::string encode_floquet_run(const FloquetRun& run) {
  ByteWriter w;
  w.put(run.run);
  put_floquet_result(w, run.result);
  w.put(run.averaging_rate).put(run.fit_rate).put(run.fit_valid);
  return w.take();
}

FloquetRun decode_floquet_run(const std::string& bytes) {
  FloquetRun run;
  ByteReader r(bytes);
  r.get(run.run);
  get_floquet_result(r, run.result);
  r.get(run.averaging_rate), r.get(run.fit_rate), r.get(run.fit_valid);
  finish(r, "Floquet run");
  return run;
}

std::string encode_floquet_edge(const FloquetEdge& e) {
  ByteWriter w;
  w.put(e.kind).put(e.D_T).put(e.bracket).put(e.stable_below).put(e.evaluations);
  put_optional(w, e.undecided_at, [&](double d) { w.put(d); });
  w.put(e.undecided_termination);
  return w.take();
}

FloquetEdge decode_floquet_edge(const std::string& bytes) {
  FloquetEdge e;
  ByteReader r(bytes);
  r.get(e.kind), r.get(e.D_T), r.get(e.bracket), r.get(e.stable_below), r.get(e.evaluations);
  get_optional(r, e.undecided_at, [&](double& d) { r.get(d); });
  r.get(e.undecided_termination);
  finish(r, "Floquet edge");
  return e;
}

std::string encode_convergence_search(const ConvergencePoint& p) {
  ByteWriter w;
  put_vector(w, p.simulated);
  put_vector(w, p.uncertainty);
  put_vector(w, p.stopped_a_T);
  w.put(p.seconds);
  return w.take();
}

void decode_convergence_search(const std::string& bytes, ConvergencePoint& p) {
  ByteReader r(bytes);
  get_vector(r, p.simulated);
  get_vector(r, p.uncertainty);
  get_vector(r, p.stopped_a_T);
  r.get(p.seconds);
  finish(r, "boundary search");
}

}  // namespace quench::studies
