#include <demps/core/box.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

using namespace demps;

TEMPLATE_TEST_CASE("Box minimum image and wrap on periodic axes", "[core][box]", float, double) {
  using V = Vec<3, TestType>;
  const Box<3, TestType> box(V(0, 0, 0), V(2, 4, 1), {true, false, true});
  const V d = box.minimum_image(V(TestType(1.5), TestType(3.5), TestType(-0.75)));
  CHECK(d[0] == Approx(-0.5));
  CHECK(d[1] == Approx(3.5));  // not periodic: unchanged
  CHECK(d[2] == Approx(0.25));
  const V w = box.wrap(V(TestType(-0.5), TestType(5), TestType(2.25)));
  CHECK(w[0] == Approx(1.5));
  CHECK(w[1] == Approx(5));
  CHECK(w[2] == Approx(0.25));
  // A point a hair below lo wraps into [lo, hi), never onto hi.
  const V tiny = box.wrap(V(-std::numeric_limits<TestType>::epsilon() * TestType(0.25), 1, 0));
  CHECK(tiny[0] >= TestType(0));
  CHECK(tiny[0] < TestType(2));
  CHECK(box.contains(V(7, 2, -3)));
  CHECK_FALSE(box.contains(V(0, 4.5, 0)));
  CHECK_FALSE(box.contains(V(std::numeric_limits<TestType>::quiet_NaN(), 1, 0)));
}

TEST_CASE("Box refuses inverted or non-finite bounds", "[core][box][errors]") {
  using V = Vec<2, double>;
  CHECK_THROWS_AS((Box<2, double>(V(0, 0), V(1, 0))), InvalidParameter);
  CHECK_THROWS_WITH((Box<2, double>(V(0, 0), V(-1, 1))), Catch::Contains("box.hi[0]"));
  CHECK_THROWS_AS((Box<2, double>(V(0, std::nan("")), V(1, 1))), InvalidParameter);
}

TEST_CASE("nearest_image equals minimum_image bit for bit for pairs closer than half a period", "[core][box]") {
  const Box<3, double> box(Vec<3, double>(-0.05, 0.0, 0.0), Vec<3, double>(0.137, 1.0, 1.0), {true, false, true});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int near = 0;
  for (int k = 0; k < 200000; ++k) {
    // two wrapped positions, one of them up to half a period outside (a grain between list builds)
    Vec<3, double> a = box.wrap(Vec<3, double>(-0.05 + 0.187 * u(rng), u(rng), u(rng)));
    Vec<3, double> b = box.wrap(Vec<3, double>(-0.05 + 0.187 * u(rng), u(rng), u(rng)));
    b[0] += 0.187 * (u(rng) - 0.5) * (k % 2);
    const Vec<3, double> d = b - a, m = box.minimum_image(d), n = box.nearest_image(d);
    if (std::abs(m[0]) < 0.49 * 0.187 && std::abs(m[2]) < 0.49) {
      ++near;
      REQUIRE(m == n);
    }
    REQUIRE(std::abs(n[0]) <= 0.5 * 0.187 * (1 + 1e-12));  // and always a minimum image
    REQUIRE(std::abs(n[2]) <= 0.5 * (1 + 1e-12));
  }
  CHECK(near > 50000);
}
