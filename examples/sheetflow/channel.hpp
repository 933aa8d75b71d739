#pragma once
// The sheetflow channel of the paper (Fig. 1): x streamwise and periodic, y spanwise between two side walls,
// z normal to the bed. Gravity is tilted by the slope: g (sin theta, 0, -cos theta). A fixed rough layer of
// grains lies on the floor, a bed of free grains is poured on it and settled (DEM only), and water fills
// the channel from the floor to the free surface (the fluid particles overlap the grains: they carry the
// mixture of eqs. 3-5).
#include <demps/dem.hpp>
#include <demps/scene/tank.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

namespace sheetflow {

using demps::Vec;
using V = Vec<3, double>;

struct ChannelSize {
  double d = 0.0035;      ///< grain diameter [m]
  double length = 0, width = 0;  ///< streamwise and spanwise size [m]
  double bed = 0;         ///< target depth of the settled bed above the floor [m]
  double water = 0;       ///< water depth above the bed top [m]
};

struct Bed {
  std::vector<V> x;                 ///< grain centres (the rough layer first)
  std::vector<std::uint8_t> fixed;  ///< 1 for the rough layer
  double top = 0;                   ///< bed surface height [m] (where the bed's packing falls off)
  double packing = 0;               ///< packing fraction of the settled bed's interior
  double settle_seconds = 0;        ///< wall time of the pour
};

/// The rough floor: one layer of fixed grains on a square lattice of spacing d with a random vertical jitter
/// of up to d/4 (no two touch the side walls).
inline std::vector<V> rough_layer(const ChannelSize& c, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> jitter(0.0, 0.25 * c.d);
  std::vector<V> x;
  const int nx = std::max(1, int(std::floor(c.length / c.d))), ny = std::max(1, int(std::floor(c.width / c.d)));
  const double hx = c.length / nx, hy = c.width / ny;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) x.emplace_back((i + 0.5) * hx, (j + 0.5) * hy, 0.5 * c.d - jitter(rng));
  return x;
}

/// Pours the free grains above the rough layer and lets them settle under the submerged weight with gravity
/// normal to the floor (the channel is tilted only afterwards), DEM only.
/// lattice: start from a jittered simple cubic packing (spacing 1.02 d) instead of a dilute random pour:
/// it settles in a few thousand steps (for throughput runs at large scale), at the price of some order.
/// pour_friction: the grains' friction coefficient during the pour (a lower one packs denser; the run then
/// uses the law's own friction).
template <class LawParams>
Bed pour_bed(const ChannelSize& c, double rho_s, double rho_l, const LawParams& law, std::uint64_t seed,
             double settle_time, bool lattice, double pour_friction) {
  using G = demps::dem::Grains<3, double, demps::dem::LinearSpringDashpot<demps::dem::ConstantFriction>,
                               demps::dem::LockedRotation>;
  std::mt19937_64 rng(seed);
  const double r = c.d / 2, vg = G::volume(r);
  const double target_packing = 0.6;
  const auto n = std::size_t(std::llround(target_packing * c.length * c.width * (c.bed - c.d) / vg));
  const double loose = 0.3, h_pour = n * vg / (loose * c.length * c.width);
  const double top = c.d + h_pour + c.d;
  demps::Box<3, double> box(V(0, 0, -c.d), V(c.length, c.width, top + 2 * c.d), {true, false, false});
  demps::dem::GrainsParameters<3, double> p;
  p.gravity = V(0, 0, -9.81 * (rho_s - rho_l) / rho_s);  // submerged weight
  typename G::LawParameters lp;
  lp.stiffness = law.stiffness;
  lp.restitution = law.restitution;
  lp.friction.mu = pour_friction;
  G g(box, p, lp);
  g.add_plane(demps::dem::Plane<3, double>(V::Zero(), V::UnitZ()));
  g.add_plane(demps::dem::Plane<3, double>(V::Zero(), V::UnitY()));
  g.add_plane(demps::dem::Plane<3, double>(V(0, c.width, 0), -V::UnitY()));
  Bed bed;
  for (const V& x : rough_layer(c, rng)) g.add(x, r, rho_s, V::Zero(), true);
  const auto pts =
      lattice ? demps::dem::jittered_lattice<3, double>(V(0, 0, c.d), V(c.length, c.width, top), r, 1.02 * c.d, n, seed + 1)
              : demps::dem::random_insertion<3, double>(g.box(), V(0, r * 1.01, c.d + r),
                                                        V(c.length, c.width - r * 1.01, top - r), r, n, seed + 1);
  for (const V& x : pts) g.add(x, r, rho_s);
  demps::Stopwatch sw;
  g.setup();
  while (g.time() < settle_time) g.step();
  bed.settle_seconds = sw.seconds();
  const auto& x = g.storage().template get<demps::dem::field::Position>();
  const auto& fx = g.storage().template get<demps::dem::field::Fixed>();
  const auto& id = g.storage().template get<demps::dem::field::Id>();
  bed.x.resize(x.size());
  bed.fixed.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {  // back in id order: the rough layer first
    bed.x[std::size_t(id[i])] = g.box().wrap(x[i]);
    bed.fixed[std::size_t(id[i])] = fx[i];
  }
  std::vector<double> z;
  for (const V& xi : bed.x) z.push_back(xi[2]);
  std::sort(z.begin(), z.end());
  bed.top = z[std::size_t(0.98 * double(z.size() - 1))] + r;  // the top of the bed's surface layer
  bed.packing = demps::dem::packing_fraction(g, 2 * c.d, bed.top - 2 * c.d);
  return bed;
}

}  // namespace sheetflow
