// Coupled<Fluid, Grains, NoCoupling> is the two solvers side by side, bit for bit, and costs nothing more;
// a type that is not a coupling scheme is refused by the concept.
#include "../coupling/coupled_tank.hpp"

#include <catch2/catch.hpp>

#include <type_traits>

using namespace demps;

namespace {
using Tank = test::CoupledTank<2, coupling::NoCoupling, dem::FreeRotation, dem::NoExternalForce>;
using Fluid = Tank::Fluid;
using Grains = Tank::Grains;

template <class S>
void add_grains(S& grains) {
  for (int k = 0; k < 5; ++k) grains.add(Vec<2, double>(0.01 + 0.008 * k, 0.05 + 0.001 * k), 0.002, 2650.0);
}
}  // namespace

TEST_CASE("NoCoupling reproduces the separate solvers bit for bit", "[solver][coupled]") {
  Tank c(0.004, 0.06, 0.04);
  add_grains(c.solver.grains());
  // the same scene, solved separately
  Fluid fluid(c.tank.domain(), Tank::fluid_params(0.004));
  Grains grains(c.tank.domain(), Tank::grain_params(), Tank::law_params());
  {
    const auto& src = c.solver.fluid().particles();
    for (std::size_t i = 0; i < src.size(); ++i)
      fluid.add(src.get<field::Position>()[i], mps::ParticleKind(src.get<mps::field::Kind>()[i]));
  }
  add_grains(grains);
  for (const auto& p : c.solver.grains().planes()) grains.add_plane(p);
  for (int k = 0; k < 30; ++k) {
    const double dt = c.solver.step();
    REQUIRE(fluid.step() == dt);
    grains.advance(dt);
  }
  CHECK(c.solver.fluid().particles().get<field::Position>() == fluid.particles().get<field::Position>());
  CHECK(c.solver.fluid().particles().get<field::Pressure>() == fluid.particles().get<field::Pressure>());
  CHECK(c.solver.grains().storage().get<dem::field::Position>() == grains.storage().get<dem::field::Position>());
  CHECK(c.solver.grains().storage().get<dem::field::Velocity>() == grains.storage().get<dem::field::Velocity>());
  CHECK(c.solver.grains().steps() == grains.steps());
}

TEST_CASE("NoCoupling is an empty type and adds nothing to the solver", "[solver][coupled]") {
  using Scheme = coupling::NoCoupling::bind<Fluid, Grains>;
  STATIC_REQUIRE(std::is_empty_v<Scheme>);
  struct SideBySide {  // what Coupled holds besides the scheme
    Fluid f;
    Grains g;
    CoupledTimings t;
    int n;
  };
  STATIC_REQUIRE(sizeof(Coupled<Fluid, Grains, coupling::NoCoupling>) == sizeof(SideBySide));
  STATIC_REQUIRE(coupling::CouplingScheme<coupling::NoCoupling, Fluid, Grains>);
  STATIC_REQUIRE(!coupling::CouplingScheme<int, Fluid, Grains>);
  using ForcedGrains = dem::Grains<2, double, dem::LinearSpringDashpot<dem::ConstantFriction>, dem::LockedRotation, dem::FluidForcing>;
  STATIC_REQUIRE(coupling::CouplingScheme<coupling::VolumeFraction, Fluid, ForcedGrains>);
}

TEST_CASE("a coupled scene without grains runs the fluid alone", "[solver][coupled]") {
  Tank c(0.004, 0.04, 0.03);
  for (int k = 0; k < 5; ++k) c.solver.step();
  CHECK(c.solver.steps() == 5);
  CHECK(c.solver.grains().steps() == 0);
  CHECK(c.solver.timings().dem == 0.0);
}
