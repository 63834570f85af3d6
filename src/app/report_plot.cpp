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

#include "app/interrupt.hpp"
#include "app/reports.hpp"
#include "quench/error.hpp"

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

namespace {

std::string quote(const std::string& s) { return gnuplot_quote(s); }

std::string header(const SceneResults& r, const std::string& what, const std::string& data, const std::string& image,
                   int width, int height) {
  return gnuplot_header(r, what, data, image, width, height);
}

std::string scene_title(const SceneResults& r) { return r.scene.title.empty() ? r.scene.name : r.scene.title; }

}  // namespace

std::string gnuplot_header(const SceneResults& r, const std::string& what, const std::string& data, const std::string& image,
                           int width, int height) {
  std::ostringstream os;
  os << "# " << what << "\n"
     << "# Scene: " << r.scene.name << (r.scene.title.empty() ? "" : " - " + r.scene.title) << "\n"
     << "# Data: " << data << " (written by quench). Restyle freely, then rerun: gnuplot " << image.substr(0, image.size() - 4)
     << ".gp\n"
     << "set terminal pngcairo size " << width << "," << height << " enhanced font 'Sans,10'\n"
     << "set output " << quote(image) << "\n"
     << "set datafile separator ','\n"
     << "set datafile missing ''\n"
     << "set grid\n";
  return os.str();
}

namespace {

PlotScript friction_script(const SceneResults& r) {
  const auto& curves = r.friction_curves->curves;
  std::vector<std::string> waveforms;
  for (const auto& c : curves)
    if (waveforms.empty() || waveforms.back() != c.waveform) waveforms.push_back(c.waveform);
  const int n = static_cast<int>(waveforms.size());
  const int cols = n == 1 ? 1 : 2;
  const int rows = (n + cols - 1) / cols;
  const int height = rows <= 1 ? 600 : 380 * rows;
  std::ostringstream os;
  os << header(r, "Effective friction mu_bar(v) (13): one panel per waveform, one curve per a_T.",
               "friction_curves.csv (waveform,a_T,v,mu_bar,slope)", "friction_curves.png", 900, height);
  os << "set xlabel 'slow slip velocity v'\nset ylabel 'effective friction {/:Italic μ̄}(v)'\n"
     << "set key top left font ',8'\n"
     << "set multiplot layout " << rows << "," << cols << " title " << quote(scene_title(r)) << " noenhanced\n";
  for (const auto& w : waveforms) {
    os << "set title " << quote(w) << " noenhanced\n";
    os << "plot ";
    bool first = true;
    int lt = 1;
    for (const auto& c : curves) {
      if (c.waveform != w) continue;
      if (!first) os << ", \\\n     ";
      first = false;
      const std::string a = csv_number(c.a_T);
      os << "'friction_curves.csv' using 3:((strcol(1) eq " << quote(w) << " && strcol(2) eq " << quote(a)
         << ") ? $4 : NaN) with lines lt " << lt++ << " lw 1.5 title " << quote("a_T = " + format_number(c.a_T, 6));
    }
    os << "\n";
  }
  os << "unset multiplot\n";
  return {"friction_curves.gp", "friction_curves.png", os.str()};
}

PlotScript map_script(const SceneResults& r) {
  const MapSpec& spec = *r.scene.map;
  bool boundaries = false;
  for (const auto& w : r.map->waveforms) boundaries = boundaries || !w.boundaries.empty();
  std::ostringstream os;
  os << header(r,
               boundaries ? "Unstable region {D < 0} of steady sliding: traced boundaries v0_lo, v0_hi vs a_T, one colour per waveform."
                          : "Unstable region {D < 0} of steady sliding: unstable map cells, one colour per waveform.",
               boundaries ? "boundaries.csv (waveform,a_T,v_lo,v_hi)" : "map.csv (waveform,a_T,v0,D,unstable)",
               "map.png", 900, 600);
  os << "set title " << quote(scene_title(r)) << " noenhanced\n"
     << "set xlabel 'dither strength a_T'\nset ylabel 'belt speed v_0'\n"
     << "set xrange [" << csv_number(spec.a_T_range[0]) << ":" << csv_number(spec.a_T_range[1]) << "]\n"
     << "set yrange [" << csv_number(spec.v0_range[0]) << ":" << csv_number(spec.v0_range[1]) << "]\n"
     << "set key top right noenhanced\n"
     << "plot ";
  int lt = 1;
  bool first = true;
  for (const auto& w : r.map->waveforms) {
    if (!first) os << ", \\\n     ";
    first = false;
    const std::string label = quote(w.waveform);
    if (boundaries) {
      // The unstable band shaded between its traced boundaries, edged by lines.
      os << "'boundaries.csv' using 2:(strcol(1) eq " << label << " ? $3 : NaN):4 with filledcurves fs transparent solid 0.12 lc "
         << lt << " notitle, \\\n     "
         << "'boundaries.csv' using 2:(strcol(1) eq " << label << " ? $3 : NaN) with lines lw 2 lc " << lt
         << " title " << label << ", \\\n     "
         << "'boundaries.csv' using 2:(strcol(1) eq " << label << " ? $4 : NaN) with lines lw 2 lc " << lt
         << " notitle";
    } else {
      os << "'map.csv' using 2:((strcol(1) eq " << label << " && $5 == 1) ? $3 : NaN) with points pt 5 ps 0.25 lc "
         << lt << " title " << label;
    }
    ++lt;
  }
  os << "\n";
  return {"map.gp", "map.png", os.str()};
}

/// K values drawn in optimum_g.png: the largest few that produced coefficients.
std::vector<int> plotted_harmonics(const OptimizeOutput& o) {
  constexpr std::size_t most = 4;
  std::vector<int> ks;
  for (const auto& row : o.rows)
    if (!row.primary.result.b.empty() && std::find(ks.begin(), ks.end(), row.harmonics) == ks.end())
      ks.push_back(row.harmonics);
  std::sort(ks.begin(), ks.end());
  if (ks.size() > most) ks.erase(ks.begin(), ks.end() - static_cast<std::ptrdiff_t>(most));
  return ks;
}

double reference_peak(const OptimizeOutput& o, const std::string& name) {
  for (const auto& ref : o.references)
    if (ref.waveform == name) return ref.moments.peak;
  return 1.0;
}

PlotScript optimum_g_script(const SceneResults& r) {
  const OptimizeOutput& o = *r.optimize;
  const Normalisation n = r.scene.optimize->options.constraints.normalisation;
  std::ostringstream os;
  os << header(r, "Optimal waveforms g(t) over one period for the largest K, against the exact square and sine of the same normalisation.",
               "waveforms.csv (K,t,g,G)", "optimum_g.png", 900, 600);
  os << "set title " << quote(scene_title(r) + " (" + std::string(to_string(n)) + ")") << " noenhanced\n"
     << "set xlabel 't'\nset ylabel 'g(t)'\nset xrange [0:2*pi]\nset samples 2001\n"
     << "set key outside right noenhanced\n"
     << "plot " << csv_number(reference_peak(o, "square")) << "*sgn(sin(x)) with lines lw 1 lc rgb 'gray40' dt 2 title 'square', \\\n"
     << "     " << csv_number(reference_peak(o, "sine")) << "*sin(x) with lines lw 1 lc rgb 'gray60' dt 3 title 'sine'";
  int lt = 1;
  for (int K : plotted_harmonics(o))
    os << ", \\\n     'waveforms.csv' using 2:($1 == " << K << " ? $3 : NaN) with lines lw 1.5 lt " << lt++
       << " title " << quote("optimum K = " + std::to_string(K));
  os << "\n";
  return {"optimum_g.gp", "optimum_g.png", os.str()};
}

PlotScript convergence_script(const SceneResults& r) {
  const OptimizeOutput& o = *r.optimize;
  const OptimizerOptions& opt = r.scene.optimize->options;
  const bool gmax = opt.objective == ObjectiveKind::gmax;
  std::ostringstream os;
  os << header(r, "Optimal objective against the bandwidth K (log x), with the exact shapes' values" +
                      std::string(gmax ? " and the gap pi/2 - G_max (right axis)." : "."),
               "comparison.csv (K,optimum,sine,triangle,square)", "optimize_convergence.png", 900, 600);
  os << "set title " << quote(scene_title(r) + ": " + std::string(to_string(opt.objective))) << " noenhanced\n"
     << "set xlabel 'harmonics K'\nset ylabel " << quote(std::string(to_string(opt.objective))) << " noenhanced\n"
     << "set logscale x\nset key bottom right noenhanced\n";
  if (gmax) os << "set logscale y2\nset y2label 'gap pi/2 - G_max' noenhanced\nset y2tics\nset ytics nomirror\n";
  os << "plot 'comparison.csv' using 1:2 with linespoints lw 2 pt 7 title 'optimum'";
  const char* styles[] = {"dt 2", "dt 3", "dt 4"};
  for (std::size_t i = 0; i < o.references.size() && i < 3; ++i)
    os << ", \\\n     'comparison.csv' using 1:" << i + 3 << " with lines " << styles[i] << " lw 1 title "
       << quote("exact " + o.references[i].waveform);
  if (gmax)
    os << ", \\\n     'comparison.csv' using 1:((pi/2 - $2) > 0 ? pi/2 - $2 : NaN) axes x1y2 with linespoints lw 1.5 pt 6 "
          "title 'gap pi/2 - G_max'";
  os << "\n";
  return {"optimize_convergence.gp", "optimize_convergence.png", os.str()};
}

}  // namespace

std::vector<PlotScript> plot_scripts(const SceneResults& r) {
  std::vector<PlotScript> out;
  if (r.friction_curves && !r.friction_curves->curves.empty()) out.push_back(friction_script(r));
  if (r.map && !r.map->waveforms.empty()) out.push_back(map_script(r));
  if (r.optimize && !r.optimize->rows.empty()) {
    if (!plotted_harmonics(*r.optimize).empty()) out.push_back(optimum_g_script(r));
    out.push_back(convergence_script(r));
  }
  if (r.simulate) simulate_plot_scripts(r, out);
  if (r.optimize && r.optimize->verify)
    convergence_plot(r, *r.optimize->verify, "optimize_verify", "simulated boundary vs averaging", out);
  if (r.verify) convergence_plot(r, *r.verify, "verify", "", out);
  if (r.basin) basin_plot_scripts(r, out);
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

/// Runs `gnuplot script_name` in `directory`, output into `log`; returns its wait status, or -1
/// if it could not start. On an interrupt, stops gnuplot and throws Interrupted.
int spawn_gnuplot(const fs::path& gnuplot, const fs::path& directory, const std::string& script_name, const fs::path& log) {
  // Everything the child needs is prepared before fork(): after it, only async-signal-safe calls.
  const std::string program = gnuplot.string(), dir = directory.string(), log_path = log.string();
  std::vector<char*> argv{const_cast<char*>("gnuplot"), const_cast<char*>(script_name.c_str()), nullptr};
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
      throw Interrupted{"plotting " + script_name};
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace

std::string run_gnuplot(const fs::path& gnuplot, const fs::path& directory, const std::string& script_name, std::string* log) {
  const fs::path log_file = directory / ".gnuplot.log";
  const int status = spawn_gnuplot(gnuplot, directory, script_name, log_file);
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
  if (!problem.empty()) fs::remove(image, ec);  // a broken image is not kept
  return problem;
}

}  // namespace quench::app
