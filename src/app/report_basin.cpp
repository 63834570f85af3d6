// Reports of [basin]: result.json pieces, basin.csv (one row per initial condition, x and x' to 7
// digits, plenty for a plot: the exact points follow from the seed), basin_sweep.csv,
// the gnuplot scripts (the basin coloured by long-run state; the fraction reached against the
// swept parameter with standard-error bars) and console lines.
#include <sstream>

#include "app/csv_builder.hpp"
#include "app/reports.hpp"

namespace quench::app {

using nlohmann::json;

namespace {

constexpr auto& states_table = EnumNames<LongRunState>::table;

/// One colour per long-run state, in EnumNames order (steady blue, locked green, oscillations
/// orange and red, decaying purple, undecided grey).
constexpr std::array<const char*, states_table.size()> state_colour{"#1f77b4", "#2ca02c", "#ff7f0e",
                                                                    "#d62728", "#9467bd", "#7f7f7f"};

std::string short_number(double x, int precision) { return std::isfinite(x) ? text_number(x, precision) : ""; }

std::string state_list(const std::vector<LongRunState>& states) {
  std::string out;
  for (LongRunState s : states) out += (out.empty() ? "" : ", ") + std::string(to_string(s));
  return out;
}

json fraction_json(const BasinFraction& f) {
  return {{"count", f.count}, {"fraction", json_number(f.fraction)}, {"standard_error", json_number(f.standard_error)}};
}
/// A decided state's fraction, or (in a basin that is mostly undecided) its count alone: a
/// fraction of too few decided runs is no answer.
json fraction_json(const BasinStability& b, const BasinFraction& f) {
  if (b.decided()) return fraction_json(f);
  return {{"count", f.count}, {"fraction", nullptr}, {"standard_error", nullptr}};
}

json fractions_json(const BasinStability& b) {
  json states = json::object();
  for (std::size_t i = 0; i < states_table.size(); ++i) {
    const bool undecided = states_table[i].first == LongRunState::undecided;
    states[std::string(states_table[i].second)] = undecided ? fraction_json(b.states[i]) : fraction_json(b, b.states[i]);
  }
  return {{"reached", fraction_json(b, b.reached)}, {"states", states}, {"stopped_early", b.stopped}};
}

std::string fraction_text(const BasinFraction& f) {
  return text_number(f.fraction, 4) + " +- " + text_number(f.standard_error, 2) + " (" + std::to_string(f.count) + ")";
}

/// The fraction reached of the decided runs and, beside it, the undecided runs and the bounds
/// they leave on the fraction of all runs; "undecided" when most runs are.
std::string reached_text(const BasinStability& b) {
  if (b.undecided == 0) return fraction_text(b.reached);
  const double n = static_cast<double>(b.runs);
  const double lo = static_cast<double>(b.reached.count) / n, hi = lo + static_cast<double>(b.undecided) / n;
  const std::string bounds = "; of all runs, reached lies in [" + text_number(lo, 4) + ", " + text_number(hi, 4) + "]";
  if (!b.decided()) return "undecided (" + b.undecided_text() + bounds + ")";
  return fraction_text(b.reached) + " of the decided runs; " + b.undecided_text() + bounds;
}

std::string parameter_label(BasinParameter p) { return p == BasinParameter::v0 ? "belt speed v0" : "dither amplitude D_T"; }

/// The script's header and its title line: the scene's title, or its name.
std::string titled_header(const SceneResults& r, const std::string& what, const std::string& data, const std::string& image,
                          int width, int height) {
  const std::string& title = r.scene.title.empty() ? r.scene.name : r.scene.title;
  return gnuplot_header(r, what, data, image, width, height) + "set title " + gnuplot_quote(title) + " noenhanced\n";
}

PlotScript basin_script(const SceneResults& r) {
  const BasinOutput& out = *r.basin;
  const BasinSpec& spec = *r.scene.basin;
  std::ostringstream os;
  os << titled_header(r, "Basin of attraction: every initial condition (x(0), x'(0)) coloured by its long-run state.",
                      "basin.csv (index,x,v,state,reached,spread,sticks_per_period)", "basin.png", 900, 700);
  os << "set xlabel 'x(0)'\nset ylabel 'dx/dt(0)'\n"
     << "set xrange [" << csv_number(spec.options.region.x_lo) << ":" << csv_number(spec.options.region.x_hi) << "]\n"
     << "set yrange [" << csv_number(spec.options.region.v_lo) << ":" << csv_number(spec.options.region.v_hi) << "]\n"
     << "set key outside bottom center horizontal noenhanced\n"
     << "plot ";
  bool first = true;
  for (std::size_t i = 0; i < states_table.size(); ++i) {
    const BasinFraction& f = out.basin.states[i];
    if (f.count == 0) continue;
    const std::string name(states_table[i].second);
    if (!first) os << ", \\\n     ";
    first = false;
    os << "'basin.csv' using 2:(strcol(4) eq " << gnuplot_quote(name) << " ? $3 : NaN) with points pt 7 ps 0.5 lc rgb '"
       << state_colour[i] << "' title " << gnuplot_quote(name + " " + fraction_text(f));
  }
  os << "\n";
  return {"basin.gp", "basin.png", os.str()};
}

PlotScript basin_sweep_script(const SceneResults& r) {
  const BasinOutput& out = *r.basin;
  const BasinSpec& spec = *r.scene.basin;
  std::ostringstream os;
  os << titled_header(r, "Basin stability against the swept parameter: the fraction of initial conditions reaching the "
                         "counted states, with binomial standard-error bars; dashed, each state's own fraction.",
                      "basin_sweep.csv (parameter,value,points,reached_count,reached_fraction,reached_standard_error, "
                      "then <state>_fraction,<state>_standard_error per state)",
                      "basin_sweep.png", 1000, 600);
  os << "set xlabel " << gnuplot_quote(parameter_label(spec.sweep->parameter)) << "\nset ylabel 'fraction of initial conditions'\n"
     << "set yrange [-0.02:1.02]\nset key outside bottom center horizontal noenhanced\n"
     << "plot 'basin_sweep.csv' using 2:5:6 with yerrorlines pt 7 ps 0.8 lw 2 lc rgb 'black' title "
     << gnuplot_quote("reached: " + state_list(spec.options.reached));
  for (std::size_t i = 0; i < states_table.size(); ++i) {
    bool any = false;
    for (const auto& p : out.sweep) any = any || p.basin.states[i].count > 0;
    if (!any) continue;
    const std::size_t column = 7 + 2 * i;
    os << ", \\\n     'basin_sweep.csv' using 2:" << column << ":" << column + 1
       << " with yerrorlines dt 2 pt 6 ps 0.6 lc rgb '" << state_colour[i] << "' title "
       << gnuplot_quote(std::string(states_table[i].second));
  }
  os << "\n";
  return {"basin_sweep.gp", "basin_sweep.png", os.str()};
}

PlotScript basin_map_script(const SceneResults& r) {
  const BasinMapOutput& map = *r.basin->map;
  const BasinMapSpec& ms = *r.scene.basin->map;
  const double dD = (ms.D_T.back() - ms.D_T.front()) / static_cast<double>(ms.D_T.size() - 1);
  const double dv = (ms.v0.back() - ms.v0.front()) / static_cast<double>(ms.v0.size() - 1);
  std::ostringstream os;
  os << titled_header(r, "Basin-stability map: per (D_T, v0) cell the fraction of initial conditions reaching the "
                         "counted states (colour 0 ... 1); red marks, averaging's unstable D_T range at each v0.",
                      "basin_map.csv (D_T,v0,points,reached_count,reached_fraction,reached_standard_error,stopped, "
                      "then <state>_fraction per state), basin_map_averaging.csv (v0,D_T_lo,D_T_hi)",
                      "basin_map.png", 900, 700);
  os << "set xlabel 'dither amplitude D_T'\nset ylabel 'belt speed v_0'\n"
     << "set xrange [" << csv_number(ms.D_T.front() - dD / 2) << ":" << csv_number(ms.D_T.back() + dD / 2) << "]\n"
     << "set yrange [" << csv_number(ms.v0.front() - dv / 2) << ":" << csv_number(ms.v0.back() + dv / 2) << "]\n"
     << "set cbrange [0:1]\nset cblabel " << gnuplot_quote("fraction reached: " + state_list(r.scene.basin->options.reached))
     << " noenhanced\nset palette defined (0 '#440154', 0.5 '#21918c', 1 '#fde725')\n"
     << "set key outside bottom center horizontal noenhanced\nset grid front\n"
     << "plot 'basin_map.csv' skip 1 using 1:2:";
  // A cell without a fraction has a blank reached_fraction: the image takes it as NaN (a blank
  // field would break its grid) and a grey box, with its own key, covers it.
  bool undecided = false;
  for (const auto& c : map.cells) undecided = undecided || !c.basin.decided();
  if (!undecided) os << "5 with image notitle";
  else
    os << "(strcol(5) eq \"\" ? NaN : column(5)) with image notitle, \\\n"
       << "     '' skip 1 using 1:(strcol(5) eq \"\" ? column(2) : NaN):(" << csv_number(dD / 2) << "):(" << csv_number(dv / 2)
       << ") with boxxyerror fs solid 1.0 noborder lc rgb '#bdbdbd' "
          "title 'undecided: too few runs with a verdict (undecided_fraction > 0.5)'";
  bool any = false;
  for (const auto& iv : map.averaging_unstable_D_T) any = any || !iv.empty();
  if (any)
    os << ", \\\n     'basin_map_averaging.csv' skip 1 using 2:1 with points pt 7 ps 0.8 lc rgb '#e41a1c' "
          "title 'averaging: D < 0 from D_T', \\\n     'basin_map_averaging.csv' skip 1 using 3:1 with points pt 6 ps 0.8 "
          "lc rgb '#e41a1c' title 'averaging: D < 0 up to D_T'";
  os << "\n";
  return {"basin_map.gp", "basin_map.png", os.str()};
}

/// "12 ms", "4.2 min", "3.1 h", "2.5 days": a duration for the summary.
std::string duration_text(double s) {
  if (s < 1.0) return text_number(s * 1e3, 3) + " ms";
  if (s < 120.0) return text_number(s, 3) + " s";
  if (s < 7200.0) return text_number(s / 60.0, 3) + " min";
  if (s < 3 * 86400.0) return text_number(s / 3600.0, 3) + " h";
  return text_number(s / 86400.0, 3) + " days";
}

constexpr double publication_runs() { return publication_map_runs; }

json basin_map_json(const BasinMapOutput& map) {
  json cells = json::array();
  for (const auto& c : map.cells) {
    // reached and stopped only: every state's fraction is in basin_map.csv (keeps result.json small)
    cells.push_back({{"D_T", json_number(c.D_T)},
                     {"v0", json_number(c.v0)},
                     {"reached", fraction_json(c.basin, c.basin.reached)},
                     {"stopped_early", c.basin.stopped}});
  }
  json averaging = json::array();
  const std::size_t nv = map.averaging_unstable_D_T.size();
  for (std::size_t j = 0; j < nv; ++j)
    averaging.push_back({{"v0", json_number(map.cells[j].v0)}, {"unstable_D_T", json_intervals(map.averaging_unstable_D_T[j])}});
  // The measured times and the projected ones are wall times (the job records them for
  // timings.json): here only what the projection is of.
  json on = json::array();
  for (int n : publication_projected_cores) on.push_back({{"cores", n}});
  return {{"cells", cells},
          {"averaging_unstable_D_T", averaging},
          {"publication_map",
           {{"cells", json::array({publication_map_cells, publication_map_cells})},
            {"initial_conditions", publication_map_points},
            {"runs", publication_runs()},
            {"on_cores", on}}}};
}

void fraction_columns(Csv& c, const BasinStability& b) {
  c.integer(b.reached.count);
  if (b.decided()) c.num(b.reached.fraction).num(b.reached.standard_error);
  else c.field("").field("");  // too few decided runs: no fraction
}

/// Every state's fraction (and standard error) columns: blank for a decided state in a basin
/// that is mostly undecided.
void state_columns(Csv& c, const BasinStability& b, bool with_standard_error) {
  for (std::size_t i = 0; i < states_table.size(); ++i) {
    const bool blank = !b.decided() && states_table[i].first != LongRunState::undecided;
    if (blank) c.field("");
    else c.num(b.states[i].fraction);
    if (!with_standard_error) continue;
    if (blank) c.field("");
    else c.num(b.states[i].standard_error);
  }
}

std::string basin_map_console(const SceneResults& r) {
  const BasinMapOutput& map = *r.basin->map;
  const BasinMapSpec& ms = *r.scene.basin->map;
  const std::size_t n = r.scene.basin->options.count();
  const double runs = static_cast<double>(map.cells.size() * n);
  std::ostringstream os;
  os << "  map over D_T x v0 (" << ms.D_T.size() << " x " << ms.v0.size() << " cells, " << n << " initial conditions each, "
     << std::to_string(static_cast<long long>(runs)) << " runs in " << duration_text(map.seconds) << " on " << map.threads
     << " threads): fraction reached, rows v0, columns D_T = " << text_number(ms.D_T.front(), 4) << " ... "
     << text_number(ms.D_T.back(), 4) << "\n";
  for (std::size_t j = ms.v0.size(); j-- > 0;) {
    os << "    v0 " << pad(text_number(ms.v0[j], 4), 7);
    long undecided = 0;
    for (std::size_t i = 0; i < ms.D_T.size(); ++i) {
      const BasinStability& b = map.cells[i * ms.v0.size() + j].basin;
      os << " " << pad(b.decided() ? text_number(b.reached.fraction, 2) : std::string("?"), 5);
      undecided += b.undecided;
    }
    if (undecided > 0) os << "  (" << undecided << " runs undecided; ? = a cell without a fraction)";
    os << "\n";
  }
  os << "  time per run " << duration_text(map.per_run_seconds) << " on one core (CPU time / runs); a "
     << publication_map_cells << " x " << publication_map_cells << " x " << publication_map_points << " map ("
     << std::to_string(static_cast<long long>(publication_runs())) << " runs) projects to "
     << text_number(projected_seconds(publication_runs(), map.per_run_seconds, 1) / 3600.0, 3) << " core-hours:";
  for (int c : publication_projected_cores)
    os << " " << duration_text(projected_seconds(publication_runs(), map.per_run_seconds, c)) << " on " << c << " cores"
       << (c == publication_projected_cores.back() ? "\n" : ",");
  return os.str();
}

}  // namespace

json basin_inputs_json(const BasinSpec& spec) {
  const BasinOptions& o = spec.options;
  json reached = json::array();
  for (LongRunState s : o.reached) reached.push_back(std::string(to_string(s)));
  json j{{"v0", json_number(spec.v0)},
         {"t_end", json_number(o.t_end)},
         {"x_range", json::array({json_number(o.region.x_lo), json_number(o.region.x_hi)})},
         {"v_range", json::array({json_number(o.region.v_lo), json_number(o.region.v_hi)})},
         {"sampling", std::string(to_string(o.sampling))},
         {"reached", reached},
         {"verdict", long_run_options_json(o.long_run)},
         {"integrator", integrator_json(o.integrator)}};
  if (o.sampling == BasinSampling::random) {
    j["points"] = o.points;
    j["seed"] = o.seed;
  } else {
    j["cells"] = json::array({o.nx, o.ny});
  }
  if (spec.waveform)
    j["tangential"] = {{"waveform", *spec.waveform}, {"D_T", json_number(spec.D_T)}, {"R_T", json_number(spec.R_T)}};
  if (const auto& sw = spec.sweep) {
    j["sweep"] = {{"parameter", std::string(to_string(sw->parameter))}, {"values", json_numbers(sw->values)}};
    if (sw->from_range) {
      j["sweep"]["range"] = json::array({json_number(sw->range[0]), json_number(sw->range[1])});
      j["sweep"]["range_points"] = sw->range_points;
    }
  }
  if (const auto& m = spec.map)
    j["map"] = {{"D_T", json_numbers(m->D_T)},
                {"v0", json_numbers(m->v0)},
                {"D_T_range", json::array({json_number(m->D_T_range[0]), json_number(m->D_T_range[1])})},
                {"D_T_points", m->D_T_points},
                {"v0_range", json::array({json_number(m->v0_range[0]), json_number(m->v0_range[1])})},
                {"v0_points", m->v0_points},
                {"cell_seeds", "basin_cell_seed(seed, cell index), cell index = D_T index x v0_points + v0 index"}};
  return j;
}

json basin_json(const SceneResults& r) {
  const BasinOutput& out = *r.basin;
  json j = fractions_json(out.basin);
  j["initial_conditions"] = out.basin.initial.size();  // its wall time: timings.json
  json files = json::array({"basin.csv"});
  if (r.scene.basin->sweep) {
    json rows = json::array();
    for (const auto& p : out.sweep) {
      json row = fractions_json(p.basin);
      row["value"] = json_number(p.value);
      rows.push_back(row);
    }
    j["sweep"] = {{"parameter", std::string(to_string(r.scene.basin->sweep->parameter))},
                  {"rows", rows}};
    files.push_back("basin_sweep.csv");
  }
  if (out.map) {
    j["map"] = basin_map_json(*out.map);
    files.push_back("basin_map.csv");
    files.push_back("basin_map_averaging.csv");
  }
  j["files"] = files;
  return j;
}

void basin_csv_files(const SceneResults& r, std::vector<OutputFile>& files) {
  const BasinStability& b = r.basin->basin;
  Csv c("index,x,v,state,reached,spread,sticks_per_period");
  for (std::size_t i = 0; i < b.outcomes.size(); ++i) {
    const LongRun& o = b.outcomes[i];
    c.integer(static_cast<long long>(i)).field(short_number(b.initial[i].x, 7)).field(short_number(b.initial[i].v, 7));
    c.field(std::string(to_string(o.state)));
    if (o.state == LongRunState::undecided) c.field("");  // no verdict: neither reached nor not
    else c.integer(b.counts_as_reached(o.state) ? 1 : 0);
    c.field(short_number(o.spread, 3)).field(short_number(o.sticks_per_period, 4)).end();
  }
  files.push_back({"basin.csv", c.take()});
  if (const auto& map = r.basin->map) {
    std::string header = "D_T,v0,points,reached_count,reached_fraction,reached_standard_error,stopped";
    for (const auto& [state, name] : states_table) header.append(",").append(name).append("_fraction");
    Csv m(header);
    for (const auto& cell : map->cells) {
      m.num(cell.D_T).num(cell.v0).integer(static_cast<long long>(r.scene.basin->options.count()));
      fraction_columns(m, cell.basin);
      m.integer(cell.basin.stopped);
      state_columns(m, cell.basin, false);
      m.end();
    }
    files.push_back({"basin_map.csv", m.take()});
    Csv a("v0,D_T_lo,D_T_hi");
    for (std::size_t j = 0; j < map->averaging_unstable_D_T.size(); ++j)
      for (const Interval& iv : map->averaging_unstable_D_T[j]) a.num(map->cells[j].v0).num(iv.lo).num(iv.hi).end();
    files.push_back({"basin_map_averaging.csv", a.take()});
  }
  if (!r.scene.basin->sweep) return;
  std::string header = "parameter,value,points,reached_count,reached_fraction,reached_standard_error";
  for (const auto& [state, name] : states_table)
    header.append(",").append(name).append("_fraction,").append(name).append("_standard_error");
  Csv s(header);
  const std::string parameter(to_string(r.scene.basin->sweep->parameter));
  for (const auto& p : r.basin->sweep) {
    s.field(parameter).num(p.value).integer(static_cast<long long>(r.scene.basin->options.count()));
    fraction_columns(s, p.basin);
    state_columns(s, p.basin, true);
    s.end();
  }
  files.push_back({"basin_sweep.csv", s.take()});
}

void basin_plot_scripts(const SceneResults& r, std::vector<PlotScript>& scripts) {
  if (!r.basin->basin.outcomes.empty()) scripts.push_back(basin_script(r));
  if (!r.basin->sweep.empty()) scripts.push_back(basin_sweep_script(r));
  if (r.basin->map) scripts.push_back(basin_map_script(r));
}

std::string basin_console(const SceneResults& r) {
  const BasinSpec& spec = *r.scene.basin;
  const BasinOptions& o = spec.options;
  const BasinOutput& out = *r.basin;
  std::ostringstream os;
  os << "\nbasin stability: " << o.count() << " initial conditions ("
     << (o.sampling == BasinSampling::random ? "random, seed " + std::to_string(o.seed)
                                             : "grid " + std::to_string(o.nx) + " x " + std::to_string(o.ny))
     << ") in x [" << text_number(o.region.x_lo, 4) << ", " << text_number(o.region.x_hi, 4) << "], x' ["
     << text_number(o.region.v_lo, 4) << ", " << text_number(o.region.v_hi, 4) << "], t_end = " << text_number(o.t_end, 4)
     << ", v0 = " << text_number(spec.v0, 4)
     << (spec.waveform ? ", " + *spec.waveform + " D_T = " + text_number(spec.D_T, 4) : std::string(", undithered")) << " ("
     << text_number(out.seconds, 3) << " s)\n"
     << "  reached (" << state_list(o.reached) << "): " << reached_text(out.basin)
     << "\n";
  for (std::size_t i = 0; i < states_table.size(); ++i)
    if (out.basin.states[i].count > 0)
      os << "    " << pad(std::string(states_table[i].second), 24)
         << (out.basin.decided() || states_table[i].first == LongRunState::undecided ? fraction_text(out.basin.states[i])
                                                                                     : std::to_string(out.basin.states[i].count))
         << "\n";
  if (spec.sweep) {
    os << "  sweep of " << to_string(spec.sweep->parameter) << " (" << out.sweep.size() << " values, "
       << text_number(out.sweep_seconds, 3) << " s): fraction reached +- standard error\n";
    for (const auto& p : out.sweep)
      os << "    " << pad(text_number(p.value, 5), 10) << reached_text(p.basin)
         << "\n";
  }
  if (out.map) os << basin_map_console(r);
  return os.str();
}

}  // namespace quench::app
