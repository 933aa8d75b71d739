// The volume-fraction coupling on water at rest: the projected mixture (eqs. 3-5), a neutrally buoyant
// grain that stays put, and a grain resting on the floor that feels Archimedes' buoyancy and nothing else.
#include "coupled_tank.hpp"
#include "resting_grains.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace demps;

TEST_CASE("projection sets the mixture density, viscosity and velocity of eqs. (3)-(5)", "[coupling][volume_fraction]") {
  test::CoupledTank<2> c(0.004, 0.06, 0.06);
  coupling::VolumeFractionParams<double> vp;
  vp.exchange = coupling::MomentumExchange::projection;  // the literal eq. (5): the velocity is overwritten
  vp.pressure_share = coupling::PressureShare::mixture;   // the only share the projection exchange takes
  c.solver.scheme() = decltype(c)::Solver::scheme_type(vp);
  const double s = 2.0, d = 0.004;
  c.solver.grains().add(Vec<2, double>(0.03, 0.03), d / 2, s * 1000, Vec<2, double>(0.1, -0.2));
  auto& fl = c.solver.fluid();
  const auto u_before = fl.particles().get<field::Velocity>();
  c.solver.scheme().before_fluid(fl, c.solver.grains());
  const auto& list = c.solver.scheme().overlaps();
  const auto& rho = fl.particles().get<mps::field::Density>();
  const auto& mu = fl.particles().get<mps::field::Viscosity>();
  const auto& u = fl.particles().get<field::Velocity>();
  double solid = 0;
  std::size_t mixed = 0;
  for (std::size_t i = 0; i < rho.size(); ++i) {
    const double phi = list.fraction[i];
    CHECK(rho[i] == Approx(1000 * (1 - phi) + s * 1000 * phi));
    CHECK(mu[i] == Approx(1e-3));  // mu_s defaults to the liquid's
    CHECK((u[i] - ((1 - phi) * u_before[i] + phi * Vec<2, double>(0.1, -0.2))).norm() < 1e-14);
    solid += phi * 0.004 * 0.004;
    mixed += phi > 0 ? 1 : 0;
  }
  CHECK(mixed >= 4);
  CHECK(solid == Approx(3.14159265358979 * 0.002 * 0.002).epsilon(1e-10));  // the grain's own area
}

TEST_CASE("a neutrally buoyant grain stays at rest", "[coupling][volume_fraction][slow]") {
  // Under the mixture share and under pore_water. Not under PressureShare::pore, whose fluid particles carry
  // the disc's mass as well: there it rises (docs/theory/coupling.md, "The pressure share").
  const auto share = GENERATE(coupling::PressureShare::mixture, coupling::PressureShare::pore_water);
  INFO("pressure share " << int(share) << " (0 mixture, 2 pore_water)");
  test::CoupledTank<2> c(0.004, 0.08, 0.08);
  coupling::VolumeFractionParams<double> vp;
  vp.pressure_share = share;
  c.solver.scheme() = decltype(c)::Solver::scheme_type(vp);
  const Vec<2, double> x0(0.04, 0.04);
  c.solver.grains().add(x0, 0.002, 1000.0);
  double drift = 0, wmax = 0, umax = 0;
  c.solver.run_until(0.3, [&](const auto& s) {
    const auto& gs = s.grains().storage();
    drift = std::max(drift, (gs.template get<dem::field::Position>()[0] - x0).norm());
    wmax = std::max(wmax, gs.template get<dem::field::Velocity>()[0].norm());
    const auto& k = s.fluid().particles().template get<mps::field::Kind>();
    const auto& u = s.fluid().particles().template get<field::Velocity>();
    for (std::size_t i = 0; i < u.size(); ++i)
      if (k[i] == 0) umax = std::max(umax, u[i].norm());
  });
  INFO("largest displacement " << drift / 0.004 << " d, largest speed " << wmax << " m/s, largest fluid speed " << umax);
  // The water itself is not quite at rest (the start-up transient of the lattice: fluid speeds up to
  // ~0.08 m/s here); the neutral grain moves less than the water around it and stays within a fraction of
  // its diameter, while a grain of s = 1.54 sinks many diameters in the same time (below).
  CHECK(drift < 0.25 * 0.004);
  CHECK(wmax < 0.5 * umax);
}

TEST_CASE("a grain heavier than water sinks in the same tank", "[coupling][volume_fraction]") {
  test::CoupledTank<2> c(0.004, 0.08, 0.08, 1e5);  // 2D: stiffness per metre of disc thickness
  const Vec<2, double> x0(0.04, 0.06);
  c.solver.grains().add(x0, 0.002, 1540.0);
  c.solver.run_until(0.3, [](const auto&) {});
  const double fall = x0[1] - c.solver.grains().storage().get<dem::field::Position>()[0][1];
  INFO("fell " << fall / 0.004 << " d");
  CHECK(fall > 5 * 0.004);
}

TEST_CASE("a grain resting on the floor feels only the buoyancy", "[coupling][volume_fraction]") {
  test::CoupledTank<2> c(0.004, 0.08, 0.08);
  const double r = 0.002, s = 1.54;
  c.solver.grains().add(Vec<2, double>(0.04, r * 0.999), r, s * 1000);
  const double buoyancy = 1000 * 9.81 * 3.14159265358979 * r * r;  // rho_l V g, V the disc area
  Vec<2, double> mean = Vec<2, double>::Zero();
  int n = 0;
  c.solver.run_until(0.3, [&](const auto& sv) {
    if (sv.time() < 0.1) return;
    mean += sv.grains().storage().template get<dem::field::ExternalForce>()[0];
    ++n;
  });
  mean /= n;
  INFO("mean fluid force (" << mean[0] << ", " << mean[1] << ") N, buoyancy " << buoyancy << " N");
  CHECK(mean[1] == Approx(buoyancy).epsilon(0.03));
  CHECK(std::abs(mean[0]) < 0.01 * buoyancy);
  // and it stays on the floor: the contact spring (k = 1e3 N/m) carries the submerged weight
  const auto& gs = c.solver.grains().storage();
  const double overlap = r - gs.get<dem::field::Position>()[0][1];
  const double submerged_weight = (s - 1) * buoyancy;
  const double last = gs.get<dem::field::ExternalForce>()[0][1];
  INFO("overlap " << overlap << " m, last fluid force " << last << " N");
  CHECK(overlap == Approx((submerged_weight + buoyancy - last) / 1e3).epsilon(0.05));
  CHECK(gs.get<dem::field::Velocity>()[0].norm() < 1e-3);
}

TEST_CASE("3D: grains resting on the floor and on each other in still water feel only the buoyancy",
          "[coupling][volume_fraction][slow]") {
  // The scene: tests/coupling/resting_grains.hpp. Each grain's fluid force, averaged over the last two thirds
  // of 1 s, must be Archimedes' buoyancy alone. Measured 2026-12-13: vertical 0.996-1.002 x buoyancy,
  // horizontal at most 0.006 (0.010 when averaged over 0.2-0.6 s).
  // Both pressure shares (coupling::PressureShare): in still water they must agree. Measured 2026-12-13 (session
  // 8): mixture 0.996-1.003 vertical, 0.006 horizontal; pore 0.988-1.020 and 0.019 (likely because its F_s multiplies the
  // fluid particles' velocity noise by rho / (1 - phi)). pore_water (session 10): as mixture, its fluid solves with rho_l.
  // Session 16, largest horizontal / largest |vertical - 1| with the walls' velocity zero | extrapolated (the
  // default since then): mixture 0.0051 / 0.0038 | 0.0054 / 0.0037, pore 0.0116 / 0.0076 | 0.0223 / 0.0093,
  // pore_water 0.0042 / 0.0032 | 0.0059 / 0.0036. Pore with extrapolated walls fails the 2 % here; that
  // combination is tests/validation/resting_grains.test.cpp (failing), pore is checked here with zero walls.
  const auto [share, walls] = GENERATE(table<coupling::PressureShare, mps::WallVelocity>(
      {{coupling::PressureShare::mixture, mps::WallVelocity::extrapolated},
       {coupling::PressureShare::pore, mps::WallVelocity::zero},
       {coupling::PressureShare::pore_water, mps::WallVelocity::extrapolated}}));
  INFO("pressure share " << int(share) << " (0 mixture, 1 pore, 2 pore_water), walls " << mps::wall_velocity_name(walls));
  test::check_only_buoyancy(test::resting_grain_forces_over_buoyancy(share, walls));
}

TEST_CASE("the drag exchange conserves momentum and relaxes the relative velocity", "[coupling][volume_fraction]") {
  // the fluid's momentum counted with the mass the scheme moves (the mixture density, or with pore_water the
  // pore water's rho_l (1 - phi); the fluid's density field holds rho_l there)
  const auto share = GENERATE(coupling::PressureShare::mixture, coupling::PressureShare::pore,
                              coupling::PressureShare::pore_water);
  INFO("pressure share " << int(share) << " (0 mixture, 1 pore, 2 pore_water)");
  test::CoupledTank<2> c(0.004, 0.06, 0.06, 1e5);
  coupling::VolumeFractionParams<double> vp;
  vp.pressure_share = share;
  c.solver.scheme() = decltype(c)::Solver::scheme_type(vp);
  auto& fl = c.solver.fluid();
  auto& gr = c.solver.grains();
  gr.add(Vec<2, double>(0.03, 0.03), 0.002, 1540.0, Vec<2, double>(0.0, -0.1));
  fl.initialize();
  gr.setup();
  auto momentum = [&] {
    const auto& u = fl.particles().get<field::Velocity>();
    const auto& id = fl.particles().get<field::Id>();
    const auto mass = c.solver.scheme().mass_density();
    const auto ids = c.solver.scheme().projected_ids();
    REQUIRE(ids.size() == u.size());
    Vec<2, double> m = Vec<2, double>::Zero();
    for (std::size_t i = 0; i < u.size(); ++i) {
      REQUIRE(ids[i] == id[i]);  // no fluid step in between: the rows are the particles
      m += mass[i] * 0.004 * 0.004 * u[i];
    }
    return m;
  };
  c.solver.scheme().before_fluid(fl, gr);  // sets the mixture density first
  const Vec<2, double> before = momentum();
  c.solver.scheme().before_fluid(fl, gr);  // the same state again: one exchange measured
  const Vec<2, double> after = momentum();
  const double dt = fl.params().dt_max;
  c.solver.scheme().after_fluid(fl, gr, dt);  // no fluid step in between: the force is the exchange alone
  const Vec<2, double> grain_impulse = gr.storage().get<dem::field::ExternalForce>()[0] * dt -
                                       (1000.0 * 9.81 * 3.14159265358979 * 0.002 * 0.002) * Vec<2, double>(0, 1) * dt;  // less the buoyancy
  INFO("fluid momentum change (" << (after - before).transpose() << "), grain impulse (" << grain_impulse.transpose() << ")");
  CHECK((after - before + grain_impulse).norm() < 1e-9 * grain_impulse.norm() + 1e-15);
  CHECK(grain_impulse[1] > 0);  // the grain moves down through still water: the drag points up
}

namespace {
/// The drag impulse on the grain at centres[0] over one exchange (as in the test above: no fluid step in between), for grains
/// of d = l0 = 4 mm at the given centres, all moving down at 0.1 m/s through still water.
double drag_on_first(coupling::Hindrance h, const std::vector<Vec<2, double>>& centres) {
  test::CoupledTank<2> c(0.004, 0.06, 0.06, 1e5);
  coupling::VolumeFractionParams<double> vp;
  vp.hindrance = h;
  c.solver.scheme() = decltype(c)::Solver::scheme_type(vp);
  auto& fl = c.solver.fluid();
  auto& gr = c.solver.grains();
  for (const auto& x : centres) gr.add(x, 0.002, 1540.0, Vec<2, double>(0.0, -0.1));
  fl.initialize();
  gr.setup();
  c.solver.scheme().before_fluid(fl, gr);
  const double dt = fl.params().dt_max;
  c.solver.scheme().after_fluid(fl, gr, dt);
  const auto& x = gr.storage().get<dem::field::Position>();  // the grains are sorted: find the first one
  std::size_t first = 0;
  for (std::size_t s = 1; s < x.size(); ++s)
    if ((x[s] - centres[0]).norm() < (x[first] - centres[0]).norm()) first = s;
  return (gr.storage().get<dem::field::ExternalForce>()[first][1] - 1000.0 * 9.81 * 3.14159265358979 * 0.002 * 0.002) * dt;
}
}  // namespace

TEST_CASE("Di Felice hindrance: a lone grain keeps its drag, neighbours raise it", "[coupling][volume_fraction]") {
  using H = coupling::Hindrance;
  // The voidage cells (at least 3 l0 = 12 mm) tile the fluid's box from its lower corner: x0 sits 4.5 mm
  // inside the cell that holds (30, 20) mm, so the grains 4.2 mm beside and above it share its cell.
  const Box<2, double> box = test::CoupledTank<2>(0.004, 0.06, 0.06, 1e5).solver.fluid().box();
  Vec<2, double> x0;
  for (int a = 0; a < 2; ++a) {
    const double h = box.length(a) / std::floor(box.length(a) / 0.012), at = a == 0 ? 0.030 : 0.020;
    x0[a] = box.lo()[a] + std::floor((at - box.lo()[a]) / h) * h + 0.0045;
  }
  const double alone = drag_on_first(H::none, {x0});
  CHECK(alone > 0);
  CHECK(drag_on_first(H::di_felice, {x0}) == Approx(alone).epsilon(1e-12));  // its own volume is left out
  const std::vector<Vec<2, double>> pair{x0, x0 + Vec<2, double>(0.0042, 0)}, trio{x0, x0 + Vec<2, double>(0.0042, 0),
                                                                                 x0 + Vec<2, double>(0, 0.0042)};
  const double pair_none = drag_on_first(H::none, pair), pair_df = drag_on_first(H::di_felice, pair);
  const double trio_df = drag_on_first(H::di_felice, trio);
  INFO("drag impulse alone " << alone << ", pair " << pair_none << " / " << pair_df << " (none / Di Felice), trio "
                             << trio_df);
  CHECK(pair_none == Approx(alone).epsilon(1e-9));  // still water: the neighbour leaves the mixture velocity alone
  CHECK(pair_df > pair_none * (1 + 1e-3));           // one neighbour's share of the fluid particles raises it
  CHECK(trio_df > pair_df * (1 + 1e-3));             // and two raise it more
}
