#include "app/atomic_output.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <fstream>
#include <random>
#include <stdexcept>
#include <system_error>
#include <vector>

#include <unistd.h>

#include "app/interrupt.hpp"

namespace quench::app {

namespace fs = std::filesystem;

namespace {
std::string random_suffix() {
  static thread_local std::mt19937_64 engine{std::random_device{}()};
  static constexpr char digits[] = "0123456789abcdefghijklmnopqrstuvwxyz";
  std::uniform_int_distribution<std::size_t> pick(0, sizeof(digits) - 2);
  std::string s;
  for (int i = 0; i < 8; ++i) s += digits[pick(engine)];
  return s;
}

std::string sibling_prefix(const fs::path& destination, const std::string& tag) {
  std::string prefix(".");
  prefix.append(destination.filename().string()).append(".").append(tag).append("-");
  return prefix;
}

fs::path unique_sibling(const fs::path& destination, const std::string& tag) {
  const fs::path parent = destination.parent_path();
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name = sibling_prefix(destination, tag);
    name.append(std::to_string(getpid())).append("-").append(random_suffix()).append(".tmp");
    const fs::path candidate = parent / name;
    std::error_code ec;
    if (!fs::exists(candidate, ec)) return candidate;
  }
  throw std::runtime_error("cannot find a free temporary name next to " + destination.string());
}

/// Whether a sibling whose name continues with `rest` ("<pid>-<random>.tmp") belongs to a process
/// still running. Names without a pid (from before pids were part of them) count as not running.
bool owner_running(const std::string& rest) {
  const auto dash = rest.find('-');
  if (dash == std::string::npos || dash == 0) return false;
  long pid = 0;
  for (std::size_t i = 0; i < dash; ++i) {
    if (rest[i] < '0' || rest[i] > '9' || pid > 100000000) return false;
    pid = pid * 10 + (rest[i] - '0');
  }
  if (pid <= 0) return false;
  if (pid == getpid()) return true;
  return kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

constexpr std::size_t write_chunk = std::size_t{1} << 22;  // 4 MiB between interrupt checks
}  // namespace

std::vector<std::string> AtomicOutput::remove_stale_siblings(const fs::path& destination) {
  const fs::path dest = fs::absolute(destination).lexically_normal();
  std::vector<std::string> removed;
  std::error_code ec;
  const fs::path parent = dest.parent_path();
  if (!fs::is_directory(parent, ec)) return removed;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() < 4 || name.compare(name.size() - 4, 4, ".tmp") != 0) continue;
    for (const char* tag : {"staging", "old"}) {
      const std::string prefix = sibling_prefix(dest, tag);
      if (name.rfind(prefix, 0) != 0 || owner_running(name.substr(prefix.size()))) continue;
      std::error_code rm;
      fs::remove_all(entry.path(), rm);
      if (!rm) removed.push_back(name);
    }
  }
  std::sort(removed.begin(), removed.end());
  return removed;
}

AtomicOutput::AtomicOutput(fs::path destination) : destination_(fs::absolute(std::move(destination)).lexically_normal()) {
  if (destination_.filename().empty()) destination_ = destination_.parent_path();
  std::error_code ec;
  fs::create_directories(destination_.parent_path(), ec);
  if (ec) throw std::runtime_error("cannot create " + destination_.parent_path().string() + ": " + ec.message());
  for (int attempt = 0; attempt < 100; ++attempt) {
    staging_ = unique_sibling(destination_, "staging");
    if (fs::create_directory(staging_, ec)) return;
    if (ec) throw std::runtime_error("cannot create staging directory " + staging_.string() + ": " + ec.message());
  }
  throw std::runtime_error("cannot create a staging directory next to " + destination_.string());
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

fs::path AtomicOutput::path(std::string_view name) const { return staging_ / fs::path(name); }

void AtomicOutput::write(std::string_view name, std::string_view content) {
  if (committed_) throw std::logic_error("AtomicOutput::write after commit");
  const fs::path p = path(name);
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot open " + p.string() + " for writing");
  for (std::size_t at = 0; at < content.size() && out; at += write_chunk) {
    throw_if_interrupted("writing " + std::string(name));
    const std::size_t size = std::min(write_chunk, content.size() - at);
    out.write(content.data() + at, static_cast<std::streamsize>(size));
  }
  out.close();
  if (!out) throw std::runtime_error("write failed: " + p.string());
}

void AtomicOutput::commit() {
  if (committed_) return;
  std::error_code ec;
  fs::path old;
  if (fs::exists(destination_, ec)) {
    old = unique_sibling(destination_, "old");
    fs::rename(destination_, old, ec);
    if (ec) throw std::runtime_error("cannot move aside " + destination_.string() + ": " + ec.message());
  }
  fs::rename(staging_, destination_, ec);
  if (ec) {
    std::error_code restore;
    if (!old.empty()) fs::rename(old, destination_, restore);
    throw std::runtime_error("cannot move results into " + destination_.string() + ": " + ec.message());
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

void AtomicOutput::commit_files() {
  if (committed_) return;
  std::error_code ec;
  fs::create_directories(destination_, ec);
  if (ec) throw std::runtime_error("cannot create " + destination_.string() + ": " + ec.message());
  std::vector<fs::path> staged;
  for (const auto& entry : fs::directory_iterator(staging_))
    if (entry.is_regular_file()) staged.push_back(entry.path());
  for (const auto& file : staged) {
    fs::rename(file, destination_ / file.filename(), ec);
    if (ec) throw std::runtime_error("cannot move " + file.filename().string() + " into " + destination_.string() + ": " + ec.message());
  }
  committed_ = true;
  fs::remove_all(staging_, ec);
}

void write_atomically(const fs::path& destination, const std::function<void(AtomicOutput&)>& writer) {
  AtomicOutput out(destination);
  writer(out);
  out.commit();
}

}  // namespace quench::app
