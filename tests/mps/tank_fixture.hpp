#pragma once
// Test helper (not a test): a fluid at rest in a tank, its bottom-centre wall pressure, and a stirred start.
#include <demps/mps/probe.hpp>
#include <demps/mps/variants.hpp>
#include <demps/scene/tank.hpp>

#include <cmath>

namespace demps::test {

template <class Fluid>
struct Tank {
  using T = typename Fluid::scalar;
  static constexpr int D = Fluid::dim;
  Fluid fluid;
  std::int64_t probe_id = -1;  ///< the wall particle under the middle of the tank
  T rho_g_h;

  static typename Fluid::Params params(T l0, T g) {
    typename Fluid::Params p;
    p.l0 = l0;
    p.re_over_l0 = T(mps::default_re_over_l0<Fluid>);
    p.gravity = Vec<D, T>::Zero();
    p.gravity[D - 1] = -g;
    p.dt_max = g > T(0) ? T(0.2) * l0 / std::sqrt(T(2) * g * T(1)) : T(1e-3);
    return p;
  }
  static scene::TankSpec<D, T> spec(T width, T water, T l0, T re) {
    scene::TankSpec<D, T> s;
    s.lo.setZero();
    s.hi = Vec<D, T>::Constant(width);
    s.hi[D - 1] = T(1.5) * water;
    s.l0 = l0;
    s.re = re;
    s.headroom = water;
    return s;
  }

  /// The default parameters, as params() gives them.
  struct Defaults {
    void operator()(typename Fluid::Params&) const {}
  };
  /// tweak(p) may change the parameters params() gives before the fluid is made (e.g. sort_every).
  template <class Tweak = Defaults>
  Tank(T width, T water, T l0, T g = T(9.81), const Tweak& tweak = {})
      : fluid(spec(width, water, l0, l0 * T(mps::default_re_over_l0<Fluid>)).domain(), tweaked(params(l0, g), tweak)) {
    auto s = spec(width, water, l0, l0 * T(mps::default_re_over_l0<Fluid>));
    scene::build_tank_walls(s, [&](const Vec<D, T>& x, mps::ParticleKind k) { fluid.add(x, k); });
    Vec<D, T> top = s.hi;
    top[D - 1] = water;
    scene::build_fluid_block(s.lo, top, l0, [&](const Vec<D, T>& x) { fluid.add(x, mps::ParticleKind::Fluid); });
    // Probe: the wall particle closest to the bottom centre.
    Vec<D, T> c = Vec<D, T>::Constant(width / 2);
    c[D - 1] = -l0 / 2;
    probe_id = mps::nearest_wall_id(fluid, c);
    rho_g_h = fluid.params().density * g * T(scene::cells_in(water, l0)) * l0;
  }

  template <class Tweak>
  static typename Fluid::Params tweaked(typename Fluid::Params p, const Tweak& tweak) {
    tweak(p);
    return p;
  }

  T probe_pressure() const {
    const auto& id = fluid.particles().template get<demps::field::Id>();
    const auto& p = fluid.particles().template get<demps::field::Pressure>();
    for (std::size_t i = 0; i < id.size(); ++i)
      if (id[i] == probe_id) return p[i];
    return std::numeric_limits<T>::quiet_NaN();
  }
};

/// A sloshing, swirling start in a 3D tank: fluid particle i gets u = (a_x sin(31 z), a_y cos(17 x),
/// a_z sin(23 y)), so particles cross the skin (list rebuilds) and cells, and join and leave the surface.
template <class Tank>
void stir(Tank& tank, const Vec<3, double>& amplitude) {
  auto& fs = tank.fluid.particles();
  const auto& x = fs.template get<field::Position>();
  auto& u = fs.template get<field::Velocity>();
  const auto& kind = fs.template get<mps::field::Kind>();
  for (std::size_t i = 0; i < x.size(); ++i)
    if (kind[i] == std::uint8_t(mps::ParticleKind::Fluid))
      u[i] = Vec<3, double>(amplitude[0] * std::sin(31 * x[i][2]), amplitude[1] * std::cos(17 * x[i][0]),
                            amplitude[2] * std::sin(23 * x[i][1]));
}

}  // namespace demps::test
