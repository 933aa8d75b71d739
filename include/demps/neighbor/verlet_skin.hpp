#pragma once
// When a Verlet list built with cutoff rc + skin must be rebuilt. It lists every pair closer than rc + skin
// at the build, so it still holds every pair closer than rc as long as no pair's separation has changed by
// more than the skin: |dx_i - dx_j| <= skin for all i, j, with dx the displacement since the build.
//
// The usual sufficient test is max |dx| <= skin / 2. A sharper one, still sufficient: for any common vector
// c, |dx_i - dx_j| <= |dx_i - c| + |dx_j - c|. With c the mean displacement of the moving particles and
// D_m = max over moving |dx - c|, D_f = max over fixed |dx| (zero for walls that never move), the pairs are
// covered when
//   moving-moving:  2 D_m <= skin
//   moving-fixed:   max over moving |dx| + D_f <= skin
//   fixed-fixed:    2 D_f <= skin.
// A uniform drift of the moving particles (the mean flow of a periodic channel) then costs no rebuild
// among them; against fixed walls the moving particles get the whole skin instead of half of it. The usual
// test is the case c = 0. Displacements are nearest images (periodic axes); one serial pass each for c and
// the maxima, in index order (deterministic).
#include "demps/core/box.hpp"

#include <algorithm>
#include <cstddef>
#include <span>

namespace demps::neighbor {

/// True when the list built at x_built may have missed a pair within the cutoff at x (file comment).
/// moving(i) says whether particle i moves; particles that do not are still checked (D_f).
template <int D, Scalar T, class Moving>
bool skin_exceeded(const Box<D, T>& box, std::span<const Vec<D, T>> x, std::span<const Vec<D, T>> x_built,
                   Moving&& moving, T skin) {
  if (x.size() != x_built.size()) return true;
  Vec<D, T> c = Vec<D, T>::Zero();
  std::size_t n_moving = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (moving(i)) {
      c += box.nearest_image(x[i] - x_built[i]);
      ++n_moving;
    }
  if (n_moving > 0) c /= T(n_moving);
  T dm2 = 0, dabs2 = 0, df2 = 0;  // squared D_m, max moving |dx|, D_f
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec<D, T> dx = box.nearest_image(x[i] - x_built[i]);
    if (moving(i)) {
      dm2 = std::max(dm2, (dx - c).squaredNorm());
      dabs2 = std::max(dabs2, dx.squaredNorm());
    } else {
      df2 = std::max(df2, dx.squaredNorm());
    }
  }
  using std::sqrt;
  const T dm = sqrt(dm2), df = sqrt(df2);
  if (T(2) * dm > skin || T(2) * df > skin) return true;
  return n_moving < x.size() && n_moving > 0 && sqrt(dabs2) + df > skin;
}

}  // namespace demps::neighbor
