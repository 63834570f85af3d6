#pragma once
// A results folder is shared with its user: quench replaces only the files it wrote there and
// keeps anything else (notes, subfolders). What it wrote is listed, one name a line, in the hidden
// file `.quench-manifest` of that folder. A folder from before the manifest existed (no
// manifest, but a result.json) counts as quench's for its top-level result.json, *.csv, *.gp,
// and *.png files.
#include <filesystem>
#include <string>
#include <vector>

#include "app/atomic_output.hpp"

namespace quench::app {

inline constexpr const char* manifest_name = ".quench-manifest";

/// Throws std::runtime_error (refusing the run before anything is computed or written) when the
/// staging folder could not be made beside `destination` (no write access), when `destination`
/// exists and is not a directory, or when it holds a file quench did not write under a name quench
/// writes (result.json, timings.json, *.csv, *.gp, *.png): quench never overwrites a user's file.
void check_results_destination(const std::filesystem::path& destination);

/// The files quench wrote into `folder` on its last run (empty when it never did).
std::vector<std::string> quench_files_in(const std::filesystem::path& folder);

struct FolderCommit {
  std::vector<std::string> removed;  ///< quench's files of the previous run that this run did not write
  std::vector<std::string> kept;     ///< entries quench did not write, left untouched ("sub/" for folders)
};

/// Commits the staged files `written` of `out` into its destination as a whole: every staged file
/// is checked complete (staged_check.hpp), the entries of an existing destination that quench did
/// not write are carried into the staging folder (hard links), and the staging folder then
/// replaces the destination by renames. Any failure before the swap leaves the destination
/// exactly as it was; a same-named file quench did not write is never overwritten (throws).
FolderCommit commit_results(AtomicOutput& out, const std::vector<std::string>& written);

/// "kept 2 files quench did not write: notes.txt, sub/" and the like; empty when nothing to say.
std::vector<std::string> folder_commit_notes(const FolderCommit& commit);

}  // namespace quench::app
