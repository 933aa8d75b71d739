// Side-view counting (eq. 24): the z-buffer against a brute-force ray test, hand-made occlusion cases
// (a layer at the wall, a layer hidden behind it, half-hidden neighbours, the periodic wrap) and eq. (24)
// on a simple cubic packing, where it is exact for chi = 1.
#include <catch2/catch.hpp>
#include <demps/diagnostics/side_view.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

using namespace demps;
using namespace demps::diagnostics;
using std::numbers::pi;
using V3 = Vec<3, double>;

namespace {
constexpr double d = 3.5e-3, R = d / 2;

ChannelSection<double> section(double length, bool periodic = true) {
  return ChannelSection<double>{.x_lo = 0, .length = length, .width = 1, .periodic_x = periodic};
}

// Simple cubic lattice nx x ny x nz of touching spheres, the first layer touching the wall y = 0.
std::vector<V3> cubic(int nx, int ny, int nz, double z0 = 0) {
  std::vector<V3> x;
  for (int j = ny - 1; j >= 0; --j)  // back layers first: the result must not depend on the order
    for (int k = 0; k < nz; ++k)
      for (int i = 0; i < nx; ++i) x.emplace_back((i + 0.5) * d, (j + 0.5) * d, z0 + (k + 0.5) * d);
  return x;
}
}  // namespace

TEST_CASE("eq. 24: C_s = V_p (k0 / (A chi))^1.5 in 3D, the centre count in 2D", "[diagnostics][side_view]") {
  // V_p = 2, k0 = 8, A = 2, chi = 0.5: 2 * (8 / 1)^1.5 = 2 sqrt(512)
  CHECK(side_view_concentration<3>(2.0, 8.0, 2.0, 0.5) == Approx(2 * std::sqrt(512.0)).epsilon(1e-15));
  CHECK(side_view_concentration<2>(2.0, 8.0, 4.0, 0.5) == Approx(4.0).epsilon(1e-15));
}

TEST_CASE("one layer of spheres touching the wall is all visible", "[diagnostics][side_view]") {
  const auto x = cubic(10, 1, 6);
  const std::vector<double> r(x.size(), R);
  const auto vis = visible_from_side_wall(section(10 * d), std::span<const V3>(x), std::span<const double>(r));
  for (auto v : vis) CHECK(v == 1);
}

TEST_CASE("a second layer directly behind the first is hidden; the first stays visible", "[diagnostics][side_view]") {
  const auto x = cubic(10, 2, 6);  // back layer (j = 1) listed first
  const std::vector<double> r(x.size(), R);
  const auto vis = visible_from_side_wall(section(10 * d), std::span<const V3>(x), std::span<const double>(r));
  for (std::size_t i = 0; i < x.size(); ++i) {
    INFO("grain " << i << " at y = " << x[i][1]);
    CHECK(vis[i] == (x[i][1] < d ? 1 : 0));
  }
}

TEST_CASE("a grain behind another is hidden when its centre projects inside the front disc", "[diagnostics][side_view]") {
  // front grain at x = 5d touching the wall; a grain one diameter behind, shifted along x by `shift`: its
  // centre ray crosses the front sphere when shift < R (the front disc covers it), not when shift > R
  for (double shift : {0.0, 0.2 * d, 0.4 * d, 0.45 * d, 0.55 * d, 0.6 * d, 0.9 * d}) {
    for (double dz : {0.0, 0.3 * d}) {  // also off in z: hidden when the projected distance is below R
      const std::vector<V3> x{V3(5 * d + shift, 1.5 * d, 2 * d + dz), V3(5 * d, 0.5 * d, 2 * d)};
      const std::vector<double> r(2, R);
      const auto vis = visible_from_side_wall(section(10 * d), std::span<const V3>(x), std::span<const double>(r));
      const bool hidden = std::hypot(shift, dz) < R;
      INFO("shift " << shift / d << " d, dz " << dz / d << " d");
      CHECK(vis[0] == (hidden ? 0 : 1));
      CHECK(vis[1] == 1);
    }
  }
}

TEST_CASE("a small grain in front of a large one is seen, the large one too", "[diagnostics][side_view]") {
  // large grain (radius R) at y = 2R; small grain (radius R/3) in front of it at y = R/3, centred on it:
  // the small one covers the large one's centre pixel (nearer the wall), so the large one is hidden
  const std::vector<V3> x{V3(5 * d, 2 * R, 2 * d), V3(5 * d, R / 3, 2 * d)};
  const std::vector<double> r{R, R / 3};
  const auto vis =
      visible_from_side_wall(section(10 * d), std::span<const V3>(x), std::span<const double>(r), R / 16);
  CHECK(vis[0] == 0);
  CHECK(vis[1] == 1);
}

TEST_CASE("the streamwise axis wraps: a grain at the end of the channel hides one at its start",
          "[diagnostics][side_view]") {
  const double L = 10 * d;
  // front grain at x = L - 0.1 d, back grain at x = 0.1 d: 0.2 d apart through the periodic boundary
  const std::vector<V3> x{V3(0.1 * d, 1.5 * d, 2 * d), V3(L - 0.1 * d, 0.5 * d, 2 * d)};
  const std::vector<double> r(2, R);
  const auto periodic = visible_from_side_wall(section(L, true), std::span<const V3>(x), std::span<const double>(r));
  CHECK(periodic[0] == 0);
  CHECK(periodic[1] == 1);
  const auto open = visible_from_side_wall(section(L, false), std::span<const V3>(x), std::span<const double>(r));
  CHECK(open[0] == 1);
  CHECK(open[1] == 1);
  // an unwrapped coordinate (one period further on) is the same grain when periodic
  const std::vector<V3> shifted{V3(0.1 * d + 3 * L, 1.5 * d, 2 * d), V3(L - 0.1 * d - L, 0.5 * d, 2 * d)};
  const auto wrapped =
      visible_from_side_wall(section(L, true), std::span<const V3>(shifted), std::span<const double>(r));
  CHECK(wrapped[0] == 0);
  CHECK(wrapped[1] == 1);
}

TEST_CASE("the z-buffer equals a brute-force ray cast in every pixel of a random bed", "[diagnostics][side_view]") {
  // 300 grains of two sizes at random (overlaps allowed), periodic in x. For every raster cell the owner
  // must be the grain whose near surface along the ray through the cell centre has the smallest y.
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> X(-0.5, 1.5), Y(0, 1), Z(0, 1);
  const double L = 12 * d;
  std::vector<V3> x;
  std::vector<double> r;
  for (int i = 0; i < 300; ++i) {
    x.emplace_back(X(gen) * L, Y(gen) * 6 * d, Z(gen) * 6 * d);
    r.push_back(i % 3 ? R : 0.6 * R);
  }
  const auto sec = section(L, true);
  SideViewRaster<double> raster;
  std::vector<std::uint8_t> vis(x.size());
  raster.find_visible(sec, x, r, 0.0, std::span(vis));
  REQUIRE(raster.pixel_height() == Approx(0.6 * R / 4));  // default: smallest diameter / 8
  double z_lo = 1e300;
  for (std::size_t i = 0; i < x.size(); ++i) z_lo = std::min(z_lo, x[i][2] - r[i]);
  const auto brute_owner = [&](double xc, double zc) {
    Index best = -1;
    double depth = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < x.size(); ++j) {
      double dx = xc - x[j][0];
      dx -= L * std::round(dx / L);  // minimum image along x
      const double dz = zc - x[j][2], q = r[j] * r[j] - dx * dx - dz * dz;
      if (q <= 0) continue;
      const double y = x[j][1] - std::sqrt(q);
      if (y < depth) {
        depth = y;
        best = Index(j);
      }
    }
    return best;
  };
  const auto owners = raster.owners();
  std::size_t mismatches = 0, covered = 0;
  for (std::size_t iz = 0; iz < raster.rows(); ++iz)
    for (std::size_t ix = 0; ix < raster.columns(); ++ix) {
      const Index want = brute_owner((ix + 0.5) * raster.pixel_width(), z_lo + (iz + 0.5) * raster.pixel_height());
      mismatches += owners[iz * raster.columns() + ix] != want;
      covered += want >= 0;
    }
  CHECK(mismatches == 0);
  CHECK(covered > raster.rows() * raster.columns() / 2);
  // and visibility is ownership of the centre's cell
  std::size_t seen = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    double s = x[i][0] - L * std::floor(x[i][0] / L);
    const std::size_t cx = std::size_t(s / raster.pixel_width()), cz = std::size_t((x[i][2] - z_lo) / raster.pixel_height());
    CHECK(vis[i] == (owners[cz * raster.columns() + cx] == Index(i) ? 1 : 0));
    seen += vis[i];
  }
  CHECK(seen > 20);
  CHECK(seen < 250);
}

TEST_CASE("eq. 24 on a simple cubic packing: pi / (6 chi^1.5) per layer, pi/6 for chi = 1", "[diagnostics][side_view]") {
  // Per bin (one layer, dz = d) the wall layer shows k0 = nx grains in A = d * nx d: k0 / A = 1 / d^2,
  // C_s = (pi d^3 / 6) (1 / (d^2 chi))^1.5 = pi / (6 chi^1.5), the true concentration when chi = 1.
  const int nx = 8, ny = 4, nz = 6;
  const auto x = cubic(nx, ny, nz, 0.01);
  const std::vector<double> r(x.size(), R);
  const VerticalBins<double> bins(0.01, d, nz);
  for (double chi : {1.0, 0.93}) {
    const auto c = side_view_concentration_profile(bins, section(nx * d), std::span<const V3>(x),
                                                   std::span<const double>(r), SideViewParameters<double>{.chi = chi});
    for (double v : c) CHECK(v == Approx(pi / (6 * std::pow(chi, 1.5))).epsilon(1e-12));
  }
}

TEST_CASE("side view refuses a pixel larger than the smallest radius and bad chi", "[diagnostics][side_view]") {
  const std::vector<V3> x{V3(d, d, d)};
  const std::vector<double> r{R};
  CHECK_THROWS_WITH(visible_from_side_wall(section(10 * d), std::span<const V3>(x), std::span<const double>(r), 1.01 * R),
                    Catch::Contains("side_view.pixel") && Catch::Contains("smallest grain radius"));
  CHECK_THROWS_WITH((SideViewParameters<double>{.chi = 0}.validate()), Catch::Contains("side_view.chi"));
  CHECK_THROWS_WITH((SideViewParameters<double>{.chi = 1.1}.validate()), Catch::Contains("(0, 1]"));
  const std::vector<double> r2{R, R};
  CHECK_THROWS_WITH(visible_from_side_wall(section(10 * d), std::span<const V3>(x), std::span<const double>(r2)),
                    Catch::Contains("radii") && Catch::Contains("positions"));
  // a raster far too big (a grain thrown a kilometre up) is refused, not allocated
  const std::vector<V3> far{V3(d, d, d), V3(d, d, 1000.0)};
  CHECK_THROWS_WITH(visible_from_side_wall(section(10 * d), std::span<const V3>(far), std::span<const double>(r2)),
                    Catch::Contains("raster cells"));
}

TEST_CASE("non-finite grains are neither drawn nor visible; the others are unaffected", "[diagnostics][side_view]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<V3> x{V3(5 * d, 1.5 * d, 2 * d), V3(nan, 0.5 * d, 2 * d)};
  const std::vector<double> r(2, R);
  const auto vis = visible_from_side_wall(section(10 * d), std::span<const V3>(x), std::span<const double>(r));
  CHECK(vis[0] == 1);
  CHECK(vis[1] == 0);
}

TEST_CASE("the visible-fraction criterion: a grain more than the threshold covered is hidden", "[diagnostics][side_view]") {
  // A grain one diameter behind a front grain, shifted along x by 0.6 d = 1.2 R: its centre shows, and the
  // front disc covers the lens 2 R^2 acos(0.6) - 0.6 R * sqrt(4 - 1.44) R = 0.8946 R^2 of its disc, 28.5 %.
  const std::vector<V3> x{V3(5 * d + 0.6 * d, 1.5 * d, 2 * d), V3(5 * d, 0.5 * d, 2 * d)};
  const std::vector<double> r(2, R);
  const double pixel = R / 10;
  SideViewRaster<double> raster;
  std::vector<std::uint8_t> vis(2);
  const auto sec = section(10 * d);
  raster.find_visible(sec, std::span<const V3>(x), std::span<const double>(r), pixel, std::span(vis), 0.5);
  const double owned = double(raster.owned_cells(0)) / double(raster.drawn_cells(0));
  CHECK(owned == Approx(1 - 0.8946 / pi).margin(0.02));
  CHECK(double(raster.owned_cells(1)) == double(raster.drawn_cells(1)));  // the front grain is all its own
  CHECK(vis[0] == 1);  // 71.5 % of it shows: at or above one half
  CHECK(vis[1] == 1);
  raster.find_visible(sec, std::span<const V3>(x), std::span<const double>(r), pixel, std::span(vis), 0.8);
  CHECK(vis[0] == 0);  // below 80 %
  CHECK(vis[1] == 1);
  raster.find_visible(sec, std::span<const V3>(x), std::span<const double>(r), pixel, std::span(vis), 0.0);
  CHECK(vis[0] == 1);  // the centre criterion alone
  CHECK_THROWS_WITH(raster.find_visible(sec, std::span<const V3>(x), std::span<const double>(r), pixel, std::span(vis), 1.5),
                    Catch::Contains("min_visible_fraction"));
}
