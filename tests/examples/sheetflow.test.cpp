// examples/sheetflow end to end on a tiny channel: the steady tests of the grains and of the water see the
// samples of the profiles' window, the same ones timeseries.csv lists (the means agree), and each verdict is
// one of steady, drifting or neither; the projection's dt is the window's, from its first and last sample.
// --alpha-ds and --courant reach the fluid (the summary echoes the fluid's own values), and --alpha-ds is
// refused where it would be ignored. The projection's costs per step leave out the first step (its one-time
// costs are accounted for apart).
#include "example_support.hpp"

#include <catch2/catch.hpp>

#include <string>

using demps::test::summary_metric;
using demps::test::text_of;

TEST_CASE("sheetflow: the grains' and the water's steady tests average the profiles' window", "[examples][sheetflow]") {
  const auto d = demps::test::fresh_dir("demps-sheetflow-summary");
  const double sample_start = 0.03;
  REQUIRE(demps::test::run_example("sheetflow", "--out " + d.string() + " --length 8 --width 4 --bed 3 --water 2"
                                   " --settle-time 0.05 --end-time 0.1 --sample-start 0.03 --threads 2", d / "run.log") == 0);
  const std::string s = text_of(d / "summary.json");
  INFO(s);

  // the means of timeseries.csv's columns over the window (t >= sample_start), computed here
  auto ts = demps::test::read_csv_columns(d / "timeseries.csv");
  REQUIRE(ts.count("u_grain_mean") == 1);
  REQUIRE(ts.count("u_fluid_mean") == 1);
  double sum_grain = 0, sum_water = 0;
  int n = 0;
  for (std::size_t k = 0; k < ts["t"].size(); ++k) {
    if (ts["t"][k] < sample_start) continue;
    sum_grain += ts["u_grain_mean"][k];
    sum_water += ts["u_fluid_mean"][k];
    ++n;
  }
  REQUIRE(n >= 5);
  CHECK(summary_metric(s, "u_grain_mean") == Approx(sum_grain / n).epsilon(1e-9));
  // the window's mean dt (the projection's) from its first and last sample's time and step count
  REQUIRE(ts.count("fluid_steps") == 1);
  std::size_t first = 0;
  while (ts["t"][first] < sample_start) ++first;
  const std::size_t last = ts["t"].size() - 1;
  const double window_dt = (ts["t"][last] - ts["t"][first]) / (ts["fluid_steps"][last] - ts["fluid_steps"][first]);
  CHECK(summary_metric(s, "dt_mean_window") == Approx(window_dt).epsilon(1e-6));
  CHECK(summary_metric(s, "dt_mean") > 0);
  CHECK(s.find("\"projection_dt_from\": \"window\"") != std::string::npos);
  CHECK(summary_metric(s, "u_water_mean") == Approx(sum_water / n).epsilon(1e-9));
  CHECK(summary_metric(s, "u_water_mean") > 0);  // the water starts to run down the slope

  for (const std::string who : {"steady", "water_steady"}) {
    const double steady = summary_metric(s, who), drifting = summary_metric(s, who + "_drifting");
    CHECK((steady == 0 || steady == 1));
    CHECK((drifting == 0 || drifting == 1));
    CHECK(steady + drifting <= 1);
    CHECK(summary_metric(s, who + "_drift_half_width") > 0);
  }
  CHECK(text_of(d / "run.log").find("; water ") != std::string::npos);  // the closing line names both verdicts

  // the projection's costs per step leave the first step out: what it took and what the others took
  // account for no more than the loop's wall time, and each is a time that was spent
  const double first_step = summary_metric(s, "first_step_seconds");
  const double per_step = summary_metric(s, "fluid_coupling_seconds_per_step");
  CHECK(first_step > 0);
  CHECK(per_step > 0);
  CHECK(first_step + (summary_metric(s, "steps") - 1) * per_step <= summary_metric(s, "wall_seconds"));
}

TEST_CASE("sheetflow --alpha-ds and --courant: the fluid's step constants, refused out of range or without DS",
          "[examples][sheetflow]") {
  const auto d = demps::test::fresh_dir("demps-sheetflow-alpha-ds");
  const std::string tiny = " --length 8 --width 4 --bed 3 --water 2 --settle-time 0.02 --threads 1";
  REQUIRE(demps::test::run_example("sheetflow", "--out " + d.string() + tiny + " --end-time 0.02 --alpha-ds 0.7",
                                   d / "run.log") == 0);
  CHECK(text_of(d / "summary.json").find("\"alpha_ds\": 0.7") != std::string::npos);
  CHECK(text_of(d / "summary.json").find("\"courant\": 0.3") != std::string::npos);  // eq. (17): 1 - alpha_DS
  REQUIRE(demps::test::run_example("sheetflow", "--out " + d.string() + tiny + " --end-time 0.02 --courant 0.25",
                                   d / "run.log") == 0);
  CHECK(text_of(d / "summary.json").find("\"courant\": 0.25") != std::string::npos);  // set apart from eq. (17)
  for (const std::string bad : {" --alpha-ds 1", " --alpha-ds 0", " --variant hl-hs-ecs --alpha-ds 0.7"}) {
    INFO(bad);
    CHECK(demps::test::run_example("sheetflow", "--out " + d.string() + tiny + " --end-time 0.02" + bad, d / "bad.log") != 0);
    CHECK(text_of(d / "bad.log").find("--alpha-ds") != std::string::npos);
    CHECK(text_of(d / "bad.log").find("pouring the bed") == std::string::npos);  // refused before the pour
  }
  // the variant without DS: the fluid's own refusal (mps::Fluid::validate), under the flag's name
  CHECK(text_of(d / "bad.log").find("no stabilisation is composed") != std::string::npos);
  CHECK(demps::test::run_example("sheetflow", "--out " + d.string() + tiny + " --end-time 0.02 --courant 1.5", d / "bad.log") != 0);
  CHECK(text_of(d / "bad.log").find("--courant") != std::string::npos);
}

TEST_CASE("sheetflow --ppe-tolerance: reaches the fluid's PPE, refused outside (0, 1) before the pour",
          "[examples][sheetflow]") {
  const auto d = demps::test::fresh_dir("demps-sheetflow-ppe-tolerance");
  const std::string tiny = " --length 8 --width 4 --bed 3 --water 2 --settle-time 0.02 --threads 1 --end-time 0.02";
  REQUIRE(demps::test::run_example("sheetflow", "--out " + d.string() + tiny + " --ppe-tolerance 1e-5", d / "run.log") == 0);
  CHECK(demps::test::summary_metric(text_of(d / "summary.json"), "ppe_tolerance") == 1e-5);
  CHECK(demps::test::run_example("sheetflow", "--out " + d.string() + tiny + " --ppe-tolerance 0", d / "bad.log") != 0);
  CHECK(text_of(d / "bad.log").find("--ppe-tolerance") != std::string::npos);
  CHECK(text_of(d / "bad.log").find("pouring the bed") == std::string::npos);
}
