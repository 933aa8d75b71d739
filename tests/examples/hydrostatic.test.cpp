// examples/hydrostatic end to end: --rest-imbalance-at writes the one-step imbalance per layer and its
// metric, and a time after the run's end is refused up front, naming the flag. A source relaxation for a
// variant whose source has none is the fluid's own refusal (mps::Fluid::validate), under the flag's name.
#include "example_support.hpp"

namespace fs = std::filesystem;
using namespace demps::test;

TEST_CASE("hydrostatic --rest-imbalance-at: rest_imbalance.csv and its metric", "[examples]") {
  const fs::path d = fresh_dir("demps-hydrostatic-rest-imbalance");
  const std::string common = " --dim 2 --l0 0.02 --width 0.2 --depth 0.2 --threads 1";
  REQUIRE(run_example("hydrostatic", "--out " + d.string() + common + " --end-time 0.1 --rest-imbalance-at 0.05",
                      d / "run.log") == 0);
  const auto csv = read_csv_columns(d / "rest_imbalance.csv");
  REQUIRE(csv.count("fluctuation_over_g") == 1);
  const auto& count = csv.at("count");
  CHECK(count.size() == 10);  // 0.2 m of water in rows of 0.02 m
  double particles = 0;
  for (double c : count) particles += c;
  CHECK(particles == 100);
  const double rms = summary_metric(text_of(d / "summary.json"), "rest_imbalance_rms_over_g");
  CHECK(rms > 0);
  CHECK(rms < 1);  // a tank at rest: a fraction of g, not a blow-up

  CHECK(run_example("hydrostatic", "--out " + d.string() + common + " --end-time 0.1 --rest-imbalance-at 0.2",
                    d / "late.log") != 0);
  CHECK(text_of(d / "late.log").find("--rest-imbalance-at") != std::string::npos);
}

TEST_CASE("hydrostatic --source-relaxation: taken by the standard source, refused by the others", "[examples]") {
  const fs::path d = fresh_dir("demps-hydrostatic-source-relaxation");
  const std::string common = " --dim 2 --l0 0.02 --width 0.2 --depth 0.2 --threads 1 --end-time 0.01";
  CHECK(run_example("hydrostatic", "--out " + d.string() + common + " --variant standard-cm --source-relaxation 0.2",
                    d / "run.log") == 0);
  for (const std::string variant : {"enhanced", "hl-hs-ecs"}) {
    INFO(variant);
    CHECK(run_example("hydrostatic", "--out " + d.string() + common + " --variant " + variant +
                                         " --source-relaxation 0.2",
                      d / "bad.log") != 0);
    const std::string log = text_of(d / "bad.log");
    CHECK(log.find("--source-relaxation") != std::string::npos);
    CHECK(log.find("source has no relaxation") != std::string::npos);
  }
}

TEST_CASE("hydrostatic: summary.json carries the projection statistics of the composed fluid", "[examples]") {
  // examples/common/pressure_projection_metrics.hpp: the PPE source and the kicks
  // (mps/pressure_projection_stats.hpp). A tank that starts from rest feels its weight at once, so the source
  // and the pressure kick are not zero; a fluid without stabilisation reports no DS kick (both DS metrics are
  // read for every variant: summary_metric fails on a missing key).
  const fs::path d = fresh_dir("demps-hydrostatic-projection-metrics");
  const std::string common = " --dim 2 --l0 0.02 --width 0.2 --depth 0.2 --threads 1 --end-time 0.05";
  for (const std::string variant : {"enhanced", "hl-hs-ecs"}) {
    INFO(variant);
    REQUIRE(run_example("hydrostatic", "--out " + d.string() + common + " --variant " + variant, d / "run.log") == 0);
    const std::string json = text_of(d / "summary.json");
    CHECK(summary_metric(json, "ppe_source_rms") > 0);
    CHECK(summary_metric(json, "pressure_kick_rms") > 0);
    CHECK(summary_metric(json, "pressure_kick_power") > 0);
    const double ds = summary_metric(json, "ds_kick_rms"), ds_power = summary_metric(json, "ds_kick_power");
    if (variant == "hl-hs-ecs") {
      CHECK(ds == 0);
      CHECK(ds_power == 0);
    }
  }
}

TEST_CASE("hydrostatic --ppe-tolerance: the solver stops there, summary.json says so, and (0, 1) is enforced",
          "[examples]") {
  // examples/common/ppe_choice.hpp: the flag sets mps::PpeSolveParams::tolerance. A looser stop takes fewer
  // iterations on the same tank (a flag that were not passed on would give the same count).
  const fs::path d = fresh_dir("demps-hydrostatic-ppe-tolerance");
  const std::string common = " --dim 2 --l0 0.02 --width 0.2 --depth 0.2 --threads 1 --end-time 0.05";
  REQUIRE(run_example("hydrostatic", "--out " + d.string() + common, d / "default.log") == 0);
  const std::string strict = text_of(d / "summary.json");
  CHECK(summary_metric(strict, "ppe_tolerance") == 1e-8);
  REQUIRE(run_example("hydrostatic", "--out " + d.string() + common + " --ppe-tolerance 1e-3", d / "loose.log") == 0);
  const std::string loose = text_of(d / "summary.json");
  CHECK(summary_metric(loose, "ppe_tolerance") == 1e-3);
  CHECK(summary_metric(loose, "ppe_iterations_mean") < summary_metric(strict, "ppe_iterations_mean"));
  CHECK(summary_metric(loose, "ppe_residual_max") <= 1e-3);
  for (const std::string bad : {"0", "1", "-1e-6", "nan"}) {
    INFO(bad);
    CHECK(run_example("hydrostatic", "--out " + d.string() + common + " --ppe-tolerance " + bad, d / "bad.log") != 0);
    CHECK(text_of(d / "bad.log").find("--ppe-tolerance") != std::string::npos);
  }
}
