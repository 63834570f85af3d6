#include "quench/simulate/basin.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "quench/core/error.hpp"

namespace quench {

namespace {

constexpr long max_points = 10000000;
constexpr int max_cells = 2000;

std::size_t state_index(LongRunState s) {
  const auto& t = EnumNames<LongRunState>::table;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i].first == s) return i;
  return t.size();
}

std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

SimState start(const BasinPoint& p, double v0) {
  // simulate() takes the phase from x'(0); this is the same choice, stated.
  const Phase phase = p.v < v0 ? Phase::slip_positive : (p.v > v0 ? Phase::slip_negative : Phase::stick);
  return {0.0, p.x, p.v, phase};
}

/// Initial condition i of a random draw with `seed`, or grid cell i.
BasinPoint basin_point(const BasinOptions& o, std::uint64_t seed, std::size_t i) {
  const BasinRegion& r = o.region;
  double u = 0.0, w = 0.0;
  if (o.sampling == BasinSampling::random) {
    u = counter_uniform(seed, 2 * i);
    w = counter_uniform(seed, 2 * i + 1);
  } else {
    const std::size_t ny = static_cast<std::size_t>(o.ny);
    u = (static_cast<double>(i / ny) + 0.5) / o.nx;
    w = (static_cast<double>(i % ny) + 0.5) / o.ny;
  }
  return {r.x_lo + (r.x_hi - r.x_lo) * u, r.v_lo + (r.v_hi - r.v_lo) * w};
}

/// The decided states over the decided runs; the undecided over all runs. With no decided run
/// the decided fractions are 0 of 0, which BasinStability::decided() says is no answer.
void tally(BasinStability& b, const std::vector<LongRunState>& states) {
  std::array<long, EnumNames<LongRunState>::table.size()> counts{};
  long reached = 0;
  for (LongRunState s : states) {
    ++counts[state_index(s)];
    if (b.counts_as_reached(s)) ++reached;
  }
  const std::size_t undecided = state_index(LongRunState::undecided);
  b.runs = static_cast<long>(states.size());
  b.undecided = counts[undecided];
  const long decided = b.runs - b.undecided;
  const auto over = [](long count, long n) { return n > 0 ? basin_fraction(count, n) : BasinFraction{}; };
  for (std::size_t i = 0; i < counts.size(); ++i) b.states[i] = over(counts[i], i == undecided ? b.runs : decided);
  b.reached = over(reached, decided);
}

/// The basin of items [first, first + n): their states tallied, the runs that stopped counted.
template <class Item, class StateOf, class StoppedOf>
BasinStability summarise(const std::vector<Item>& items, std::size_t first, std::size_t n,
                         const std::vector<LongRunState>& reached, StateOf state_of, StoppedOf stopped_of) {
  BasinStability b;
  b.reached_states = reached;
  std::vector<LongRunState> states(n);
  for (std::size_t i = 0; i < n; ++i) {
    states[i] = state_of(items[first + i]);
    if (stopped_of(items[first + i])) ++b.stopped;
  }
  tally(b, states);
  return b;
}

}  // namespace

void BasinOptions::validate() const {
  const BasinRegion& r = region;
  require(std::isfinite(r.x_lo) && std::isfinite(r.x_hi) && r.x_lo < r.x_hi, "x_range", "needs finite lo < hi");
  require(std::isfinite(r.v_lo) && std::isfinite(r.v_hi) && r.v_lo < r.v_hi, "v_range", "needs finite lo < hi");
  if (sampling == BasinSampling::random)
    require(points >= 1 && points <= max_points, "points", "must be in 1 … 10^7, got " + std::to_string(points));
  else
    require(nx >= 1 && ny >= 1 && nx <= max_cells && ny <= max_cells, "cells",
            "must be in 1 … 2000 each, got [" + std::to_string(nx) + ", " + std::to_string(ny) + "]");
  require_positive(t_end, "t_end");
  require(!reached.empty(), "reached", "needs at least one long-run state");
  // undecided is no state a motion reaches (the run stopped early, or its tail was too short)
  require(std::find(reached.begin(), reached.end(), LongRunState::undecided) == reached.end(), "reached",
          "cannot hold undecided: it means no verdict (e.g. a run that stopped early), not a state reached");
  integrator.validate();
  long_run.validate();
}

std::size_t BasinOptions::count() const {
  return sampling == BasinSampling::random ? static_cast<std::size_t>(points)
                                           : static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
}

double counter_uniform(std::uint64_t seed, std::uint64_t counter) {
  // Two rounds: the seed picks a stream, the counter a position in it.
  return static_cast<double>(splitmix64(splitmix64(seed) ^ counter) >> 11) * 0x1p-53;
}

std::vector<BasinPoint> basin_initial_conditions(const BasinOptions& o) {
  o.validate();
  std::vector<BasinPoint> out(o.count());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = basin_point(o, o.seed, i);
  return out;
}

BasinFraction basin_fraction(long count, long n) {
  require(n > 0 && count >= 0 && count <= n, "count", "needs 0 <= count <= n, n > 0");
  const double p = static_cast<double>(count) / static_cast<double>(n);
  return {count, p, std::sqrt(p * (1.0 - p) / static_cast<double>(n))};
}

std::string BasinStability::undecided_text() const {
  if (undecided == 0) return "";
  std::string why;
  const long short_tail = undecided - stopped;
  if (stopped > 0) why = std::to_string(stopped) + " stopped before t_end (max_steps, zeno or a failed step)";
  if (short_tail > 0)
    why += (why.empty() ? "" : ", ") + std::to_string(short_tail) +
           " too short for the long-run classifier (fewer than 3 section points in a half of the tail; raise t_end)";
  return std::to_string(undecided) + " of " + std::to_string(runs) + " runs undecided: " + why;
}

bool BasinStability::counts_as_reached(LongRunState s) const {
  return std::find(reached_states.begin(), reached_states.end(), s) != reached_states.end();
}

BasinStability basin_stability(const SimulationModel& model, const BasinOptions& o, const ParallelOptions& parallel,
                               const std::function<void(std::size_t, std::size_t)>& progress) {
  auto sweep = basin_sweep([&](double) { return model; }, {model.v0}, o, true, parallel, progress);
  return std::move(sweep.front());
}

std::vector<BasinStability> basin_sweep(const std::function<SimulationModel(double)>& model_at,
                                        const std::vector<double>& values, const BasinOptions& o, bool keep_outcomes,
                                        const ParallelOptions& parallel,
                                        const std::function<void(std::size_t, std::size_t)>& progress) {
  require(!values.empty(), "values", "needs at least one parameter value");
  const std::vector<BasinPoint> initial = basin_initial_conditions(o);
  std::vector<SimulationModel> models;
  for (double v : values) {
    models.push_back(model_at(v));
    models.back().validate();
  }
  const std::size_t n = initial.size();
  // One flat loop over (value, point): the slow values do not idle the other threads.
  const std::vector<LongRun> outcomes = distributed_map<LongRun>(
      n * models.size(),
      [&](std::size_t k) {
        const SimulationModel& m = models[k / n];
        return classify_long_run(m, start(initial[k % n], m.v0), o.t_end, o.long_run, o.integrator);
      },
      encode_long_run, decode_long_run, parallel, progress);
  std::vector<BasinStability> out(models.size());
  for (std::size_t m = 0; m < models.size(); ++m) {
    BasinStability& b = out[m];
    b = summarise(
        outcomes, m * n, n, o.reached, [](const LongRun& r) { return r.state; },
        [](const LongRun& r) { return r.run_termination != SimTermination::completed; });
    if (keep_outcomes) {
      b.initial = initial;
      b.outcomes.assign(outcomes.begin() + static_cast<std::ptrdiff_t>(m * n),
                        outcomes.begin() + static_cast<std::ptrdiff_t>((m + 1) * n));
    }
  }
  return out;
}

std::uint64_t basin_cell_seed(std::uint64_t seed, std::size_t cell) {
  // 63 bits: a TOML integer holds it, so one cell can be rerun as a single [basin] scene
  return splitmix64(splitmix64(seed) ^ splitmix64(static_cast<std::uint64_t>(cell))) >> 1;
}

std::vector<BasinStability> basin_map(const std::vector<SimulationModel>& cells, const BasinOptions& o,
                                      const ParallelOptions& parallel,
                                      const std::function<void(std::size_t, std::size_t)>& progress) {
  require(!cells.empty(), "cells", "needs at least one cell");
  o.validate();
  for (const SimulationModel& m : cells) m.validate();
  const std::size_t n = o.count();
  // Only the verdict per run: a publication-size map has 10^7 runs and more.
  struct Verdict {
    LongRunState state;
    bool stopped;
  };
  // Two bytes per run across ranks (state, stopped); decode checks both, so a corrupt record throws.
  const auto encode = [](const Verdict& v) {
    return std::string{static_cast<char>(v.state), static_cast<char>(v.stopped ? 1 : 0)};
  };
  const auto decode = [](const std::string& b) {
    constexpr int states = static_cast<int>(EnumNames<LongRunState>::table.size());
    if (b.size() != 2 || b[0] < 0 || b[0] >= states || (b[1] != 0 && b[1] != 1))
      throw std::runtime_error("basin_map: a run's record from another rank is corrupt");
    return Verdict{static_cast<LongRunState>(b[0]), b[1] == 1};
  };
  const std::vector<Verdict> verdicts = distributed_map<Verdict>(
      n * cells.size(),
      [&](std::size_t k) {
        const SimulationModel& m = cells[k / n];
        const BasinPoint p = basin_point(o, basin_cell_seed(o.seed, k / n), k % n);
        const LongRun r = classify_long_run(m, start(p, m.v0), o.t_end, o.long_run, o.integrator);
        return Verdict{r.state, r.run_termination != SimTermination::completed};
      },
      encode, decode, parallel, progress);
  std::vector<BasinStability> out;
  for (std::size_t c = 0; c < cells.size(); ++c)
    out.push_back(summarise(
        verdicts, c * n, n, o.reached, [](const Verdict& v) { return v.state; }, [](const Verdict& v) { return v.stopped; }));
  return out;
}

}  // namespace quench
