// Bad initial states a fluid refuses before its first step: particles on top of each other (the stability
// table's near-coincident pair, docs/results/stability.md).
#include "tank_fixture.hpp"

#include <catch2/catch.hpp>

using namespace demps;

TEST_CASE("fluid: two particles starting on top of each other are refused by id", "[mps][errors]") {
  using Fluid = mps::EnhancedFluid<2, double>;
  for (double gap : {0.0, 1e-6, 0.01}) {
    test::Tank<Fluid> t(0.1, 0.05, 0.01);
    const auto& x = t.fluid.particles().get<field::Position>();
    std::size_t inner = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (t.fluid.particles().get<mps::field::Kind>()[i] == 0 && x[i][1] > 0.02) {
        inner = i;
        break;
      }
    const Vec<2, double> twin = x[inner] + Vec<2, double>(gap * 0.01, 0.0);
    const auto id = t.fluid.add(twin, mps::ParticleKind::Fluid);
    INFO("gap " << gap << " l0");
    CHECK_THROWS_WITH(t.fluid.initialize(), Catch::Contains("initial spacing of particles") &&
                                                Catch::Contains(fmt::format("id {}", id)) && Catch::Contains(">= 0.05 l0"));
  }
  test::Tank<Fluid> ok(0.1, 0.05, 0.01);  // the ordinary lattice passes
  CHECK_NOTHROW(ok.fluid.initialize());
}
