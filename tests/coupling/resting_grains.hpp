#pragma once
// The resting-grains scene of the still-water buoyancy checks (tests/coupling/volume_fraction.test.cpp and
// tests/validation/resting_grains.test.cpp): the paper's sizes (d = l0 = 3.5 mm, s = 1.54) and fluid
// (enhanced) in a 10 l0 tank, a 4 x 4 layer of grains on the floor, off the tank's centre lines, and a 3 x 3
// layer in its hollows, resting on the grains below. Returns each grain's fluid force averaged over the
// last two thirds of 1 s, over Archimedes' buoyancy (which it must equal).
#include "coupled_tank.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

namespace demps::test {

inline std::vector<Vec<3, double>> resting_grain_forces_over_buoyancy(coupling::PressureShare share,
                                                                     mps::WallVelocity walls) {
  using Tank = CoupledTank<3, coupling::VolumeFraction, dem::LockedRotation, dem::FluidForcing,
                           mps::EnhancedFluid<3, double>>;
  const double l0 = 0.0035, w = 10 * l0, r = l0 / 2, d = 2 * r, s = 1.54;
  Tank c(l0, w, w, 1e3, walls);
  coupling::VolumeFractionParams<double> vp;
  vp.pressure_share = share;
  c.solver.scheme() = Tank::Solver::scheme_type(vp);
  int grains = 0;
  for (int layer = 0; layer < 2; ++layer)
    for (int a = 0; a < 4 - layer; ++a)
      for (int b = 0; b < 4 - layer; ++b) {
        const double gap = 1.0005 * d, off = 0.5 * layer * d;
        c.solver.grains().add(Vec<3, double>(0.3 * w + off + a * gap, 0.3 * w + off + b * gap,
                                             0.999 * r + layer * std::sqrt(0.5) * gap),
                              r, s * 1000);
        ++grains;
      }
  const double buoyancy = 1000 * 9.81 * 4.0 / 3.0 * 3.14159265358979 * r * r * r;
  std::vector<Vec<3, double>> mean(std::size_t(grains), Vec<3, double>::Zero());
  int n = 0;
  c.solver.run_until(1.0, [&](const auto& sv) {
    if (sv.time() < 1.0 / 3) return;  // after the water's start-up sinking (docs/results/sheetflow.md)
    const auto& gs = sv.grains().storage();
    const auto& f = gs.template get<dem::field::ExternalForce>();
    const auto& id = gs.template get<demps::field::Id>();
    for (std::size_t i = 0; i < f.size(); ++i) mean[std::size_t(id[i])] += f[i];
    ++n;
  });
  for (auto& m : mean) m /= double(n) * buoyancy;
  return mean;
}

/// Checks each grain's mean fluid force: vertical within 3 % of the buoyancy, horizontal below 2 % of it.
/// Grains 0-15 are the floor layer, 16-24 the upper one.
inline void check_only_buoyancy(const std::vector<Vec<3, double>>& forces) {
  for (std::size_t g = 0; g < forces.size(); ++g) {
    const auto& m = forces[g];
    INFO("grain " << g << " (layer " << (g < 16 ? 0 : 1) << "): mean fluid force / buoyancy (" << m[0] << ", " << m[1]
                  << ", " << m[2] << ")");
    CHECK(m[2] == Approx(1.0).epsilon(0.03));
    CHECK(std::hypot(m[0], m[1]) < 0.02);
  }
}

}  // namespace demps::test
