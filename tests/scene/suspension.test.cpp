// scene::suspension_lattice: the concentration it promises, no two grains closer than a diameter (across the
// horizontal period too), every grain inside its layer, the same grains for the same seed, and a refusal
// where the concentration cannot be packed in the width.
#include <demps/scene/suspension.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace demps;

TEST_CASE("suspension_lattice: concentration, separation, bounds, determinism", "[scene][suspension]") {
  const double d = 0.0035, width = 10 * d, lo = 2 * d, hi = 76 * d;
  // cells per width by hand: cell = d (pi / 6c)^(1/3) = 2.97 / 1.74 / 1.20 / 1.02 d -> ceil(10 d / cell)
  const std::pair<double, int> cases[] = {{0.02, 4}, {0.1, 6}, {0.3, 9}, {0.5, 10}};
  for (const auto& [c, nx] : cases) {
    const auto x = scene::suspension_lattice(c, d, width, lo, hi, 7u);
    const double a = width / nx, cell = d * std::cbrt(std::numbers::pi / (6 * c)), az = cell * cell * cell / (a * a);
    const double layers = std::floor((hi - lo) / az);
    INFO("c = " << c);
    REQUIRE(double(x.size()) == layers * nx * nx);
    CHECK(double(x.size()) * std::numbers::pi / 6 * d * d * d / (width * width * layers * az) == Approx(c).epsilon(1e-12));
    double closest = 1e9;
    for (std::size_t i = 0; i < x.size(); ++i) {
      CHECK((x[i][0] >= 0 && x[i][0] < width && x[i][1] >= 0 && x[i][1] < width));
      CHECK((x[i][2] >= lo + d / 2 - 1e-12 && x[i][2] <= hi - d / 2 + 1e-12));
      for (std::size_t j = i + 1; j < x.size(); ++j) {
        Vec<3, double> r = x[j] - x[i];
        for (int k = 0; k < 2; ++k) r[k] -= width * std::round(r[k] / width);
        closest = std::min(closest, r.norm());
      }
    }
    INFO("closest pair " << closest / d << " d");
    CHECK(closest >= d * (1 - 1e-12));
  }
  CHECK(scene::suspension_lattice(0.1, d, width, lo, hi, 3u) == scene::suspension_lattice(0.1, d, width, lo, hi, 3u));
  CHECK(scene::suspension_lattice(0.1, d, width, lo, hi, 3u) != scene::suspension_lattice(0.1, d, width, lo, hi, 4u));
  CHECK_THROWS_AS(scene::suspension_lattice(0.0, d, width, lo, hi, 1u), InvalidParameter);
  CHECK_THROWS_AS(scene::suspension_lattice(0.6, d, width, lo, hi, 1u), InvalidParameter);
  CHECK_THROWS_AS(scene::suspension_lattice(0.1, d, 0.5 * d, lo, hi, 1u), InvalidParameter);
  // 10.5 d wide at c = 0.5: 11 cells would be 0.95 d, 10 cells of 1.05 d leave 0.95 d between layers
  CHECK_THROWS_AS(scene::suspension_lattice(0.5, d, 10.5 * d, lo, hi, 1u), InvalidParameter);
}
