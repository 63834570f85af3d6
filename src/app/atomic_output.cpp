#include "app/atomic_output.hpp"

#include <fstream>
#include <random>
#include <stdexcept>
#include <system_error>
#include <vector>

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

fs::path unique_sibling(const fs::path& destination, const std::string& tag) {
  const fs::path parent = destination.parent_path();
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name(".");
    name.append(destination.filename().string()).append(".").append(tag).append("-").append(random_suffix()).append(".tmp");
    const fs::path candidate = parent / name;
    std::error_code ec;
    if (!fs::exists(candidate, ec)) return candidate;
  }
  throw std::runtime_error("cannot find a free temporary name next to " + destination.string());
}
}  // namespace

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
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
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
