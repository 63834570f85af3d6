#pragma once
// The one contract of every solver result in the library (after Ceres Solver's Summary):
//   termination  how the solver ended: a vocabulary enum of that solver (vocabulary.hpp), one
//                value per way of ending that its code can produce, each documented;
//   message      readable: what happened and, for an ending that is not a success, why. Solvers
//                that run in hot loops (quadrature, roots, the simulation) leave it empty on a
//                plain success, where there is nothing to add and formatting text would cost;
//   brief_report() one line, "<solver>: <termination> — <message or a description>", with no
//                wall times, so that it can be stored in results that must be reproducible.
// This header holds the formatting they share, so every brief_report reads the same way.
#include <string>
#include <string_view>

#include "quench/core/vocabulary.hpp"

namespace quench {

/// "<solver>: <termination> — <message>": the head of every brief_report().
inline std::string brief_line(std::string_view solver, std::string_view termination, std::string_view message) {
  std::string out;
  out.reserve(solver.size() + termination.size() + message.size() + 8);
  out.append(solver).append(": ").append(termination).append(" — ").append(message);
  return out;
}

/// The same with the termination's vocabulary name.
template <class E>
  requires requires { EnumNames<E>::table; }
std::string brief_line(std::string_view solver, E termination, std::string_view message) {
  return brief_line(solver, to_string(termination), message);
}

}  // namespace quench
