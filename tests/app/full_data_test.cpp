// Default results are written at the resolution their plot needs, full data on request
// ([scene] full_data = true or `run --full-data`): output_detail.hpp, docs/guide/results.md.
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "app/output_detail.hpp"
#include "app_process_util.hpp"
#include "app_test_util.hpp"

using namespace quench::app;
using namespace quench::app::test;
namespace fs = std::filesystem;

namespace {

// One run (D_T = 0), 3001 series points (t = 0 .. 300 every 0.1), a 40 x 40 map and a
// friction curve of 401 points.
const std::string scene_text = R"(
[friction]
law = "stribeck"
mu_s = 0.4
mu_m = 0.29
v_m = 0.2
[[waveform]]
shape = "sine"
[friction_curves]
a_T_over_v_m = [0.5]
v_range = [-0.6, 0.6]
points = 401
[map]
a_T_range = [0.0, 0.25]
v0_range = [0.0, 0.25]
cells = [40, 40]
boundary_points = 50
[simulate]
t_end = 300.0
v0 = [0.05]
[simulate.tangential]
waveform = "sine"
D_T = [0.0]
[simulate.outputs]
series = true
series_interval = 0.1
)";

std::size_t data_rows(const fs::path& file) {
  std::istringstream in(read_file(file));
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n - 1;  // the header
}

/// The most significant digits of any number in a CSV text (its exponent left out).
std::size_t most_digits(const fs::path& file) {
  std::istringstream in(read_file(file));
  std::size_t most = 0;
  for (std::string field; std::getline(in, field, ',');) {
    for (const std::string& part : {field.substr(0, field.find('\n')), field.substr(field.find('\n') + 1)}) {
      std::string digits;
      for (char c : part.substr(0, part.find('e')))
        if ((c >= '1' && c <= '9') || (c == '0' && !digits.empty())) digits += c;
      if (part.find_first_not_of("0123456789.-e") == std::string::npos) most = std::max(most, digits.size());
    }
  }
  return most;
}

fs::path run_to(const TempDir& dir, const fs::path& scene, const std::string& out, const std::string& flags = "") {
  const auto r = run_quench("run -q --no-plots " + shell_quote(scene.string()) + " --out " + shell_quote((dir / out).string()) +
                                " " + flags,
                            dir.path());
  INFO(r.output);
  REQUIRE(r.status == 0);
  return dir / out / "small";
}

}  // namespace

TEST_CASE("app: results are reduced by default and complete with --full-data or [scene] full_data", "[app][cli][output]") {
  TempDir dir;
  const fs::path scene = write_file(dir / "small.toml", scene_text);
  const fs::path reduced = run_to(dir, scene, "reduced");
  const fs::path flag = run_to(dir, scene, "flag", "--full-data");
  const fs::path key = run_to(dir, write_file(dir / "small_key.toml", "[scene]\nname = \"small\"\nfull_data = true\n" + scene_text),
                              "key");

  CHECK(data_rows(reduced / "time_series.csv") <= series_rows_per_run);
  CHECK(data_rows(reduced / "map.csv") == 20 * 20);  // every other cell of 40 (at most 20 a side)
  CHECK(data_rows(reduced / "friction_curves.csv") == curve_points);  // every other point, both ends
  CHECK(most_digits(reduced / "map.csv") <= static_cast<std::size_t>(plot_digits));
  CHECK(!fs::exists(reduced / "time_series_plot.csv"));  // the plot reads the bounded file itself
  for (const fs::path& full : {flag, key}) {
    INFO(full.string());
    CHECK(data_rows(full / "time_series.csv") == 3001);
    CHECK(data_rows(full / "map.csv") == 40 * 40);
    CHECK(data_rows(full / "friction_curves.csv") == 401);
    CHECK(most_digits(full / "map.csv") > static_cast<std::size_t>(plot_digits));  // shortest round-trip
    CHECK(read_file(full / "time_series.csv") == read_file(flag / "time_series.csv"));
  }
  // The summaries do not depend on it.
  CHECK(read_file(reduced / "runs.csv") == read_file(flag / "runs.csv"));
  CHECK(read_file(reduced / "boundaries.csv") == read_file(flag / "boundaries.csv"));
}

TEST_CASE("app: [scene] full_data must be a boolean, with file and line", "[app][scene][output]") {
  TempDir dir;
  CHECK_THAT(scene_parse_error(dir, "[scene]\nfull_data = 1\n"),
             Catch::Contains("scene.toml:2") && Catch::Contains("scene.full_data") && Catch::Contains("boolean"));
}
