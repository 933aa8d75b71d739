#pragma once
// The exact start-up of a laminar film on an incline: a layer of depth H on a no-slip floor (z = 0) with a
// shear-free surface (z = H), at rest at t = 0, driven by the along-slope gravity g_s = g sin(theta) and
// resisted by the kinematic viscosity nu. With zeta = z / H, tau = nu t / H^2 and U = g_s H^2 / nu,
//   u(z, t) = U [ zeta - zeta^2 / 2 - sum_n 2 / lambda_n^3 sin(lambda_n zeta) exp(-lambda_n^2 tau) ],
//   lambda_n = (2n - 1) pi / 2,
// the solution of u_t = nu u_zz + g_s with u(0) = 0, u_z(H) = 0, u(z, 0) = 0 (separation of variables: the
// steady profile zeta - zeta^2/2 has sine coefficients 2 / lambda_n^3 on the eigenfunctions sin(lambda_n
// zeta), which satisfy both boundary conditions). Its depth mean is
//   <u>(t) = U [ 1/3 - sum_n 2 / lambda_n^4 exp(-lambda_n^2 tau) ]   (sum 2/lambda_n^4 = 1/3: <u>(0) = 0),
// and the surface velocity tends to U / 2. The reference of the film_flow example (docs/results/mps.md): the
// fluid solver's viscosity, floor, free surface, periodic axes and tilted gravity against a closed form.
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace demps::mps {

template <Scalar T>
class GravityFilm {
public:
  /// depth H > 0 [m], along-slope gravity g_s > 0 [m/s^2], kinematic viscosity nu > 0 [m^2/s].
  GravityFilm(T depth, T along_slope_gravity, T nu) : H_(depth), gs_(along_slope_gravity), nu_(nu) {
    check::positive("depth", depth);
    check::positive("along_slope_gravity", along_slope_gravity);
    check::positive("nu", nu);
  }

  T depth() const noexcept { return H_; }
  /// U = g_s H^2 / nu: twice the steady surface velocity, three times the steady depth mean.
  T velocity_scale() const noexcept { return gs_ * H_ * H_ / nu_; }
  /// H^2 / nu: the film's viscous time; the slowest mode decays as exp(-pi^2/4 t nu / H^2).
  T viscous_time() const noexcept { return H_ * H_ / nu_; }

  /// u(z, t) for 0 <= z <= H (clamped outside), t >= 0 (t < 0 reads as 0).
  T velocity(T z, T t) const noexcept {
    const T zeta = std::clamp(z / H_, T(0), T(1));
    const T tau = std::max(t, T(0)) / viscous_time();
    T sum = 0;
    for_modes(tau, [&](T lambda, T decay) { sum += T(2) / (lambda * lambda * lambda) * std::sin(lambda * zeta) * decay; });
    return velocity_scale() * (zeta - zeta * zeta / T(2) - sum);
  }

  /// The depth mean <u>(t).
  T mean_velocity(T t) const noexcept {
    const T tau = std::max(t, T(0)) / viscous_time();
    T sum = 0;
    for_modes(tau, [&](T lambda, T decay) { sum += T(2) / (lambda * lambda * lambda * lambda) * decay; });
    return velocity_scale() * (T(1) / T(3) - sum);
  }

private:
  // Visits the modes lambda_n with their decay exp(-lambda_n^2 tau) until a mode's 2/lambda^3 weight (the
  // profile's, the larger of the two series) times its decay is below 1e-14 of the first: at tau = 0 the
  // profile series converges as 1/n^3 and needs ~2e4 modes; at tau >= 0.01 a few dozen.
  template <class Visit>
  static void for_modes(T tau, Visit&& visit) {
    constexpr int max_modes = 100000;
    for (int n = 1; n <= max_modes; ++n) {
      const T lambda = T(2 * n - 1) * std::numbers::pi_v<T> / T(2);
      const T decay = std::exp(-lambda * lambda * tau);
      visit(lambda, decay);
      const T lead = T(8) / (std::numbers::pi_v<T> * std::numbers::pi_v<T> * std::numbers::pi_v<T>);  // n = 1 weight
      if (T(2) / (lambda * lambda * lambda) * decay < T(1e-14) * lead) break;
    }
  }

  T H_, gs_, nu_;
};

}  // namespace demps::mps
