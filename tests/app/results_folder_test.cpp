// A results folder is shared with its user: a re-run replaces only what quench wrote there,
// removes its own files that the run no longer writes, keeps (and names) the rest, and refuses a
// regular file in its place. A plot that failed is reported and not kept.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "app/atomic_output.hpp"
#include "app/reports.hpp"
#include "app/results_folder.hpp"
#include "app/staged_check.hpp"
#include "app_process_util.hpp"
#include "app_test_util.hpp"

using namespace quench::app;
using namespace quench::studies;
using namespace quench::app::test;
namespace fs = std::filesystem;

namespace {
const char* const with_map = quick_map_scene;
const char* without_map = R"([scene]
name = "tiny"
[[waveform]]
shape = "sine"
[table]
)";

std::string run_args(const fs::path& scene, const fs::path& out, const std::string& extra = "--no-plots") {
  return "run " + shell_quote(scene.string()) + " " + extra + " --out " + shell_quote(out.string());
}
}  // namespace

TEST_CASE("app: a re-run keeps the user's files and folders in the results folder, and names them", "[app][cli][output]") {
  TempDir dir;
  const auto scene = write_file(dir / "tiny.toml", with_map);
  const auto out = dir / "out";
  REQUIRE(run_quench(run_args(scene, out), dir.path()).status == 0);
  write_file(out / "tiny" / "notes.txt", "my notes");
  fs::create_directories(out / "tiny" / "sub");
  write_file(out / "tiny" / "sub" / "mine.csv", "1,2");
  write_file(out / "tiny" / "map.csv", "edited by hand");  // quench's file: replaced
  const auto r = run_quench(run_args(scene, out), dir.path());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(read_file(out / "tiny" / "notes.txt") == "my notes");
  CHECK(read_file(out / "tiny" / "sub" / "mine.csv") == "1,2");
  CHECK(read_file(out / "tiny" / "map.csv").rfind("waveform,", 0) == 0);
  CHECK_THAT(r.output, Catch::Contains("note: kept 2 files quench did not write: notes.txt, sub/"));
  CHECK_THAT(r.output, !Catch::Contains("replaced"));
  CHECK(entries_starting(out, ".tiny.").empty());
  // A user's file under a name quench writes is never overwritten: the run is refused before it
  // computes anything (before, it was replaced with a note), and the folder is left as it was.
  write_file(scene, std::string(with_map) + "[friction_curves]\na_T_over_v_m = [0.5]\n");
  write_file(out / "tiny" / "friction_curves.csv", "mine too");
  const std::string before = read_file(out / "tiny" / "result.json");
  const auto again = run_quench(run_args(scene, out), dir.path());
  INFO(again.output);
  CHECK(again.status == 2);
  CHECK_THAT(again.output, Catch::Contains("holds 1 file that quench did not write but might (friction_curves.csv)") &&
                               Catch::Contains("never overwrites"));
  CHECK(read_file(out / "tiny" / "friction_curves.csv") == "mine too");
  CHECK(read_file(out / "tiny" / "result.json") == before);
  CHECK(entries_starting(out, ".tiny.").empty());
}

TEST_CASE("app: a folder of the user's without a manifest is never written over", "[app][cli][output]") {
  // No manifest and no result.json: nothing in it is quench's. Before, its map.csv was overwritten.
  TempDir dir;
  const auto scene = write_file(dir / "tiny.toml", with_map);
  const auto out = dir / "out";
  fs::create_directories(out / "tiny");
  write_file(out / "tiny" / "map.csv", "the user's own map");
  write_file(out / "tiny" / "notes.txt", "notes");
  const auto r = run_quench(run_args(scene, out), dir.path());
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("(map.csv): quench never overwrites them"));
  CHECK(read_file(out / "tiny" / "map.csv") == "the user's own map");
  CHECK_FALSE(fs::exists(out / "tiny" / "result.json"));
  // A folder of other files only is shared: quench writes beside them and keeps them.
  fs::remove(out / "tiny" / "map.csv");
  const auto ok = run_quench(run_args(scene, out), dir.path());
  INFO(ok.output);
  CHECK(ok.status == 0);
  CHECK(read_file(out / "tiny" / "notes.txt") == "notes");
  CHECK_THAT(ok.output, Catch::Contains("kept 1 file quench did not write: notes.txt"));
}

TEST_CASE("app: folder notes name at most 10 entries", "[app][output]") {
  FolderCommit c;
  for (char ch = 'a'; ch <= 'l'; ++ch) c.kept.push_back(std::string(1, ch) + ".txt");
  const auto notes = folder_commit_notes(c);
  REQUIRE(notes.size() == 1);
  CHECK(notes[0] == "kept 12 files quench did not write: a.txt, b.txt, c.txt, d.txt, e.txt, f.txt, g.txt, h.txt, i.txt, "
                    "j.txt and 2 more");
}

TEST_CASE("app: a re-run removes quench's files of the previous run that it no longer writes", "[app][cli][output]") {
  TempDir dir;
  const auto scene = write_file(dir / "tiny.toml", with_map);
  const auto out = dir / "out";
  REQUIRE(run_quench(run_args(scene, out), dir.path()).status == 0);
  REQUIRE(fs::exists(out / "tiny" / "map.csv"));
  write_file(scene, without_map);
  const auto r = run_quench(run_args(scene, out), dir.path());
  INFO(r.output);
  REQUIRE(r.status == 0);
  // [map] is gone: its data and script (boundary_points > 0: boundaries.csv too) go with it.
  for (const char* name : {"map.csv", "boundaries.csv", "map.gp"}) CHECK_FALSE(fs::exists(out / "tiny" / name));
  CHECK(fs::exists(out / "tiny" / "table.csv"));
  CHECK_THAT(r.output, Catch::Contains("note: removed 3 files of the previous run that this run did not write: "
                                       "boundaries.csv, map.csv, map.gp"));
  CHECK_THAT(r.output, !Catch::Contains("kept"));
}

TEST_CASE("app: a results folder from before the manifest: quench-named files are quench's, others are kept",
          "[app][cli][output]") {
  TempDir dir;
  const auto scene = write_file(dir / "tiny.toml", without_map);
  const auto out = dir / "out";
  fs::create_directories(out / "tiny");
  write_file(out / "tiny" / "result.json", "{}");
  write_file(out / "tiny" / "map.csv", "old");
  write_file(out / "tiny" / "map.png", "old");
  write_file(out / "tiny" / "README.md", "about these results");
  const auto r = run_quench(run_args(scene, out), dir.path());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_FALSE(fs::exists(out / "tiny" / "map.csv"));
  CHECK_FALSE(fs::exists(out / "tiny" / "map.png"));
  CHECK(read_file(out / "tiny" / "README.md") == "about these results");
  CHECK_THAT(r.output, Catch::Contains("removed 2 files of the previous run that this run did not write: map.csv, map.png"));
  CHECK_THAT(r.output, Catch::Contains("kept 1 file quench did not write: README.md"));
  // From now on the manifest says what is quench's.
  const std::string manifest = read_file(out / "tiny" / manifest_name);
  CHECK(manifest.rfind("result.json\n", 0) == 0);
  CHECK_THAT(manifest, Catch::Contains("table.csv\n"));
  CHECK_THAT(manifest, !Catch::Contains("README.md"));
}

TEST_CASE("app: a regular file where the results folder would go is refused, exit 2, nothing written", "[app][cli][output]") {
  TempDir dir;
  const auto scene = write_file(dir / "tiny.toml", without_map);
  const auto out = dir / "out";
  fs::create_directories(out);
  write_file(out / "tiny", "a file of mine");
  const auto r = run_quench(run_args(scene, out), dir.path());
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("error: results path " + (out / "tiny").string() + " exists and is not a folder"));
  CHECK(read_file(out / "tiny") == "a file of mine");
  CHECK(entries_starting(out, ".tiny.").empty());
  CHECK_THAT(r.output, !Catch::Contains("scene tiny"));  // refused before computing
}

TEST_CASE("app: commit_results is all or nothing: a writer that throws leaves the old folder as it was", "[app][output]") {
  TempDir dir;
  const auto dest = dir / "tiny";
  {
    AtomicOutput out(dest);
    out.write("result.json", "{\"run\": \"old\"}\n");
    out.write("map.csv", "old map\n");
    commit_results(out, {"result.json", "map.csv"});
  }
  write_file(dest / "notes.txt", "mine");
  CHECK_THROWS_AS(([&] {
                    AtomicOutput out(dest);
                    out.write("result.json", "new");
                    throw std::runtime_error("writer failed");
                  }()),
                  std::runtime_error);
  const auto unchanged = [&] {
    CHECK(read_file(dest / "result.json") == "{\"run\": \"old\"}\n");
    CHECK(read_file(dest / "map.csv") == "old map\n");
    CHECK(read_file(dest / "notes.txt") == "mine");
    CHECK(quench_files_in(dest) == std::vector<std::string>{"map.csv", "result.json"});
    CHECK(entries_starting(dir.path(), ".tiny.").empty());
  };
  unchanged();
  // A staged file that is not complete (a full disk truncates it) stops the commit before the swap.
  CHECK_THROWS_WITH(([&] {
                      AtomicOutput out(dest);
                      out.write("map.csv", "new map\n");
                      out.write("result.json", "{\"run\": ");
                      commit_results(out, {"result.json", "map.csv"});
                    }()),
                    Catch::Contains("the new result.json is a JSON file that does not parse") &&
                        Catch::Contains("is left as it was"));
  unchanged();
  // A complete run replaces the folder as a whole and carries the user's file over.
  {
    AtomicOutput out(dest);
    out.write("result.json", "{\"run\": \"new\"}\n");
    const FolderCommit c = commit_results(out, {"result.json"});
    CHECK(c.removed == std::vector<std::string>{"map.csv"});
    CHECK(c.kept == std::vector<std::string>{"notes.txt"});
  }
  CHECK(read_file(dest / "result.json") == "{\"run\": \"new\"}\n");
  CHECK_FALSE(fs::exists(dest / "map.csv"));
  CHECK(read_file(dest / "notes.txt") == "mine");
  CHECK(entries_starting(dir.path(), ".tiny.").empty());
}

TEST_CASE("app: a plot that fails is reported incomplete (exit 3), its image not kept, gnuplot's output in a log",
          "[app][cli][output][plots]") {
  TempDir dir;
  const auto scene = write_file(dir / "tiny.toml", with_map);
  const auto out = dir / "out";
  // First a good run with an image from a stand-in gnuplot, so a stale map.png exists.
  // (the smallest file the completeness check takes for a PNG: its signature and an IEND chunk)
  const std::string good =
      fake_gnuplot_path(dir, "good", "printf '\\211PNG\\r\\n\\032\\n\\0\\0\\0\\0IEND\\256B`\\202' > \"${1%.gp}.png\"");
  REQUIRE(run_quench(run_args(scene, out, ""), dir.path(), "env PATH=" + shell_quote(good)).status == 0);
  REQUIRE(fs::exists(out / "tiny" / "map.png"));
  // A gnuplot that fails midway, as a real one does: an empty image, a few lines of output, status 1.
  const std::string bad = fake_gnuplot_path(dir, "bad",
                                            ": > \"${1%.gp}.png\"\n"
                                            "echo 'plot x' >&2\n"
                                            "echo '     ^' >&2\n"
                                            "echo \"\\\"$1\\\" line 7: warning: just a warning\" >&2\n"
                                            "echo \"\\\"$1\\\" line 9: all points y value undefined!\" >&2\n"
                                            "echo 'second error line' >&2\n"
                                            "exit 1");
  const auto r = run_quench(run_args(scene, out, ""), dir.path(), "env PATH=" + shell_quote(bad));
  INFO(r.output);
  CHECK(r.status == 3);
  CHECK_FALSE(fs::exists(out / "tiny" / "map.png"));
  CHECK_THAT(r.output, Catch::Contains("map.png: plot failed: \"map.gp\" line 9: all points y value undefined! "
                                       "(all of gnuplot's output: map.gnuplot.log)"));
  CHECK_THAT(r.output, !Catch::Contains("second error line"));  // the full text is in the log only
  CHECK_THAT(read_file(out / "tiny" / "map.gnuplot.log"), Catch::Contains("second error line"));
  const auto j = nlohmann::json::parse(read_file(out / "tiny" / "result.json"));
  REQUIRE(j["incomplete"].size() == 1);
  CHECK(j["incomplete"][0]["key"] == "map.png");
  // gnuplot exiting 0 without an image, or with an empty one, is a failure too.
  const std::string empty = fake_gnuplot_path(dir, "empty", ": > \"${1%.gp}.png\"");
  const auto e = run_quench(run_args(scene, out, ""), dir.path(), "env PATH=" + shell_quote(empty));
  CHECK(e.status == 3);
  CHECK_THAT(e.output, Catch::Contains("map.png: plot failed: gnuplot wrote an empty map.png"));
  CHECK_FALSE(fs::exists(out / "tiny" / "map.png"));
  CHECK_FALSE(fs::exists(out / "tiny" / "map.gnuplot.log"));  // no output this time: the old log goes
  // A truncated image behind a zero exit status (a full disk): not kept, not listed, incomplete.
  const std::string truncated = fake_gnuplot_path(dir, "truncated", "printf '\\211PNG\\r\\n\\032\\nIHDR' > \"${1%.gp}.png\"");
  const auto t = run_quench(run_args(scene, out, ""), dir.path(), "env PATH=" + shell_quote(truncated));
  INFO(t.output);
  CHECK(t.status == 3);
  CHECK_THAT(t.output, Catch::Contains("map.png: plot failed: gnuplot wrote a truncated PNG image (no IEND chunk at its end)"));
  CHECK_FALSE(fs::exists(out / "tiny" / "map.png"));
  CHECK_THAT(read_file(out / "tiny" / manifest_name), !Catch::Contains("map.png"));
}

TEST_CASE("app: staged_file_problem tells complete result files from truncated ones", "[app][output]") {
  TempDir dir;
  const auto check = [&](const std::string& name, const std::string& bytes) {
    return staged_file_problem(write_file(dir / name, bytes));
  };
  const std::string png_head("\x89PNG\r\n\x1a\n", 8), iend("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  CHECK(check("a.png", png_head + "IHDR...." + iend).empty());
  CHECK_THAT(check("b.png", png_head + "IHDR"), Catch::Contains("truncated PNG"));
  CHECK_THAT(check("c.png", "PNG\n"), Catch::Contains("not a PNG"));
  CHECK(check("a.csv", "x,y\n1,2\n\"a, b\",3\n").empty());
  CHECK_THAT(check("b.csv", "x,y\n1,2\n3"), Catch::Contains("no newline"));
  CHECK_THAT(check("c.csv", "x,y\n1,2\n3\n"), Catch::Contains("row 3 has 1 fields, the header 2"));
  CHECK_THAT(check("d.csv", ""), Catch::Contains("empty CSV"));
  CHECK(check("a.json", "{\"a\": [1, 2]}\n").empty());
  CHECK_THAT(check("b.json", "{\"a\": [1, "), Catch::Contains("does not parse"));
  CHECK(check("a.gp", "plot x\n").empty());
}

TEST_CASE("app: make_plot with the real gnuplot: a script that fails leaves no image and gives gnuplot's error line",
          "[app][output][plots]") {
  const auto gnuplot = find_on_path("gnuplot");
  if (gnuplot.empty()) {
    WARN("gnuplot not on PATH: skipped");
    return;
  }
  TempDir dir;
  // gnuplot opens the image at `set output`, then finds no data: a 0-byte x.png and status 1.
  write_file(dir / "x.gp", "set terminal pngcairo size 100,100\nset output 'x.png'\nplot 'missing.csv' using 1:2\n");
  std::string log;
  CHECK(make_plot(gnuplot, dir.path(), "x.gp", "x.png", &log) == "\"x.gp\" line 3: No data in plot");
  CHECK_FALSE(fs::exists(dir / "x.png"));
  CHECK_THAT(log, Catch::Contains("warning: Cannot find or open file \"missing.csv\""));
  CHECK_FALSE(fs::exists(dir / ".gnuplot.log"));
  // The same script with its data present succeeds and keeps its image.
  write_file(dir / "missing.csv", "0 0\n1 1\n");
  CHECK(make_plot(gnuplot, dir.path(), "x.gp", "x.png") == "");
  CHECK(fs::file_size(dir / "x.png") > 0);
}

TEST_CASE("app: a results parent that cannot be written is refused before anything is computed, exit 2",
          "[app][cli][output]") {
  // Permission bits do not stop root (as CI runs); the immutable attribute does, where chattr is
  // permitted (CAP_LINUX_IMMUTABLE).
  TempDir dir;
  const auto scene = write_file(dir / "tiny.toml", without_map);
  const auto parent = dir / "locked";
  fs::create_directories(parent);
  if (std::system(("chattr +i " + shell_quote(parent.string()) + " 2>/dev/null").c_str()) != 0) {
    WARN("chattr +i is not permitted here: the immutable-parent case is not exercised");
    return;
  }
  const auto r = run_quench(run_args(scene, parent / "out"), dir.path());
  [[maybe_unused]] const int unlocked = std::system(("chattr -i " + shell_quote(parent.string())).c_str());
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("is not writable") && Catch::Contains("choose another --out"));
  CHECK_THAT(r.output, !Catch::Contains("scene tiny"));  // refused before computing
  CHECK(fs::is_empty(parent));
}
