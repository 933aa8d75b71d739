// examples/sheetflow end to end on a tiny channel: the steady tests of the grains and of the water see the
// samples of the profiles' window, the same ones timeseries.csv lists (the means agree), and each verdict is
// one of steady, drifting or neither.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {
std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
/// The number after "name": in a summary.json.
double metric(const std::string& json, const std::string& name) {
  const auto at = json.find("\"" + name + "\":");
  REQUIRE(at != std::string::npos);
  return std::stod(json.substr(at + name.size() + 3));
}
}  // namespace

TEST_CASE("sheetflow: the grains' and the water's steady tests average the profiles' window", "[examples][sheetflow]") {
  const fs::path d = fs::temp_directory_path() / "demps-sheetflow-summary";
  fs::remove_all(d);
  fs::create_directories(d);
  const double sample_start = 0.03;
  const std::string cmd = std::string(DEMPS_EXAMPLES_DIR) + "/sheetflow --quiet --out " + d.string() +
                          " --length 8 --width 4 --bed 3 --water 2 --settle-time 0.05 --end-time 0.1"
                          " --sample-start 0.03 --threads 2 > " + (d / "run.log").string() + " 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const std::string s = text_of(d / "summary.json");
  INFO(s);

  // the means of timeseries.csv's columns over the window (t >= sample_start), computed here
  std::ifstream ts(d / "timeseries.csv");
  std::string line;
  std::getline(ts, line);
  REQUIRE(line.rfind("t,u_grain_mean,u_fluid_mean,", 0) == 0);
  double sum_grain = 0, sum_water = 0;
  int n = 0;
  while (std::getline(ts, line)) {
    std::stringstream row(line);
    std::string t, ug, uw;
    std::getline(row, t, ',');
    std::getline(row, ug, ',');
    std::getline(row, uw, ',');
    if (std::stod(t) < sample_start) continue;
    sum_grain += std::stod(ug);
    sum_water += std::stod(uw);
    ++n;
  }
  REQUIRE(n >= 5);
  CHECK(metric(s, "u_grain_mean") == Approx(sum_grain / n).epsilon(1e-9));
  CHECK(metric(s, "u_water_mean") == Approx(sum_water / n).epsilon(1e-9));
  CHECK(metric(s, "u_water_mean") > 0);  // the water starts to run down the slope

  for (const std::string who : {"steady", "water_steady"}) {
    const double steady = metric(s, who), drifting = metric(s, who + "_drifting");
    CHECK((steady == 0 || steady == 1));
    CHECK((drifting == 0 || drifting == 1));
    CHECK(steady + drifting <= 1);
    CHECK(metric(s, who + "_drift_half_width") > 0);
  }
  CHECK(text_of(d / "run.log").find("; water ") != std::string::npos);  // the closing line names both verdicts
}
