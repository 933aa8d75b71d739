// Exact sphere-slab volumes and disc-slab areas against the spherical-cap / circular-segment formulas and
// quadrature; the sum over bins is the grain volume; a simple cubic lattice has concentration pi/6.
#include <catch2/catch.hpp>
#include <demps/diagnostics/slab_volume.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace demps;
using namespace demps::diagnostics;
using std::numbers::pi;

namespace {
// Volume of a spherical cap of height h on a sphere of radius R (textbook formula).
double cap(double R, double h) { return pi * h * h * (3 * R - h) / 3; }

// Midpoint quadrature of the section area (pi (R^2 - s^2) or 2 sqrt(R^2 - s^2)) over [za, zb] - zc.
template <int D>
double quadrature(double R, double zc, double za, double zb) {
  const int n = 200000;
  double sum = 0;
  const double h = (zb - za) / n;
  for (int i = 0; i < n; ++i) {
    const double s = za + (i + 0.5) * h - zc;
    if (std::abs(s) >= R) continue;
    sum += D == 3 ? pi * (R * R - s * s) : 2 * std::sqrt(R * R - s * s);
  }
  return sum * h;
}
}  // namespace

TEST_CASE("sphere slab volume: hemisphere, cap differences, outside, reversed", "[diagnostics][slab]") {
  const double R = 0.7, zc = 1.3;
  CHECK(ball_measure<3>(R) == Approx(4.0 / 3 * pi * R * R * R).epsilon(1e-15));
  CHECK(sphere_slab_volume(R, zc, zc - 5, zc + 5) == Approx(ball_measure<3>(R)).epsilon(1e-15));
  CHECK(sphere_slab_volume(R, zc, zc, zc + R) == Approx(2.0 / 3 * pi * R * R * R).epsilon(1e-15));
  // [zc, zc + R/2]: hemisphere minus the cap of height R/2 = 11/24 pi R^3
  CHECK(sphere_slab_volume(R, zc, zc, zc + R / 2) == Approx(11.0 / 24 * pi * R * R * R).epsilon(1e-14));
  CHECK(sphere_slab_volume(R, zc, zc, zc + R / 2) == Approx(2.0 / 3 * pi * R * R * R - cap(R, R / 2)).epsilon(1e-14));
  // a slab cut by the bottom pole: the cap of height 0.3 R
  CHECK(sphere_slab_volume(R, zc, zc - 2 * R, zc - 0.7 * R) == Approx(cap(R, 0.3 * R)).epsilon(1e-14));
  // a slab straddling the centre: sphere minus two caps
  CHECK(sphere_slab_volume(R, zc, zc - 0.4 * R, zc + 0.1 * R) ==
        Approx(ball_measure<3>(R) - cap(R, 0.6 * R) - cap(R, 0.9 * R)).epsilon(1e-14));
  CHECK(sphere_slab_volume(R, zc, zc + R, zc + 2 * R) == 0.0);
  CHECK(sphere_slab_volume(R, zc, zc - 3 * R, zc - R) == 0.0);
  CHECK(sphere_slab_volume(R, zc, zc + 0.2, zc - 0.2) == 0.0);  // reversed slab
}

TEST_CASE("disc slab area: half disc, segment, outside", "[diagnostics][slab]") {
  const double R = 0.7, zc = -0.2;
  CHECK(ball_measure<2>(R) == Approx(pi * R * R).epsilon(1e-15));
  CHECK(disc_slab_area(R, zc, zc - 1, zc + 1) == Approx(pi * R * R).epsilon(1e-14));
  CHECK(disc_slab_area(R, zc, zc, zc + R) == Approx(pi * R * R / 2).epsilon(1e-14));
  // [zc, zc + R/2]: sector of angle 2 pi/6 ... = R^2 (pi/6 + sqrt(3)/4) (triangle + sector)
  CHECK(disc_slab_area(R, zc, zc, zc + R / 2) == Approx(R * R * (pi / 6 + std::sqrt(3.0) / 4)).epsilon(1e-14));
  // a circular segment of height h = R/2 at the top: R^2 acos(1/2) - (R/2) R sin(60 deg)
  CHECK(disc_slab_area(R, zc, zc + R / 2, zc + 2 * R) ==
        Approx(R * R * std::acos(0.5) - 0.5 * R * R * std::sqrt(3.0) / 2).epsilon(1e-14));
  CHECK(disc_slab_area(R, zc, zc + R, zc + 2 * R) == 0.0);
}

TEMPLATE_TEST_CASE_SIG("slab measure agrees with quadrature on random slabs", "[diagnostics][slab]", ((int D), D), 2, 3) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  for (int t = 0; t < 40; ++t) {
    const double R = 0.3 + 0.1 * (t % 7), zc = 0.1 * t;
    double za = zc + U(gen), zb = zc + U(gen);
    if (za > zb) std::swap(za, zb);
    const double exact = ball_slab_measure<D>(R, zc, za, zb), q = quadrature<D>(R, zc, za, zb);
    INFO("R " << R << " slab " << za - zc << " .. " << zb - zc);
    CHECK(exact == Approx(q).epsilon(1e-7).margin(1e-12));
  }
}

TEST_CASE("thin slabs keep their relative accuracy (the error scales with the slab)", "[diagnostics][slab]") {
  const double R = 1.75e-3, zc = 0.1, za = zc + 0.3 * R, zb = za + 1e-9 * R;
  // the slab as the function sees it: a, b relative to the centre (exact differences, Sterbenz), then
  // section area times height, exact to O(h / R)
  const double a = za - zc, b = zb - zc;
  REQUIRE(b > a);
  CHECK(sphere_slab_volume(R, zc, za, zb) == Approx(pi * (R * R - a * a) * (b - a)).epsilon(1e-8));
  CHECK(disc_slab_area(R, zc, za, zb) == Approx(2 * std::sqrt(R * R - a * a) * (b - a)).epsilon(1e-6));
}

TEMPLATE_TEST_CASE_SIG("summed over bins, the slab parts add up to the grain volume", "[diagnostics][slab]", ((int D), D),
                       2, 3) {
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> Z(0.1, 0.9), Rd(0.005, 0.04);
  std::vector<Vec<D, double>> x(500, Vec<D, double>::Zero());
  std::vector<double> r(500);
  double total = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i][D - 1] = Z(gen);
    r[i] = Rd(gen);
    total += ball_measure<D>(r[i]);
  }
  const VerticalBins<double> bins(0.0, 0.0137, 80);  // covers [0, 1.096): every grain entirely
  std::vector<double> sum(80, 0.0);
  add_slab_measures<D, double>(bins, x, r, std::span(sum));
  double s = 0;
  for (double v : sum) s += v;
  CHECK(s == Approx(total).epsilon(1e-13));
  // one grain alone, spread over three bins or more, adds up exactly too
  std::fill(sum.begin(), sum.end(), 0.0);
  add_slab_measures<D, double>(bins, std::span(x).first(1), std::span(r).first(1), std::span(sum));
  double one = 0;
  for (double v : sum) one += v;
  CHECK(one == Approx(ball_measure<D>(r[0])).epsilon(1e-14));
}

TEST_CASE("a grain cut by the bottom of the first bin counts only its part inside", "[diagnostics][slab]") {
  const VerticalBins<double> bins(1.0, 0.5, 2);
  std::vector<Vec<3, double>> x{Vec<3, double>(0, 0, 1.0)};
  std::vector<double> r{0.2};
  std::vector<double> sum(2, 0.0);
  add_slab_measures<3, double>(bins, x, r, std::span(sum));
  CHECK(sum[0] == Approx(ball_measure<3>(0.2) / 2).epsilon(1e-14));
  CHECK(sum[1] == 0.0);
}

TEST_CASE("simple cubic lattice of touching spheres: concentration pi/6 in every interior bin", "[diagnostics][slab]") {
  const double d = 3.5e-3, R = d / 2;
  const int nx = 6, ny = 5, nz = 10;
  std::vector<Vec<3, double>> x;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) x.emplace_back((i + 0.5) * d, (j + 0.5) * d, 0.02 + (k + 0.5) * d);
  std::vector<double> r(x.size(), R);
  const ChannelSection<double> sec{.x_lo = 0, .length = nx * d, .width = ny * d};
  // bins of one lattice period, deliberately not aligned with the layers: each interior slab still holds
  // exactly one layer's worth of sphere volume
  const VerticalBins<double> bins(0.02 + 0.37 * d, d, nz - 1);
  const auto c = concentration_profile<3, double>(bins, sec, x, r);
  for (double v : c) CHECK(v == Approx(pi / 6).epsilon(1e-12));
}

TEST_CASE("square lattice of touching discs (2D): area fraction pi/4", "[diagnostics][slab]") {
  const double d = 1.0;
  std::vector<Vec<2, double>> x;
  for (int k = 0; k < 8; ++k)
    for (int i = 0; i < 5; ++i) x.emplace_back((i + 0.5) * d, (k + 0.5) * d);
  std::vector<double> r(x.size(), d / 2);
  const auto c = concentration_profile<2, double>(VerticalBins<double>(0.81 * d, d, 6),
                                                  ChannelSection<double>{.x_lo = 0, .length = 5 * d}, x, r);
  for (double v : c) CHECK(v == Approx(pi / 4).epsilon(1e-12));
}

TEST_CASE("slab measures refuse spans of unequal length and bad radii, naming them", "[diagnostics][slab]") {
  const VerticalBins<double> bins(0, 1, 2);
  std::vector<Vec<3, double>> x(3, Vec<3, double>::Zero());
  std::vector<double> r(2, 0.1), out(2, 0.0);
  CHECK_THROWS_WITH((add_slab_measures<3, double>(bins, x, r, std::span(out))),
                    Catch::Contains("radii") && Catch::Contains("positions"));
  r = {0.1, -0.1, 0.1};
  CHECK_THROWS_WITH((add_slab_measures<3, double>(bins, x, r, std::span(out))), Catch::Contains("radii[1]"));
  r = {0.1, 0.1, 0.1};
  std::vector<double> wrong(3, 0.0);
  CHECK_THROWS_WITH((add_slab_measures<3, double>(bins, x, r, std::span(wrong))), Catch::Contains("bins.count"));
}
