// Validation (label: validation, ~1 min on one core): the enhanced fluid's laminar film against its closed
// form (mps/film_flow.hpp) at the default viscosity nu = 5e-5, where the viscous stress is a few pascal.
// Both cases fail today (docs/results/mps.md, "Film flow"): the minimum-pressure term of the gradient
// (p^_i, GCmin) holds the particle lattice against shear stresses below ~2 Pa, so the film slides over the
// floor as a block at 0.38-0.47 of the exact depth mean (zero walls; 0.24 with the extrapolated walls, the
// default), and the block's speed falls with the step: 0.0799 / 0.0721 m/s at dt_max 1.4 / 0.7 ms with zero
// walls, 0.0743 / 0.0645 with the default.
#include "../examples/example_support.hpp"

#include <string>

namespace fs = std::filesystem;
using namespace demps::test;

namespace {
/// Runs the default 2D film to 20 s (0.8 viscous times) with extra flags; its summary.json text.
std::string film(const fs::path& d, const std::string& name, const std::string& flags) {
  REQUIRE(run_example("film_flow", "--out " + (d / name).string() + " --end-time 20 --threads 1 " + flags,
                      d / (name + ".log")) == 0);
  return text_of(d / name / "summary.json");
}
}  // namespace

TEST_CASE("the enhanced fluid's film follows the closed form at nu = 5e-5", "[validation][film_flow]") {
  const fs::path d = fresh_dir("demps-validation-film");
  for (const std::string walls : {"zero", "extrapolated"}) {
    INFO("--wall-velocity " << walls);
    const std::string s = film(d, walls, "--wall-velocity " + walls);
    CHECK(summary_metric(s, "mean_velocity_rel_error") < 0.05);
    CHECK(summary_metric(s, "profile_rel_error") < 0.05);
  }
}

TEST_CASE("the enhanced fluid's film is converged in the time step", "[validation][film_flow]") {
  // dt_max 1.4 and 0.7 ms, both below the step the film would take (2.8 ms, the body-force limit)
  const fs::path d = fresh_dir("demps-validation-film-dt");
  const double coarse = summary_metric(film(d, "dt1.4", "--dt-max 0.0014"), "mean_velocity");
  const double fine = summary_metric(film(d, "dt0.7", "--dt-max 0.0007"), "mean_velocity");
  CHECK(std::abs(coarse - fine) < 0.02 * fine);
}
