// validate() of the evaluator's option structs: the defaults pass, and each rule names its field
// (the key the app maps to file:line:key).
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <string>

#include "quench/averaging/averaging.hpp"
#include "quench/core/error.hpp"
#include "quench/core/quadrature.hpp"
#include "quench/core/roots.hpp"
#include "quench/averaging/stability.hpp"

using namespace quench;

namespace {
template <class Options>
std::string rejected_key(Options o, const std::function<void(Options&)>& change) {
  change(o);
  try {
    o.validate();
  } catch (const InputError& e) {
    return e.key();
  }
  return "";
}
}  // namespace

TEST_CASE("options: the evaluator's defaults validate", "[options]") {
  CHECK_NOTHROW(QuadratureOptions{}.validate());
  CHECK_NOTHROW(RootOptions{}.validate());
  CHECK_NOTHROW(AveragingOptions{}.validate());
  CHECK_NOTHROW(StabilityOptions{}.validate());
}

TEST_CASE("options: each rule names its field", "[options]") {
  using Q = QuadratureOptions;
  CHECK(rejected_key<Q>({}, [](Q& o) { o.rel_tol = 1.0; }) == "rel_tol");
  CHECK(rejected_key<Q>({}, [](Q& o) { o.rel_tol = NAN; }) == "rel_tol");
  CHECK(rejected_key<Q>({}, [](Q& o) { o.abs_tol = -1e-3; }) == "abs_tol");
  CHECK(rejected_key<Q>({}, [](Q& o) { o.max_subintervals = 0; }) == "max_subintervals");
  using R = RootOptions;
  CHECK(rejected_key<R>({}, [](R& o) { o.x_rel_tol = -1.0; }) == "x_rel_tol");
  CHECK(rejected_key<R>({}, [](R& o) { o.x_abs_tol = o.x_rel_tol = 0.0; }) == "x_abs_tol");
  CHECK(rejected_key<R>({}, [](R& o) { o.max_iterations = 0; }) == "max_iterations");
  using A = AveragingOptions;
  CHECK(rejected_key<A>({}, [](A& o) { o.panel_nodes = 1; }) == "panel_nodes");
  CHECK(rejected_key<A>({}, [](A& o) { o.panel_nodes = 65; }) == "panel_nodes");
  CHECK(rejected_key<A>({}, [](A& o) { o.panel_resolution = 0.0; }) == "panel_resolution");
  CHECK(rejected_key<A>({}, [](A& o) { o.quadrature.rel_tol = -1.0; }) == "rel_tol");
  using S = StabilityOptions;
  CHECK(rejected_key<S>({}, [](S& o) { o.scan_points = 7; }) == "scan_points");
  CHECK(rejected_key<S>({}, [](S& o) { o.area_rel_tol = 1.0; }) == "area_rel_tol");
  CHECK(rejected_key<S>({}, [](S& o) { o.roots.max_iterations = 0; }) == "max_iterations");
  CHECK(rejected_key<S>({}, [](S& o) { o.averaging.panel_nodes = 100; }) == "panel_nodes");
}
