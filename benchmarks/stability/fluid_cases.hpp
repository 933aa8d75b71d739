#pragma once
// Fluid-only cases (2D): the dam break of Martin & Moyce (column a x 2a in a tank 4a long, walls 6a high, as
// examples/dam_break) at a given resolution and time-step factor, and a still tank with two fluid particles
// almost (or exactly) on top of each other.
#include "energy.hpp"
#include "options.hpp"

#include <demps/mps/time_step.hpp>
#include <demps/mps/variants.hpp>
#include <demps/scene/tank.hpp>

#include <array>
#include <cmath>

namespace stability {

constexpr double gravity = 9.81;

/// The step the library would choose with its automatic settings (courant 0.2 = 1 - alpha_DS, the case's
/// default dt_max) in the present state: the reference of the time-step factor.
template <class Fluid>
double automatic_dt(const Fluid& f, double dt_max_auto) {
  const auto& u = f.particles().template get<demps::field::Velocity>();
  const auto& kind = f.particles().template get<demps::mps::field::Kind>();
  double umax = 0;
  for (std::size_t i = 0; i < u.size(); ++i)
    if (kind[i] == std::uint8_t(demps::mps::ParticleKind::Fluid)) umax = std::max(umax, double(u[i].norm()));
  const double nu = double(f.params().viscosity / f.params().density);
  const double courant = Fluid::Stabilization::active ? 1 - double(f.params().alpha_ds) : 0.2;
  return demps::mps::choose_time_step(demps::mps::TimeStepLimits<double>{courant, 0.125, dt_max_auto, 0.25},
                                      double(f.params().l0), umax, nu, double(f.params().gravity.norm()))
      .dt;
}

/// Fluid parameters of a gravity case (g along -z, the last axis); dt_factor scales the Courant number and the case's dt_max together
/// (so dt = factor x automatic wherever the Courant limit or dt_max binds).
template <class Fluid>
typename Fluid::Params fluid_params(double l0, double dt_max_auto, double dt_factor) {
  typename Fluid::Params p;
  p.l0 = l0;
  p.re_over_l0 = demps::mps::default_re_over_l0<Fluid>;
  p.gravity = -gravity * demps::Vec<Fluid::dim, double>::Unit(Fluid::dim - 1);
  p.dt_max = dt_factor * dt_max_auto;
  const double courant = Fluid::Stabilization::active ? 1 - double(p.alpha_ds) : 0.2;
  if (dt_factor != 1) p.courant = dt_factor * courant;  // > 1 is refused by the library: that is the result
  return p;
}

/// Runs step() to end_time; after each step: the driver's finiteness check, the energy sample, the ratio of
/// the step taken to the automatic one and which limit set it.
template <class Fluid, class Step, class Energy, class Check>
void run_fluid_loop(const Fluid& fluid, double end_time, double dt_max_auto, Step&& step, Energy&& energy,
                    Check&& check, EnergyRecord& rec, Result& r) {
  check(0.0);
  {
    const auto [kf, kg, e] = energy();
    rec.add(0, kf, kg, e);
  }
  double ratio_sum = 0, ratio_min = 1e300, ratio_max = 0, umax = 0;
  std::array<long, 4> limits{};
  long n = 0;
  auto record = [&] {  // also when the run stops: the numbers up to the failure
    r.metric("steps", double(n)).metric("t_end", double(fluid.time())).metric("u_max", umax);
    if (n > 0) {
      r.metric("dt_ratio_mean", ratio_sum / double(n)).metric("dt_ratio_min", ratio_min).metric("dt_ratio_max", ratio_max);
      r.metric("limit_user", double(limits[0]) / double(n)).metric("limit_courant", double(limits[1]) / double(n));
      r.metric("limit_viscous", double(limits[2]) / double(n)).metric("limit_force", double(limits[3]) / double(n));
      r.metric("dt_last", double(fluid.last_dt()));
    }
    r.metric("ppe_failures", double(fluid.ppe_stats().failures)).metric("ppe_iterations_max", fluid.ppe_stats().iterations_max);
    r.metric("ppe_iterations_last", double(fluid.last_ppe().iterations));
  };
  try {
    while (double(fluid.time()) < end_time * (1 - 1e-12)) {
      const double auto_dt = automatic_dt(fluid, dt_max_auto);
      const double dt = double(step());
      ++n;
      check(double(fluid.time()));
      const auto [kf, kg, e] = energy();
      rec.add(double(fluid.time()), kf, kg, e);
      const double ratio = dt / auto_dt;
      ratio_sum += ratio;
      ratio_min = std::min(ratio_min, ratio);
      ratio_max = std::max(ratio_max, ratio);
      ++limits[std::size_t(fluid.last_limit())];
      umax = std::max(umax, fluid_energy(fluid).umax);
    }
  } catch (...) {
    record();
    throw;
  }
  record();
}

template <class Fluid>
demps::scene::TankSpec<Fluid::dim, double> tank_spec(const demps::Vec<Fluid::dim, double>& size, double headroom,
                                                     const typename Fluid::Params& p) {
  demps::scene::TankSpec<Fluid::dim, double> t;
  t.hi = size;
  t.l0 = p.l0;
  t.re = p.l0 * p.re_over_l0;
  t.headroom = headroom;
  return t;
}

/// Martin & Moyce's dam break, a = 0.146 m (l0 default a / 20), to end_time (default 0.6 s).
inline void case_dam_break(const Options& o, Result& r, EnergyRecord& rec) {
  using Fluid = demps::mps::EnhancedFluid<2, double>;
  using V = demps::Vec<2, double>;
  const double a = 0.146, l0 = o.l0 > 0 ? o.l0 : a / 20, end = o.end_time > 0 ? o.end_time : 0.6;
  const double dt_max_auto = 0.2 * l0 / std::sqrt(2 * gravity * 2 * a);  // examples/dam_break's default
  r.metric("l0", l0).metric("dt_factor", o.dt_factor).metric("dt_max_auto", dt_max_auto);
  const auto p = fluid_params<Fluid>(l0, dt_max_auto, o.dt_factor);
  r.metric("courant", p.courant);
  const auto tank = tank_spec<Fluid>(V(4 * a, 6 * a), 6 * a, p);
  Fluid fluid(tank.domain(), p);
  demps::scene::build_tank_walls(tank, [&](const V& x, demps::mps::ParticleKind k) { fluid.add(x, k); });
  demps::scene::build_fluid_block(V::Zero().eval(), V(a, 2 * a), l0,
                                  [&](const V& x) { fluid.add(x, demps::mps::ParticleKind::Fluid); });
  fluid.initialize();
  const auto e0 = fluid_energy(fluid);
  // released potential energy: the column spread into a flat layer over the tank, h = area / 4a
  const double h = e0.mass / p.density / (4 * a);
  const double e_avail = e0.potential - e0.mass * gravity * h / 2;
  r.metric("fluid_particles", double(fluid.count(demps::mps::ParticleKind::Fluid)));
  r.metric("e_avail", e_avail).metric("e_ref", e_avail + 1e-3 * e0.mass * gravity * 2 * a);
  run_fluid_loop(
      fluid, end, dt_max_auto, [&] { return fluid.step(); },
      [&] {
        const auto e = fluid_energy(fluid);
        return std::array<double, 3>{e.kinetic, 0.0, e.kinetic + e.potential};
      },
      [&](double t) { require_finite_fluid(fluid, t); }, rec, r);
}

/// Water at rest in a tank 0.1 m wide and deep (l0 = 5 mm) with one more fluid particle at sep x l0 from the
/// particle nearest the middle (sep = 0: the same position); no_pair: the same tank without it (control).
template <class Fluid>
void fluid_pair(const Options& o, Result& r, EnergyRecord& rec) {
  using V = demps::Vec<2, double>;
  const double W = 0.1, H = 0.1, l0 = o.l0 > 0 ? o.l0 : 0.005, end = o.end_time > 0 ? o.end_time : 0.5;
  const double dt_max_auto = 0.2 * l0 / std::sqrt(gravity * H);
  const auto p = fluid_params<Fluid>(l0, dt_max_auto, 1);
  const auto tank = tank_spec<Fluid>(V(W, 1.5 * H), 0.5 * H, p);
  Fluid fluid(tank.domain(), p);
  demps::scene::build_tank_walls(tank, [&](const V& x, demps::mps::ParticleKind k) { fluid.add(x, k); });
  V nearest = V::Zero();
  double best = 1e300;
  std::int64_t id_a = -1, id_b = -1;  // the pair, by particle id
  demps::scene::build_fluid_block(V::Zero().eval(), V(W, H), l0, [&](const V& x) {
    const auto i = fluid.add(x, demps::mps::ParticleKind::Fluid);
    if ((x - V(W / 2, H / 2)).norm() < best) best = (x - V(W / 2, H / 2)).norm(), nearest = x, id_a = std::int64_t(i);
  });
  if (!o.no_pair) id_b = std::int64_t(fluid.add(V(nearest + o.sep * l0 * V(0.6, 0.8)), demps::mps::ParticleKind::Fluid));
  double sep_min = 1e300, sep_now = 0;
  auto pair_separation = [&] {  // |x_b - x_a| / l0
    if (id_b < 0) return;
    const auto& id = fluid.particles().template get<demps::field::Id>();
    const auto& x = fluid.particles().template get<demps::field::Position>();
    V xa = V::Zero(), xb = V::Zero();
    for (std::size_t i = 0; i < id.size(); ++i) {
      if (id[i] == id_a) xa = x[i];
      if (id[i] == id_b) xb = x[i];
    }
    sep_now = double((xb - xa).norm()) / l0;
    sep_min = std::min(sep_min, sep_now);
  };
  r.metric("sep_over_l0", o.no_pair ? -1 : o.sep).metric("l0", l0);
  r.note("variant", Fluid::variant());
  fluid.initialize();
  const auto e0 = fluid_energy(fluid);
  r.metric("e_avail", 0).metric("e_ref", 1e-3 * e0.mass * gravity * H);
  r.metric("fluid_particles", double(fluid.count(demps::mps::ParticleKind::Fluid)));
  pair_separation();  // at the start, so that a run stopping in its first step still reports it
  auto record_pair = [&] {
    if (id_b < 0) return;
    r.metric("pair_separation_end", sep_now).metric("pair_separation_min", sep_min);
  };
  try {
    run_fluid_loop(
        fluid, end, dt_max_auto,
        [&] {
          const auto dt = fluid.step();
          pair_separation();
          return dt;
        },
        [&] {
          const auto e = fluid_energy(fluid);
          return std::array<double, 3>{e.kinetic, 0.0, e.kinetic + e.potential};
        },
        [&](double t) { require_finite_fluid(fluid, t); }, rec, r);
  } catch (...) {
    record_pair();
    throw;
  }
  record_pair();
}

inline void case_fluid_pair(const Options& o, Result& r, EnergyRecord& rec) {
  if (o.variant == "standard") fluid_pair<demps::mps::StandardFluid<2, double>>(o, r, rec);
  else fluid_pair<demps::mps::EnhancedFluid<2, double>>(o, r, rec);
}

}  // namespace stability
