#pragma once
// Errors in a scene file: every message reads `FILE:LINE: key 'section.key': what is wrong`, so an
// editor can jump to it. Unknown keys carry the closest valid key ("did you mean 'zeta'?").
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace quench::studies {

/// Where a key sits in a scene file (line 0 = unknown, e.g. a scene built in code).
struct SourceRef {
  std::string file;
  int line = 0;
};

class SceneError : public std::runtime_error {
 public:
  /// `key` is the dotted scene key ("system.zeta", "waveform[2].b"); may be empty.
  SceneError(SourceRef where, std::string key, std::string problem);
  const std::string& file() const noexcept { return where_.file; }
  int line() const noexcept { return where_.line; }
  const std::string& key() const noexcept { return key_; }
  const std::string& problem() const noexcept { return problem_; }

 private:
  SourceRef where_;
  std::string key_;
  std::string problem_;
};

/// Levenshtein distance (insertions, deletions, substitutions; a transposition counts 2).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word` by edit distance, or "" when none is plausibly meant
/// (distance larger than max(2, |word|/2)).
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

/// "unknown key 'zetta', did you mean 'zeta'? (valid: zeta, F)" — the problem text for an unknown
/// name among `valid`. `what` is "key", "section", "law", ...
std::string unknown_name_message(std::string_view what, std::string_view word,
                                 const std::vector<std::string>& valid);

}  // namespace quench::studies
