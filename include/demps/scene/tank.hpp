#pragma once
// A rectangular tank: an interior [lo, hi] bounded on every non-periodic axis by one layer of wall
// particles (pressure solved) and the dummy particles that fill their kernel support, open at the top of
// the vertical axis (the last one). Periodic axes have no walls. The domain box adds the wall layers and a
// headroom above the tank for splashes.
//
// Which dummies: a wall particle reads the particles closer than re. The outermost rows that any step
// reads are the wall particles' (a fluid particle sits at least l0 further in), so a lattice point behind
// the walls is needed exactly when it lies within re of a wall particle. Behind a face that is m l0 with
// m l0 < re; at an edge or corner, the Euclidean distance to the nearest wall particle (tests/scene/tank).
#include "demps/core/box.hpp"
#include "demps/core/errors.hpp"
#include "demps/mps/particle_kind.hpp"
#include "demps/scene/lattice_fill.hpp"

#include <array>
#include <cmath>

namespace demps::scene {

template <int D, Scalar T>
struct TankSpec {
  Vec<D, T> lo = Vec<D, T>::Zero();  ///< interior lower corner (inner face of the walls)
  Vec<D, T> hi = Vec<D, T>::Ones();  ///< interior upper corner; hi[D-1] is the top of the side walls
  T l0 = T(0.01);
  T re = T(0.031);                   ///< kernel radius: sets the number of dummy layers
  std::array<bool, D> periodic{};    ///< periodic axes (the vertical axis must not be periodic)
  T headroom = T(0);                 ///< free space above the tank inside the domain box

  void validate() const {
    check::positive("l0", l0);
    check::positive("re", re);
    check::non_negative("headroom", headroom);
    if (periodic[D - 1]) throw InvalidParameter("periodic vertical axis", "true", "false (the tank has a bottom)");
    for (int a = 0; a < D; ++a)
      if (!(hi[a] - lo[a] >= l0))
        throw InvalidParameter(fmt::format("tank size along axis {}", a), fmt::format("{}", hi[a] - lo[a]),
                               fmt::format(">= l0 = {}", l0));
  }
  /// Wall + dummy layers: one wall layer and the dummy layers m = 1, 2, ... with m l0 < re behind it, which
  /// is ceil(re/l0) - 1 of them (2 at re = 2.1 l0 or 3 l0, 3 at re = 3.1 l0): a wall particle's full support.
  int layers() const { return static_cast<int>(std::ceil(re / l0 - T(1e-9))); }
  T thickness() const { return T(layers()) * l0; }

  Box<D, T> domain() const {
    Vec<D, T> blo = lo, bhi = hi;
    for (int a = 0; a < D; ++a)
      if (!periodic[a]) blo[a] -= thickness();
    for (int a = 0; a + 1 < D; ++a)
      if (!periodic[a]) bhi[a] += thickness();
    bhi[D - 1] += headroom;
    return Box<D, T>(blo, bhi, periodic);
  }
};

/// Calls add(x, kind) for every wall and dummy particle of the tank.
template <int D, Scalar T, class Add>
void build_tank_walls(const TankSpec<D, T>& s, Add&& add) {
  s.validate();
  const Box<D, T> box = s.domain();
  Vec<D, T> hi = box.hi();
  hi[D - 1] = s.hi[D - 1];  // walls stop at the top of the tank
  // A dummy is kept when its squared distance to the nearest wall particle, in l0^2, is below (re/l0)^2: per
  // axis it lies (k_a - 1) l0 beyond the wall layer, k_a its layer along that axis.
  const T reach2 = (s.re / s.l0) * (s.re / s.l0) - T(1e-9);
  for_each_lattice_point<D, T>(box.lo(), hi, s.l0, [&](const Vec<D, T>& x) {
    int layer = 0;  // how many cells outside the interior (max over non-periodic axes)
    T behind2 = 0;  // squared distance to the nearest wall particle, in l0^2
    for (int a = 0; a < D; ++a) {
      if (s.periodic[a]) continue;
      int k = 0;
      if (x[a] < s.lo[a]) k = 1 + static_cast<int>(std::floor((s.lo[a] - x[a]) / s.l0));
      if (a + 1 < D && x[a] > s.hi[a]) k = 1 + static_cast<int>(std::floor((x[a] - s.hi[a]) / s.l0));
      layer = std::max(layer, k);
      if (k > 1) behind2 += T((k - 1) * (k - 1));
    }
    if (layer == 0) return;
    if (layer == 1)
      add(x, mps::ParticleKind::Wall);
    else if (behind2 < reach2)
      add(x, mps::ParticleKind::Dummy);
  });
}

/// Calls add(x) for every lattice point of the fluid block [lo, hi] (which should lie inside the tank).
template <int D, Scalar T, class Add>
void build_fluid_block(const Vec<D, T>& lo, const Vec<D, T>& hi, T l0, Add&& add) {
  for_each_lattice_point<D, T>(lo, hi, l0, add);
}

}  // namespace demps::scene
