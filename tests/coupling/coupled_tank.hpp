#pragma once
// Test helper (not a test): a coupled solver with water at rest in a small tank and grains added by the test.
#include <demps/coupling.hpp>
#include <demps/dem.hpp>
#include <demps/mps/variants.hpp>
#include <demps/scene/tank.hpp>
#include <demps/solver.hpp>

namespace demps::test {

template <int D, class Scheme = coupling::VolumeFraction, class Rotation = dem::LockedRotation,
          class Forcing = dem::FluidForcing, class FluidT = mps::HlHsEcsDsFluid<D, double>>
struct CoupledTank {
  using T = double;
  using V = Vec<D, T>;
  using Fluid = FluidT;
  using Grains = dem::Grains<D, T, dem::LinearSpringDashpot<dem::ConstantFriction>, Rotation, Forcing>;
  using Solver = Coupled<Fluid, Grains, Scheme>;

  static constexpr T g = 9.81;
  T l0, width, water;
  scene::TankSpec<D, T> tank;
  Solver solver;

  static scene::TankSpec<D, T> spec(T width, T water, T l0) {
    scene::TankSpec<D, T> s;
    s.hi = V::Constant(width);
    s.hi[D - 1] = T(1.5) * water;
    s.l0 = l0;
    s.re = l0 * T(3.1);
    s.headroom = T(0.5) * water;
    return s;
  }
  static typename Fluid::Params fluid_params(T l0, mps::WallVelocity walls = typename Fluid::Params{}.wall_velocity) {
    typename Fluid::Params p;
    p.wall_velocity = walls;
    p.l0 = l0;
    p.re_over_l0 = T(3.1);
    p.gravity = -g * V::Unit(D - 1);
    p.dt_max = T(0.2) * l0 / T(0.3);
    return p;
  }
  static typename Grains::Parameters grain_params() {
    typename Grains::Parameters p;
    p.gravity = -g * V::Unit(D - 1);
    return p;
  }
  static typename Grains::LawParameters law_params(T stiffness = T(1e3)) {
    typename Grains::LawParameters p;
    p.stiffness = stiffness;
    p.restitution = 0.5;
    p.friction.mu = 0.4;
    return p;
  }

  /// water fills [0, width]^(D-1) x [0, water]; the tank walls rise to 1.5 x water (headroom above).
  /// walls: what they carry into the viscous term (the library's default unless given).
  CoupledTank(T l0_, T width_, T water_, T stiffness = T(1e3),
              mps::WallVelocity walls = typename Fluid::Params{}.wall_velocity)
      : l0(l0_), width(width_), water(water_), tank(spec(width_, water_, l0_)),
        solver(tank.domain(), fluid_params(l0_, walls), grain_params(), law_params(stiffness)) {
    scene::build_tank_walls(tank, [&](const V& x, mps::ParticleKind k) { solver.fluid().add(x, k); });
    V top = tank.hi;
    top[D - 1] = water;
    scene::build_fluid_block(V::Zero().eval(), top, l0, [&](const V& x) { solver.fluid().add(x, mps::ParticleKind::Fluid); });
    for (int a = 0; a < D; ++a) {
      V n = V::Zero();
      n[a] = 1;
      solver.grains().add_plane(dem::Plane<D, T>(V::Zero(), n));
      if (a + 1 < D) solver.grains().add_plane(dem::Plane<D, T>(tank.hi, -n));
    }
  }
};

}  // namespace demps::test
