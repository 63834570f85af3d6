#pragma once
// Running the quench binary as a child process the test can watch and signal (for interrupts),
// and stand-in gnuplot programs on a private PATH.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app_test_util.hpp"

extern char** environ;

namespace quench::app::test {

/// Scene "tiny": computes in milliseconds and writes table.csv, map.csv, boundaries.csv and map.gp.
inline const char* const quick_map_scene = R"([scene]
name = "tiny"
[[waveform]]
shape = "sine"
[table]
[map]
a_T_range = [0.0, 0.3]
v0_range = [0.0, 0.3]
cells = [5, 5]
boundary_points = 3
)";

/// `quench ARGS...` started in the background, stdout and stderr into files of `log_dir`, with
/// PATH replaced by `path` when it is not empty.
class Child {
 public:
  Child(const std::vector<std::string>& args, const std::filesystem::path& log_dir, const std::string& path = "")
      : stdout_(log_dir / "child-stdout.log"), stderr_(log_dir / "child-stderr.log") {
    std::vector<std::string> argv_s{QUENCH_BINARY};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> env_s;
    for (char** e = environ; *e != nullptr; ++e)
      if (path.empty() || std::string(*e).rfind("PATH=", 0) != 0) env_s.emplace_back(*e);
    if (!path.empty()) env_s.push_back("PATH=" + path);
    std::vector<char*> env;
    for (auto& e : env_s) env.push_back(e.data());
    env.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, stdout_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (posix_spawn(&pid_, QUENCH_BINARY, &actions, nullptr, argv.data(), env.data()) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      kill(pid_, SIGKILL);
      wait_exit(std::chrono::seconds(10));
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  void signal(int sig) const { kill(pid_, sig); }
  /// Waits up to `limit` for the child to end; returns its raw wait status, or -1 on timeout.
  int wait_exit(std::chrono::milliseconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < end) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        return status;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return -1;
  }
  std::string out() const { return read_file(stdout_); }
  std::string err() const { return read_file(stderr_); }

 private:
  std::filesystem::path stdout_, stderr_;
  pid_t pid_ = -1;
  bool reaped_ = false;
};

/// Polls `done` every 2 ms for up to `limit`; returns whether it became true.
template <class F>
bool eventually(F done, std::chrono::milliseconds limit = std::chrono::seconds(30)) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return done();
}

/// Entries of `dir` whose names start with `prefix` (e.g. ".tiny.staging-").
inline std::vector<std::filesystem::path> entries_starting(const std::filesystem::path& dir, const std::string& prefix) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().filename().string().rfind(prefix, 0) == 0) out.push_back(e.path());
  return out;
}

/// A directory `dir/NAME-bin` holding an executable `gnuplot` that runs `body` (sh), for a PATH
/// of "that directory:/usr/bin:/bin". $1 is the script name, run in the staging directory.
inline std::string fake_gnuplot_path(const TempDir& dir, const std::string& name, const std::string& body) {
  const auto bin = dir / (name + "-bin");
  std::filesystem::create_directories(bin);
  write_file(bin / "gnuplot", "#!/bin/sh\n" + body + "\n");
  chmod((bin / "gnuplot").c_str(), 0755);
  return bin.string() + ":/usr/bin:/bin";
}

}  // namespace quench::app::test
