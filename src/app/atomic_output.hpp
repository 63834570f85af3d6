#pragma once
// All-or-nothing output directories: files are written into a fresh staging directory next to
// the destination, then the staging directory is renamed into place. Until commit() the
// destination is untouched; if anything throws before commit(), the staging directory is removed.
// Staging and set-aside names are `.<destination name>.staging-<pid>-<random>.tmp` (and `.old-`):
// the pid tells a later run whether one left behind by a crash is stale (remove_stale_siblings).
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "app/interrupt.hpp"

namespace quench::app {

class AtomicOutput {
 public:
  /// Creates the parent of `destination` if needed and a unique staging directory beside it.
  explicit AtomicOutput(std::filesystem::path destination);
  ~AtomicOutput();  ///< removes the staging directory unless committed
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::filesystem::path& destination() const { return destination_; }
  const std::filesystem::path& staging() const { return staging_; }
  /// Path of `name` inside the staging directory (for tools that write files themselves).
  std::filesystem::path path(std::string_view name) const;
  /// Writes `content` to staging/name; throws std::runtime_error on any failure, Interrupted
  /// (between chunks of a large file) when an interrupt was requested.
  void write(std::string_view name, std::string_view content);
  /// Replaces the destination by the staging directory (an existing destination is moved aside
  /// first and removed after the swap).
  void commit();
  /// Merges instead of replacing: moves each file of the staging directory into the destination
  /// directory (created if needed) by one rename per file, so each file appears complete or not
  /// at all, a same-named file is replaced, and files that were not staged are kept.
  void commit_files();
  bool committed() const { return committed_; }

  /// Removes the staging and set-aside directories of `destination` whose process is no longer
  /// running (killed, crashed); returns their names. Those of live processes are left alone.
  static std::vector<std::string> remove_stale_siblings(const std::filesystem::path& destination);

 private:
  OutputInProgress in_progress_;  // first: it outlives the destructor's removal of the staging folder
  std::filesystem::path destination_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

/// Runs `writer` on a staging directory for `destination` and commits when it returns normally.
void write_atomically(const std::filesystem::path& destination, const std::function<void(AtomicOutput&)>& writer);

}  // namespace quench::app
