// Long run (label: validation): the 2D dam break of examples/dam_break (column L x 2L, L = 0.146 m, tank
// 4 L long, l0 = L/20) must run past the far-wall impact without a numerical failure. Before the DS fix
// (docs/theory/mps.md, "DS") hl-hs-ecs-ds stopped at t = 0.094 s and enhanced at t = 0.081 s with a
// particle thrown out of the top; the front error against Martin & Moyce is reported by the example
// (front_rmse in summary.json, docs/results/mps.md), not asserted here.
// The standard variant with the collision model needs the relaxed source of the most used open MPS code
// (omega = 0.2, source.hpp): with omega = 1 it left the domain at t = 0.055 s at L/40 (docs/results/mps.md).
#include <demps/mps/variants.hpp>
#include <demps/scene/tank.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace demps;

namespace {
struct Outcome {
  double t_wall = -1;  ///< when the front reached the far wall
  long failures = 0;   ///< PPE solves that did not converge
};

/// Runs the default dam break to 0.5 s at spacing l0 with the given source relaxation.
template <class F>
Outcome run_dam_break(double l0, double relaxation = 1.0) {
  using V = Vec<2, double>;
  const double L = 0.146, g = 9.81;
  typename F::Params p;
  p.l0 = l0;
  p.re_over_l0 = mps::default_re_over_l0<F>;
  p.gravity = V(0, -g);
  p.dt_max = 0.2 * l0 / std::sqrt(2 * g * 2 * L);  // the example's default
  p.source_relaxation = relaxation;
  scene::TankSpec<2, double> tank;
  tank.hi = V(4 * L, 6 * L);
  tank.l0 = l0;
  tank.re = l0 * p.re_over_l0;
  tank.headroom = 6 * L;
  F fluid(tank.domain(), p);
  scene::build_tank_walls(tank, [&](const V& x, mps::ParticleKind k) { fluid.add(x, k); });
  scene::build_fluid_block(tank.lo, V(L, 2 * L), l0, [&](const V& x) { fluid.add(x, mps::ParticleKind::Fluid); });
  Outcome o;
  fluid.run_until(0.5, [&](const F& f) {
    const auto& x = f.particles().template get<field::Position>();
    const auto& kind = f.particles().template get<mps::field::Kind>();
    for (std::size_t i = 0; i < x.size(); ++i)
      if (kind[i] == std::uint8_t(mps::ParticleKind::Fluid) && x[i][0] >= 4 * L - 0.5 * l0 && o.t_wall < 0)
        o.t_wall = double(f.time());
  });
  o.failures = long(fluid.ppe_stats().failures);
  return o;
}
}  // namespace

TEMPLATE_TEST_CASE("dam break, 2D: the run survives the far-wall impact", "[validation][mps][dam_break]",
                   (mps::HlHsEcsDsFluid<2, double>), (mps::EnhancedFluid<2, double>)) {
  using F = TestType;
  Outcome o;
  REQUIRE_NOTHROW(o = run_dam_break<F>(0.146 / 20));
  INFO(F::variant() << ": front at the far wall at t = " << o.t_wall << " s");
  CHECK(o.t_wall > 0.0);
  CHECK(o.failures == 0);
}

TEST_CASE("dam break, 2D: standard MPS with the collision model and the relaxed source survives at L/20 and L/40",
          "[validation][mps][dam_break]") {
  using F = mps::StandardCmFluid<2, double>;
  for (int n : {20, 40}) {
    Outcome o;
    INFO("l0 = L/" << n << ", omega = 0.2");
    REQUIRE_NOTHROW(o = run_dam_break<F>(0.146 / n, 0.2));
    INFO("front at the far wall at t = " << o.t_wall << " s");
    CHECK(o.t_wall > 0.0);
    CHECK(o.failures == 0);
  }
}
