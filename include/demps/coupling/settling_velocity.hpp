#pragma once
// Reference terminal velocity of a grain settling in still liquid, Ferguson & Church (2004), J. Sed.
// Research 74(6): w = R g d^2 / (C1 nu + sqrt(0.75 C2 R g d^3)), R = s - 1 the submerged specific gravity.
// C1 = 18 (the Stokes limit) and C2 = 0.4 (the drag coefficient of smooth spheres at high Re) give the
// smooth-sphere curve; natural sand uses C2 = 1.0 - 1.2. Signed: negative R (a light grain) rises.
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"

#include <cmath>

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

}  // namespace demps::coupling
