#pragma once
// Reference terminal velocity of a grain settling in still liquid, Ferguson & Church (2004), J. Sed.
// Research 74(6): w = R g d^2 / (C1 nu + sqrt(0.75 C2 R g d^3)), R = s - 1 the submerged specific gravity.
// C1 = 18 (the Stokes limit) and C2 = 0.4 (the drag coefficient of smooth spheres at high Re) give the
// smooth-sphere curve; natural sand uses C2 = 1.0 - 1.2. Signed: negative R (a light grain) rises.
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"

#include <algorithm>
#include <cmath>
#include <span>

namespace demps::coupling {

template <Scalar T>
struct FergusonChurch {
  T C1 = T(18);
  T C2 = T(0.4);
  /// Settling speed [m/s] (positive: downwards) of a grain of diameter d [m] and specific density s in a
  /// liquid of kinematic viscosity nu [m2/s] under gravity g [m/s2].
  T operator()(T d, T s, T nu, T g) const {
    check::positive("d", d);
    check::positive("s", s);
    check::positive("nu", nu);
    check::positive("g", g);
    const T R = s - T(1);
    const T Ra = std::abs(R);
    const T w = Ra * g * d * d / (C1 * nu + std::sqrt(T(0.75) * C2 * Ra * g * d * d * d));
    return R < T(0) ? -w : w;
  }
};

/// A settling grain's terminal velocity measured from its trajectory: the mean downward speed over the part
/// of the fall from 40 % to 80 % of the way from z_release to z_floor, and its drift, the change between the
/// two halves of that window relative to the mean (small when the grain has settled). `samples` < 4: no
/// window (the grain did not fall far enough); then `speed` is the largest |w| seen.
template <Scalar T>
struct SettledSpeed {
  T speed = T(0), drift = T(0);
  std::size_t samples = 0;
};

template <Scalar T>
SettledSpeed<T> settled_speed(std::span<const T> z, std::span<const T> w, T z_release, T z_floor) {
  if (z.size() != w.size())
    throw InvalidParameter("settled_speed w size", fmt::format("{}", w.size()), fmt::format("{} (z samples)", z.size()));
  const T za = z_release - T(0.4) * (z_release - z_floor), zb = z_release - T(0.8) * (z_release - z_floor);
  T a = 0, b = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < z.size(); ++k) n += (z[k] <= za && z[k] >= zb) ? 1 : 0;
  SettledSpeed<T> r;
  r.samples = n;
  if (n < 4) {
    for (T v : w) r.speed = std::max(r.speed, std::abs(v));
    return r;
  }
  const std::size_t h = n / 2;
  std::size_t m = 0;
  for (std::size_t k = 0; k < z.size(); ++k)
    if (z[k] <= za && z[k] >= zb) (m++ < h ? a : b) += -w[k];
  a /= T(h);
  b /= T(n - h);
  r.speed = T(0.5) * (a + b);
  r.drift = (b - a) / std::max(std::abs(r.speed), T(1e-12));
  return r;
}

}  // namespace demps::coupling
