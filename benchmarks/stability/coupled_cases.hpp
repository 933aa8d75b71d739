#pragma once
// Coupled DEM-MPS cases, 3D by default (--dim 2 for the 2D variants), the paper's fluid (Wendland + HL + HS +
// ECS + GC + DS) and the volume-fraction coupling with its default drag exchange: one grain released in still
// water at a density ratio s (and a fluid time-step factor), and heavy grains dropped from the air through the
// free surface onto a fixed bed. Grains: d = 3.5 mm (2D: discs per metre of thickness), e = 0.5, mu = 0.4,
// free rotation, linear spring-dashpot (k from --k), the automatic DEM step t_c / 50.
#include "energy.hpp"
#include "fluid_cases.hpp"
#include "options.hpp"

#include <demps/coupling.hpp>
#include <demps/dem.hpp>
#include <demps/solver.hpp>

#include <cstdlib>

namespace stability {

constexpr double grain_d = 0.0035, rho_l = 1000;

template <int D>
struct CoupledScene {
  using Fluid = demps::mps::EnhancedFluid<D, double>;
  using Grains = demps::dem::Grains<D, double, demps::dem::LinearSpringDashpot<demps::dem::ConstantFriction>,
                                    demps::dem::FreeRotation, demps::dem::FluidForcing>;
  using Solver = demps::Coupled<Fluid, Grains, demps::coupling::VolumeFraction>;
  using V = demps::Vec<D, double>;

  demps::scene::TankSpec<D, double> tank;
  Solver solver;
  double H;

  static typename Grains::Parameters grain_params() {
    typename Grains::Parameters p;
    p.gravity = -gravity * V::Unit(D - 1);
    return p;
  }
  static typename Grains::LawParameters law(double k) {
    typename Grains::LawParameters p;
    p.stiffness = k;
    p.restitution = 0.5;
    p.friction.mu = 0.4;
    return p;
  }
  static V tank_size(const V& water) {
    V s = water;
    s[D - 1] *= 1.5;
    return s;
  }

  /// Water fills [0, water]; the tank walls rise to 1.5 x its depth, headroom 0.5 x depth above; grain planes
  /// on the floor and every side wall.
  CoupledScene(const V& water, const typename Fluid::Params& fp, double k)
      : tank(tank_spec<Fluid>(tank_size(water), 0.5 * water[D - 1], fp)),
        solver(tank.domain(), fp, grain_params(), law(k)),
        H(water[D - 1]) {
    demps::scene::build_tank_walls(tank, [&](const V& x, demps::mps::ParticleKind kd) { solver.fluid().add(x, kd); });
    demps::scene::build_fluid_block(V::Zero().eval(), water, fp.l0,
                                    [&](const V& x) { solver.fluid().add(x, demps::mps::ParticleKind::Fluid); });
    for (int a = 0; a < D; ++a) {
      solver.grains().add_plane(demps::dem::Plane<D, double>(V::Zero(), V::Unit(a)));
      if (a + 1 < D) solver.grains().add_plane(demps::dem::Plane<D, double>(tank.hi, -V::Unit(a)));
    }
  }

  /// The water surface: the top of the initial fluid block.
  double surface() const { return H; }
  std::array<double, 3> energy() const {
    const auto f = fluid_energy(solver.fluid());
    const auto& g = solver.grains();
    const double kg = g.size() ? double(g.kinetic_energy()) : 0.0;
    const double eg = g.size() ? kg + grain_potential(g, gravity, rho_l, surface()) + contact_energy(g) : 0.0;
    return {f.kinetic, kg, f.kinetic + f.potential + eg};
  }
  void check(double t) const {
    require_finite_fluid(solver.fluid(), t);
    if (solver.grains().size()) require_finite_grains(solver.grains(), t);
  }
  /// The reference-energy floor of the coupled cases: 1e-3 x M_water g H.
  double e_floor() const {
    const double m = rho_l * std::pow(double(solver.fluid().params().l0), D);
    return 1e-3 * double(solver.fluid().count(demps::mps::ParticleKind::Fluid)) * m * gravity * H;
  }
  /// Potential energy of one grain of specific density s at height z (the definition of grain_potential).
  double grain_pe(double s, double z) const {
    const double v = Grains::volume(grain_d / 2), m = s * rho_l * v;
    return m * gravity * z - rho_l * v * gravity * std::min(z, surface());
  }

  /// Runs to end with the energy record; tracks the largest fluid force on a free grain relative to its
  /// weight and the largest grain speed (recorded also when the run stops). STABILITY_TRACE=1 prints every grain after every step (and at the failing step) to stderr.
  void run(double end, double dt_max_auto, EnergyRecord& rec, Result& r) {
    solver.fluid().initialize();
    r.metric("fluid_particles", double(solver.fluid().count(demps::mps::ParticleKind::Fluid)));
    const bool trace = std::getenv("STABILITY_TRACE") != nullptr;
    double force_max = 0, speed_max = 0;
    const auto& gs = solver.grains().storage();
    auto print = [&](const char* when) {
      for (std::size_t i = 0; i < gs.size(); ++i) {
        if (gs.template get<demps::dem::field::Fixed>()[i]) continue;
        const double w = double(gs.template get<demps::dem::field::Mass>()[i]) * gravity;
        fmt::print(stderr, "{} t {:.5f} grain {} z {:.5f} w {:+.4f} fluid force / weight (vertical) {:+.3f} substeps {}\n",
                   when, double(solver.time()), gs.template get<demps::field::Id>()[i],
                   gs.template get<demps::dem::field::Position>()[i][D - 1],
                   gs.template get<demps::dem::field::Velocity>()[i][D - 1],
                   gs.template get<demps::dem::field::ExternalForce>()[i][D - 1] / w, solver.last_substeps());
      }
    };
    auto record = [&] {
      r.metric("fluid_force_max_over_weight", force_max).metric("grain_speed_max", speed_max);
    };
    try {
      run_fluid_loop(
          solver.fluid(), end, dt_max_auto,
          [&] {
            double dt = 0;
            try {
              dt = double(solver.step());
            } catch (...) {
              if (trace) print("failing step:");
              throw;
            }
            for (std::size_t i = 0; i < gs.size(); ++i) {
              if (gs.template get<demps::dem::field::Fixed>()[i]) continue;
              const double w = double(gs.template get<demps::dem::field::Mass>()[i]) * gravity;
              force_max = std::max(force_max, double(gs.template get<demps::dem::field::ExternalForce>()[i].norm()) / w);
              speed_max = std::max(speed_max, double(gs.template get<demps::dem::field::Velocity>()[i].norm()));
            }
            if (trace) print("after step:");
            return dt;
          },
          [&] { return energy(); }, [&](double t) { check(t); }, rec, r);
    } catch (...) {
      record();
      throw;
    }
    record();
    r.metric("dem_dt", double(solver.grains().dt())).metric("dem_steps", double(solver.grains().steps()));
  }
};

/// One grain of specific density s in still water, released 4 d below the surface (s > 1), at mid depth
/// (s = 1) or 4 d above the floor (s < 1); no_grain: the same tank and time-step settings without it. 3D: tank 10 d x 10 d, 20 d of water, l0 = d, 0.6 s (the settling
/// example's tank, shallower). 2D: 0.06 m wide, 0.1 m of water, l0 = d / 2, 1 s.
template <int D>
void density(const Options& o, Result& r, EnergyRecord& rec) {
  using Scene = CoupledScene<D>;
  using V = typename Scene::V;
  const double l0 = o.l0 > 0 ? o.l0 : (D == 3 ? grain_d : grain_d / 2);
  const double end = o.end_time > 0 ? o.end_time : (D == 3 ? 0.6 : 1.0);
  V water = V::Constant(D == 3 ? 10 * grain_d : 0.06);
  water[D - 1] = D == 3 ? 20 * grain_d : 0.1;
  const double H = water[D - 1];
  const double w_ref = demps::coupling::FergusonChurch<double>{}(grain_d, o.s, 1e-6, gravity);
  const double dt_max_auto = 0.2 * l0 / std::max(std::abs(w_ref), 0.05);  // examples/settling's default
  r.metric("s", o.s).metric("l0", l0).metric("dt_factor", o.dt_factor).metric("dt_max_auto", dt_max_auto);
  r.metric("k", o.k).metric("w_ferguson_church", w_ref);
  const auto fp = fluid_params<typename Scene::Fluid>(l0, dt_max_auto, o.dt_factor);
  r.metric("courant", fp.courant);
  Scene c(water, fp, o.k);
  const double z0 = o.s > 1 ? H - 4 * grain_d : (o.s < 1 ? 4 * grain_d : H / 2);
  V x0 = 0.5 * water;
  x0[D - 1] = z0;
  if (!o.no_grain) c.solver.grains().add(x0, grain_d / 2, o.s * rho_l);
  const double z_rest = o.s > 1 ? grain_d / 2 : (o.s < 1 ? H : z0);
  const double e_avail = o.no_grain ? 0.0 : c.grain_pe(o.s, z0) - c.grain_pe(o.s, z_rest);
  r.metric("grains", o.no_grain ? 0 : 1);
  r.metric("e_avail", e_avail).metric("e_floor", c.e_floor()).metric("e_ref", e_avail + c.e_floor());
  c.run(end, dt_max_auto, rec, r);
  if (o.no_grain) return;
  const auto& gs = c.solver.grains().storage();
  const auto& v = gs.template get<demps::dem::field::Velocity>();
  const auto& x = gs.template get<demps::dem::field::Position>();
  r.metric("grain_z_end", x[0][D - 1]).metric("grain_speed_end", v[0].norm());
  r.metric("grain_displacement_end_d", (x[0] - x0).norm() / grain_d);
}

inline void case_density(const Options& o, Result& r, EnergyRecord& rec) {
  if (o.dim == 2) density<2>(o, r, rec);
  else density<3>(o, r, rec);
}

/// Eight grains (s = 2.65 and 7.8 alternating) released at rest 1.5-2.9 cm above the water fall through the
/// free surface onto a fixed bed of grains on the floor. 3D: water 16 d x 8 d x 12 d, l0 = d, bed 16 x 8;
/// 2D: 0.08 m wide, 6 cm deep, l0 = d / 2, bed of 22. 0.5 s.
template <int D>
void drop(const Options& o, Result& r, EnergyRecord& rec) {
  using Scene = CoupledScene<D>;
  using V = typename Scene::V;
  const double l0 = o.l0 > 0 ? o.l0 : (D == 3 ? grain_d : grain_d / 2), end = o.end_time > 0 ? o.end_time : 0.5;
  V water;
  if constexpr (D == 3) water = V(16 * grain_d, 8 * grain_d, 12 * grain_d);
  else water = V(0.08, 0.06);
  const double H = water[D - 1];
  const double dt_max_auto = 0.2 * l0 / 0.5;  // speed scale: entry at sqrt(2 g 0.015..0.029) = 0.54-0.75 m/s
  const auto fp = fluid_params<typename Scene::Fluid>(l0, dt_max_auto, o.dt_factor);
  r.metric("l0", l0).metric("k", o.k).metric("dt_max_auto", dt_max_auto);
  Scene c(water, fp, o.k);
  const double rg = grain_d / 2;
  const int nx = int(std::floor(water[0] / grain_d + 1e-9)), ny = D == 3 ? int(std::floor(water[1] / grain_d + 1e-9)) : 1;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      V x = V::Constant(rg);
      x[0] = rg + grain_d * i;
      if constexpr (D == 3) x[1] = rg + grain_d * j;
      c.solver.grains().add(x, rg, 2650.0, V::Zero(), true);
    }
  double e_avail = 0;
  for (int k = 0; k < 8; ++k) {
    const double s = k % 2 ? 7.8 : 2.65, z = H + 0.015 + 0.002 * k;
    V x = 0.5 * water;
    x[0] = (k + 0.5) / 8 * water[0];
    if constexpr (D == 3) x[1] = (k % 2 ? 0.35 : 0.65) * water[1];
    x[D - 1] = z;
    c.solver.grains().add(x, rg, s * rho_l);
    e_avail += c.grain_pe(s, z) - c.grain_pe(s, 3 * rg);  // to rest on the bed, about 3 r above the floor
  }
  r.metric("grains_dropped", 8).metric("bed_grains", double(nx * ny));
  r.metric("e_avail", e_avail).metric("e_floor", c.e_floor()).metric("e_ref", e_avail + c.e_floor());
  c.run(end, dt_max_auto, rec, r);
  const auto& gs = c.solver.grains().storage();
  double zmax = 0, vmax = 0;
  for (std::size_t i = 0; i < gs.size(); ++i)
    if (!gs.template get<demps::dem::field::Fixed>()[i]) {
      zmax = std::max(zmax, double(gs.template get<demps::dem::field::Position>()[i][D - 1]));
      vmax = std::max(vmax, double(gs.template get<demps::dem::field::Velocity>()[i].norm()));
    }
  r.metric("dropped_z_max_end", zmax).metric("dropped_speed_max_end", vmax);
}

inline void case_drop(const Options& o, Result& r, EnergyRecord& rec) {
  if (o.dim == 2) drop<2>(o, r, rec);
  else drop<3>(o, r, rec);
}

}  // namespace stability
