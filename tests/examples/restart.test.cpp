// The examples' --checkpoint / --checkpoint-every / --restart: a run restarted from its periodic checkpoint
// and run to the same end time writes the same final checkpoint, byte for byte, as the run that was never
// stopped; the restarted run continues the output files instead of starting them again.
#include "example_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using demps::test::fresh_dir;
using demps::test::run_example;
using demps::test::summary_metric;
using demps::test::text_of;

namespace {
/// The checkpoints c.<step>.ckp in dir, by step.
std::vector<std::pair<long, fs::path>> checkpoints(const fs::path& dir, const std::string& stem) {
  std::vector<std::pair<long, fs::path>> out;
  const std::regex re(stem + R"(\.(\d+)\.ckp)");
  for (const auto& e : fs::directory_iterator(dir)) {
    std::smatch m;
    const std::string name = e.path().filename().string();
    if (std::regex_match(name, m, re)) out.emplace_back(std::stol(m[1]), e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST_CASE("hydrostatic: restarted half-way, the final checkpoint is byte-identical", "[examples][checkpoint]") {
  const fs::path d = fresh_dir("demps-restart-hydrostatic");
  const std::string common = " --l0 0.02 --end-time 0.2 --threads 2 --vtk --vtk-every 0.02";
  REQUIRE(run_example("hydrostatic", "--out " + (d / "a").string() + common + " --checkpoint " + (d / "a" / "c.*.ckp").string() +
                                 " --checkpoint-every 0.1", d / "a.log") == 0);
  const auto a = checkpoints(d / "a", "c");
  REQUIRE(a.size() == 2);  // t = 0.1 and the end
  REQUIRE(run_example("hydrostatic", "--out " + (d / "a").string() + common + " --restart " + a[0].second.string() +
                                 " --checkpoint " + (d / "a" / "r.*.ckp").string(), d / "b.log") == 0);
  const auto r = checkpoints(d / "a", "r");
  REQUIRE(r.size() == 1);
  CHECK(r[0].first == a[1].first);
  CHECK(text_of(r[0].second) == text_of(a[1].second));
  // the summary counts the steps since the restart, as its timings and wall time do (the checkpoints are
  // named by step)
  CHECK(summary_metric(text_of(d / "a" / "summary.json"), "steps") == double(r[0].first - a[0].first));
  // the VTK series goes on after the frames before the restart: 11 frames (t = 0, 0.02, ..., 0.2), no repeats
  const std::string pvd = text_of(d / "a" / "particles.pvd");
  std::ptrdiff_t frames = 0;
  for (std::size_t at = pvd.find("<DataSet"); at != std::string::npos; at = pvd.find("<DataSet", at + 1)) ++frames;
  CHECK(frames == 11);
  CHECK(text_of(d / "b.log").find("restarted from") != std::string::npos);
}

TEST_CASE("examples refuse a bad checkpoint request cleanly", "[examples][checkpoint]") {
  const fs::path d = fresh_dir("demps-restart-refusals");
  CHECK(run_example("hydrostatic", "--out " + d.string() + " --checkpoint-every 0.1", d / "1.log") != 0);
  CHECK(text_of(d / "1.log").find("--checkpoint-every") != std::string::npos);
  { std::ofstream(d / "junk.ckp") << "not a checkpoint at all, just some text to be refused"; }
  CHECK(run_example("hydrostatic", "--out " + d.string() + " --end-time 0.01 --restart " + (d / "junk.ckp").string(), d / "2.log") != 0);
  CHECK(text_of(d / "2.log").find("not a demps checkpoint") != std::string::npos);
  // a hydrostatic checkpoint into a run of another variant
  REQUIRE(run_example("hydrostatic", "--out " + d.string() + " --l0 0.02 --end-time 0.01 --checkpoint " + (d / "h.ckp").string(),
              d / "3.log") == 0);
  CHECK(run_example("hydrostatic", "--out " + d.string() + " --l0 0.02 --end-time 0.02 --variant hl-hs-ecs-ds --restart " +
                               (d / "h.ckp").string(), d / "4.log") != 0);
  CHECK(text_of(d / "4.log").find("is not this solver") != std::string::npos);
}

TEST_CASE("sheetflow: restarted from its periodic checkpoint, the run ends with the same bytes", "[examples][checkpoint]") {
  const fs::path d = fresh_dir("demps-restart-sheetflow");
  const std::string common = " --out " + d.string() +
                             " --length 8 --width 4 --bed 3 --water 2 --end-time 0.02 --settle-time 0.05 --threads 2";
  REQUIRE(run_example("sheetflow", common + " --checkpoint " + (d / "c.*.ckp").string() + " --checkpoint-every 0.01", d / "a.log") == 0);
  const auto a = checkpoints(d, "c");
  REQUIRE(a.size() == 2);
  const std::string whole = text_of(d / "summary.json");
  REQUIRE(run_example("sheetflow", common + " --restart " + a[0].second.string() + " --checkpoint " + (d / "r.*.ckp").string(),
              d / "b.log") == 0);
  const auto r = checkpoints(d, "r");
  REQUIRE(r.size() == 1);
  CHECK(text_of(r[0].second) == text_of(a[1].second));
  CHECK(text_of(d / "b.log").find("pouring") == std::string::npos);  // the bed came from the checkpoint
  // the summary's steps and DEM sub-steps are the restarted run's own, as its timings are
  const std::string half = text_of(d / "summary.json");
  CHECK(summary_metric(half, "steps") == double(r[0].first - a[0].first));
  CHECK(summary_metric(half, "dem_steps") > 0);
  CHECK(summary_metric(half, "dem_steps") < summary_metric(whole, "dem_steps"));
  // the time series was continued, not repeated: strictly increasing times
  std::ifstream ts(d / "timeseries.csv");
  std::string line;
  std::getline(ts, line);
  double last = -1;
  int rows = 0;
  while (std::getline(ts, line)) {
    const double t = std::stod(line);
    CHECK(t > last);
    last = t;
    ++rows;
  }
  CHECK(rows >= 3);
}
