#pragma once
// Time-step control of the MPS fluid: the smallest of the Courant limit alpha_dt l0 / u_max (eq. 17 ties
// alpha_dt to DS: alpha_dt = 1 - alpha_DS), the viscous limit c_visc rho l0^2 / mu, the body-force limit
// c_force sqrt(l0 / |a|) (a = gravity: a particle starting at rest moves at most c_force^2 l0 / 2 in a step,
// the force criterion of particle methods), and the user maximum.
// demps never runs a step above these limits: it reduces dt (documented in docs/theory/mps.md).
#include "demps/core/types.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace demps::mps {

template <Scalar T>
struct TimeStepLimits {
  T courant;            ///< alpha_dt
  T viscous = T(0.125); ///< c_visc in dt <= c_visc rho l0^2 / mu (explicit diffusion limit 1/(2D) rounded down)
  T dt_max;             ///< user maximum
  T force = T(0.15);    ///< c_force in dt <= c_force sqrt(l0 / |a|)
};

/// Which limit set dt.
enum class StepLimit { user, courant, viscous, force };

template <Scalar T>
struct StepChoice {
  T dt;
  StepLimit limit;
};

/// u_max: largest fluid speed; nu_max: largest kinematic viscosity; a_max: largest body acceleration.
template <Scalar T>
StepChoice<T> choose_time_step(const TimeStepLimits<T>& lim, T l0, T u_max, T nu_max, T a_max = T(0)) {
  StepChoice<T> c{lim.dt_max, StepLimit::user};
  if (a_max > T(0)) {
    const T df = lim.force * std::sqrt(l0 / a_max);
    if (df < c.dt) c = {df, StepLimit::force};
  }
  if (u_max > T(0)) {
    const T dc = lim.courant * l0 / u_max;
    if (dc < c.dt) c = {dc, StepLimit::courant};
  }
  if (nu_max > T(0)) {
    const T dv = lim.viscous * l0 * l0 / nu_max;
    if (dv < c.dt) c = {dv, StepLimit::viscous};
  }
  return c;
}

}  // namespace demps::mps
