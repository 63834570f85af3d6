#pragma once
// What a job of the studies layer receives from whoever runs it, instead of process-wide state:
// how to run its sweeps (threads and, under MPI, the app's distributor), whether it should stop,
// where its progress goes, and where it records how long its parts took. The library layers below
// keep taking their plain options (ParallelOptions, progress callbacks,
// IntegratorOptions::checkpoint); the context is what fills them, so two runs in one process (two
// Python calls, two tests) share nothing.
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "quench/averaging/stability.hpp"
#include "quench/core/parallel.hpp"
#include "quench/optimize/optimize.hpp"
#include "quench/simulate/simulate.hpp"

namespace quench::studies {

/// Thrown when a run's stop was requested, naming the phase that noticed it ("map sine",
/// "simulation"). Deliberately not a std::exception, so that no catch (const std::exception&) on
/// the way up can mistake it for a failure and carry on.
struct Interrupted {
  std::string where;
};

class StopToken;

/// The owner of a stop request. Not std::stop_source: its request_stop() may take a lock and runs
/// the registered stop callbacks, neither of which a signal handler may do. request_stop() here
/// is one store to a lock-free atomic, which is async-signal-safe, so a SIGINT handler may call it
/// directly; the jobs read the flag at their checks (progress callbacks, integrator checkpoints).
class StopSource {
 public:
  void request_stop() noexcept { requested_.store(true, std::memory_order_relaxed); }  ///< async-signal-safe
  bool stop_requested() const noexcept { return requested_.load(std::memory_order_relaxed); }
  void reset() noexcept { requested_.store(false, std::memory_order_relaxed); }
  /// A token that reads this source; it must not outlive it.
  StopToken token() const noexcept;

 private:
  std::atomic<bool> requested_{false};
  static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler needs a lock-free flag");
};

/// Where a job looks whether it should stop: a StopSource's flag, and/or a poll that throws by
/// itself (the Python module's: it runs Python's signal handlers, so KeyboardInterrupt ends a
/// run). A default token never stops.
class StopToken {
 public:
  StopToken() = default;
  /// A token that calls `poll` at every check; `poll` may throw to stop the run.
  static StopToken polling(void (*poll)()) noexcept;

  bool stop_requested() const noexcept { return flag_ != nullptr && flag_->load(std::memory_order_relaxed); }
  /// Runs the poll, then throws Interrupted{where} if a stop was requested.
  void throw_if_stopped(std::string_view where) const;

 private:
  friend class StopSource;
  const std::atomic<bool>* flag_ = nullptr;
  void (*poll_)() = nullptr;
};

/// One named wall time ("optimize K=8", "simulate run 3", "map"), in seconds.
struct WallTime {
  std::string name;
  double seconds = 0.0;
};

/// The timings sink of a run. Jobs record into it from any thread (record locks); the app writes
/// what it holds to timings.json, beside the results and never inside them, so that the results
/// of a re-run are the same bytes.
class RunStats {
 public:
  void record(std::string name, double seconds);
  /// Everything recorded so far, in the order it was recorded.
  std::vector<WallTime> timings() const;

 private:
  mutable std::mutex mutex_;
  std::vector<WallTime> timings_;
};

/// Records the wall time from its construction to its destruction under `name`.
class ScopedTiming {
 public:
  ScopedTiming(RunStats& stats, std::string name) : stats_(stats), name_(std::move(name)) {}
  ScopedTiming(const ScopedTiming&) = delete;
  ScopedTiming& operator=(const ScopedTiming&) = delete;
  ~ScopedTiming();

 private:
  RunStats& stats_;
  std::string name_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// Makes a progress callback for a named long loop ("map sine", "boundaries sine"); may return
/// an empty function (no progress wanted).
using ProgressFactory = std::function<ProgressCallback(const std::string& label)>;

/// The run a job belongs to. A default context runs on all cores of this process, never stops,
/// shows no progress and keeps its timings in a sink of its own. Copies share the timings sink
/// (a job that runs a sub-study with other parallel options records into the same run).
struct RunContext {
  // Out of line: GCC 12, inlining the aggregate initialisation of a temporary context, warns that
  // the distributor's std::function may be used uninitialised (it is value-initialised).
  RunContext();

  ParallelOptions parallel{};  ///< every sweep's threads and distributor
  StopToken stop{};            ///< read by the progress callbacks and integrator checkpoints below
  ProgressFactory progress{};  ///< may be empty
  std::shared_ptr<RunStats> stats = std::make_shared<RunStats>();

  /// A callback for the loop `label` that first checks for a stop (throwing Interrupted{label})
  /// and then reports to this context's progress, if any. Never empty, so that loops stay
  /// interruptible without progress bars.
  ProgressCallback progress_for(const std::string& label) const;
  /// `o` with its checkpoint reading this context's stop token (Interrupted{"simulation"}): the
  /// one place a job's integrators learn to stop. The options must not outlive the context.
  IntegratorOptions checked(IntegratorOptions o) const;
  /// `o` with its checkpoint reading this context's stop token (Interrupted{"optimisation"}): the
  /// solves of an optimisation, a Pareto front, a robust design or a certificate's evidence stop
  /// within one objective evaluation. The options must not outlive the context.
  OptimizerOptions checked(OptimizerOptions o) const;
  /// Records a wall time in this run's sink.
  void record(std::string name, double seconds) const { stats->record(std::move(name), seconds); }
};

/// Seconds since `start` on the steady clock.
double seconds_since(std::chrono::steady_clock::time_point start);

}  // namespace quench::studies
