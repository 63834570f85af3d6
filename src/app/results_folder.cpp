#include "app/results_folder.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace quench::app {

namespace fs = std::filesystem;

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// A plain file name (no directory part), as a manifest line must be.
bool plain_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos && name != manifest_name;
}

bool legacy_quench_name(const std::string& name) {
  return name == "result.json" || ends_with(name, ".csv") || ends_with(name, ".gp") || ends_with(name, ".png");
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
  const auto status = fs::symlink_status(destination, ec);
  if (ec || !fs::exists(status)) return;
  if (fs::is_directory(fs::status(destination, ec))) return;
  throw std::runtime_error("results path " + destination.string() +
                           " exists and is not a folder: quench will not replace it; move it away or choose another --out");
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

FolderCommit commit_results(AtomicOutput& out, const std::vector<std::string>& written) {
  std::ostringstream manifest;
  for (const auto& name : written) {
    if (!plain_name(name)) throw std::logic_error("commit_results: '" + name + "' is not a plain file name");
    manifest << name << "\n";
  }
  out.write(manifest_name, manifest.str());
  FolderCommit report;
  const fs::path& dest = out.destination();
  std::error_code ec;
  check_results_destination(dest);
  if (!fs::exists(dest, ec)) {
    out.commit();
    return report;
  }
  const std::vector<std::string> previous = quench_files_in(dest);
  for (const auto& name : written)
    if (std::find(previous.begin(), previous.end(), name) == previous.end() && fs::exists(dest / name, ec))
      report.replaced_foreign.push_back(name);
  out.commit_files();
  for (const auto& name : previous) {
    if (std::find(written.begin(), written.end(), name) != written.end()) continue;
    std::error_code rm;
    if (fs::is_regular_file(fs::symlink_status(dest / name, rm)) && fs::remove(dest / name, rm)) report.removed.push_back(name);
  }
  for (const auto& entry : fs::directory_iterator(dest, ec)) {
    const std::string name = entry.path().filename().string();
    if (name == manifest_name || std::find(written.begin(), written.end(), name) != written.end()) continue;
    report.kept.push_back(entry.is_directory(ec) ? name + "/" : name);
  }
  std::sort(report.kept.begin(), report.kept.end());
  return report;
}

std::vector<std::string> folder_commit_notes(const FolderCommit& c) {
  std::vector<std::string> notes;
  if (!c.removed.empty())
    notes.push_back("removed " + files(c.removed.size()) + " of the previous run that this run did not write: " + list(c.removed));
  if (!c.replaced_foreign.empty())
    notes.push_back("replaced " + files(c.replaced_foreign.size()) + " of the same name that quench had not written: " +
                    list(c.replaced_foreign));
  if (!c.kept.empty()) notes.push_back("kept " + files(c.kept.size()) + " quench did not write: " + list(c.kept));
  return notes;
}

}  // namespace quench::app
