// CellConcentration (coupling/cell_concentration.hpp): the other grains' fraction of a grain's cell, against
// counts by hand on a fluid lattice, across a periodic tiling, and with the part of a cell outside the
// fluid (and its wall and dummy particles) left out.
#include <demps/coupling/cell_concentration.hpp>

#include <catch2/catch.hpp>

#include <vector>

using namespace demps;

namespace {
using V = Vec<3, double>;
/// One fluid particle per unit cube of [0, n)^3 at the cube centres (vf = 1).
std::vector<V> lattice(int nx, int ny, int nz) {
  std::vector<V> x;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) x.emplace_back(i + 0.5, j + 0.5, k + 0.5);
  return x;
}
std::vector<std::uint8_t> fluid_kinds(const std::vector<V>& x) {
  return std::vector<std::uint8_t>(x.size(), std::uint8_t(mps::ParticleKind::Fluid));
}
}  // namespace

TEST_CASE("CellConcentration counts the other grains of a grain's cell", "[coupling][cell_concentration]") {
  const Box<3, double> box(V(0, 0, 0), V(6, 6, 6), {true, true, false});
  const auto fluid = lattice(6, 6, 6);
  // cells of 3: 2 x 2 x 2 cells of 27 fluid particles; grains 0, 1, 2 in cell (0,0,0), grain 3 alone in (1,1,1),
  // grain 4 at x = 6 - 1e-12 (the last cell along x)
  const std::vector<V> g{V(1, 1, 1), V(2, 2, 2), V(0.5, 2.5, 1.5), V(4, 4, 4), V(6 - 1e-12, 1, 1)};
  const std::vector<double> vol{0.5, 1.0, 2.0, 0.7, 0.3};
  coupling::CellConcentration<3, double> c;
  c.build(box, fluid, fluid_kinds(fluid), 1.0, g, vol, 3.0);
  CHECK(c.cells() == std::array<std::int64_t, 3>{2, 2, 2});
  CHECK(c.other_fraction(0, vol[0]) == Approx((1.0 + 2.0) / 27));
  CHECK(c.other_fraction(1, vol[1]) == Approx((0.5 + 2.0) / 27));
  CHECK(c.other_fraction(2, vol[2]) == Approx((0.5 + 1.0) / 27));
  CHECK(c.other_fraction(3, vol[3]) == 0.0);  // alone: its own volume is left out
  CHECK(c.other_fraction(4, vol[4]) == 0.0);  // in cell (1,0,0), alone
}

TEST_CASE("CellConcentration: only fluid volume counts; a cell wider than asked tiles the period",
          "[coupling][cell_concentration]") {
  // a box 7 long in x (periodic): cells of at least 3 -> 2 cells of 3.5; the fluid fills only z < 2 of the
  // z range [0, 4) (one cell of 4 along z): the cell's fluid volume is its particles', not its size
  const Box<3, double> box(V(0, 0, 0), V(7, 3, 4), {true, true, false});
  auto particles = lattice(7, 3, 2);
  auto kinds = fluid_kinds(particles);
  for (const V& w : lattice(7, 3, 4))  // wall and dummy particles in the same cells (z = 2.5, 3.5): not fluid
    if (w[2] > 2) {
      particles.push_back(w);
      kinds.push_back(std::uint8_t(w[2] < 3 ? mps::ParticleKind::Wall : mps::ParticleKind::Dummy));
    }
  const std::vector<V> g{V(1, 1, 1), V(2, 2, 1.5)};
  const std::vector<double> vol{1.0, 1.5};
  coupling::CellConcentration<3, double> c;
  c.build(box, particles, kinds, 1.0, g, vol, 3.0);
  CHECK(c.cells() == std::array<std::int64_t, 3>{2, 1, 1});
  // cell x in [0, 3.5): fluid particles at x = 0.5 .. 3.5? centres 0.5, 1.5, 2.5 (3.5 is in the next cell) -> 3 x 3 x 2
  CHECK(c.other_fraction(0, vol[0]) == Approx(1.5 / 18));
  CHECK(c.other_fraction(1, vol[1]) == Approx(1.0 / 18));
  CHECK_THROWS_AS(c.build(box, particles, kinds, 1.0, g, vol, 0.0), InvalidParameter);
  CHECK_THROWS_AS(c.build(box, particles, kinds, 1.0, g, std::vector<double>{1.0}, 3.0), InvalidParameter);
  CHECK_THROWS_AS(c.build(box, particles, std::vector<std::uint8_t>(3), 1.0, g, vol, 3.0), InvalidParameter);
}
