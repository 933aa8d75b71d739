// examples/hindered_settling end to end on a tiny column: the suspension falls, the outputs are written, a
// measuring band above the water is refused by name.
#include "example_support.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

namespace fs = std::filesystem;
using demps::test::summary_metric;
using demps::test::text_of;

namespace {
int run(const std::string& args, const fs::path& log) { return demps::test::run_example("hindered_settling", args, log); }
}  // namespace

TEST_CASE("hindered_settling: a small suspension settles and the outputs are written", "[examples][hindered_settling]") {
  const fs::path d = demps::test::fresh_dir("demps-hindered-settling");
  const std::string small = " --width 7 --depth 24 --band-lo 4 --band-hi 16 --settle-time 0.05 --end-time 0.1"
                            " --window-start 0.05 --concentration 0.1 --threads 2";
  for (const char* h : {"none", "di-felice"}) {
    const fs::path out = d / h;
    REQUIRE(run("--out " + out.string() + small + " --hindrance " + h, d / (std::string(h) + ".log")) == 0);
    const std::string s = text_of(out / "summary.json");
    INFO(h << ": " << s);
    CHECK(summary_metric(s, "settling_velocity") > 0.01);  // falling after 0.05-0.1 s (about 0.1 m/s at 0.05 s)
    CHECK(summary_metric(s, "band_grains_min") > 0);
    CHECK(summary_metric(s, "ppe_failures") == 0);
    CHECK(fs::file_size(out / "series.csv") > 100);
    CHECK(s.find("\"pressure_share\": \"pore-water\"") != std::string::npos);  // the default share
    CHECK(s.find("-share") == std::string::npos);                              // not named in the variant
  }
  for (const std::string share : {"pore", "mixture"}) {  // the shares other than the default (pore-water) run
    const fs::path out = d / share;                       // and are named in the summary's parameters and variant
    REQUIRE(run("--out " + out.string() + small + " --pressure-share " + share, d / (share + ".log")) == 0);
    const std::string s = text_of(out / "summary.json");
    INFO(s);
    CHECK(summary_metric(s, "settling_velocity") > 0.01);
    CHECK(s.find("\"pressure_share\": \"" + share + "\"") != std::string::npos);
    CHECK(s.find(" + " + share + "-share") != std::string::npos);
  }
  CHECK(run("--out " + (d / "bad").string() + " --pressure-share liquid", d / "bad_share.log") != 0);
  CHECK(text_of(d / "bad_share.log").find("--pressure-share") != std::string::npos);
  CHECK(run("--out " + (d / "bad").string() + " --depth 24 --band-hi 30", d / "bad.log") != 0);
  CHECK(text_of(d / "bad.log").find("--band-hi") != std::string::npos);
}
