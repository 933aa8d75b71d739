// The Ferguson & Church (2004) reference against its limits: Stokes for small grains, the drag-dominated
// square-root law for large ones, about 0.23 m/s for the paper's grain.
#include <demps/coupling/settling_velocity.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using demps::coupling::FergusonChurch;

TEST_CASE("Ferguson-Church settling velocity", "[coupling][reference]") {
  const FergusonChurch<double> fc;
  const double g = 9.81, nu = 1e-6;
  SECTION("the paper's grain: d = 3.5 mm, s = 1.54") { CHECK(fc(0.0035, 1.54, nu, g) == Approx(0.2326).epsilon(2e-3)); }
  SECTION("Stokes limit for fine grains") {
    const double d = 2e-6, R = 1.65;
    CHECK(fc(d, 1 + R, nu, g) == Approx(R * g * d * d / (18 * nu)).epsilon(2e-3));
  }
  SECTION("square-root law for coarse grains") {
    const double d = 0.05, R = 1.65;
    CHECK(fc(d, 1 + R, nu, g) == Approx(std::sqrt(R * g * d / (0.75 * 0.4))).epsilon(2e-2));
  }
  SECTION("neutral and light grains") {
    CHECK(fc(0.0035, 1.0, nu, g) == 0.0);
    CHECK(fc(0.0035, 0.5, nu, g) < 0.0);
  }
  SECTION("bad input is refused") { CHECK_THROWS_AS(fc(-1.0, 1.5, nu, g), demps::InvalidParameter); }
}

TEST_CASE("settled speed from a trajectory", "[coupling][reference]") {
  using demps::coupling::settled_speed;
  std::vector<double> z, w;
  SECTION("a fall at constant speed: that speed, no drift") {
    for (int k = 0; k <= 100; ++k) {
      z.push_back(1.0 - 0.01 * k);
      w.push_back(-0.2);
    }
    const auto s = settled_speed<double>(z, w, 1.0, 0.0);
    CHECK(s.speed == Approx(0.2));
    CHECK(s.drift == Approx(0.0).margin(1e-12));
    CHECK(s.samples == 41);  // heights 0.6 ... 0.2
  }
  SECTION("still accelerating: positive drift") {
    for (int k = 0; k <= 100; ++k) {
      z.push_back(1.0 - 0.01 * k);
      w.push_back(-0.1 - 0.001 * k);
    }
    CHECK(settled_speed<double>(z, w, 1.0, 0.0).drift > 0.05);
  }
  SECTION("no fall: the largest speed, no window") {
    z = {0.5, 0.5, 0.5};
    w = {0.01, -0.03, 0.02};
    const auto s = settled_speed<double>(z, w, 0.5, 0.0);
    CHECK(s.samples == 0);
    CHECK(s.speed == Approx(0.03));
  }
}
