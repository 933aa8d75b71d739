// The projection list: every overlapping fluid-grain pair found (brute force oracle), volume conserved per
// grain when asked, fractions within [0, 1], masked particles skipped, periodic images used.
#include <demps/coupling/projection.hpp>

#include <catch2/catch.hpp>

#include <random>

using namespace demps;
using namespace demps::coupling;

namespace {
template <int D>
struct Scene {
  using V = Vec<D, double>;
  Box<D, double> box;
  std::vector<V> xf, xg;
  std::vector<double> rg;
  std::vector<std::uint8_t> take;
};

/// A periodic box filled with a lattice of fluid particles (spacing l0 = 1) and n random grains of d = 1.
template <int D>
Scene<D> make_scene(int cells, std::size_t grains, unsigned seed, double radius = 0.5) {
  using V = Vec<D, double>;
  Scene<D> s;
  std::array<bool, D> per{};
  per.fill(true);
  s.box = Box<D, double>(V::Zero(), V::Constant(cells), per);
  std::array<int, D> k{};
  for (;;) {
    V x;
    for (int a = 0; a < D; ++a) x[a] = k[a] + 0.5;
    s.xf.push_back(x);
    int a = 0;
    while (a < D && ++k[a] == cells) k[a++] = 0;
    if (a == D) break;
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, cells);
  for (std::size_t g = 0; g < grains; ++g) {
    V x;
    for (int a = 0; a < D; ++a) x[a] = u(rng);
    s.xg.push_back(x);
    s.rg.push_back(radius);
  }
  s.take.assign(s.xf.size(), 1);
  return s;
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("overlap list matches a brute-force oracle", "[coupling][projection]", ((int D), D), 2, 3) {
  auto s = make_scene<D>(7, 12, 3);
  s.take[5] = 0;  // a wall particle: never projected onto
  GrainBins<D, double> bins;
  OverlapList<D, double> list;
  build_overlaps<D, double>(s.box, s.xf, s.take, s.xg, s.rg, 1.0, false, bins, list);
  const double rf = fluid_particle_radius<D, double>(1.0);
  std::size_t expected = 0;
  for (std::size_t i = 0; i < s.xf.size(); ++i) {
    double sum = 0;
    for (std::size_t g = 0; g < s.xg.size(); ++g) {
      const double d = s.box.minimum_image(Vec<D, double>(s.xg[g] - s.xf[i])).norm();
      const double v = s.take[i] ? lens_volume<D, double>(s.rg[g], rf, d) : 0.0;
      if (v > 0) ++expected;
      sum += v;
    }
    double got = 0;
    for (auto k = list.offsets[i]; k < list.offsets[i + 1]; ++k) got += list.volume[std::size_t(k)];
    // l0 = 1: V_f = 1; a row with more solid than the particle holds is scaled back to 1
    REQUIRE(got == Approx(std::min(sum, 1.0)).margin(1e-14));
    CHECK(list.fraction[i] == Approx(std::min(sum, 1.0)).margin(1e-14));
  }
  CHECK(list.entries() == expected);
  CHECK(list.offsets[6] == list.offsets[5]);  // the masked particle has no row
}

TEMPLATE_TEST_CASE_SIG("volume conservation per grain", "[coupling][projection]", ((int D), D), 2, 3) {
  auto s = make_scene<D>(8, 1, 11);
  GrainBins<D, double> bins;
  OverlapList<D, double> raw, conserved;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 8);
  double mean_ratio = 0, worst = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    for (int a = 0; a < D; ++a) s.xg[0][a] = u(rng);
    build_overlaps<D, double>(s.box, s.xf, s.take, s.xg, s.rg, 1.0, false, bins, raw);
    build_overlaps<D, double>(s.box, s.xf, s.take, s.xg, s.rg, 1.0, true, bins, conserved);
    double vr = 0, vc = 0;
    for (double v : raw.volume) vr += v;
    for (double v : conserved.volume) vc += v;
    const double vs = ball_volume<D, double>(0.5);
    REQUIRE(vc == Approx(vs).epsilon(1e-12));  // exactly the grain's volume
    mean_ratio += vr / vs / trials;
    worst = std::max(worst, std::abs(vr / vs - 1));
  }
  INFO("raw projected volume / grain volume: mean " << mean_ratio << ", worst deviation " << worst);
  // Without the scaling the projected volume is right only on average over positions (the balls of the
  // fluid particles cover space once on average), with a position-dependent error.
  CHECK(mean_ratio == Approx(1.0).epsilon(0.02));
  CHECK(worst > 1e-3);
}

TEST_CASE("fractions are clipped to 1 where grains crowd a particle", "[coupling][projection]") {
  auto s = make_scene<3>(6, 0, 1);
  // nine overlapping grains piled on one fluid particle at (2.5, 2.5, 2.5)
  for (int k = 0; k < 9; ++k) {
    s.xg.push_back(Vec<3, double>(2.5 + 0.05 * k, 2.5, 2.5));
    s.rg.push_back(0.5);
  }
  GrainBins<3, double> bins;
  OverlapList<3, double> list;
  build_overlaps<3, double>(s.box, s.xf, s.take, s.xg, s.rg, 1.0, false, bins, list);
  CHECK(list.clipped >= 1);
  for (double f : list.fraction) {
    CHECK(f >= 0.0);
    CHECK(f <= 1.0 + 1e-12);
  }
}

TEST_CASE("a grain across the periodic boundary projects like one inside", "[coupling][projection]") {
  auto s = make_scene<3>(6, 1, 2);
  GrainBins<3, double> bins;
  OverlapList<3, double> a, b;
  s.xg[0] = Vec<3, double>(3.2, 3.1, 3.3);
  build_overlaps<3, double>(s.box, s.xf, s.take, s.xg, s.rg, 1.0, false, bins, a);
  s.xg[0] = Vec<3, double>(0.2, 0.1, 3.3);  // shifted by (-3, -3, 0): the lattice is invariant
  build_overlaps<3, double>(s.box, s.xf, s.take, s.xg, s.rg, 1.0, false, bins, b);
  double va = 0, vb = 0;
  for (double v : a.volume) va += v;
  for (double v : b.volume) vb += v;
  CHECK(a.entries() == b.entries());
  CHECK(va == Approx(vb).epsilon(1e-12));
}
