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
               boundaries ? "Unstable region {D < 0} of steady sliding: each band between its traced boundaries v_lo, v_hi "
                            "(one curve per branch), shaded and keyed per waveform."
                          : "Unstable region {D < 0} of steady sliding: unstable map cells, keyed per waveform.",
               boundaries ? "boundaries.csv (waveform,a_T,v_lo,v_hi,branch)" : "map.csv (waveform,a_T,v0,D,unstable)",
               "map.png", 1000, 600);
  os << "set title " << quote(scene_title(r)) << " noenhanced\n"
     << "set xlabel 'dither strength {/:Italic a_T}'\nset ylabel 'belt speed {/:Italic v}_0'\n"
     << "set xrange [" << csv_number(spec.a_T_range[0]) << ":" << csv_number(spec.a_T_range[1]) << "]\n"
     << "set yrange [" << csv_number(spec.v0_range[0]) << ":" << csv_number(spec.v0_range[1]) << "]\n"
     << "set key outside right top noenhanced\n"
     << "plot ";
  int lt = 1;
  bool first = true;
  const auto next = [&] {
    if (!first) os << ", \\\n     ";
    first = false;
  };
  for (const auto& w : r.map->waveforms) {
    const std::string is_w = "strcol(1) eq " + quote(w.waveform);
    const std::string key = quote("unstable, " + w.waveform);
    if (boundaries) {
      // Each branch its own band (boundaries.csv holds a block of rows per branch, so the filter
      // leaves each band contiguous), shaded in the waveform's colour and edged by its dash type;
      // the first band carries the key.
      const int n = branch_count(boundary_branches(w.boundaries));
      for (int b = 0; b < n; ++b) {
        const std::string sel = "(" + is_w + " && $5 == " + std::to_string(b) + ")";
        next();
        os << "'boundaries.csv' using 2:(" << sel << " ? $3 : NaN):4 with filledcurves fs transparent solid 0.15 lc " << lt
           << (b == 0 ? " title " + key : std::string(" notitle")) << ", \\\n     "
           << "'boundaries.csv' using 2:(" << sel << " ? $3 : NaN) with lines lw 2 dt " << lt << " lc " << lt << " notitle, \\\n     "
           << "'boundaries.csv' using 2:(" << sel << " ? $4 : NaN) with lines lw 2 dt " << lt << " lc " << lt << " notitle";
      }
    } else {
      // Later waveforms drawn smaller, so overlapping cells of earlier ones stay visible.
      const char* sizes[] = {"0.6", "0.45", "0.3", "0.2"};
      next();
      os << "'map.csv' using 2:((" << is_w << " && $5 == 1) ? $3 : NaN) with points pt 5 ps " << sizes[std::min(lt - 1, 3)]
         << " lc " << lt << " title " << key;
    }
    ++lt;
  }
  os << "\n";
  return {"map.gp", "map.png", os.str()};
}

/// K values drawn in optimum_g.png: every K that produced coefficients, ascending.
std::vector<int> plotted_harmonics(const OptimizeOutput& o) {
  std::vector<int> ks;
  for (const auto& row : o.rows)
    if (!row.primary.result.b.empty() && std::find(ks.begin(), ks.end(), row.harmonics) == ks.end())
      ks.push_back(row.harmonics);
  std::sort(ks.begin(), ks.end());
  return ks;
}

double reference_peak(const OptimizeOutput& o, const std::string& name) {
  for (const auto& ref : o.references)
    if (ref.waveform == name) return ref.moments.peak;
  return 1.0;
}

/// The objective in the paper's symbols (gnuplot enhanced text), for axis labels.
std::string objective_label(ObjectiveKind k) {
  switch (k) {
    case ObjectiveKind::gmax: return "{/:Italic G}_{max}";
    case ObjectiveKind::g2: return "⟨{/:Italic G}^2⟩";
    case ObjectiveKind::stribeck_area: return "Stribeck unstable area {/:Italic A}";
    case ObjectiveKind::full_quench: return "full-quench strength {/:Italic a}_T^L";
    case ObjectiveKind::required_strength: return "required strength max_{v_0} {/:Italic a}*(v_0)";
    case ObjectiveKind::window_area: return "unstable area in the window";
  }
  return std::string(to_string(k));
}

PlotScript optimum_g_script(const SceneResults& r) {
  const OptimizeOutput& o = *r.optimize;
  const Normalisation n = r.scene.optimize->options.constraints.normalisation;
  std::ostringstream os;
  os << header(r, "Optimal waveforms g(t) over one period, one curve per K, against the exact square and sine of the same normalisation.",
               "waveforms.csv (K,t,g; G as well with full_data)", "optimum_g.png", 900, 600);
  os << "set title " << quote(scene_title(r) + " (" + std::string(to_string(n)) + ")") << " noenhanced\n"
     << "set xlabel '{/:Italic t}'\nset ylabel '{/:Italic g}({/:Italic t})'\nset xrange [0:2*pi]\nset samples 2001\n"
     << "set key outside right noenhanced\n"
     << "set palette defined (0 '#1f3b99', 0.5 '#2ca02c', 1 '#d62728')\nunset colorbox\n"
     << "plot " << csv_number(reference_peak(o, "square")) << "*sgn(sin(x)) with lines lw 1 lc rgb 'gray40' dt 2 title 'square', \\\n"
     << "     " << csv_number(reference_peak(o, "sine")) << "*sin(x) with lines lw 1 lc rgb 'gray60' dt 3 title 'sine'";
  // Every K, coloured along one palette from the smallest K to the largest (a colour cycle would
  // repeat after eight curves).
  const std::vector<int> ks = plotted_harmonics(o);
  for (std::size_t i = 0; i < ks.size(); ++i)
    os << ", \\\n     'waveforms.csv' using 2:($1 == " << ks[i] << " ? $3 : NaN) with lines lw 1.5 lc palette frac "
       << csv_number(ks.size() == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(ks.size() - 1))
       << " title " << quote("optimum K = " + std::to_string(ks[i]));
  os << "\n";
  return {"optimum_g.gp", "optimum_g.png", os.str()};
}

PlotScript convergence_script(const SceneResults& r) {
  const OptimizeOutput& o = *r.optimize;
  const OptimizerOptions& opt = r.scene.optimize->options;
  const bool gmax = opt.objective == ObjectiveKind::gmax;
  // Draw only curves with points: gnuplot refuses a log axis whose every value is undefined (an
  // infeasible bound leaves no optimum, so no gap either).
  bool any_optimum = false, any_gap = false;
  for (const auto& row : o.rows)
    if (!row.primary.result.b.empty()) {
      any_optimum = true;
      any_gap = any_gap || (gmax && row.primary.gap > 0.0);
    }
  std::ostringstream os;
  os << header(r, "Optimal objective against the bandwidth K (log x), with the exact shapes' values" +
                      std::string(any_gap ? " and the gap pi/2 - G_max (right axis)." : "."),
               "comparison.csv (K,optimum,sine,triangle,square)", "optimize_convergence.png", 900, 600);
  os << "set title " << quote(scene_title(r) + (any_optimum ? "" : " (no K produced an optimum)")) << " noenhanced\n"
     << "set xlabel 'harmonics {/:Italic K}'\nset ylabel " << quote(objective_label(opt.objective)) << "\n"
     << "set logscale x\nset key outside right top noenhanced\n";
  if (any_gap) os << "set logscale y2\nset y2label 'gap {/Symbol p}/2 - {/:Italic G}_{max}'\nset y2tics\nset ytics nomirror\n";
  os << "plot ";
  bool first = true;
  if (any_optimum) {
    os << "'comparison.csv' using 1:2 with linespoints lw 2 pt 7 title 'optimum'";
    first = false;
  }
  const char* styles[] = {"dt 2", "dt 3", "dt 4"};
  for (std::size_t i = 0; i < o.references.size() && i < 3; ++i) {
    os << (first ? "" : ", \\\n     ") << "'comparison.csv' using 1:" << i + 3 << " with lines " << styles[i]
       << " lw 1 title " << quote("exact " + o.references[i].waveform);
    first = false;
  }
  if (any_gap)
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
  if (r.optimize && !r.optimize->robust.empty()) out.push_back(robust_plot_script(r));
  if (r.optimize && r.optimize->verify)
    convergence_plot(r, *r.optimize->verify, "optimize_verify", "simulated boundary vs averaging", out);
  if (r.verify) convergence_plot(r, *r.verify, "verify", "", out);
  if (r.pareto) pareto_plot_scripts(r, out);
  if (r.basin) basin_plot_scripts(r, out);
  for (const auto& [name, output] : r.registered)
    if (const auto& f = find_section_module(name)->plot_scripts) f(r, output, out);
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
  if (!problem.empty()) fs::remove(image, ec);  // a broken image is not kept
  else shrink_png(directory, image_name);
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
