#pragma once
// The voidage function of Di Felice (1994), Int. J. Multiphase Flow 20(1): the drag on a sphere among others
// at fluid fraction eps is the single-sphere drag at the superficial slip velocity times eps^-chi, with
//   chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2),
// Re the Reynolds number of the superficial slip. chi is 3.7 in the Stokes and in the high-Re limit and dips
// to 3.05 at Re = 10^1.5 = 32 (3.46 at the paper's grain, Re ~ 800); it is fitted to fluidisation and sedimentation data, which it reproduces with the
// Richardson-Zaki exponent. The drag exchange of the volume-fraction coupling measures the slip against
// the mixture velocity, which is the superficial slip, so the factor applies to it as it is
// (docs/theory/coupling.md, "Hindered settling").
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"

#include <algorithm>
#include <cmath>

namespace demps::coupling {

template <Scalar T>
T di_felice_exponent(T reynolds) {
  check::non_negative("Reynolds number", reynolds);
  const T lg = std::log10(std::max(reynolds, T(1e-12)));
  return T(3.7) - T(0.65) * std::exp(-(T(1.5) - lg) * (T(1.5) - lg) / T(2));
}

/// eps^-chi(Re); eps is clamped below at 0.1 (a fluid fraction a packed bed never reaches) so that the
/// factor stays finite.
template <Scalar T>
T di_felice_factor(T eps, T reynolds) {
  if (!(eps > T(0) && eps <= T(1))) throw InvalidParameter("fluid fraction", fmt::format("{}", eps), "(0, 1]");
  return std::pow(std::max(eps, T(0.1)), -di_felice_exponent(reynolds));
}

}  // namespace demps::coupling
