#pragma once
// Exact part of a grain inside a horizontal slab: the volume of a sphere (3D) or the area of a disc (2D)
// of radius R centred at height zc between the planes z = za and z = zb. Summing it over grains gives the
// true volume-fraction profile, the quantity eq. (24)'s side-view count estimates (docs/theory/diagnostics.md).
#include "demps/core/types.hpp"
#include "demps/diagnostics/detail/inputs.hpp"
#include "demps/diagnostics/vertical_bins.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

namespace demps::diagnostics {

/// Volume of a sphere (3D) or area of a disc (2D) of radius r: V_p of eq. (24).
template <int D, Scalar T>
  requires SpatialDimension<D>
constexpr T ball_measure(T r) noexcept {
  if constexpr (D == 3)
    return T(4) / T(3) * std::numbers::pi_v<T> * r * r * r;
  else
    return std::numbers::pi_v<T> * r * r;
}

/// Volume of the sphere of radius R at height zc between z = za and z = zb (za <= zb; 0 otherwise).
/// With a, b the slab ends relative to the centre clamped to [-R, R], the integral of the section area
/// pi (R^2 - s^2) over [a, b] is pi (b - a) (R^2 - (a^2 + a b + b^2) / 3): the spherical-cap formulas in a
/// form whose error scales with the slab, not with the sphere (thin slabs stay accurate).
template <Scalar T>
T sphere_slab_volume(T R, T zc, T za, T zb) noexcept {
  const T a = std::clamp(za - zc, -R, R), b = std::clamp(zb - zc, -R, R);
  if (!(b > a)) return T(0);
  return std::numbers::pi_v<T> * (b - a) * (R * R - (a * a + a * b + b * b) / T(3));
}

/// Area of the disc of radius R at height zc between z = za and z = zb: the integral of the chord
/// 2 sqrt(R^2 - s^2) over [a, b], [s sqrt(R^2 - s^2) + R^2 asin(s / R)] from a to b (a, b as above).
template <Scalar T>
T disc_slab_area(T R, T zc, T za, T zb) noexcept {
  const T a = std::clamp(za - zc, -R, R), b = std::clamp(zb - zc, -R, R);
  if (!(b > a)) return T(0);
  // R^2 - s^2 as (R - s)(R + s): exactly 0 at s = +-R. The difference of squares is not, once a compiler
  // contracts it into fma(R, R, -s*s) (Clang folds it so: a whole disc came out 1.4e-9 too large).
  const auto F = [R](T s) {
    return s * std::sqrt(std::max(T(0), (R - s) * (R + s))) + R * R * std::asin(std::clamp(s / R, T(-1), T(1)));
  };
  return F(b) - F(a);
}

/// sphere_slab_volume in 3D, disc_slab_area in 2D.
template <int D, Scalar T>
  requires SpatialDimension<D>
T ball_slab_measure(T R, T zc, T za, T zb) noexcept {
  if constexpr (D == 3)
    return sphere_slab_volume(R, zc, za, zb);
  else
    return disc_slab_area(R, zc, za, zb);
}

/// Adds to out[k] the part of every grain's volume (area in 2D) inside bin k; out has bins.count() entries.
/// Each grain visits only the bins its extent [zc - R, zc + R] touches: O(N * bins per grain). Parts
/// below the first or above the last bin are dropped; grains with a non-finite position add nothing.
template <int D, Scalar T, Scalar A>
  requires SpatialDimension<D>
void add_slab_measures(const VerticalBins<T>& bins, std::span<const Vec<D, T>> positions, std::span<const T> radii,
                       std::span<A> out) {
  detail::check_length("radii", radii.size(), "positions", positions.size());
  detail::check_length("slab measures", out.size(), "bins.count", std::size_t(bins.count()));
  detail::check_radii(radii);
  const int n = bins.count();
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const T zc = positions[i][D - 1], R = radii[i];
    if (!std::isfinite(static_cast<double>(zc))) continue;
    const T s0 = std::floor((zc - R - bins.z0()) / bins.dz()), s1 = std::floor((zc + R - bins.z0()) / bins.dz());
    if (s1 < T(0) || s0 >= T(n)) continue;
    const int k0 = s0 < T(0) ? 0 : int(s0), k1 = s1 >= T(n) ? n - 1 : int(s1);
    for (int k = k0; k <= k1; ++k)
      out[std::size_t(k)] += A(ball_slab_measure<D>(R, zc, bins.lower(k), bins.upper(k)));
  }
}

/// The volume-fraction profile of one snapshot: grain volume in each slab over the slab volume
/// dz * section.cross_section<D>() (area fraction in 2D). The time mean of this is
/// GrainProfileAccumulator's `concentration`.
template <int D, Scalar T>
  requires SpatialDimension<D>
std::vector<T> concentration_profile(const VerticalBins<T>& bins, const ChannelSection<T>& section,
                                     std::span<const Vec<D, T>> positions, std::span<const T> radii) {
  section.template validate<D>();
  std::vector<detail::accumulator_t<T>> sum(std::size_t(bins.count()), 0);
  add_slab_measures<D, T>(bins, positions, radii, std::span(sum));
  const auto slab = detail::accumulator_t<T>(bins.dz()) * section.template cross_section<D>();
  std::vector<T> c(sum.size());
  for (std::size_t k = 0; k < c.size(); ++k) c[k] = T(sum[k] / slab);
  return c;
}

}  // namespace demps::diagnostics
