// gnuplot scripts (saved next to the images so a researcher can restyle and rerun them) and their
// invocation. Scripts read the CSV files; they never contain computed data themselves.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>
#include <thread>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/scene_sections.hpp"
#include "app/boundary_branches.hpp"
#include "app/interrupt.hpp"
#include "app/reports.hpp"
#include "app/staged_check.hpp"
#include "quench/core/error.hpp"

namespace quench::app {

std::string gnuplot_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "''";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out + "'";
}

namespace fs = std::filesystem;

std::string gnuplot_header(const SceneResults& r, const std::string& what, const std::string& data, const std::string& image,
                           int width, int height) {
  std::ostringstream os;
  os << "# " << what << "\n"
     << "# Scene: " << r.scene.name << (r.scene.title.empty() ? "" : " - " + r.scene.title) << "\n"
     << "# Data: " << data << " (written by quench). Restyle freely, then rerun: gnuplot " << image.substr(0, image.size() - 4)
     << ".gp\n"
     << "set terminal pngcairo size " << width << "," << height << " enhanced font 'Sans,10'\n"
     << "set output " << gnuplot_quote(image) << "\n"
     << "set datafile separator ','\n"
     << "set datafile missing ''\n"
     << "set grid\n";
  return os.str();
}

std::vector<PlotScript> plot_scripts(const SceneResults& r) {
  std::vector<PlotScript> out;
  for (const auto& m : section_modules()) m.plot_scripts(r, out);
  return out;
}

fs::path find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / name;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

namespace {

/// gnuplot's own error line ("NAME.gp" line 12: ...), preferring an error to a warning; else
/// the first non-blank line of its output.
std::string first_error_line(const std::string& output, const std::string& script_name) {
  const std::string prefix = "\"" + script_name + "\" line ";
  std::string warning, first;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    const auto begin = line.find_first_not_of(" \t");
    if (begin == std::string::npos) continue;
    line = line.substr(begin);
    if (line.rfind(prefix, 0) == 0) {
      if (line.find("warning:") == std::string::npos) return line;
      if (warning.empty()) warning = line;
    }
    if (first.empty() && line.find_first_not_of("^ ") != std::string::npos) first = line;
  }
  return !warning.empty() ? warning : first;
}

/// Runs `program args...` in `directory`, output into `log`; returns its wait status, or -1
/// if it could not start. On an interrupt, stops it and throws Interrupted (naming `what`).
int spawn_in(const fs::path& executable, const std::vector<std::string>& args, const fs::path& directory, const fs::path& log,
             const std::string& what) {
  // Everything the child needs is prepared before fork(): after it, only async-signal-safe calls.
  const std::string program = executable.string(), dir = directory.string(), log_path = log.string();
  std::vector<char*> argv{const_cast<char*>(program.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const int out = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = open("/dev/null", O_RDONLY);
    if (out < 0 || in < 0 || chdir(dir.c_str()) != 0) _exit(127);
    dup2(in, STDIN_FILENO);
    dup2(out, STDOUT_FILENO);
    dup2(out, STDERR_FILENO);
    execv(program.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return status;
    if (r < 0 && errno != EINTR) return -1;
    if (interrupt_requested()) {
      // SIGKILL: a child not yet past exec still runs quench's handler, which would swallow a
      // SIGTERM; what gnuplot leaves is in the staging directory, removed on the way out.
      kill(pid, SIGKILL);
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      throw Interrupted{what};
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace

std::string run_gnuplot(const fs::path& gnuplot, const fs::path& directory, const std::string& script_name, std::string* log) {
  const fs::path log_file = directory / ".gnuplot.log";
  const int status = spawn_in(gnuplot, {script_name}, directory, log_file, "plotting " + script_name);
  std::string output;
  {
    std::ifstream in(log_file);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    output = buffer.str();
  }
  std::error_code ec;
  fs::remove(log_file, ec);
  if (log) *log = output;
  if (status == -1) return "could not start gnuplot";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127 && output.empty()) return "could not start gnuplot";
  if (!WIFEXITED(status)) return "gnuplot was killed by signal " + std::to_string(WTERMSIG(status));
  if (WEXITSTATUS(status) != 0) {
    const std::string line = first_error_line(output, script_name);
    return line.empty() ? "gnuplot exited with status " + std::to_string(WEXITSTATUS(status)) + " on " + script_name : line;
  }
  return {};
}

std::string make_plot(const fs::path& gnuplot, const fs::path& directory, const std::string& script_name,
                      const std::string& image_name, std::string* log) {
  std::string problem = run_gnuplot(gnuplot, directory, script_name, log);
  std::error_code ec;
  const fs::path image = directory / image_name;
  if (problem.empty() && !fs::exists(image, ec)) problem = "gnuplot wrote no " + image_name;
  if (problem.empty() && fs::file_size(image, ec) == 0) problem = "gnuplot wrote an empty " + image_name;
  if (problem.empty()) {
    shrink_png(directory, image_name);
    // a full disk or a killed gnuplot leaves a truncated image behind a zero exit status
    if (const std::string broken = staged_file_problem(image); !broken.empty()) problem = "gnuplot wrote " + broken;
  }
  if (!problem.empty()) fs::remove(image, ec);  // a broken image is not kept
  return problem;
}

void shrink_png(const fs::path& directory, const std::string& image_name) {
  const fs::path pngquant = find_on_path("pngquant");
  if (pngquant.empty()) return;
  // A palette of at most 256 colours holds the shades an antialiased plot has (the image looks the
  // same; checked on the heatmaps and the dense series) at ~35% of cairo's truecolour file.
  // pngquant is deterministic; on any failure (or a larger file, or quality below 70) it leaves
  // the image as it is.
  const fs::path log = directory / ".pngquant.log";
  spawn_in(pngquant, {"--quality=70-95", "--strip", "--skip-if-larger", "--force", "--output", image_name, image_name}, directory,
           log, "shrinking " + image_name);
  std::error_code ec;
  fs::remove(log, ec);
}

}  // namespace quench::app
