#pragma once
// Exact overlap of a grain with a fluid particle: the integral of phi_sl over a fluid particle's volume in
// eqs. (3)-(5) of the paper. A fluid particle of spacing l0 stands for the volume l0^D; demps represents
// it as the sphere (disc in 2D) of that volume, radius r_f = l0 (3 / (4 pi))^(1/3) in 3D and l0 / sqrt(pi)
// in 2D, and a grain as its sphere (disc). The overlap is the lens where the two intersect, in closed form
// (docs/theory/coupling.md, "Volume fraction"); tests/coupling/overlap.test.cpp checks it against
// quadrature and the limiting cases.
#include "demps/core/types.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace demps::coupling {

/// Volume of a D-ball of radius r (area of a disc in 2D, per unit thickness).
template <int D, Scalar T>
constexpr T ball_volume(T r) noexcept {
  if constexpr (D == 3)
    return T(4) / T(3) * std::numbers::pi_v<T> * r * r * r;
  else
    return std::numbers::pi_v<T> * r * r;
}

/// Radius of the ball whose volume is l0^D: the shape demps gives a fluid particle of spacing l0.
template <int D, Scalar T>
T fluid_particle_radius(T l0) noexcept {
  if constexpr (D == 3)
    return l0 * std::cbrt(T(3) / (T(4) * std::numbers::pi_v<T>));
  else
    return l0 / std::sqrt(std::numbers::pi_v<T>);
}

/// Volume (area in 2D) of the intersection of two balls of radii R and r whose centres are d apart.
/// 3D: the lens V = pi (R + r - d)^2 (d^2 + 2 d (R + r) - 3 (R - r)^2) / (12 d).
/// 2D: the sum of two circular segments.
template <int D, Scalar T>
T lens_volume(T R, T r, T d) noexcept {
  if (d >= R + r) return T(0);
  const T small = std::min(R, r);
  if (d <= std::abs(R - r)) return ball_volume<D, T>(small);
  if constexpr (D == 3) {
    const T h = R + r - d;
    return std::numbers::pi_v<T> * h * h * (d * d + T(2) * d * (R + r) - T(3) * (R - r) * (R - r)) / (T(12) * d);
  } else {
    const T cr = std::clamp((d * d + r * r - R * R) / (T(2) * d * r), T(-1), T(1));
    const T cR = std::clamp((d * d + R * R - r * r) / (T(2) * d * R), T(-1), T(1));
    const T k = (-d + r + R) * (d + r - R) * (d - r + R) * (d + r + R);
    return r * r * std::acos(cr) + R * R * std::acos(cR) - T(0.5) * std::sqrt(std::max(k, T(0)));
  }
}

}  // namespace demps::coupling
