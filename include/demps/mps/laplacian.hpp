#pragma once
// Laplacian schemes (policy role: Laplacian). Both are pair sums of the form
//   <lap phi>_i = sum_{j != i} L(r_ij) (phi_j - phi_i),
// so a scheme is one radial coefficient L(r); the PPE matrix and the viscous term are built from it and
// stay symmetric (L depends only on |r_ij|).
//
// Standard (Koshizuka & Oka 1996): L = 2 D w / (lambda n0), lambda = sum r^2 w / sum w on the lattice.
//   Exact for quadratic fields on the reference lattice by construction of lambda.
// Higher-order HL (Khayyer & Gotoh 2010; eq. 12 of the paper): L proportional to w'' + (D - 1) w'/r, the
//   radial Laplacian of the kernel. Khayyer & Gotoh divide by n0; on the lattice that overestimates the
//   Laplacian of a quadratic by sum_lap_r2 / (2 D n0) = 1.83 (2D) / 1.64 (3D) at re = 2.1 l0 with the
//   Wendland kernel and 1.27 / 1.11 at 3.1 l0, so demps normalises like the standard scheme does with
//   lambda: L = 2D (w'' + (D - 1) w'/r) / sum_lap_r2 (kernel/lattice_reference.hpp). The printed eq. (12) has "- (D_s - 1)/r w'" next to a separate
//   (dp_ij/dr) w' term; read with dp_ij/dr = p_ij / r that is L = (w'' - (D - 2) w'/r)/n0, which in the
//   continuum limit overestimates the Laplacian of a quadratic by (2D - 1)/2 (1.5x in 2D, 2.5x in 3D).
//   The consistent form above is what docs/theory/mps.md derives and tests/mps/laplacian.test.cpp checks.
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"
#include "demps/kernel/kernel_concept.hpp"
#include "demps/kernel/lattice_reference.hpp"

#include <algorithm>
#include <concepts>

namespace demps::mps {

/// A Laplacian scheme for dimension D, scalar T: constructible from the lattice reference, with a pair
/// coefficient for any kernel of the same D and T.
template <class L, class K>
concept LaplacianScheme = kernel::Kernel<K> && std::constructible_from<L, const kernel::LatticeReference<typename K::scalar>&> &&
  requires(const L l, const K k, typename K::scalar r) {
    { l.coefficient(k, r) } -> std::same_as<typename K::scalar>;
    { L::name } -> std::convertible_to<const char*>;
  };

template <int D, Scalar T>
  requires SpatialDimension<D>
class StandardLaplacian {
public:
  static constexpr const char* name = "standard";
  explicit StandardLaplacian(const kernel::LatticeReference<T>& ref) : scale_(T(2 * D) / (ref.lambda * ref.n0)) {}
  template <kernel::Kernel K>
  T coefficient(const K& k, T r) const noexcept {
    return scale_ * k.w(r);
  }

private:
  T scale_;
};

/// HL as derived (consistent, lattice-normalised), negative lobe included. With the Wendland kernel the
/// radial Laplacian w'' + (D-1) w'/r is negative for q = r/re < D/(D+3) (0.4 in 2D, 0.5 in 3D): at
/// re = 3.1 l0 the nearest neighbours get negative coefficients, the PPE matrix loses its M-matrix property
/// and in 3D becomes indefinite (CG diverges; tests/mps/laplacian.test.cpp shows it). Kept for study and
/// for kernels/radii where the coefficients stay positive.
template <int D, Scalar T>
  requires SpatialDimension<D>
class RawHigherOrderLaplacian {
public:
  static constexpr const char* name = "HLraw";
  explicit RawHigherOrderLaplacian(const kernel::LatticeReference<T>& ref) : scale_(T(2 * D) / ref.sum_lap_r2) {
    if (!(ref.sum_lap_r2 > T(0)))  // Koshizuka-Oka in 3D: w'' + 2 w'/r = 0 identically
      throw InvalidParameter("kernel for HL", "a kernel whose radial Laplacian vanishes",
                             "a kernel with sum r^2 lap w > 0 (e.g. Wendland)");
  }
  template <kernel::Kernel K>
  T coefficient(const K& k, T r) const noexcept {
    return kernel::radial_laplacian(k, r) * scale_;  // eq. (12), consistent and lattice-normalised
  }

private:
  T scale_;
};

/// HL used by the enhanced variant: the radial Laplacian of the kernel with its negative lobe removed,
/// L = 2D max(0, w'' + (D-1) w'/r) / sum r^2 max(0, ...), still exact for quadratics on the reference
/// lattice and an M-matrix in the PPE (symmetric positive definite with the Dirichlet rows).
template <int D, Scalar T>
  requires SpatialDimension<D>
class HigherOrderLaplacian {
public:
  static constexpr const char* name = "HL";
  explicit HigherOrderLaplacian(const kernel::LatticeReference<T>& ref) : scale_(T(2 * D) / ref.sum_lap_pos_r2) {
    if (!(ref.sum_lap_pos_r2 > T(0)))
      throw InvalidParameter("kernel for HL", "a kernel whose radial Laplacian is nowhere positive",
                             "a kernel with sum r^2 max(0, lap w) > 0 (e.g. Wendland)");
  }
  template <kernel::Kernel K>
  T coefficient(const K& k, T r) const noexcept {
    return std::max(T(0), kernel::radial_laplacian(k, r)) * scale_;
  }

private:
  T scale_;
};

}  // namespace demps::mps
