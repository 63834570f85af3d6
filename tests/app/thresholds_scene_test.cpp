// [thresholds] with a waveform that breaks (32): the closed forms are flagged, not passed off.
#include <cmath>
#include <cstdio>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "app/reports.hpp"
#include "app_test_util.hpp"
#include "spiky_waveform.hpp"

using namespace quench;
using namespace quench::app;
using quench::app::test::SceneFile;
using quench::app::test::TempDir;

namespace {

const SceneFile thresholds_file{"thresholds_scene.toml"};

/// sin^p t's coefficients as a TOML array, every digit kept.
std::string sine_power_coefficients(int p) {
  const std::vector<double> b = quench::test::sine_power_coefficients(p);
  std::string text = "[";
  char buf[40];
  for (std::size_t j = 0; j < b.size(); ++j) {
    std::snprintf(buf, sizeof buf, "%.17g", b[j]);
    text += (j ? ", " : "") + std::string(buf);
  }
  return text + "]";
}

/// The paper's Stribeck system with a sine and sin^81 t at unit rms (g(π/2) = 4.0: D < 0 below
/// a_T G_max, tests/averaging/stribeck_band_test.cpp).
std::string spiky_scene() {
  return "[system]\nzeta = 0.005\nF = 1.0\n[friction]\nlaw = \"stribeck\"\nmu_s = 0.4\nmu_m = 0.29\nv_m = 0.2\n"
         "[[waveform]]\nshape = \"sine\"\nnormalisation = \"unit_rms\"\n"
         "[[waveform]]\nlabel = \"spike\"\nshape = \"fourier\"\nnormalisation = \"unit_rms\"\nb = " +
         sine_power_coefficients(81) + "\n[thresholds]\nv0_range = [0.0, 0.4]\na_T_max = 0.6\n";
}

}  // namespace

TEST_CASE("[thresholds]: a waveform that breaks (32) is named, the sine is not", "[app][thresholds]") {
  TempDir dir;
  const SceneResults r = thresholds_file.run(dir, spiky_scene());
  REQUIRE(r.thresholds.has_value());
  REQUIRE(r.thresholds->waveforms.size() == 2);
  const auto& sine = r.thresholds->waveforms[0];
  const auto& spike = r.thresholds->waveforms[1];
  REQUIRE(sine.condition_32.has_value());
  REQUIRE(spike.condition_32.has_value());
  CHECK(sine.condition_32->holds());
  CHECK_FALSE(spike.condition_32->holds());

  // result.json: the failure, with where D < 0, only for the spike
  const nlohmann::json j = results_json(r)["outputs"]["thresholds"]["waveforms"];
  CHECK_FALSE(j[0]["closed_form"].contains("condition_32"));
  REQUIRE(j[1]["closed_form"].contains("condition_32"));
  CHECK(j[1]["closed_form"]["condition_32"]["holds"] == false);
  CHECK(j[1]["closed_form"]["condition_32"]["min_D"].get<double>() < 0.0);

  // a warning naming the waveform, a_T and v0, in result.json and on the console
  REQUIRE(r.notices.warnings.size() == 1);
  CHECK(r.notices.warnings[0].key == "thresholds");
  CHECK_THAT(r.notices.warnings[0].message, Catch::StartsWith("spike: (32) fails") && Catch::Contains("at a_T = ") &&
                                                 Catch::Contains("v0 = ") && Catch::Contains("the numerical ones do"));
  CHECK_THAT(console_summary(r), Catch::Contains("(32) fails"));
  CHECK(r.notices.complete());

  // and the closed-form a_T^L is not the numerical one: sliding stays unstable beyond it
  REQUIRE(spike.aL.value.has_value());
  REQUIRE(spike.a_full_quench.value.has_value());
  CHECK(*spike.a_full_quench.value > *spike.aL.value);
}
