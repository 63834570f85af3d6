#include "app/report_accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "quench/studies/accuracy_common.hpp"
#include "app/atomic_output.hpp"
#include "app/csv_builder.hpp"
#include "app/reports.hpp"
#include "quench/core/version.hpp"

namespace quench::app {

namespace fs = std::filesystem;

namespace {

// CSV fields hold free text: commas, quotes and line breaks are replaced so every row keeps its columns.
std::string csv_text(const std::string& s) {
  std::string out;
  for (char c : s) out += c == ',' ? ';' : c == '"' ? '\'' : (c == '\n' || c == '\r') ? ' ' : c;
  return out;
}

// Markdown table cells: '|' would end the cell.
std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

std::string time_cell(double s) {
  if (s >= 1.0) return studies::short_number(s, 3) + " s";
  if (s >= 1e-3) return studies::short_number(s * 1e3, 3) + " ms";
  return studies::short_number(s * 1e6, 3) + " µs";
}

std::string layer_heading(const std::string& layer) {
  if (layer.empty()) return "Other";
  std::string h = layer;
  h[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(h[0])));
  return h;
}

int layer_rank(const std::string& layer) {
  if (layer == "evaluator") return 0;
  if (layer == "optimizer") return 1;
  if (layer == "integrator") return 2;
  if (layer == "verifier") return 3;
  return 4;
}

const std::string kBegin = "<!-- quench accuracy layer: ";
const std::string kEnd = "<!-- end of quench accuracy layer: ";

}  // namespace

std::string accuracy_layer(const AccuracyStudy& study) {
  const auto u = study.name.find('_');
  return u == std::string::npos ? study.name : study.name.substr(0, u);
}

std::string accuracy_csv(const AccuracyStudy& study) {
  Csv csv("setting,series,value,error,seconds,note,label");
  for (const auto& name : study_series(study))
    for (const AccuracyPoint* p : series_trend(study, name).points)
      csv.num(p->setting)
          .field(csv_text(p->series))
          .num(p->value)
          .num(p->error)
          .num(p->seconds)
          .field(csv_text(p->note))
          .field(csv_text(point_label(*p)))
          .end();
  return csv.take();
}

std::string accuracy_plot_script(const AccuracyStudy& study) {
  const std::string csv = study.name + ".csv", png = study.name + ".png";
  bool clamped = false;
  for (const auto& p : study.points) clamped = clamped || p.error < kAccuracyPlotFloor;
  std::ostringstream os;
  os << "# Accuracy against cost: " << study.title << "\n"
     << "# Data: " << csv << " (setting,series,value,error,seconds,note,label; written by quench accuracy). "
     << "Restyle freely, then rerun: gnuplot " << study.name << ".gp\n"
     << "set terminal pngcairo size 1100,720 enhanced font 'Sans,10'\n"
     << "set output " << gnuplot_quote(png) << "\n"
     << "set datafile separator ','\n"
     << "set datafile missing ''\n"
     << "set grid\n"
     << "set logscale xy\n"
     << "set format x '10^{%L}'\nset format y '10^{%L}'\n"
     << "set title " << gnuplot_quote(study.title) << " noenhanced\n"
     << "set xlabel " << gnuplot_quote("wall time per evaluation [s] (best of repeats)") << " noenhanced\n"
     << "set ylabel " << gnuplot_quote(study.quantity) << " noenhanced\n"
     << "set key outside right top noenhanced font ',8'\n"
     << "floor = " << csv_number(kAccuracyPlotFloor) << "\n"
     << "err(e) = (e > floor ? e : floor)\n";
  if (clamped)
    os << "set label 1 " << gnuplot_quote("errors below 1e-17 (exact zeros included) are drawn at 1e-17")
       << " at graph 0.01, graph 0.03 font ',8' noenhanced\n";
  os << "set label 2 " << gnuplot_quote("knob: " + study.knob) << " at screen 0.01, screen 0.015 font ',8' noenhanced\n"
     << "set bmargin 5\n"
     << "plot ";
  // Twelve distinct colours and point types: studies have up to a dozen series.
  static const char* const colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf",
                                        "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#000080", "#008000"};
  static const int points[] = {7, 5, 9, 11, 13, 15, 4, 6, 8, 10, 12, 14};
  std::size_t i = 0;
  for (const auto& name : study_series(study)) {
    const std::string sel = "(strcol(2) eq " + gnuplot_quote(csv_text(name)) + " ? err($4) : NaN)";
    const std::string colour = std::string("rgb '") + colours[i % 12] + "'";
    if (i > 0) os << ", \\\n     ";
    os << gnuplot_quote(csv) << " using 5:" << sel << " with linespoints lw 1.5 pt " << points[i % 12] << " ps 0.9 lc " << colour
       << " title " << gnuplot_quote(name) << ", \\\n     " << gnuplot_quote(csv) << " using 5:" << sel
       << ":7 with labels offset char 0.8,0.6 left font ',7' textcolor " << colour << " noenhanced notitle";
    ++i;
  }
  // The default's label: the one its points share, else its number.
  std::string default_label;
  for (const auto& p : study.points)
    if (p.setting == study.default_setting) {
      const std::string l = point_label(p);
      default_label = default_label.empty() || default_label == l ? l : studies::short_number(study.default_setting, 6);
    }
  if (default_label.empty()) default_label = studies::short_number(study.default_setting, 6);
  os << ", \\\n     " << gnuplot_quote(csv) << " using 5:(strcol(1) eq " << gnuplot_quote(csv_number(study.default_setting))
     << " ? err($4) : NaN) with points pt 6 ps 2.4 lw 2 lc rgb 'black' title "
     << gnuplot_quote("quench default (" + default_label + ")") << "\n";
  return os.str();
}

std::string accuracy_layer_markdown(const std::string& layer, const std::vector<const AccuracyStudy*>& studies,
                                    const std::vector<std::string>& images) {
  std::ostringstream md;
  md << kBegin << layer << " -->\n## " << layer_heading(layer) << "\n\n";
  for (const AccuracyStudy* s : studies) {
    md << "### " << s->title << "\n\n";
    const std::string png = s->name + ".png";
    if (std::find(images.begin(), images.end(), png) != images.end()) md << "![" << s->name << "](" << png << ")\n\n";
    md << "- study: `" << s->name << "` (data `" << s->name << ".csv`, plot script `" << s->name << ".gp`)\n"
       << "- knob: " << s->knob << "\n"
       << "- error: " << s->quantity << "\n"
       << "- reference: " << s->reference << "\n"
       << "- quench default: **" << studies::short_number(s->default_setting, 6) << "** (rows marked ◀)\n\n";
    md << "| series | setting | value | error | time | note |\n|---|---|---|---|---|---|\n";
    for (const auto& name : study_series(*s))
      for (const AccuracyPoint* p : series_trend(*s, name).points) {
        const bool is_default = p->setting == s->default_setting;
        md << "| " << md_cell(p->series) << " | " << (is_default ? "**" + md_cell(point_label(*p)) + "** ◀" : md_cell(point_label(*p)))
           << " | " << studies::short_number(p->value, 12) << " | " << studies::short_number(p->error, 3) << " | " << time_cell(p->seconds) << " | "
           << md_cell(p->note) << " |\n";
      }
    md << "\n**Verdict.** " << s->verdict << "\n\n";
  }
  md << kEnd << layer << " -->\n";
  return md.str();
}

std::string merge_accuracy_summary(const std::string& existing,
                                   const std::vector<std::pair<std::string, std::string>>& layer_sections) {
  // Sections already there, by layer.
  std::map<std::string, std::string> sections;
  std::size_t pos = 0;
  while ((pos = existing.find(kBegin, pos)) != std::string::npos) {
    const std::size_t name_end = existing.find(" -->", pos);
    if (name_end == std::string::npos) break;
    const std::string layer = existing.substr(pos + kBegin.size(), name_end - pos - kBegin.size());
    const std::string end_marker = kEnd + layer + " -->\n";
    const std::size_t end = existing.find(end_marker, name_end);
    if (end == std::string::npos) break;
    sections[layer] = existing.substr(pos, end + end_marker.size() - pos);
    pos = end + end_marker.size();
  }
  for (const auto& [layer, text] : layer_sections) sections[layer] = text;
  std::vector<std::string> layers;
  for (const auto& [layer, text] : sections) layers.push_back(layer);
  std::stable_sort(layers.begin(), layers.end(), [](const std::string& a, const std::string& b) {
    return layer_rank(a) != layer_rank(b) ? layer_rank(a) < layer_rank(b) : a < b;
  });
  std::ostringstream out;
  out << "# What accuracy costs\n\n"
      << "Written by `quench accuracy` (quench " << version << "). Each study sweeps one numerical knob and measures the "
      << "error of a quantity against a reference computed at much higher accuracy, and the wall time "
      << "(std::chrono::steady_clock, best of repeats; timings depend on the machine and its load). "
      << "Plots: error against time on log-log axes, one curve per series, each point labelled with its setting, "
      << "quench's default circled; errors below " << studies::short_number(kAccuracyPlotFloor) << " are drawn at "
      << studies::short_number(kAccuracyPlotFloor) << ". One section per layer: `quench accuracy --only LAYER` rewrites "
      << "only that layer's files and section.\n\n";
  for (const auto& layer : layers) out << sections[layer] << "\n";
  return out.str();
}

AccuracyWriteReport write_accuracy_report(const std::vector<AccuracyStudy>& studies, const fs::path& directory,
                                          const AccuracyWriteOptions& options) {
  AccuracyWriteReport report;
  report.directory = fs::absolute(directory).lexically_normal();
  for (const auto& stale : AtomicOutput::remove_stale_siblings(report.directory))
    report.notes.push_back("removed " + stale + ", left by an interrupted run");
  AtomicOutput out(report.directory);
  std::vector<std::string> scripts;
  for (const auto& s : studies) {
    if (s.name.empty() || s.name.find_first_of("/\\ ") != std::string::npos)
      throw std::invalid_argument("accuracy study name '" + s.name + "' is not a plain file stem");
    out.write(s.name + ".csv", accuracy_csv(s));
    out.write(s.name + ".gp", accuracy_plot_script(s));
    report.files.push_back(s.name + ".csv");
    report.files.push_back(s.name + ".gp");
    scripts.push_back(s.name);
  }
  // Plots that exist: made now, or already in the directory from an earlier run of the same study.
  std::vector<std::string> images;
  if (options.plots && !scripts.empty()) {
    const auto gnuplot = find_on_path("gnuplot");
    if (gnuplot.empty()) {
      report.notes.emplace_back("gnuplot not found: wrote data and .gp scripts, no images");
    } else {
      for (const auto& stem : scripts) {
        const std::string problem = make_plot(gnuplot, out.staging(), stem + ".gp", stem + ".png");
        if (problem.empty()) {
          images.push_back(stem + ".png");
          report.files.push_back(stem + ".png");
        } else {
          report.notes.push_back("plot " + stem + ".png failed: " + problem);
        }
      }
    }
  } else if (!options.plots) {
    report.notes.emplace_back("--no-plots: wrote data and .gp scripts, no images");
  }
  if (!options.plots)
    for (const auto& stem : scripts)
      if (std::error_code ec; fs::exists(report.directory / (stem + ".png"), ec)) images.push_back(stem + ".png");

  // summary.md: this run's layers replaced, the others kept.
  std::vector<std::string> layers;
  for (const auto& s : studies)
    if (std::find(layers.begin(), layers.end(), accuracy_layer(s)) == layers.end()) layers.push_back(accuracy_layer(s));
  std::vector<std::pair<std::string, std::string>> sections;
  for (const auto& layer : layers) {
    std::vector<const AccuracyStudy*> in_layer;
    for (const auto& s : studies)
      if (accuracy_layer(s) == layer) in_layer.push_back(&s);
    sections.emplace_back(layer, accuracy_layer_markdown(layer, in_layer, images));
  }
  std::string existing;
  if (std::ifstream in(report.directory / "summary.md", std::ios::binary); in) {
    std::ostringstream buf;
    buf << in.rdbuf();
    existing = buf.str();
  }
  out.write("summary.md", merge_accuracy_summary(existing, sections));
  report.files.emplace_back("summary.md");
  out.commit_files();
  return report;
}

}  // namespace quench::app
