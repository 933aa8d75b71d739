// mps/rest_imbalance.hpp: the acceleration a liquid at rest is left with after one step from rest, on a
// layer of water periodic along x over a floor (2D). On the lattice the balance is exact up to a mean per
// layer. On one disordered arrangement the stabilised GC leaves about 3x the plain GC's interior imbalance:
// its minimum-pressure term is the larger part (docs/theory/mps.md, "What the p^_i term costs at rest",
// where the 3D factor is ~15). The fluid that is measured is left as it was.
#include <demps/mps/rest_imbalance.hpp>
#include <demps/mps/variants.hpp>
#include <demps/scene/tank.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <type_traits>

using namespace demps;

namespace {

constexpr double l0 = 0.01, width = 0.2, water = 0.2;

template <class F>
F layer(double jitter, double settle) {
  using V = Vec<2, double>;
  scene::TankSpec<2, double> s;
  s.hi = V(width, 1.5 * water);
  s.l0 = l0;
  s.re = l0 * mps::default_re_over_l0<F>;
  s.periodic = {true, false};
  s.headroom = water;
  typename F::Params p;
  p.l0 = l0;
  p.re_over_l0 = mps::default_re_over_l0<F>;
  p.gravity = V(0, -9.81);
  p.dt_max = 1e-3;
  F fluid(s.domain(), p);
  scene::build_tank_walls(s, [&](const V& x, mps::ParticleKind k) { fluid.add(x, k); });
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-jitter * l0, jitter * l0);
  scene::build_fluid_block(s.lo, V(width, water), l0, [&](const V& x) {
    fluid.add(V(x + V(u(rng), u(rng))), mps::ParticleKind::Fluid);
  });
  if (settle > 0) fluid.run_until(settle, [](const F&) {});  // an arrangement past the start-up
  return fluid;
}

/// rms about the layer means over the layers away from the floor (its first 3 rows) and the surface (its top 4 rows)
template <class R>
double interior_fluctuation(const R& r) {
  double s2 = 0;
  std::size_t n = 0;
  for (std::size_t k = 3; k + 4 < r.layers.size(); ++k) {
    s2 += r.layers[k].fluctuation * r.layers[k].fluctuation * double(r.layers[k].count);
    n += r.layers[k].count;
  }
  return std::sqrt(s2 / double(n));
}

}  // namespace

TEST_CASE("rest imbalance: near zero on the lattice, the minimum-pressure term's on a jittered layer", "[mps]") {
  using Enhanced = mps::EnhancedFluid<2, double>;
  using PlainGc = mps::PlainGcFluid<2, double>;

  static_assert(std::is_same_v<typename Enhanced::Storage, typename PlainGc::Storage>);

  auto lattice = layer<Enhanced>(0.0, 0.0);
  const auto on_lattice = mps::rest_imbalance(lattice);
  REQUIRE(on_lattice.layers.size() == std::size_t(water / l0 + 0.5));
  for (const auto& layer : on_lattice.layers) CHECK(layer.count == std::size_t(width / l0 + 0.5));
  const double lattice_interior = interior_fluctuation(on_lattice);
  CHECK(lattice.steps() == 0);  // the fluid measured is not stepped
  CHECK(lattice_interior < 1e-6);

  // One arrangement, both gradients: a jittered layer run for 0.3 s with the stabilised GC, and a plain-GC
  // fluid given the same particles.
  auto gc_min = layer<Enhanced>(0.05, 0.3);
  auto plain = layer<PlainGc>(0.0, 0.0);
  plain.particles() = gc_min.particles();
  const double with_min = interior_fluctuation(mps::rest_imbalance(gc_min));
  const double without = interior_fluctuation(mps::rest_imbalance(plain));
  INFO("interior |u|/(g dt) about the layer means after one step: lattice " << lattice_interior << ", GCmin "
                                                                           << with_min << ", plain GC " << without);
  CHECK(with_min > 0.02);
  CHECK(with_min > 2 * without);  // measured 0.063 against 0.021 (3D, periodic tank: ~0.065 against ~0.004)
}

TEST_CASE("rest imbalance needs gravity", "[mps]") {
  using F = mps::EnhancedFluid<2, double>;
  typename F::Params p;
  p.l0 = l0;
  p.gravity.setZero();
  F fluid(Box<2, double>(Vec<2, double>::Zero(), Vec<2, double>::Ones()), p);
  CHECK_THROWS_AS(mps::rest_imbalance(fluid), InvalidParameter);
}
