#include "app/results_folder.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

#include "app/staged_check.hpp"

namespace quench::app {

namespace fs = std::filesystem;

namespace {

/// A plain file name (no directory part), as a manifest line must be.
bool plain_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos && name != manifest_name;
}

bool legacy_quench_name(const std::string& name) {
  return name == "result.json" || name.ends_with(".csv") || name.ends_with(".gp") || name.ends_with(".png");
}

/// The names, at most 10 of them (a folder of a thousand files makes one line, not a page).
std::string list(const std::vector<std::string>& names) {
  constexpr std::size_t most = 10;
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < most; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > most) out += " and " + std::to_string(names.size() - most) + " more";
  return out;
}

std::string files(std::size_t n) { return std::to_string(n) + (n == 1 ? " file" : " files"); }

}  // namespace

void check_results_destination(const fs::path& destination) {
  std::error_code ec;
  // The staging folder is made beside the destination: its nearest existing ancestor must take it.
  fs::path parent = destination.parent_path().empty() ? fs::path(".") : destination.parent_path();
  while (!fs::exists(parent, ec) && parent.has_parent_path() && parent != parent.parent_path()) parent = parent.parent_path();
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    throw std::runtime_error("cannot write results beside " + destination.string() + ": " + parent.string() +
                             " is not writable (" + std::error_code(errno, std::generic_category()).message() +
                             "); choose another --out");
  const auto status = fs::symlink_status(destination, ec);
  if (ec || !fs::exists(status)) return;
  if (!fs::is_directory(fs::status(destination, ec)))
    throw std::runtime_error("results path " + destination.string() +
                             " exists and is not a folder: quench will not replace it; move it away or choose another --out");
  const std::vector<std::string> ours = quench_files_in(destination);
  std::vector<std::string> foreign;
  for (const auto& entry : fs::directory_iterator(destination, ec)) {
    const std::string name = entry.path().filename().string();
    if (name == manifest_name || std::find(ours.begin(), ours.end(), name) != ours.end()) continue;
    if (legacy_quench_name(name) || name == "timings.json") foreign.push_back(name);
  }
  std::sort(foreign.begin(), foreign.end());
  if (!foreign.empty())
    throw std::runtime_error(destination.string() + " holds " + files(foreign.size()) +
                             " that quench did not write but might (" + list(foreign) +
                             "): quench never overwrites them; move them away or choose another --out");
}

std::vector<std::string> quench_files_in(const fs::path& folder) {
  std::vector<std::string> out;
  std::error_code ec;
  if (std::ifstream in(folder / manifest_name); in) {
    for (std::string line; std::getline(in, line);)
      if (plain_name(line)) out.push_back(line);
  } else if (fs::is_regular_file(folder / "result.json", ec)) {
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
      const std::string name = entry.path().filename().string();
      if (entry.is_regular_file(ec) && legacy_quench_name(name)) out.push_back(name);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

/// `from` (a file, a symlink or a folder tree) appears at `to` without being changed: hard links
/// where the file system has them, else a copy.
void link_or_copy(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  const auto status = fs::symlink_status(from, ec);
  if (fs::is_symlink(status)) {
    fs::copy_symlink(from, to, ec);
  } else if (fs::is_directory(status)) {
    fs::create_directory(to, ec);
    if (!ec)
      for (const auto& entry : fs::directory_iterator(from, ec)) link_or_copy(entry.path(), to / entry.path().filename());
  } else {
    fs::create_hard_link(from, to, ec);
    if (ec) fs::copy_file(from, to, ec = {});
  }
  if (ec) throw std::runtime_error("cannot carry " + from.string() + " over into the new results: " + ec.message());
}

/// Every staged file complete (staged_check.hpp); else the run stops here, the old folder as it was.
void verify_staged(const AtomicOutput& out, const std::vector<std::string>& written) {
  for (const auto& name : written)
    if (const std::string problem = staged_file_problem(out.path(name)); !problem.empty())
      throw std::runtime_error("the new " + name + " is " + problem + " (a full disk?): " + out.destination().string() +
                               " is left as it was");
}

}  // namespace

FolderCommit commit_results(AtomicOutput& out, const std::vector<std::string>& written) {
  std::ostringstream manifest;
  for (const auto& name : written) {
    if (!plain_name(name)) throw std::logic_error("commit_results: '" + name + "' is not a plain file name");
    manifest << name << "\n";
  }
  out.write(manifest_name, manifest.str());
  verify_staged(out, written);
  FolderCommit report;
  const fs::path& dest = out.destination();
  std::error_code ec;
  check_results_destination(dest);
  if (fs::exists(dest, ec)) {
    // The new folder is built whole in staging, the user's entries carried over, and then swapped
    // in by renames: a failure at any point leaves the old folder exactly as it was.
    const std::vector<std::string> previous = quench_files_in(dest);
    for (const auto& entry : fs::directory_iterator(dest, ec)) {
      const std::string name = entry.path().filename().string();
      if (name == manifest_name) continue;
      const bool ours = std::find(previous.begin(), previous.end(), name) != previous.end();
      const bool rewritten = std::find(written.begin(), written.end(), name) != written.end();
      if (rewritten && !ours)
        throw std::runtime_error(dest.string() + "/" + name + " was not written by quench: quench never overwrites it; "
                                 "move it away or choose another --out (the old folder is left as it was)");
      if (ours) {
        if (!rewritten) report.removed.push_back(name);
        continue;
      }
      link_or_copy(entry.path(), out.path(name));
      report.kept.push_back(entry.is_directory(ec) ? name + "/" : name);
    }
    std::sort(report.removed.begin(), report.removed.end());
    std::sort(report.kept.begin(), report.kept.end());
  }
  out.commit();
  return report;
}

std::vector<std::string> folder_commit_notes(const FolderCommit& c) {
  std::vector<std::string> notes;
  if (!c.removed.empty())
    notes.push_back("removed " + files(c.removed.size()) + " of the previous run that this run did not write: " + list(c.removed));
  if (!c.kept.empty()) notes.push_back("kept " + files(c.kept.size()) + " quench did not write: " + list(c.kept));
  return notes;
}

}  // namespace quench::app
