#pragma once
// Helpers for the app-layer tests: a fresh temporary directory per test, file writing, and
// running the quench binary.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "app/run_scene.hpp"
#include "app/scene_parse.hpp"
#include "quench/studies/scene_errors.hpp"

namespace quench::app::test {

/// A fresh directory under the system temp dir, removed with everything in it at scope exit.
class TempDir {
 public:
  TempDir() {
    std::mt19937_64 rng{std::random_device{}()};
    for (;;) {
      path_ = std::filesystem::temp_directory_path() / ("quench-app-test-" + std::to_string(rng()));
      if (std::filesystem::create_directory(path_)) break;
    }
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline std::filesystem::path write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  return p;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct RunResult {
  int status = -1;  ///< exit status
  std::string output;  ///< stdout and stderr
};

/// Runs `quench ARGS` (args already shell-quoted) with an optional environment prefix.
inline RunResult run_quench(const std::string& args, const std::filesystem::path& log_dir, const std::string& env = "") {
  const auto log = log_dir / "quench-output.log";
  const std::string cmd = env + " " + shell_quote(QUENCH_BINARY) + " " + args + " >" + shell_quote(log.string()) + " 2>&1";
  const int raw = std::system(cmd.c_str());
  RunResult r;
  r.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
  r.output = read_file(log);
  std::filesystem::remove(log);
  return r;
}

/// Parses `text` as scene file NAME in `dir`; returns the SceneError message ("" if it parsed).
inline std::string scene_parse_error(const TempDir& dir, const std::string& text, const std::string& name = "scene.toml") {
  const auto file = write_file(dir / name, text);
  try {
    (void)parse_scene_file(file);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

/// Scenes written as the file `name` in a test's directory: parsed, or the error they raise (one
/// name per test file, so that its messages name the same file).
struct SceneFile {
  std::string name;
  Scene parse(const TempDir& dir, const std::string& text) const { return parse_scene_file(write_file(dir / name, text)); }
  std::string error(const TempDir& dir, const std::string& text) const { return scene_parse_error(dir, text, name); }
  SceneResults run(const TempDir& dir, const std::string& text) const { return run_scene(parse(dir, text)); }
};

/// True if no number anywhere in `j` is NaN or infinite.
inline bool finite_everywhere(const nlohmann::json& j) {
  if (j.is_number_float()) return std::isfinite(j.get<double>());
  if (j.is_array() || j.is_object())
    for (const auto& e : j)
      if (!finite_everywhere(e)) return false;
  return true;
}

}  // namespace quench::app::test
