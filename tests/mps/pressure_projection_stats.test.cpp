// The projection statistics (mps/pressure_projection_stats.hpp): their arithmetic, and that the fluid's record of a
// step's PPE source and pressure kick is what the step did, recomputed from outside the solver.
#include "tank_fixture.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <unordered_map>

using namespace demps;

TEST_CASE("projection stats: step means, per-second power and the rms about the mean", "[mps][projection]") {
  mps::PressureProjectionStats s;
  CHECK(s.kick_power() == 0.0);
  CHECK(s.source_rms_mean() == 0.0);
  s.add(0.1, 2.0, 0.3, 0.0);
  s.add(0.3, 4.0, 0.1, 0.2);
  CHECK(s.steps == 2);
  CHECK(s.time == Approx(0.4));
  CHECK(s.source_rms_mean() == Approx(3.0));
  CHECK(s.kick_rms_mean() == Approx(0.2));
  CHECK(s.kick_power() == Approx((0.09 + 0.01) / 0.4));
  CHECK(s.ds_rms_mean() == Approx(0.1));
  CHECK(s.ds_power() == Approx(0.04 / 0.4));
  // {(1, 0), (3, 0)}: mean (2, 0), rms about it 1; a constant set has none
  CHECK(mps::rms_about_mean(Vec<2, double>(4, 0), 10.0, 2) == Approx(1.0));
  CHECK(mps::rms_about_mean(Vec<2, double>(2, 2), 4.0, 2) == Approx(0.0).margin(1e-12));
  CHECK(mps::rms_about_mean(Vec<2, double>(0, 0), 0.0, 0) == 0.0);
  CHECK(mps::rms(8.0, 2) == Approx(2.0));  // {2, 2}
  CHECK(mps::rms(0.0, 0) == 0.0);
}

namespace {
/// Sets every particle's viscosity to zero and gives the water a sideways slosh: the velocity change of a
/// step is then g dt plus the pressure kick (and the stabilisation's, if composed).
template <class Fluid>
void inviscid_slosh(Fluid& fluid, double width) {
  auto& fs = fluid.particles();
  for (auto& mu : fs.template get<mps::field::Viscosity>()) mu = 0;
  const auto& x = fs.template get<field::Position>();
  auto& u = fs.template get<field::Velocity>();
  for (std::size_t i = 0; i < x.size(); ++i)
    if (fs.template get<mps::field::Kind>()[i] == std::uint8_t(mps::ParticleKind::Fluid))
      u[i][0] = 0.3 * (1 - 2 * x[i][0] / width);
}

template <class Fluid>
std::unordered_map<std::int64_t, Vec<Fluid::dim, double>> velocity_by_id(const Fluid& fluid) {
  std::unordered_map<std::int64_t, Vec<Fluid::dim, double>> out;
  const auto& fs = fluid.particles();
  for (std::size_t i = 0; i < fs.size(); ++i) out[fs.template get<field::Id>()[i]] = fs.template get<field::Velocity>()[i];
  return out;
}
}  // namespace

TEST_CASE("projection stats: the fluid records the step's source and pressure kick", "[mps][projection]") {
  // The standard variant without viscosity has no stabilisation: u^{k+1} - u^k = g dt + kick, and its source
  // is -(n* - n0)/(n0 dt) with n* the number density the step leaves in the particles.
  using Fluid = mps::StandardFluid<2, double>;
  test::Tank<Fluid> tank(0.2, 0.1, 0.01);
  inviscid_slosh(tank.fluid, 0.2);
  tank.fluid.step();  // the first step settles the start (the column's first compression)
  for (int k = 0; k < 3; ++k) {
    const auto before = velocity_by_id(tank.fluid);
    const double kick_sum_before = tank.fluid.pressure_projection_stats().kick_rms_sum;
    const double source_sum_before = tank.fluid.pressure_projection_stats().source_rms_sum;
    const double dt = tank.fluid.step();
    const auto& fs = tank.fluid.particles();
    const auto& kind = fs.template get<mps::field::Kind>();
    const auto& n = fs.template get<mps::field::NumberDensity>();
    const auto& surface = fs.template get<mps::field::Surface>();
    const double n0 = tank.fluid.reference().n0;
    Vec<2, double> sum = Vec<2, double>::Zero();
    double square = 0, source_square = 0;
    long count = 0, rows = 0;
    for (std::size_t i = 0; i < fs.size(); ++i) {
      if (kind[i] != std::uint8_t(mps::ParticleKind::Fluid)) continue;
      const Vec<2, double> kick =
          fs.template get<field::Velocity>()[i] - before.at(fs.template get<field::Id>()[i]) - dt * tank.fluid.params().gravity;
      sum += kick;
      square += kick.squaredNorm();
      ++count;
      if (!surface[i]) {
        const double s = -(n[i] - n0) / (n0 * dt);
        source_square += s * s;
        ++rows;
      }
    }
    const double kick = mps::rms_about_mean(sum, square, count);
    const double source = std::sqrt(source_square / double(rows));
    INFO("step " << tank.fluid.steps() << ": kick rms " << kick << " m/s, source rms " << source << " 1/s");
    CHECK(kick > 1e-4);  // the slosh does move the pressure
    CHECK(tank.fluid.pressure_projection_stats().kick_rms_sum - kick_sum_before == Approx(kick).epsilon(1e-6));
    CHECK(tank.fluid.pressure_projection_stats().source_rms_sum - source_sum_before == Approx(source).epsilon(1e-9));
  }
  CHECK(tank.fluid.pressure_projection_stats().steps == 4);
  CHECK(tank.fluid.pressure_projection_stats().ds_rms_sum == 0.0);  // nothing stabilises
}

TEST_CASE("projection stats: the stabilisation's kick is recorded where it acts", "[mps][projection]") {
  // Two isolated fluid particles (surface, p = 0) closing at 0.05 m/s each from 0.85 l0, no gravity or
  // viscosity, dt = 0.01 s: without DS they would end at 0.75 l0; DS stops them at d_ij = 0.8 l0 (fluid.test.cpp,
  // "DS inside the fluid step..."), moving each by 0.025 l0 in dt, a correction of 0.025 m/s on both.
  using F = mps::HlHsEcsDsFluid<2, double>;
  const double l0 = 0.01;
  F::Params p;
  p.l0 = l0;
  p.viscosity = 0;
  p.dt_max = 0.01;
  F f(Box<2, double>(Vec<2, double>(-0.1, -0.1), Vec<2, double>(0.1, 0.1)), p);
  f.add(Vec<2, double>(-0.425 * l0, 0), mps::ParticleKind::Fluid, Vec<2, double>(0.05, 0));
  f.add(Vec<2, double>(0.425 * l0, 0), mps::ParticleKind::Fluid, Vec<2, double>(-0.05, 0));
  REQUIRE(f.step() == Approx(0.01));
  const auto& s = f.pressure_projection_stats();
  CHECK(s.steps == 1);
  CHECK(s.ds_rms_mean() == Approx(0.025).epsilon(1e-9));
  CHECK(s.ds_power() == Approx(0.025 * 0.025 / 0.01).epsilon(1e-9));
  CHECK(s.kick_rms_mean() == 0.0);       // both on the surface: p = 0, no pressure kick
  CHECK(s.source_rms_mean() == 0.0);     // and no row off the surface to count
}
