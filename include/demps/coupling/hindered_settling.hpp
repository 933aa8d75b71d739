#pragma once
// Reference for a settling suspension: Richardson & Zaki (1954), w = w0 (1 - c)^n, the mean settling velocity
// of grains at volume concentration c against the terminal velocity w0 of one grain, with the exponent of
// Rowe (1987), n = (4.7 + 0.41 Re^0.75) / (1 + 0.175 Re^0.75), Re = w0 d / nu (4.7 in the Stokes limit,
// 2.34 at high Re). Used by examples/hindered_settling.
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"

#include <cmath>

namespace demps::coupling {

template <Scalar T>
T rowe_exponent(T reynolds) {
  check::non_negative("Reynolds number", reynolds);
  const T r = std::pow(reynolds, T(0.75));
  return (T(4.7) + T(0.41) * r) / (T(1) + T(0.175) * r);
}

/// w0 (1 - c)^n for 0 <= c < 1.
template <Scalar T>
T richardson_zaki(T w0, T c, T n) {
  check::finite("w0", w0);
  if (!(c >= T(0) && c < T(1))) throw InvalidParameter("concentration", fmt::format("{}", c), "[0, 1)");
  return w0 * std::pow(T(1) - c, n);
}

}  // namespace demps::coupling
