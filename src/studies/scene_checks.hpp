#pragma once
// The shorthands of the scene validators (scene.cpp, scene_*.cpp): a number as scene errors print
// it, a failure at a scene key, and the value checks they share. One inline copy here rather than
// one per file: the studies layer is also compiled as one translation unit (unity build), where
// two files' definitions of the same name would clash.
#include <cmath>
#include <string>

#include "quench/studies/scene.hpp"

namespace quench::studies::scene_checks {

inline std::string num(double x) { return scene_number(x); }

[[noreturn]] inline void fail(const Scene& s, const std::string& key, const std::string& problem) {
  scene_fail(s, key, problem);
}

inline void check_finite(const Scene& s, const std::string& key, double x) {
  if (!std::isfinite(x)) fail(s, key, "must be a finite number, got " + num(x));
}

inline void check_positive(const Scene& s, const std::string& key, double x) {
  if (!(std::isfinite(x) && x > 0.0)) fail(s, key, "must be > 0, got " + num(x));
}

}  // namespace quench::studies::scene_checks
