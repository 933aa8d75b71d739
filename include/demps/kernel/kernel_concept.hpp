#pragma once
// The kernel policy role: a weight w(r) with compact support re and its first two radial derivatives.
// MPS weights are not normalised: every operator divides by the reference number density n0 instead.
#include "demps/core/types.hpp"

#include <concepts>

namespace demps::kernel {

/// A kernel instantiated for dimension K::dim and scalar K::scalar.
template <class K>
concept Kernel = requires(const K k, typename K::scalar r) {
  typename K::scalar;
  requires Scalar<typename K::scalar>;
  requires SpatialDimension<K::dim>;
  { k.radius() } -> std::same_as<typename K::scalar>;
  { k.w(r) } -> std::same_as<typename K::scalar>;    // weight, 0 for r >= re
  { k.dw(r) } -> std::same_as<typename K::scalar>;   // dw/dr
  { k.d2w(r) } -> std::same_as<typename K::scalar>;  // d2w/dr2
};

/// A kernel template, as users name it in a composition (e.g. kernel::Wendland), instantiable on <D, T>.
template <template <int, class> class K>
concept KernelTemplate = Kernel<K<3, double>> && Kernel<K<2, float>>;

/// w'(r) / r, the radial factor of grad w = (w'/r) r_vec that the rate of the number density (HS, ECS) uses. A kernel may provide it as a member (Wendland's is a polynomial in q, no
/// division); otherwise it is k.dw(r) / r. r > 0.
template <Kernel K>
typename K::scalar dw_over_r(const K& k, typename K::scalar r) noexcept {
  if constexpr (requires { { k.dw_over_r(r) } -> std::same_as<typename K::scalar>; })
    return k.dw_over_r(r);
  else
    return k.dw(r) / r;
}

/// The radial Laplacian of the kernel, w''(r) + (D - 1) w'(r) / r, what the HL Laplacian (eq. 12) is built
/// from. A kernel may provide it as a member; otherwise it is composed from d2w and dw. r > 0.
template <Kernel K>
typename K::scalar radial_laplacian(const K& k, typename K::scalar r) noexcept {
  using T = typename K::scalar;
  if constexpr (requires { { k.radial_laplacian(r) } -> std::same_as<T>; })
    return k.radial_laplacian(r);
  else
    return k.d2w(r) + T(K::dim - 1) * k.dw(r) / r;
}

}  // namespace demps::kernel
