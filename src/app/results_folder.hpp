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

/// Throws std::runtime_error (refusing the run before anything is computed or written) when
/// `destination` exists and is not a directory.
void check_results_destination(const std::filesystem::path& destination);

/// The files quench wrote into `folder` on its last run (empty when it never did).
std::vector<std::string> quench_files_in(const std::filesystem::path& folder);

struct FolderCommit {
  std::vector<std::string> removed;  ///< quench's files of the previous run that this run did not write
  std::vector<std::string> kept;     ///< entries quench did not write, left untouched ("sub/" for folders)
  std::vector<std::string> replaced_foreign;  ///< files quench had not written that this run replaced (same name)
};

/// Commits the staged files `written` of `out` into its destination: a new folder appears whole;
/// into an existing one each file is moved in by one rename (complete or not at all), then the
/// previous run's files that were not rewritten are removed and the manifest is updated.
FolderCommit commit_results(AtomicOutput& out, const std::vector<std::string>& written);

/// "kept 2 files quench did not write: notes.txt, sub/" and the like; empty when nothing to say.
std::vector<std::string> folder_commit_notes(const FolderCommit& commit);

}  // namespace quench::app
