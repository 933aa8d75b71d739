#pragma once
// Free-surface detection: a particle (fluid or wall) is on the surface, and gets the Dirichlet condition
// p = 0, when its number density is low, n_i < beta n0 (Koshizuka & Oka 1996), or when its neighbours sit
// on one side, |sum_j w_ij r_ij / |r_ij|| / n0 > gamma (a neighbour-distribution criterion in the spirit of
// Khayyer, Gotoh & Shao 2009; it catches splash and surface particles whose n is still close to n0).
// The asymmetry test applies only to particles with n_i < asymmetry_below n0: a particle whose support is
// as full as a lattice particle's below the second row is inside the liquid whatever the arrangement of its
// neighbours. Without this limit, a sheared, disordered interior (the inclined channel of the sheetflow
// case) has neighbour asymmetries above gamma, interior particles get p = 0, and the liquid collapses
// (tests/mps/free_surface.test.cpp; docs/theory/mps.md, "Free surface").
// Dummy particles are never on the surface: they carry no pressure.
#include "demps/core/errors.hpp"
#include "demps/kernel/kernel_concept.hpp"
#include "demps/mps/pair_view.hpp"

#include <cmath>
#include <cstdint>
#include <span>

namespace demps::mps {

/// beta = 0 or gamma = 0 means "from the lattice" (auto_surface_thresholds). The classic fixed beta = 0.97
/// (Koshizuka & Oka, re = 2.1 l0) sits right at the second row's n/n0 = 0.969 for the Wendland kernel at
/// re = 3.1 l0, so that row flickers in and out of the Dirichlet set and the pressure with it.
template <Scalar T>
struct FreeSurfaceParams {
  T beta = T(0);   ///< number-density threshold in (0, 1), or 0 = auto
  T gamma = T(0);  ///< neighbour-asymmetry threshold > 0, or 0 = auto; large values disable the criterion
  /// The asymmetry test runs only where n < asymmetry_below n0; 0 = auto (halfway between the second row's
  /// n/n0 and 1 on the lattice).
  T asymmetry_below = T(0);
  void validate() const {
    check::in_right_open("surface beta", beta, T(0), T(1));
    check::non_negative("surface gamma", gamma);
    check::in_closed("surface asymmetry_below", asymmetry_below, T(0), T(2));
  }
};

/// Thresholds halfway between the top row and the second row of a flat lattice surface: beta from their
/// n/n0, gamma from their asymmetry |sum w r^_ij| / n0 (top row: 0.66-0.78 and 0.19-0.29; second row
/// 0.92-1.0 and 0-0.07 for Wendland and Koshizuka-Oka at re = 2.1-3.1 l0).
template <kernel::Kernel K>
FreeSurfaceParams<typename K::scalar> auto_surface_thresholds(const K& k, typename K::scalar l0) {
  using T = typename K::scalar;
  constexpr int D = K::dim;
  const int m = static_cast<int>(std::ceil(k.radius() / l0)) + 1;
  double n0 = 0, n[2] = {0, 0}, a[2] = {0, 0};
  const int kmin = D == 3 ? -m : 0, kmax = D == 3 ? m : 0;
  for (int x = -m; x <= m; ++x)
    for (int y = -m; y <= m; ++y)  // y: the vertical lattice axis of this sum (its orientation does not matter)
      for (int z = kmin; z <= kmax; ++z) {
        if (x == 0 && y == 0 && z == 0) continue;
        const double r = double(l0) * std::sqrt(double(x * x + y * y + z * z));
        if (!(r < double(k.radius()))) continue;
        const double w = double(k.w(T(r)));
        n0 += w;
        for (int depth = 0; depth < 2; ++depth)
          if (y <= depth) {  // only the rows at or below the surface exist
            n[depth] += w;
            a[depth] += w * double(y) * double(l0) / r;
          }
      }
  FreeSurfaceParams<T> p;
  p.beta = T(0.5 * (n[0] + n[1]) / n0);
  p.gamma = T(0.5 * (std::abs(a[0]) + std::abs(a[1])) / n0);
  p.asymmetry_below = T(0.5 * (n[1] / n0 + 1.0));
  return p;
}

/// Marks surface[i] = 1 for surface particles; n holds the number density at the same positions.
template <kernel::Kernel K, int D = K::dim, Scalar T = typename K::scalar>
void detect_free_surface(const K& k, const PairView<D, T>& v, std::span<const T> n, T n0,
                         const FreeSurfaceParams<T>& p, std::span<std::uint8_t> surface) {
  const auto N = static_cast<std::ptrdiff_t>(v.size());
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
  for (std::ptrdiff_t ii = 0; ii < N; ++ii) {
    const auto i = std::size_t(ii);
    if (v.kind_of(i) == ParticleKind::Dummy) {
      surface[i] = 0;
      continue;
    }
    bool s = n[i] < p.beta * n0;
    if (!s && n[i] < p.asymmetry_below * n0) {
      Vec<D, T> a = Vec<D, T>::Zero();
      v.for_each_neighbor(i, k.radius(), [&](std::size_t, const Vec<D, T>& d, T r) { a += k.w(r) / r * d; });
      s = a.norm() > p.gamma * n0;
    }
    surface[i] = s ? 1 : 0;
  }
}

}  // namespace demps::mps
