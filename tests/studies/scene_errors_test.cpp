// Scene errors read FILE:LINE: key 'k': problem, and unknown names come with the closest valid
// one. Edit distances checked against hand-counted Levenshtein distances.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "quench/studies/scene_errors.hpp"

using namespace quench::studies;
using Catch::Matchers::Contains;

TEST_CASE("SceneError keeps where, key and problem apart and reads file:line: key: problem", "[scene_errors]") {
  const SceneError e({"problems/a.toml", 12}, "system.zeta", "must be >= 0, got -1");
  CHECK(e.file() == "problems/a.toml");
  CHECK(e.line() == 12);
  CHECK(e.key() == "system.zeta");
  CHECK(e.problem() == "must be >= 0, got -1");
  CHECK_THAT(e.what(), Contains("problems/a.toml:12"));
  CHECK_THAT(e.what(), Contains("system.zeta"));
  CHECK_THAT(e.what(), Contains("must be >= 0, got -1"));
}

TEST_CASE("edit_distance is Levenshtein's", "[scene_errors]") {
  CHECK(edit_distance("", "") == 0);
  CHECK(edit_distance("zeta", "zeta") == 0);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("kitten", "sitting") == 3);  // the textbook example: 2 substitutions, 1 insertion
  CHECK(edit_distance("zetta", "zeta") == 1);
  CHECK(edit_distance("ab", "ba") == 2);           // a transposition counts 2
  CHECK(edit_distance("flaw", "lawn") == 2);
}

TEST_CASE("closest_match suggests only plausible names", "[scene_errors]") {
  const std::vector<std::string> keys{"zeta", "F", "v0", "harmonics"};
  CHECK(closest_match("zetta", keys) == "zeta");
  CHECK(closest_match("harmonic", keys) == "harmonics");
  CHECK(closest_match("completely_different", keys).empty());
  CHECK(closest_match("x", {}).empty());
}

TEST_CASE("unknown_name_message names the word, a suggestion and the valid names", "[scene_errors]") {
  const std::string m = unknown_name_message("key", "zetta", {"zeta", "F"});
  CHECK_THAT(m, Contains("'zetta'"));
  CHECK_THAT(m, Contains("did you mean 'zeta'"));
  CHECK_THAT(m, Contains("zeta, F"));
  CHECK_THAT(unknown_name_message("law", "qwerty", {"stribeck", "decreasing"}), !Contains("did you mean"));
}
