#pragma once
// Time-step control of the MPS fluid: the smallest of the Courant limit alpha_dt l0 / u_max (eq. 17 ties
// alpha_dt to DS: alpha_dt = 1 - alpha_DS), the viscous limit c_visc rho l0^2 / mu, the body-force limit
// c_force sqrt(l0 / |a|) (a = gravity: a particle starting at rest moves at most c_force^2 l0 / 2 in a step,
// the force criterion of particle methods), and the user maximum.
// demps never runs a step above these limits: it reduces dt (documented in docs/theory/mps.md).
// Landing on an end time (step_to_land): the last few steps share what remains equally, so none is shorter
// than 0.9 of the chosen dt (unless the whole remaining interval is shorter than one step). A sliver of a
// last step is not harmless: the PPE source of the velocity divergence already in u^k is divided by dt, so
// the pressure of a 3.5e-6 s last step after 1 ms steps was 18 rho g H in the 2D hydrostatic tank at
// l0 = 16 mm, and its velocity kick raised the rms fluid speed from 0.021 to 0.050 m/s (the "16 mm pressure
// event" of docs/results/mps.md). Halving the last two steps instead still gave a 6 % pressure jump there.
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

/// Steps over which step_to_land spreads the remainder: the shortest landing step is (1 - 1/landing_steps) dt.
inline constexpr int landing_steps = 10;

/// The step to take with `remaining` time left to an end time when the limits allow `dt`: dt while
/// landing_steps or more steps remain, else remaining / n with n = ceil(remaining / dt), an equal share of
/// what is left (file comment). n is rounded down when remaining is within 1e-9 of n - 1 steps, so that an
/// end time on a multiple of dt is not missed by round-off: the step may then exceed dt by that 1e-9.
template <Scalar T>
T step_to_land(T dt, T remaining) {
  if (remaining >= T(landing_steps) * dt) return dt;
  const T n = std::max(T(1), std::ceil(remaining / dt * (T(1) - T(1e-9))));
  return remaining / n;
}

}  // namespace demps::mps
