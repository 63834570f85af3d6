// The one-line reports of the simulation results (simulate.hpp, smoothed_friction.hpp). Kept out
// of simulate.cpp and smoothed_friction.cpp: those are the integrators, and a report is not.
#include <string>

#include "quench/core/error.hpp"
#include "quench/core/summary.hpp"
#include "quench/simulate/simulate.hpp"
#include "quench/simulate/smoothed_friction.hpp"

namespace quench {

namespace {
// What the run did, when its message has nothing to say (a completed run).
std::string ended_at(SimTermination termination, const std::string& message, const SimState& final_state) {
  if (!message.empty() || termination != SimTermination::completed) return message;
  return "reached t = " + format_number(final_state.t, 10);
}
}  // namespace

std::string SimulationSummary::brief_report() const {
  return brief_line("simulation", termination, ended_at(termination, message, final_state)) + "; " +
         std::to_string(steps) + " steps, " + std::to_string(rejected) + " rejected, " + std::to_string(stick_events) +
         " sticks, " + std::to_string(unstick_events) + " unsticks, " + std::to_string(reversal_events) + " reversals; " +
         std::string(to_string(method)) + (method_note.empty() ? "" : " (" + method_note + ")");
}

std::string SmoothedSummary::brief_report() const {
  return brief_line("smoothed simulation", termination, ended_at(termination, message, final_state)) + "; " +
         std::to_string(steps) + " steps, " + std::to_string(rejected) + " rejected";
}

}  // namespace quench
