#pragma once
// Energies of fluid particles and grains [J] (2D: per metre of thickness), and the driver's finiteness check of
// a whole state. Vertical axis = the last one; potential energies are measured from z = 0 (the tank floor).
#include "monitor.hpp"

#include <demps/dem/fields.hpp>
#include <demps/mps/particle_kind.hpp>

#include <cmath>

namespace stability {

struct FluidEnergy {
  double kinetic = 0, potential = 0, mass = 0;
  double umax = 0;
};

/// Kinetic and potential energy of the fluid particles (mass rho l0^D each; walls and dummies do not move).
template <class Fluid>
FluidEnergy fluid_energy(const Fluid& f) {
  constexpr int D = Fluid::dim;
  const auto& x = f.particles().template get<demps::field::Position>();
  const auto& u = f.particles().template get<demps::field::Velocity>();
  const auto& kind = f.particles().template get<demps::mps::field::Kind>();
  const double m = double(f.params().density) * std::pow(double(f.params().l0), D);
  const double g = double(f.params().gravity.norm());
  FluidEnergy e;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (kind[i] != std::uint8_t(demps::mps::ParticleKind::Fluid)) continue;
    const double u2 = double(u[i].squaredNorm());
    e.kinetic += 0.5 * m * u2;
    e.potential += m * g * double(x[i][D - 1]);
    e.mass += m;
    e.umax = std::max(e.umax, std::sqrt(u2));
  }
  return e;
}

/// Every position, velocity and pressure of the fluid is finite (the driver's own check, after each step).
template <class Fluid>
void require_finite_fluid(const Fluid& f, double t) {
  require_finite_vectors(f.particles().template get<demps::field::Position>(), "fluid position", t);
  require_finite_vectors(f.particles().template get<demps::field::Velocity>(), "fluid velocity", t);
  require_finite_vectors(f.particles().template get<demps::field::Pressure>(), "fluid pressure", t);
}

/// Every position, velocity, force (and angular velocity) of the grains is finite.
template <class Grains>
void require_finite_grains(const Grains& g, double t) {
  const auto& s = g.storage();
  require_finite_vectors(s.template get<demps::dem::field::Position>(), "grain position", t);
  require_finite_vectors(s.template get<demps::dem::field::Velocity>(), "grain velocity", t);
  require_finite_vectors(s.template get<demps::dem::field::Force>(), "grain force", t);
  if constexpr (Grains::rotates)
    require_finite_vectors(s.template get<demps::dem::field::AngularVelocity>(), "grain angular velocity", t);
}

/// Gravitational potential energy of the free grains, m g z; in a coupled scene with the water surface at
/// z_surface, minus rho_l V g min(z, z_surface), the potential energy of the water the grain displaces (a
/// grain that rises by dz below the surface lets that water sink by dz): the slope is the buoyant weight
/// (m - rho_l V) g below the surface and the weight m g above it, continuous at the surface.
template <class Grains>
double grain_potential(const Grains& g, double gmag, double rho_l = 0, double z_surface = 0) {
  constexpr int D = Grains::VecT::RowsAtCompileTime;
  const auto& s = g.storage();
  const auto& x = s.template get<demps::dem::field::Position>();
  const auto& m = s.template get<demps::dem::field::Mass>();
  const auto& r = s.template get<demps::dem::field::Radius>();
  const auto& fx = s.template get<demps::dem::field::Fixed>();
  double e = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (fx[i]) continue;
    const double z = double(x[i][D - 1]);
    e += double(m[i]) * gmag * z;
    if (rho_l > 0) e -= rho_l * double(Grains::volume(r[i])) * gmag * std::min(z, z_surface);
  }
  return e;
}

/// Elastic energy stored in the contacts: k_n delta^2 / 2 + |e_t|^2 / (2 k_t) (the stored tangential spring is
/// a force), grain-grain and grain-wall, from the contact history of the last force evaluation.
template <class Grains>
double contact_energy(const Grains& g) {
  const auto& h = g.history();
  const auto& law = g.law();
  double e = 0;
  auto add = [&](const auto& st, bool wall) {
    if (!(st.overlap > 0)) return;
    const double kn = double(law.normal_stiffness(wall)), kt = double(law.tangential_stiffness(wall));
    e += 0.5 * kn * double(st.overlap) * double(st.overlap) + 0.5 * double(st.spring.squaredNorm()) / kt;
  };
  for (const auto& st : h.pairs) add(st, false);
  for (const auto& st : h.walls) add(st, true);
  return e;
}

}  // namespace stability
