// Long run (label: validation): the 2D dam break of examples/dam_break (column L x 2L, L = 0.146 m, tank
// 4 L long, l0 = L/20) must run past the far-wall impact without a numerical failure. Before the DS fix
// (docs/theory/mps.md, "DS") hl-hs-ecs-ds stopped at t = 0.094 s and enhanced at t = 0.081 s with a
// particle thrown out of the top; the front error against Martin & Moyce is reported by the example
// (front_rmse in summary.json, docs/results/mps.md), not asserted here.
#include <demps/mps/variants.hpp>
#include <demps/scene/tank.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace demps;

TEMPLATE_TEST_CASE("dam break, 2D: the run survives the far-wall impact", "[validation][mps][dam_break]",
                   (mps::HlHsEcsDsFluid<2, double>), (mps::EnhancedFluid<2, double>)) {
  using F = TestType;
  using V = Vec<2, double>;
  const double L = 0.146, l0 = L / 20, g = 9.81;
  typename F::Params p;
  p.l0 = l0;
  p.re_over_l0 = mps::default_re_over_l0<F>;
  p.gravity = V(0, -g);
  p.dt_max = 0.2 * l0 / std::sqrt(2 * g * 2 * L);  // the example's default
  scene::TankSpec<2, double> tank;
  tank.hi = V(4 * L, 6 * L);
  tank.l0 = l0;
  tank.re = l0 * p.re_over_l0;
  tank.headroom = 6 * L;
  F fluid(tank.domain(), p);
  scene::build_tank_walls(tank, [&](const V& x, mps::ParticleKind k) { fluid.add(x, k); });
  scene::build_fluid_block(tank.lo, V(L, 2 * L), l0, [&](const V& x) { fluid.add(x, mps::ParticleKind::Fluid); });
  double t_wall = -1;
  REQUIRE_NOTHROW(fluid.run_until(0.5, [&](const F& f) {
    const auto& x = f.particles().template get<field::Position>();
    const auto& kind = f.particles().template get<mps::field::Kind>();
    for (std::size_t i = 0; i < x.size(); ++i)
      if (kind[i] == std::uint8_t(mps::ParticleKind::Fluid) && x[i][0] >= 4 * L - 0.5 * l0 && t_wall < 0)
        t_wall = double(f.time());
  }));
  INFO(F::variant() << ": front at the far wall at t = " << t_wall << " s");
  CHECK(t_wall > 0.0);
  CHECK(fluid.ppe_stats().failures == 0);
}
