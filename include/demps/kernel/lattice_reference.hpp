#pragma once
// Reference quantities of a kernel on the full-support square (2D) or cubic (3D) lattice of spacing l0:
// n0 = sum_{j != 0} w(|x_j|) (Koshizuka & Oka 1996) and the Laplacian parameter
// lambda = sum r^2 w / sum w (Koshizuka & Oka 1996, eq. 12), both over lattice points with |x_j| < re.
// MPS takes these from the initial (undisturbed) arrangement, so they are lattice sums, not integrals.
#include "demps/core/errors.hpp"
#include "demps/kernel/kernel_concept.hpp"

#include <algorithm>
#include <cmath>

namespace demps::kernel {

template <Scalar T>
struct LatticeReference {
  T n0;          ///< reference number density
  T lambda;      ///< sum r^2 w / sum w (units of length^2)
  T sum_r2_w;    ///< sum r^2 w, used by some Laplacian normalisations
  int neighbors; ///< lattice points inside the support, excluding the centre
  /// sum r^2 (w'' + (D-1) w'/r): the lattice moment of the kernel's radial Laplacian. An operator
  /// sum L(r) (phi_j - phi_i) with L = 2D (w'' + (D-1) w'/r) / sum_lap_r2 is exact for quadratic phi on the
  /// lattice (as lambda makes the standard Laplacian exact).
  T sum_lap_r2;
  /// sum (-w') r: the lattice moment of the kernel slope. (D / sum_mdw_r) sum (w'/r) r_ij . u_ij is
  /// minus the divergence of u, exact for linear u on the lattice.
  T sum_mdw_r;
  /// sum r^2 max(0, w'' + (D-1) w'/r): the same moment with the negative lobe of the radial Laplacian
  /// removed (mps::HigherOrderLaplacian keeps the PPE matrix an M-matrix that way).
  T sum_lap_pos_r2;
};

template <Kernel K>
LatticeReference<typename K::scalar> lattice_reference(const K& k, typename K::scalar l0) {
  using T = typename K::scalar;
  constexpr int D = K::dim;
  check::positive("lattice spacing l0", l0);
  const T re = k.radius();
  const int m = static_cast<int>(std::ceil(re / l0)) + 1;
  // Sum in long double then round once: the reference must not depend on summation order.
  long double n0 = 0, r2w = 0, lap_r2 = 0, mdw_r = 0, lap_pos_r2 = 0;
  int count = 0;
  const int kmin = D == 3 ? -m : 0, kmax = D == 3 ? m : 0;
  for (int a = -m; a <= m; ++a)
    for (int b = -m; b <= m; ++b)
      for (int c = kmin; c <= kmax; ++c) {
        if (a == 0 && b == 0 && c == 0) continue;
        const T r = l0 * std::sqrt(T(a * a + b * b + c * c));
        if (!(r < re)) continue;
        const T w = k.w(r);
        n0 += w;
        r2w += static_cast<long double>(r) * r * w;
        const T lap = kernel::radial_laplacian(k, r);
        lap_r2 += static_cast<long double>(r) * r * lap;
        lap_pos_r2 += static_cast<long double>(r) * r * std::max(lap, T(0));
        mdw_r += -static_cast<long double>(k.dw(r)) * r;
        ++count;
      }
  return {static_cast<T>(n0), static_cast<T>(r2w / n0), static_cast<T>(r2w), count, static_cast<T>(lap_r2),
          static_cast<T>(mdw_r), static_cast<T>(lap_pos_r2)};
}

}  // namespace demps::kernel
