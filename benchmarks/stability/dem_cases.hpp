#pragma once
// DEM-only cases (3D): a small granular bed collapsing onto a plane at a given contact stiffness, and grains
// that overlap when the run starts. Grains: d = 3.5 mm, s = 1.54 (the paper's), e = 0.7, mu = 0.38, free
// rotation, linear spring-dashpot with tangential history, the automatic step t_c / 50.
#include "energy.hpp"
#include "options.hpp"

#include <demps/dem.hpp>

#include <random>

namespace stability {

using DemGrains = demps::dem::Grains<3, double, demps::dem::LinearSpringDashpot<demps::dem::ConstantFriction>,
                                     demps::dem::FreeRotation>;
using V3 = demps::Vec<3, double>;

inline DemGrains::LawParameters dem_law(double k) {
  DemGrains::LawParameters lp;
  lp.stiffness = k;
  lp.restitution = 0.7;
  lp.friction.mu = 0.38;
  return lp;
}

/// Total mechanical energy of a DEM scene: kinetic (translation + rotation) + m g z + contact springs.
inline double dem_energy(const DemGrains& g) {
  return double(g.kinetic_energy()) + grain_potential(g, 9.81) + contact_energy(g);
}

/// Steps g to end_time, checking finiteness after every step and sampling the energy about 3000 times.
inline void run_dem(DemGrains& g, double end_time, EnergyRecord& rec, Result& r) {
  g.setup();
  require_finite_grains(g, 0);
  rec.add(0, 0, double(g.kinetic_energy()), dem_energy(g));
  r.metric("e_ref", rec.energy_first());  // the total mechanical energy at t = 0 (after any relaxation)
  const double steps = end_time / double(g.dt());
  const long every = std::max(1L, long(steps / 3000));
  r.metric("dem_dt", double(g.dt())).metric("tc_over_dt", double(g.dt_ratio())).metric("steps_planned", steps);
  r.metric("initial_overlaps", double(g.initial_overlaps())).metric("relax_sweeps", double(g.relax_sweeps()));
  while (g.time() < end_time * (1 - 1e-12)) {
    g.step();
    require_finite_grains(g, g.time());
    if (g.steps() % every == 0) rec.add(g.time(), 0, double(g.kinetic_energy()), dem_energy(g));
  }
  rec.add(g.time(), 0, double(g.kinetic_energy()), dem_energy(g));
  r.metric("steps", double(g.steps())).metric("t_end", g.time());
  r.metric("contacts_per_grain_end", 2.0 * double(g.contacts()) / double(g.size()));
}

/// A dense granular bed: `grains` grains on a jittered cubic lattice of spacing 1.05 d (8 x 8 per layer, the
/// first layer 0.05 d above the plane z = 0, solid fraction 0.45) with random velocities (|v_a| <= 0.5 m/s),
/// in a box periodic in x and y (8.4 d x 8.4 d): collisions from the first steps, then a bed compressed by
/// gravity. Simulated time 0.02 s (at k = 1e8 N/m that is 8e5 steps of t_c / 50).
inline void case_dem_stiffness(const Options& o, Result& r, EnergyRecord& rec) {
  constexpr double d = 0.0035, rho = 1540, v0 = 0.5, a = 1.05 * d;
  constexpr int n = 8;
  const int layers = (o.grains + n * n - 1) / (n * n);
  const double lx = n * a;
  const demps::Box<3, double> box(V3::Zero(), V3(lx, lx, (layers + 20) * a), {true, true, false});
  demps::dem::GrainsParameters<3, double> gp;
  DemGrains g(box, gp, dem_law(o.k));
  g.add_plane(demps::dem::Plane<3, double>(V3::Zero(), V3::UnitZ()));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int c = 0; c < o.grains; ++c) {
    const int i = c % n, j = (c / n) % n, k = c / (n * n);
    const V3 x = V3((i + 0.5) * a, (j + 0.5) * a, d / 2 + 0.05 * d + k * a) + 0.02 * d * V3(u(rng), u(rng), u(rng));
    g.add(x, d / 2, rho, v0 * V3(u(rng), u(rng), u(rng)));
  }
  r.metric("k", o.k).metric("grains", o.grains);
  run_dem(g, o.end_time, rec, r);
}

/// 27 grains on a 3 x 3 x 3 lattice resting on the plane, spaced so that neighbours overlap by o.overlap x
/// radius (o.overlap = 2: every grain of a pair at the same centre), with the default initial-overlap
/// policy (refuse) or relax.
inline void case_overlap(const Options& o, Result& r, EnergyRecord& rec) {
  constexpr double d = 0.0035, rho = 1540;
  const double spacing = d - o.overlap * d / 2;
  const double lx = 10 * d;
  const demps::Box<3, double> box(V3::Zero(), V3(lx, lx, 20 * d), {true, true, false});
  demps::dem::GrainsParameters<3, double> gp;
  gp.initial_overlap = o.mode == "relax" ? demps::dem::InitialOverlap::relax : demps::dem::InitialOverlap::refuse;
  DemGrains g(box, gp, dem_law(o.k));
  g.add_plane(demps::dem::Plane<3, double>(V3::Zero(), V3::UnitZ()));
  const V3 c(lx / 2, lx / 2, d / 2 + 2 * d);
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) g.add(c + spacing * V3(i, j, k), d / 2, rho);
  if (o.coincident)  // one more grain exactly at the centre of the middle one
    g.add(c, d / 2, rho);
  r.metric("overlap_over_radius", o.overlap).metric("k", o.k).metric("grains", double(g.size()));
  run_dem(g, o.end_time, rec, r);
}

}  // namespace stability
