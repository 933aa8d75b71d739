// Stiff and extreme coupled cases: density ratios from neutral to steel, and a heavy grain dropped through
// the free surface onto a bed. Each must run without a numerical failure, keep the grain in the water, and
// end with bounded velocities (the grain at rest on the bed, the water calm again).
#include "coupled_tank.hpp"

#include <catch2/catch.hpp>

using namespace demps;

namespace {
/// Largest fluid particle speed.
template <class S>
double fluid_speed(const S& s) {
  const auto& k = s.fluid().particles().template get<mps::field::Kind>();
  const auto& u = s.fluid().particles().template get<field::Velocity>();
  double m = 0;
  for (std::size_t i = 0; i < u.size(); ++i)
    if (k[i] == 0) m = std::max(m, u[i].norm());
  return m;
}
}  // namespace

TEST_CASE("a grain settles without blowing up at density ratios 1 to 7.8", "[coupling][extreme][slow]") {
  for (double s : {1.0, 1.54, 2.65, 7.8}) {
    // 2D: a disc of unit thickness, so the contact stiffness is per metre of thickness (1e5 N/m keeps a
    // steel disc hitting the floor at ~0.5 m/s within a few per cent of its radius)
    test::CoupledTank<2> c(0.004, 0.06, 0.08, 1e5);
    const double r = 0.002;
    c.solver.grains().add(Vec<2, double>(0.03, 0.06), r, s * 1000);
    double wmax = 0, umax = 0;
    REQUIRE_NOTHROW(c.solver.run_until(0.5, [&](const auto& sv) {
      wmax = std::max(wmax, double(sv.grains().storage().template get<dem::field::Velocity>()[0].norm()));
      umax = std::max(umax, fluid_speed(sv));
    }));
    const auto& x = c.solver.grains().storage().get<dem::field::Position>()[0];
    const auto& v = c.solver.grains().storage().get<dem::field::Velocity>()[0];
    INFO("s = " << s << ": grain at (" << x[0] << ", " << x[1] << "), speed now " << v.norm() << ", max " << wmax
                << " m/s; fluid max " << umax << " m/s");
    CHECK(x[1] > 0.0);
    CHECK(x[1] < 0.08);
    CHECK(wmax < 2.0);   // free fall from 2 cm in air would reach only 0.63 m/s
    CHECK(umax < 2.0);
    if (s > 2) CHECK(x[1] < 2.5 * r);  // the heavy ones have landed on the floor within 0.5 s
  }
}

TEST_CASE("a heavy grain dropped through the free surface lands on a bed and stays", "[coupling][extreme]") {
  test::CoupledTank<2> c(0.004, 0.08, 0.06, 1e5);
  const double r = 0.002;
  for (int k = 0; k < 20; ++k)  // a fixed rough bed on the floor
    c.solver.grains().add(Vec<2, double>(0.002 + 0.004 * k, r), r, 2650.0, Vec<2, double>::Zero(), true);
  // s = 7.8, released 1.5 cm above the water surface (in the air of the headroom), aimed between two bed grains
  c.solver.grains().add(Vec<2, double>(0.040, 0.075), r, 7800.0);
  double umax = 0;
  REQUIRE_NOTHROW(c.solver.run_until(0.6, [&](const auto& sv) { umax = std::max(umax, fluid_speed(sv)); }));
  const auto& gs = c.solver.grains().storage();
  const auto& id = gs.get<field::Id>();
  std::size_t k = 0;
  while (id[k] != 20) ++k;
  const auto& x = gs.get<dem::field::Position>()[k];
  INFO("dropped grain at (" << x[0] << ", " << x[1] << "), speed " << gs.get<dem::field::Velocity>()[k].norm()
                            << ", fluid max speed " << umax);
  CHECK(x[1] > r);          // on top of the bed, not through it
  CHECK(x[1] < 4 * r);
  CHECK(gs.get<dem::field::Velocity>()[k].norm() < 0.05);  // at rest again
  CHECK(umax < 3.0);
}
