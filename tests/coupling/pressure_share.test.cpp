// The downslope momentum budget of the volume-fraction coupling (coupling::PressureShare): in a periodic
// channel tilted by theta, with water and a packed layer of fixed grains at rest, the first step's x-force on
// fluid and grains together must be the weight of the water, rho_l g_x V_pore. The pore and pore_water (default)
// shares give that; the mixture share (the default before session 10) also pushes the liquid weight of the
// grains' volume downslope, rho_l g_x V_total (docs/theory/coupling.md, "The pressure share and the downslope
// budget").
#include <demps/coupling.hpp>
#include <demps/dem.hpp>
#include <demps/mps/variants.hpp>
#include <demps/scene/tank.hpp>
#include <demps/solver.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

using namespace demps;

namespace {
struct Budget {
  double total_x = 0;        ///< fluid momentum rate (the scheme's mass density) + fluid force on the grains, x
  double pore_weight_x = 0;  ///< rho_l g_x (fluid volume - grain volume)
  double full_weight_x = 0;  ///< rho_l g_x (fluid volume)
  std::size_t grains = 0;
};

Budget first_step_budget(coupling::PressureShare share) {
  using T = double;
  using V = Vec<3, T>;
  using Fluid = mps::EnhancedFluid<3, T>;
  using Grains = dem::Grains<3, T, dem::LinearSpringDashpot<dem::ConstantFriction>, dem::LockedRotation, dem::FluidForcing>;
  using Solver = Coupled<Fluid, Grains, coupling::VolumeFraction>;
  const T l0 = 0.0035, g = 9.81, theta = 5.0 * 3.14159265358979 / 180.0;
  const int n = 8, layers = 3, water = 8;  // 8 x 8 periodic columns of water 8 l0 deep, 3 grain layers
  const V gravity(g * std::sin(theta), 0, -g * std::cos(theta));
  scene::TankSpec<3, T> tank;
  tank.hi = V(n * l0, n * l0, 1.5 * water * l0);
  tank.l0 = l0;
  tank.re = 3.1 * l0;
  tank.periodic = {true, true, false};
  typename Fluid::Params fp;
  fp.l0 = l0;
  fp.re_over_l0 = 3.1;
  fp.gravity = gravity;
  fp.dt_max = 5e-4;
  typename Grains::Parameters gp;
  gp.gravity = gravity;
  typename Grains::LawParameters lp;
  lp.stiffness = 500;
  lp.restitution = 0.7;
  lp.friction.mu = 0.4;
  coupling::VolumeFractionParams<T> vp;
  vp.pressure_share = share;
  Solver solver(tank.domain(), fp, gp, lp, vp);
  scene::build_tank_walls(tank, [&](const V& x, mps::ParticleKind k) { solver.fluid().add(x, k); });
  scene::build_fluid_block(V::Zero().eval(), V(n * l0, n * l0, water * l0), l0,
                           [&](const V& x) { solver.fluid().add(x, mps::ParticleKind::Fluid); });
  solver.grains().add_plane(dem::Plane<3, T>(V::Zero(), V::UnitZ()));
  const T r = 0.5 * l0;  // simple cubic packing on the fluid lattice, c = pi / 6 in the layers
  for (int k = 0; k < layers; ++k)
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) solver.grains().add(V((a + 0.5) * l0, (b + 0.5) * l0, (k + 0.5) * l0), r, 1540.0, V::Zero(), true);
  solver.step();

  const auto& fl = solver.fluid().particles();
  const auto& u = fl.get<demps::field::Velocity>();
  const auto& id = fl.get<demps::field::Id>();
  const auto& kind = fl.get<mps::field::Kind>();
  std::unordered_map<std::int64_t, std::size_t> index;
  for (std::size_t i = 0; i < id.size(); ++i) index[id[i]] = i;
  const auto rho_mass = solver.scheme().mass_density();
  const auto ids = solver.scheme().projected_ids();
  const T vol = l0 * l0 * l0, dt = solver.fluid().last_dt();
  Budget b;
  std::size_t fluid = 0;
  for (std::size_t row = 0; row < ids.size(); ++row) {
    const std::size_t i = index.at(ids[row]);
    if (kind[i] != std::uint8_t(mps::ParticleKind::Fluid)) continue;
    b.total_x += rho_mass[row] * vol * u[i][0] / dt;  // from rest
    ++fluid;
  }
  const auto& F = solver.grains().storage().get<dem::field::ExternalForce>();
  for (const auto& f : F) b.total_x += f[0];
  b.grains = F.size();
  const T grain_volume = T(F.size()) * 4.0 / 3.0 * 3.14159265358979 * r * r * r;
  b.full_weight_x = 1000.0 * gravity[0] * T(fluid) * vol;
  b.pore_weight_x = 1000.0 * gravity[0] * (T(fluid) * vol - grain_volume);
  return b;
}
}  // namespace

TEST_CASE("pressure share: downslope, fluid and grains together carry the water's weight (pore) or more (mixture)",
          "[coupling][pressure_share]") {
  const Budget pore = first_step_budget(coupling::PressureShare::pore);
  const Budget pore_water = first_step_budget(coupling::PressureShare::pore_water);
  const Budget mixture = first_step_budget(coupling::PressureShare::mixture);
  INFO("pore share: x-force / pore-water weight " << pore.total_x / pore.pore_weight_x);
  INFO("pore-water share: x-force / pore-water weight " << pore_water.total_x / pore_water.pore_weight_x);
  INFO("mixture share: x-force / pore-water weight " << mixture.total_x / mixture.pore_weight_x
                                                      << " (full-volume weight / pore weight "
                                                      << mixture.full_weight_x / mixture.pore_weight_x << ")");
  CHECK(pore.grains == 192);
  // measured 2026-12-13: 1.0000 and 1.24433 against 1.24432 (the x pressure force cancels to ~1e-6)
  CHECK(pore.total_x == Approx(pore.pore_weight_x).epsilon(1e-3));
  CHECK(pore_water.total_x == Approx(pore_water.pore_weight_x).epsilon(1e-3));
  CHECK(mixture.total_x == Approx(mixture.full_weight_x).epsilon(1e-3));
  CHECK(mixture.full_weight_x > 1.2 * mixture.pore_weight_x);  // the setup tells the two apart
}

TEST_CASE("pressure share: bad coupling parameters are refused by name", "[coupling][pressure_share][errors]") {
  using Fluid = mps::EnhancedFluid<3, double>;
  using Grains = dem::Grains<3, double, dem::LinearSpringDashpot<dem::ConstantFriction>, dem::LockedRotation, dem::FluidForcing>;
  using Bind = coupling::VolumeFraction::bind<Fluid, Grains>;
  auto message = [](const coupling::VolumeFractionParams<double>& p) {
    try {
      Bind b(p);
    } catch (const InvalidParameter& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  coupling::VolumeFractionParams<double> p;
  CHECK(message(p).empty());
  p.min_pore_fraction = 0;
  CHECK(message(p).find("coupling.min_pore_fraction") != std::string::npos);
  p.min_pore_fraction = 1.5;
  CHECK(message(p).find("coupling.min_pore_fraction") != std::string::npos);
  p.min_pore_fraction = 0.1;
  p.pressure_share = coupling::PressureShare::pore;
  CHECK(message(p).empty());
  p.exchange = coupling::MomentumExchange::projection;
  CHECK(message(p).find("coupling.pressure_share") != std::string::npos);
  p.pressure_share = coupling::PressureShare::pore_water;
  CHECK(message(p).find("coupling.pressure_share") != std::string::npos);
  p.pressure_share = coupling::PressureShare::mixture;  // the projection exchange with the mixture share
  CHECK(message(p).empty());
}
