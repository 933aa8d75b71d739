// examples/hydrostatic end to end: --rest-imbalance-at writes the one-step imbalance per layer and its
// metric, and a time after the run's end is refused up front, naming the flag.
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
