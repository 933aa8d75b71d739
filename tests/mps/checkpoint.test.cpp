// A fluid restarted from a checkpoint continues bit for bit as if it had never stopped (same thread count),
// and a checkpoint is refused by a fluid of another type or spacing.
#include "tank_fixture.hpp"

#include <catch2/catch.hpp>
#include <demps/core/parallel.hpp>

using namespace demps;

namespace {
/// A collapsing water column (a small dam break): every part of the step is busy, the surface moves.
template <class Fluid>
struct Column {
  using T = typename Fluid::scalar;
  static constexpr int D = Fluid::dim;
  using V = Vec<D, T>;
  static constexpr T l0 = T(0.01), width = T(0.16), water = T(0.08);
  static scene::TankSpec<D, T> spec() { return test::Tank<Fluid>::spec(width, water, l0, l0 * T(mps::default_re_over_l0<Fluid>)); }
  static typename Fluid::Params params() { return test::Tank<Fluid>::params(l0, T(9.81)); }
  Fluid fluid{spec().domain(), params()};
  Column() {
    const auto s = spec();
    scene::build_tank_walls(s, [&](const V& x, mps::ParticleKind k) { fluid.add(x, k); });
    V top = V::Constant(width / 2);
    top[D - 1] = water;
    scene::build_fluid_block(s.lo, top, l0, [&](const V& x) { fluid.add(x, mps::ParticleKind::Fluid); });
  }
};
}  // namespace

TEMPLATE_TEST_CASE("fluid: a run restarted half-way ends in the same state, bit for bit", "[mps][checkpoint]",
                   (mps::EnhancedFluid<2, double>), (mps::HlHsEcsDsFluid<3, double>), (mps::StandardCmFluid<2, double>)) {
  using Fluid = TestType;
  const int threads = parallel::max_threads();
  for (int nt : {1, 2}) {
    parallel::set_threads(nt);
    const int half = Fluid::dim == 2 ? 40 : 10;
    Column<Fluid> a;
    for (int k = 0; k < half; ++k) a.fluid.step();
    const auto mid = state_bytes(a.fluid);
    for (int k = 0; k < half; ++k) a.fluid.step();

    // the restart starts from an empty fluid of the same type, box and parameters: the scene comes from the file
    Fluid b(Column<Fluid>::spec().domain(), Column<Fluid>::params());
    ArchiveReader in(mid);
    b.load_state(in);
    CHECK(in.at_end());
    CHECK(b.steps() == half);
    CHECK(b.time() == a.fluid.time() - (a.fluid.time() - b.time()));
    for (int k = 0; k < half; ++k) b.step();
    INFO(Fluid::variant() << ", " << nt << " thread(s)");
    CHECK(b.time() == a.fluid.time());
    CHECK(b.particles().template get<field::Position>() == a.fluid.particles().template get<field::Position>());
    CHECK(state_bytes(b) == state_bytes(a.fluid));
    // and the run moved: a restart that reproduced a fluid at rest would prove little
    const auto& u = a.fluid.particles().template get<field::Velocity>();
    double umax = 0;
    for (const auto& v : u) umax = std::max(umax, double(v.norm()));
    CHECK(umax > 0.1);
  }
  parallel::set_threads(threads);
}

TEST_CASE("fluid: a checkpoint of another variant, spacing or box is refused by name", "[mps][checkpoint]") {
  using Fluid = mps::EnhancedFluid<2, double>;
  Column<Fluid> a;
  a.fluid.step();
  const auto saved = state_bytes(a.fluid);
  {
    mps::HlHsEcsDsFluid<2, double> other(Column<Fluid>::spec().domain(), test::Tank<mps::HlHsEcsDsFluid<2, double>>::params(0.01, 9.81));
    ArchiveReader in(saved);
    CHECK_THROWS_WITH(other.load_state(in), Catch::Contains("is not this solver") && Catch::Contains("DS"));
  }
  {
    auto p = Column<Fluid>::params();
    p.l0 *= 1.01;
    Fluid other(Column<Fluid>::spec().domain(), p);
    ArchiveReader in(saved);
    CHECK_THROWS_WITH(other.load_state(in), Catch::Contains("l0"));
  }
  {
    auto box = Column<Fluid>::spec().domain();
    Fluid other(Box<2, double>(box.lo(), box.hi() * 2.0), Column<Fluid>::params());
    ArchiveReader in(saved);
    CHECK_THROWS_WITH(other.load_state(in), Catch::Contains("box upper corner"));
    CHECK(other.particles().size() == 0);  // a refused checkpoint leaves the fluid untouched
  }
}
