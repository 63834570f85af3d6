#include <catch2/catch.hpp>

#include "app/scene_sections.hpp"

#include <cmath>
#include <numbers>

#include "app/reports.hpp"
#include "app/scene_parse.hpp"
#include "sim_setup.hpp"
#include "app_test_util.hpp"

using namespace quench;
using namespace quench::app;
using namespace quench::studies;
using namespace quench::app::test;

namespace {

const std::string header =
    "[friction]\nlaw = \"decreasing\"\n\n[[waveform]]\nshape = \"triangle\"\n\n";

const SceneFile simulate_file{"sim.toml"};

}  // namespace

TEST_CASE("app: a [simulate] scene parses with defaults filled in", "[app][simulate]") {
  TempDir dir;
  const Scene s = simulate_file.parse(dir, header + "[simulate]\n[simulate.tangential]\nwaveform = \"triangle\"\n");
  REQUIRE(s.simulate);
  CHECK(output_sections(s) == std::vector<std::string>{"simulate"});
  const SimulateSpec& sim = *s.simulate;
  CHECK(sim.effects == std::vector<SimEffect>{SimEffect::damping, SimEffect::friction, SimEffect::tangential_dither});
  CHECK(sim.t_end == 500.0);
  CHECK(sim.initial == SimInitial::rest);
  CHECK(sim.v0 == std::vector<double>{0.05});
  REQUIRE(sim.tangential);
  CHECK(sim.tangential->waveforms == std::vector<std::string>{"triangle"});
  CHECK(sim.tangential->R_T == 10.0);
  CHECK(!sim.outputs.any());
  CHECK(sim.integrator.rel_tol == IntegratorOptions{}.rel_tol);
  CHECK(sim.integrator.method == IntegratorOptions{}.method);
  // the embedded pair is chosen by name, from the one vocabulary
  const Scene d = simulate_file.parse(dir, header + "[simulate]\n[simulate.tangential]\nwaveform = \"triangle\"\n"
                                      "[simulate.integrator]\nmethod = \"dopri5\"\n");
  CHECK(d.simulate->integrator.method == IntegrationMethod::dopri5);
  CHECK_THAT(simulate_file.error(dir, header + "[simulate]\n[simulate.tangential]\nwaveform = \"triangle\"\n"
                                       "[simulate.integrator]\nmethod = \"rk4\"\n"),
             Catch::Contains(":11: key 'simulate.integrator.method'") && Catch::Contains("dopri5, dop853"));
  // a D_T range resolves to its points
  const Scene r = simulate_file.parse(dir, header + "[simulate]\n[simulate.tangential]\nwaveform = \"triangle\"\nD_T_range = [0, 16]\nD_T_points = 33\n");
  REQUIRE(r.simulate->tangential->D_T.size() == 33);
  CHECK(r.simulate->tangential->D_T[1] == Approx(0.5));
}

TEST_CASE("app: [simulate] errors name the key, with suggestions", "[app][simulate]") {
  TempDir dir;
  const std::string ok_tangential = "[simulate.tangential]\nwaveform = \"triangle\"\n";
  SECTION("unknown key") {
    const std::string e = simulate_file.error(dir, header + "[simulate]\nt_ned = 5.0\n" + ok_tangential);
    CHECK_THAT(e, Catch::Contains("simulate.t_ned") && Catch::Contains("did you mean 't_end'"));
  }
  SECTION("unknown output key") {
    const std::string e = simulate_file.error(dir, header + "[simulate]\n" + ok_tangential + "[simulate.outputs]\npoincar = true\n");
    CHECK_THAT(e, Catch::Contains("simulate.outputs.poincar") && Catch::Contains("poincare"));
  }
  SECTION("effects without friction") {
    const std::string e = simulate_file.error(dir, header + "[simulate]\neffects = [\"damping\"]\n");
    CHECK_THAT(e, Catch::Contains("simulate.effects") && Catch::Contains("friction is required"));
  }
  SECTION("tangential_dither without [simulate.tangential]") {
    const std::string e = simulate_file.error(dir, header + "[simulate]\neffects = [\"friction\", \"tangential_dither\"]\n");
    CHECK_THAT(e, Catch::Contains("simulate.effects") && Catch::Contains("[simulate.tangential]"));
  }
  SECTION("a waveform label that does not exist") {
    const std::string e = simulate_file.error(dir, header + "[simulate]\n[simulate.tangential]\nwaveform = \"trinagle\"\n");
    CHECK_THAT(e, Catch::Contains("simulate.tangential.waveform") && Catch::Contains("trinagle") &&
                      Catch::Contains("did you mean 'triangle'"));
  }
  SECTION("an unknown effect") {
    const std::string e = simulate_file.error(dir, header + "[simulate]\neffects = [\"friction\", \"dampng\"]\n");
    CHECK_THAT(e, Catch::Contains("simulate.effects") && Catch::Contains("damping"));
  }
}

TEST_CASE("app: [simulate] computes only the requested outputs", "[app][simulate]") {
  TempDir dir;
  const std::string base = header + "[simulate]\nt_end = 50.0\nv0 = 1.0\n[simulate.tangential]\nwaveform = \"triangle\"\nD_T = 8.0\n";
  SECTION("all outputs false: nothing observed") {
    const Scene s = simulate_file.parse(dir, base + "[simulate.outputs]\nseries = false\npoincare = false\nverdict = false\n");
    const SceneResults r = run_scene(s);
    REQUIRE(r.simulate);
    REQUIRE(r.simulate->runs.size() == 1);
    const SimRun& run = r.simulate->runs[0];
    CHECK(run.summary.termination == SimTermination::completed);
    CHECK(run.series.empty());
    CHECK(run.poincare.empty());
    CHECK(run.envelope.empty());
    // and hold no memory
    CHECK(run.series.capacity() == 0);
    CHECK(run.poincare.capacity() == 0);
    CHECK(run.envelope.capacity() == 0);
    CHECK(!run.stick_fraction);
    CHECK(!run.frequency);
    CHECK(!run.verdict);
    CHECK(r.simulate->sweeps.empty());
  }
  SECTION("poincare = true: one point per dither period") {
    const Scene s = simulate_file.parse(dir, base + "[simulate.outputs]\npoincare = true\n");
    const SceneResults r = run_scene(s);
    const SimRun& run = r.simulate->runs.at(0);
    const double expected = 50.0 * 10.0 / (2.0 * std::numbers::pi);
    CHECK(std::abs(static_cast<double>(run.poincare.size()) - expected) <= 2.0);
    CHECK(run.series.empty());
    CHECK(!run.verdict);
  }
  SECTION("poincare_from keeps the section's points from then on; the frequency still sees them all") {
    const SceneResults all = run_scene(simulate_file.parse(dir, base + "[simulate.outputs]\npoincare = true\nfrequency = true\n"));
    const SceneResults tail =
        run_scene(simulate_file.parse(dir, base + "[simulate.outputs]\npoincare = true\nfrequency = true\npoincare_from = 40.0\n"));
    const SimRun &a = all.simulate->runs.at(0), &b = tail.simulate->runs.at(0);
    REQUIRE(!b.poincare.empty());
    std::vector<SimPoint> late;
    for (const SimPoint& p : a.poincare)
      if (p.t >= 40.0) late.push_back(p);
    REQUIRE(late.size() == b.poincare.size());  // exactly the points at t >= 40, bit for bit
    for (std::size_t i = 0; i < late.size(); ++i) CHECK((late[i].t == b.poincare[i].t && late[i].x == b.poincare[i].x));
    REQUIRE((a.frequency && b.frequency));
    CHECK(a.frequency->value == b.frequency->value);
    CHECK(results_json(tail)["inputs"]["simulate"]["outputs"]["poincare_from"] == 40.0);
  }
}

TEST_CASE("app: an output not asked for constructs and attaches no observer", "[app][simulate]") {
  // Each output's observers and no others; stick_fraction, dither_power and energy are read off
  // the run summary and need none. With nothing asked, simulate() is given no observer at all, so
  // no segment is ever built for one (simulate.hpp) and no observer is ever called. The verdict's
  // long-run state comes from the classifier's own observer on the same run.
  struct Case {
    bool SimOutputsSpec::*flag;  ///< nullptr: no output
    bool poincare, series, envelope, unsticks, long_run;
  };
  const std::vector<Case> cases{{nullptr, false, false, false, false, false},
                                {&SimOutputsSpec::poincare, true, false, false, false, false},
                                {&SimOutputsSpec::series, false, true, false, false, false},
                                {&SimOutputsSpec::envelope, false, false, true, false, false},
                                {&SimOutputsSpec::verdict, false, false, false, false, true},
                                {&SimOutputsSpec::frequency, true, false, false, true, false},
                                {&SimOutputsSpec::stick_fraction, false, false, false, false, false},
                                {&SimOutputsSpec::dither_power, false, false, false, false, false},
                                {&SimOutputsSpec::energy, false, false, false, false, false}};
  const DecreasingLaw law(0.4, 0.29, 0.2);
  SimulationModel model;
  model.law = &law;
  for (const Case& c : cases) {
    SimOutputsSpec o;
    if (c.flag != nullptr) o.*c.flag = true;
    RunObservers observers(o, model, 10.0, 50.0, LongRunOptions{});
    const std::size_t expected = std::size_t{c.poincare} + c.series + c.envelope + c.unsticks + c.long_run;
    CHECK(observers.poincare.has_value() == c.poincare);
    CHECK(observers.series.has_value() == c.series);
    CHECK(observers.envelope.has_value() == c.envelope);
    CHECK(observers.unsticks.has_value() == c.unsticks);
    CHECK(observers.long_run.has_value() == c.long_run);
    CHECK(observers.attached() == expected);
    CHECK((observers.observer() == nullptr) == (expected == 0));
  }
}

TEST_CASE("app: an effect not asked for does not enter the model, and a_N = 0 is the run without normal dither",
          "[app][simulate]") {
  TempDir dir;
  const std::string waveforms = header + "[[waveform]]\nshape = \"sine\"\n\n";
  const std::string tangential = "[simulate.tangential]\nwaveform = \"triangle\"\nD_T = 8.0\n";
  const std::string outputs = "[simulate.outputs]\npoincare = true\n";
  const auto scene = [&](const std::string& effects, const std::string& extra) {
    return simulate_file.parse(dir, waveforms + "[simulate]\nt_end = 40.0\nv0 = 1.0\neffects = [" + effects + "]\n" + tangential + extra +
                          outputs);
  };
  const Scene plain = scene("\"damping\", \"friction\", \"tangential_dither\"", "");
  const auto law = make_friction_law(plain.friction.law, plain.friction.parameter_map());
  {
    const SimModels models(plain, *plain.simulate, *law);
    const SimulationModel m = models.model(1.0, "triangle", 8.0);
    CHECK(!m.normal);  // no normal_dither asked: no normal-force term
    REQUIRE(m.tangential);
    CHECK(m.tangential->amplitude == 8.0);
    CHECK(m.zeta == plain.system.zeta);
    CHECK(!models.model(1.0, "", 0.0).tangential);          // undithered: no tangential term
    CHECK(!models.model(1.0, "triangle", 0.0).tangential);  // D_T = 0 likewise
  }
  const Scene undamped = scene("\"friction\", \"tangential_dither\"", "");
  CHECK(SimModels(undamped, *undamped.simulate, *law).model(1.0, "triangle", 8.0).zeta == 0.0);  // no damping term at all

  const std::string normal = "[simulate.normal]\nwaveform = \"sine\"\nR_N = 10.0\n";
  const std::string all = "\"damping\", \"friction\", \"tangential_dither\", \"normal_dither\"";
  const Scene zero = scene(all, normal + "a_N = 0.0\n");
  const Scene some = scene(all, normal + "a_N = 0.2\n");
  CHECK(SimModels(some, *some.simulate, *law).model(1.0, "triangle", 8.0).normal);
  const SimRun a = run_scene(plain).simulate->runs.at(0);
  const SimRun b = run_scene(zero).simulate->runs.at(0);
  const SimRun c = run_scene(some).simulate->runs.at(0);
  // bit for bit: the same steps, events and section points
  CHECK(a.summary.final_state.t == b.summary.final_state.t);
  CHECK(a.summary.final_state.x == b.summary.final_state.x);
  CHECK(a.summary.final_state.y == b.summary.final_state.y);
  CHECK(a.summary.steps == b.summary.steps);
  CHECK(a.summary.rejected == b.summary.rejected);
  CHECK(a.summary.stick_events == b.summary.stick_events);
  REQUIRE(a.poincare.size() == b.poincare.size());
  bool same = true;
  for (std::size_t i = 0; i < a.poincare.size(); ++i)
    same = same && a.poincare[i].x == b.poincare[i].x && a.poincare[i].y == b.poincare[i].y;
  CHECK(same);
  CHECK(c.summary.final_state.x != a.summary.final_state.x);  // a_N > 0 does enter
}

TEST_CASE("app: a small [simulate] D_T sweep produces sweep rows and finite JSON", "[app][simulate]") {
  TempDir dir;
  const Scene s = simulate_file.parse(dir, header +
                                 "[simulate]\nt_end = 60.0\nv0 = 1.0\n[simulate.tangential]\nwaveform = \"triangle\"\n"
                                 "D_T = [2.0, 8.0, 14.0]\n[simulate.outputs]\nverdict = true\nenergy = true\n"
                                 "frequency = true\nstick_fraction = true\n[simulate.verdict]\nduration = 60.0\n"
                                 "bisection_tol = 0.5\n");
  const SceneResults r = run_scene(s);
  REQUIRE(r.simulate);
  REQUIRE(r.simulate->runs.size() == 3);
  REQUIRE(r.simulate->sweeps.size() == 1);
  const SimSweep& sw = r.simulate->sweeps[0];
  CHECK(sw.runs.size() == 3);
  CHECK(!sw.averaging_unstable_D_T.empty());
  for (const auto& run : r.simulate->runs) REQUIRE(run.verdict);
  // D_T = 8 is inside averaging's unstable interval, 2 and 14 outside
  CHECK(r.simulate->runs[1].verdict->averaging_rate > 0.0);
  CHECK(r.simulate->runs[2].verdict->averaging_rate < 0.0);
  const auto files = csv_files(r);
  bool sweep_csv = false;
  for (const auto& f : files)
    if (f.name == "sweep.csv") {
      sweep_csv = true;
      CHECK(std::count(f.content.begin(), f.content.end(), '\n') == 4);  // header + 3 rows
    }
  CHECK(sweep_csv);
  const nlohmann::json j = results_json(r);
  CHECK(j["outputs"]["simulate"]["runs"].size() == 3);
  CHECK(j["outputs"]["simulate"]["sweeps"].size() == 1);
  CHECK(finite_everywhere(j));
  CHECK(j.dump().find("NaN") == std::string::npos);
  CHECK(!console_summary(r).empty());
}

TEST_CASE("app: [simulate.outputs] floquet bisects the Fig. 11 edges and writes floquet.csv and JSON", "[app][simulate][floquet]") {
  // Fig. 11 system (decreasing law, v0 = 1, triangle, R_T = 10), a coarse D_T grid: the forced
  // orbit is stable at 4, unstable at 8, stable again (sticking or reversing) at 14. The edges are
  // bisected to 1e-3 and must bracket averaging's 5.544 from below (finite-R_T shift, floquet_test)
  // and sit just below averaging's grazing 12.732 (the orbit grazes at 12.60).
  TempDir dir;
  const Scene s = simulate_file.parse(dir, header +
                                 "[simulate]\nt_end = 20.0\nv0 = 1.0\n[simulate.tangential]\nwaveform = \"triangle\"\n"
                                 "D_T = [4.0, 8.0, 14.0]\n[simulate.outputs]\nfloquet = true\n"
                                 "[simulate.floquet]\nbisection_tol = 1e-3\n");
  const SceneResults r = run_scene(s);
  REQUIRE(r.simulate);
  REQUIRE(r.simulate->floquet);
  const FloquetOutput& f = *r.simulate->floquet;
  REQUIRE(f.runs.size() == 3);
  CHECK(f.runs[0].result.stable);
  CHECK_FALSE(f.runs[1].result.stable);
  CHECK(f.runs[2].result.stable);
  CHECK(f.runs[2].result.kind != OrbitKind::sliding);
  REQUIRE(f.sweeps.size() == 1);
  const FloquetSweep& sw = f.sweeps[0];
  CHECK(sw.complete());  // every orbit found, every bisection refined: nothing undecided
  CHECK(sw.unfound_D_T.empty());
  REQUIRE(sw.unstable_D_T.size() == 1);
  CHECK(sw.unstable_D_T[0].lo > 5.4);
  CHECK(sw.unstable_D_T[0].lo < 5.544);
  CHECK(sw.unstable_D_T[0].hi > 12.5);
  CHECK(sw.unstable_D_T[0].hi < 12.732);
  bool grazing = false;
  for (const auto& e : sw.edges) {
    CHECK(e.bracket <= 1e-3);
    if (e.kind == FloquetEdge::Kind::grazing) {
      grazing = true;
      CHECK(e.D_T == Approx(sw.unstable_D_T[0].hi).margin(2e-3));  // instability ends where the orbit grazes
    }
  }
  CHECK(grazing);
  bool csv = false;
  for (const auto& file : csv_files(r))
    if (file.name == "floquet.csv") {
      csv = true;
      CHECK(std::count(file.content.begin(), file.content.end(), '\n') == 4);  // header + 3 runs
    }
  CHECK(csv);
  const nlohmann::json j = results_json(r);
  CHECK(j["outputs"]["simulate"]["floquet"]["sweeps"][0]["edges"].size() == sw.edges.size());
  CHECK(finite_everywhere(j));
}

TEST_CASE("app: [simulate.floquet] errors name file, line and key", "[app][simulate][floquet]") {
  TempDir dir;
  const std::string base = header + "[simulate]\n[simulate.tangential]\nwaveform = \"triangle\"\nD_T = [3.0]\n";
  SECTION("tolerance out of range") {
    const std::string e = simulate_file.error(dir, base + "[simulate.floquet]\ntolerance = 0.5\n");
    CHECK_THAT(e, Catch::Contains("sim.toml:") && Catch::Contains("simulate.floquet.tolerance") && Catch::Contains("1e-3"));
  }
  SECTION("an unknown key") {
    const std::string e = simulate_file.error(dir, base + "[simulate.floquet]\nbisection = 1e-3\n");
    CHECK_THAT(e, Catch::Contains("simulate.floquet.bisection") && Catch::Contains("bisection_tol"));
  }
  SECTION("a negative bisection tolerance") {
    const std::string e = simulate_file.error(dir, base + "[simulate.floquet]\nbisection_tol = -1.0\n");
    CHECK_THAT(e, Catch::Contains("simulate.floquet.bisection_tol"));
  }
  SECTION("a section phase outside [0, 2 pi)") {
    const std::string e = simulate_file.error(dir, base + "[simulate.floquet]\nsection_phase = 7.0\n");
    CHECK_THAT(e, Catch::Contains("sim.toml:") && Catch::Contains("simulate.floquet.section_phase"));
  }
  SECTION("an iteration bound out of range") {
    const std::string e = simulate_file.error(dir, base + "[simulate.floquet]\nmax_iterations = 0\n");
    CHECK_THAT(e, Catch::Contains("sim.toml:") && Catch::Contains("simulate.floquet.max_iterations"));
  }
  SECTION("floquet without tangential dither") {
    const std::string e = simulate_file.error(dir, header + "[simulate]\neffects = [\"friction\"]\n[simulate.outputs]\nfloquet = true\n");
    CHECK_THAT(e, Catch::Contains("simulate.outputs.floquet") && Catch::Contains("tangential"));
  }
}

TEST_CASE("app: the verdict classifies the reported run with the library's classifier (D_T = 12.65 is dither-locked)",
          "[app][simulate]") {
  // Fig. 11 at D_T = 12.65 sticks once per dither period on a converged section; the app used to
  // call it steady sliding. The verdict comes from an observer on the reported run, so it is the
  // library's classify_long_run on the same model and initial state, number for number.
  TempDir dir;
  const Scene s = simulate_file.parse(dir, header +
                                 "[simulate]\nt_end = 400.0\nv0 = 1.0\n[simulate.tangential]\nwaveform = \"triangle\"\n"
                                 "D_T = 12.65\n[simulate.outputs]\nverdict = true\nseries = true\n");
  const SceneResults r = run_scene(s);
  const SimRun& run = r.simulate->runs.at(0);
  REQUIRE(run.verdict);
  const LongRun& v = run.verdict->long_run;
  CHECK(v.state == LongRunState::dither_locked_stick);
  const auto law = make_friction_law(s.friction.law, s.friction.parameter_map());
  const SimulationModel m = SimModels(s, *s.simulate, *law).model(1.0, "triangle", 12.65);
  const LongRun lib = classify_long_run(m, run.initial, 400.0, s.simulate->verdict.long_run, s.simulate->integrator);
  CHECK(lib.state == v.state);
  CHECK(lib.spread == v.spread);
  CHECK(lib.tail_sticks == v.tail_sticks);
  CHECK(v.tail_sticks <= run.summary.stick_events);
  const nlohmann::json j = results_json(r);
  CHECK(j["outputs"]["simulate"]["runs"][0]["verdict"]["long_run"]["state"] == "dither_locked_stick");
}

// ---- runs that stop before t_end: never counted as answers -------------------------------------------

namespace {

/// The notice of `notices.incomplete` whose key is `key` ("" = none), its message.
std::string incomplete_message(const Notices& n, const std::string& key) {
  for (const auto& i : n.incomplete)
    if (i.key == key) return i.message;
  return "";
}

const OutputFile& csv_named(const std::vector<OutputFile>& files, const std::string& name) {
  for (const auto& f : files)
    if (f.name == name) return f;
  FAIL("no " << name);
  return files.front();
}

}  // namespace

TEST_CASE("app: a run stopped by max_steps is undecided in console, CSV and JSON, and the CLI exits incomplete",
          "[app][simulate][incomplete]") {
  // 10 steps cannot reach t_end = 300 (the undithered run from rest needs ~900): the run stops, so
  // no long-run state may be claimed for it.
  TempDir dir;
  const std::string text = header + "[simulate]\neffects = [\"damping\", \"friction\"]\nt_end = 300.0\nv0 = 1.0\n"
                                    "[simulate.outputs]\nverdict = true\n"
                                    "[simulate.integrator]\nmax_steps = 10\n";
  const SceneResults r = run_scene(simulate_file.parse(dir, text));
  REQUIRE(r.simulate->runs.size() == 1);
  const SimRun& run = r.simulate->runs[0];
  REQUIRE(run.summary.termination == SimTermination::max_steps);
  const double t_stop = run.summary.final_state.t;
  CHECK(t_stop < 300.0);
  CHECK(run.verdict->long_run.state == LongRunState::undecided);
  const std::string console = console_summary(r);
  CHECK_THAT(console, Catch::Contains("undecided") && Catch::Contains("max_steps") && Catch::Contains("INCOMPLETE"));
  CHECK_THAT(console, !Catch::Contains("steady_sliding") && !Catch::Contains("decaying"));
  CHECK_THAT(csv_named(csv_files(r), "runs.csv").content, Catch::Contains(",max_steps,") && Catch::Contains(",undecided,"));
  const nlohmann::json j = results_json(r);
  CHECK(j["outputs"]["simulate"]["runs"][0]["status"] == "max_steps");
  CHECK(j["outputs"]["simulate"]["runs"][0]["verdict"]["long_run"]["state"] == "undecided");
  REQUIRE(j["incomplete"].size() == 1);
  CHECK(j["incomplete"][0]["key"] == "simulate.integrator.max_steps");
  const std::string m = incomplete_message(r.notices, "simulate.integrator.max_steps");
  CHECK_THAT(m, Catch::Contains("1 of 1 runs stopped before t_end = 300") && Catch::Contains(text_number(t_stop, 5)));

  const auto scene = write_file(dir / "stopped.toml", text);
  const auto cli = app::test::run_quench("run " + app::test::shell_quote(scene.string()) + " --no-plots --out " +
                                        app::test::shell_quote((dir / "out").string()),
                                    dir.path());
  CHECK(cli.status == exit_code::incomplete);
  CHECK_THAT(cli.output, Catch::Contains("undecided"));
  CHECK(std::filesystem::exists(dir / "out" / "stopped" / "result.json"));  // written, and marked incomplete
}

TEST_CASE("app: the Fig. 11 sweep with max_steps = 2000 claims no range and says how many runs stopped and where",
          "[app][simulate][incomplete]") {
  // Under DOP853 every run of Fig. 11 needs ~10^4 steps per 300 time units (more at larger D_T):
  // 2000 stop them all before t = 100 of 2000. The committed result (oscillating from rest on
  // [3.67, 12.60]) must not turn into "none". (The step counts are DOP853's: the method is pinned.)
  TempDir dir;
  const SceneResults r = run_scene(simulate_file.parse(dir, header +
                                                  "[simulate]\nt_end = 2000.0\nv0 = 1.0\n[simulate.tangential]\n"
                                                  "waveform = \"triangle\"\nD_T_range = [0.0, 16.0]\nD_T_points = 33\n"
                                                  "[simulate.outputs]\nverdict = true\n[simulate.verdict]\nbisection_tol = 1e-3\n"
                                                  "[simulate.integrator]\nmethod = \"dop853\"\nmax_steps = 2000\n"));
  REQUIRE(r.simulate->sweeps.size() == 1);
  const SimSweep& sw = r.simulate->sweeps[0];
  CHECK_FALSE(sw.complete());
  long long long_run_stops = 0;
  for (const auto& s : sw.stopped) long_run_stops += !s.growth && !s.bisection;
  CHECK(long_run_stops == 33);
  CHECK(sw.oscillating_D_T.empty());
  CHECK(sw.bisection_runs == 0);  // no two neighbours with a decided state: nothing to bisect
  const std::string console = console_summary(r);
  CHECK_THAT(console, Catch::Contains("undecided: 33 of 33 runs stopped early (max_steps) at D_T = 0 … 16"));
  CHECK_THAT(console, Catch::Contains("oscillating from rest:              D_T in undecided"));
  CHECK_THAT(console, Catch::Contains("long run from rest changes at D_T = undecided"));
  CHECK_THAT(console, !Catch::Contains("D_T in none") && !Catch::Contains("D_T = none"));
  CHECK_THAT(incomplete_message(r.notices, "simulate.tangential"), Catch::Contains("33 of 33 runs stopped early"));
  CHECK_THAT(incomplete_message(r.notices, "simulate.integrator.max_steps"), Catch::Contains("33 of 33 runs stopped"));
  const nlohmann::json j = results_json(r)["outputs"]["simulate"]["sweeps"][0];
  CHECK(j["complete"] == false);
  std::size_t json_long_run = 0;
  for (const auto& u : j["undecided_runs"]) json_long_run += u["run"] == "long_run" && u["status"] == "max_steps";
  CHECK(json_long_run == 33);
  // sweep.csv: an undecided run is neither oscillating (1) nor not (0)
  const std::string sweep = csv_named(csv_files(r), "sweep.csv").content;
  const std::string second = sweep.substr(sweep.find('\n') + 1, sweep.find('\n', sweep.find('\n') + 1) - sweep.find('\n') - 1);
  CHECK_THAT(second, Catch::Contains(",undecided,,"));
}

TEST_CASE("app: a bisection step on a run that stopped early ends there and is reported undecided",
          "[app][simulate][incomplete]") {
  // Fig. 11 system, t_end = 300: the runs at D_T = 12 and 12.6 oscillate (stick-slip), the one at
  // 12.8 slides; under DOP853 (pinned: the counts are its) each needs at most ~21 550 integrator
  // steps (accepted + rejected). The bisection's
  // first step, 12.7, needs ~22 430 (the grazing orbit rejects many steps): with max_steps = 22000
  // the grid is decided and that step is not, so the change stays bracketed by [12.6, 12.8].
  TempDir dir;
  const SceneResults r = run_scene(simulate_file.parse(dir, header +
                                                  "[simulate]\nt_end = 300.0\nv0 = 1.0\n[simulate.tangential]\n"
                                                  "waveform = \"triangle\"\nD_T = [12.0, 12.6, 12.8]\n"
                                                  "[simulate.outputs]\nverdict = true\n[simulate.verdict]\nduration = 60.0\n"
                                                  "bisection_tol = 0.05\n[simulate.integrator]\nmethod = \"dop853\"\nmax_steps = 22000\n"));
  for (const auto& run : r.simulate->runs) REQUIRE(run.summary.termination == SimTermination::completed);
  const SimSweep& sw = r.simulate->sweeps.at(0);
  REQUIRE(sw.stopped.size() == 1);
  const StoppedRun& s = sw.stopped[0];
  CHECK(s.bisection);
  CHECK_FALSE(s.growth);
  CHECK(s.termination == SimTermination::max_steps);
  CHECK(s.D_T == Approx(12.7));
  CHECK(s.bracket.lo == Approx(12.6));
  CHECK(s.bracket.hi == Approx(12.8));
  CHECK(sw.bisection_runs == 1);  // ended at its first step
  const std::string console = console_summary(r);
  CHECK_THAT(console, Catch::Contains("long-run bisection met a run stopped early (max_steps) at D_T = 12.7: the change lies in "
                                      "[12.6, 12.8]"));
  CHECK_THAT(console, Catch::Contains("(undecided where runs stopped early)"));
  CHECK_FALSE(r.notices.complete());
  const nlohmann::json u = results_json(r)["outputs"]["simulate"]["sweeps"][0]["undecided_runs"];
  REQUIRE(u.size() == 1);
  CHECK(u[0]["bisection"] == true);
  CHECK(u[0]["bracket"][0].get<double>() == Approx(12.6));
}

TEST_CASE("app: runs that reach t_end leave no incomplete notice and the CLI exits 0", "[app][simulate][incomplete]") {
  TempDir dir;
  const std::string text = header + "[simulate]\nt_end = 60.0\nv0 = 1.0\n[simulate.tangential]\nwaveform = \"triangle\"\n"
                                    "D_T = [2.0, 8.0, 14.0]\n[simulate.outputs]\nverdict = true\n[simulate.verdict]\n"
                                    "duration = 60.0\nbisection_tol = 0.5\n";
  const SceneResults r = run_scene(simulate_file.parse(dir, text));
  CHECK(r.notices.complete());
  CHECK(r.simulate->sweeps.at(0).complete());
  CHECK(results_json(r)["outputs"]["simulate"]["sweeps"][0]["undecided_runs"].empty());
  const auto scene = write_file(dir / "complete.toml", text);
  const auto cli = app::test::run_quench("run " + app::test::shell_quote(scene.string()) + " --no-plots --out " +
                                        app::test::shell_quote((dir / "out").string()),
                                    dir.path());
  CHECK(cli.status == exit_code::ok);
  CHECK_THAT(cli.output, !Catch::Contains("INCOMPLETE"));
}

TEST_CASE("app: periodic orbits not found leave the Floquet sweep undecided, not 'none', and mark it incomplete",
          "[app][simulate][floquet][incomplete]") {
  // One Newton iteration from averaging's equilibrium (off the orbit by ~1e-4) cannot meet the
  // fixed-point tolerance 1e-11: no orbit is found, so no stability range may be claimed.
  TempDir dir;
  const SceneResults r = run_scene(simulate_file.parse(dir, header +
                                                  "[simulate]\nt_end = 60.0\nv0 = 1.0\n[simulate.tangential]\n"
                                                  "waveform = \"triangle\"\nD_T = [4.0, 8.0, 14.0]\n[simulate.outputs]\n"
                                                  "floquet = true\n[simulate.floquet]\nmax_iterations = 1\n"));
  REQUIRE(r.simulate->floquet);
  const FloquetSweep& sw = r.simulate->floquet->sweeps.at(0);
  CHECK(sw.unfound_D_T == std::vector<double>{4.0, 8.0, 14.0});
  CHECK_FALSE(sw.complete());
  CHECK(sw.unstable_D_T.empty());
  const std::string console = console_summary(r);
  CHECK_THAT(console, Catch::Contains("undecided: orbit not found at 3 of 3 points, D_T = 4, 8, 14"));
  CHECK_THAT(console, Catch::Contains("unstable orbit (max |lambda| > 1): D_T in undecided"));
  REQUIRE(r.notices.incomplete.size() == 1);
  CHECK(r.notices.incomplete[0].key == "simulate.floquet");
  CHECK_THAT(r.notices.incomplete[0].message, Catch::Contains("3 of 3 periodic orbits not found (no_convergence)"));
  const nlohmann::json j = results_json(r)["outputs"]["simulate"]["floquet"]["sweeps"][0];
  CHECK(j["complete"] == false);
  CHECK(j["orbit_not_found_D_T"].size() == 3);
}

TEST_CASE("app: a [simulate] run too short for the long-run classifier is undecided with its reason, and incomplete",
          "[app][simulate][incomplete]") {
  // t_end = 10 at R_T = 10 holds 16 dither periods: the run completes, but the classifier's tail
  // is too short for a verdict. Before, the verdict said undecided with no reason and nothing was
  // marked incomplete (exit 0).
  TempDir dir;
  const SceneResults r = simulate_file.run(dir, header +
                                                 "[simulate]\nt_end = 10.0\nv0 = 1.0\n[simulate.tangential]\nwaveform = \"triangle\"\n"
                                                 "D_T = 8.0\n[simulate.outputs]\nverdict = true\n");
  REQUIRE(r.simulate->runs.size() == 1);
  const SimRun& run = r.simulate->runs.front();
  REQUIRE(run.verdict);
  CHECK(run.summary.termination == SimTermination::completed);
  CHECK(run.verdict->long_run.termination == LongRunTermination::tail_too_short);
  CHECK(run.verdict->long_run.state == LongRunState::undecided);
  CHECK_THAT(console_summary(r), Catch::Contains("undecided (tail_too_short)"));
  CHECK_FALSE(r.notices.complete());
  bool marked = false;
  for (const auto& n : r.notices.incomplete)
    marked = marked || (n.key == "simulate.verdict" && n.message.find("v0 = 1, D_T = 8: long-run state undecided (") == 0);
  CHECK(marked);
}

TEST_CASE("app: a dither a run cannot use is refused before anything runs, with the reason", "[app][simulate][cost]") {
  // Before: R_T = 1e-6 ran silently (and ignored SIGTERM for minutes), R_T = 1e6 / 1e300 and
  // t_end = 1e12 were estimated at seconds and ran for minutes without progress.
  TempDir dir;
  const auto scene = [&](const std::string& t_end, const std::string& R_T) {
    return header + "[simulate]\nt_end = " + t_end + "\nv0 = 1.0\n[simulate.tangential]\nwaveform = \"triangle\"\nD_T = 8.0\nR_T = " +
           R_T + "\n";
  };
  CHECK_THAT(simulate_file.error(dir, scene("100.0", "1e-6")),
             Catch::Contains("key 'simulate.tangential.R_T'") && Catch::Contains("is below 1"));
  CHECK_THAT(simulate_file.error(dir, scene("100.0", "1e300")),
             Catch::Contains("key 'simulate.tangential.R_T'") && Catch::Contains("more than max_steps = 200000000 allows"));
  CHECK_THAT(simulate_file.error(dir, scene("1e12", "10.0")),
             Catch::Contains("t_end = 1e+12 at R_T = 10 is") && Catch::Contains("shorten t_end or raise max_steps"));
  CHECK(simulate_file.error(dir, scene("100.0", "10.0")).empty());
}
