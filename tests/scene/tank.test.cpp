// The tank's walls: every wall particle has the full lattice support within re (walls, dummies and the
// interior's lattice together), and every dummy particle is within re of some wall particle, i.e. the tank
// holds exactly the dummies its walls read. Brute force over the particles, 2D and 3D, kernel radii on and
// off the lattice spacing, periodic axes and an interior that is not a multiple of l0.
#include <demps/kernel/lattice_reference.hpp>
#include <demps/kernel/wendland.hpp>
#include <demps/scene/tank.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace demps;

namespace {

template <int D>
struct Built {
  std::vector<Vec<D, double>> all, wall, dummy;
};

template <int D>
Built<D> build(const scene::TankSpec<D, double>& s) {
  Built<D> b;
  scene::build_tank_walls(s, [&](const Vec<D, double>& x, mps::ParticleKind k) {
    (k == mps::ParticleKind::Wall ? b.wall : b.dummy).push_back(x);
    b.all.push_back(x);
  });
  scene::build_fluid_block(s.lo, s.hi, s.l0, [&](const Vec<D, double>& x) { b.all.push_back(x); });
  return b;
}

template <int D>
void check_tank(double re_over_l0, std::array<bool, D> periodic, double size_cells) {
  scene::TankSpec<D, double> s;
  s.l0 = 0.01;
  s.re = re_over_l0 * s.l0;
  s.periodic = periodic;
  s.lo = Vec<D, double>::Constant(0.0);
  s.hi = Vec<D, double>::Constant(size_cells * s.l0);
  s.hi[D - 1] = 12 * s.l0;
  const auto b = build(s);
  const auto box = s.domain();
  INFO(D << "D, re = " << re_over_l0 << " l0, " << b.wall.size() << " wall and " << b.dummy.size() << " dummy particles");
  REQUIRE(!b.wall.empty());
  for (const auto& x : b.all) REQUIRE(box.contains(x));
  const double re2 = s.re * s.re * (1 - 1e-9);
  // the full lattice support: the neighbour count of the reference n0 (lattice points closer than re)
  const long want = kernel::lattice_reference(kernel::Wendland<D, double>(s.re), s.l0).neighbors;
  long checked = 0;
  // full support of every wall particle whose support stays below the open top
  for (const auto& w : b.wall) {
    if (w[D - 1] > s.hi[D - 1] - s.re) continue;
    long n = 0;
    for (const auto& y : b.all)
      if (y != w && box.nearest_image(Vec<D, double>(y - w)).squaredNorm() < re2) ++n;
    REQUIRE(n == want);
    ++checked;
  }
  CHECK(checked >= 8);  // (a periodic 2D tank of 8 cells has 8 bottom wall particles)
  // no dummy that no wall particle reads
  for (const auto& d : b.dummy) {
    bool read = false;
    for (const auto& w : b.wall) read = read || box.nearest_image(Vec<D, double>(d - w)).squaredNorm() < re2;
    REQUIRE(read);
  }
}

}  // namespace

TEST_CASE("tank walls: full support for every wall particle, and only the dummies it reads (2D)", "[scene][tank]") {
  for (double re : {2.1, 3.0, 3.1, 4.0})
  {
    check_tank<2>(re, {false, false}, 8.0);
    check_tank<2>(re, {false, false}, 9.4);  // an interior that is not a multiple of l0 (9 cells)
    check_tank<2>(re, {true, false}, 8.0);   // (a periodic axis must hold whole cells)
  }
}

TEST_CASE("tank walls: full support for every wall particle, and only the dummies it reads (3D)", "[scene][tank]") {
  for (double re : {2.1, 3.1}) {
    check_tank<3>(re, {false, false, false}, 7.0);
    check_tank<3>(re, {true, false, false}, 7.0);
  }
}

TEST_CASE("tank layers: one wall layer and the dummy layers closer than re", "[scene][tank]") {
  scene::TankSpec<3, double> s;
  s.l0 = 0.0035;
  for (auto [re, layers] : {std::pair{2.1, 3}, {3.0, 3}, {3.1, 4}, {4.0, 4}}) {
    s.re = re * s.l0;
    CHECK(s.layers() == layers);
    CHECK(s.thickness() == Approx(layers * s.l0));
  }
}
