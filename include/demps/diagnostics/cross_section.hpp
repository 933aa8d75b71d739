#pragma once
// The cross-sectional mean streamwise velocity of the grains: the time series of the paper's Fig. 2, by
// which the approach to the equilibrium sheetflow is judged (with SteadyStateTest).
#include "demps/core/types.hpp"
#include "demps/diagnostics/detail/inputs.hpp"

#include <cstdint>
#include <limits>
#include <span>

namespace demps::diagnostics {

/// Mean of the streamwise (axis 0) velocity over the free grains (fixed[i] == 0); NaN when every grain is
/// fixed or there is none. All free grains count, whatever their height: the mean over the whole cross
/// section of the channel, as in Fig. 2.
template <int D, Scalar T>
  requires SpatialDimension<D>
T cross_section_mean_velocity(std::span<const Vec<D, T>> velocities, std::span<const std::uint8_t> fixed) {
  detail::check_length("fixed", fixed.size(), "velocities", velocities.size());
  detail::accumulator_t<T> sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < velocities.size(); ++i)
    if (!fixed[i]) {
      sum += velocities[i][0];
      ++n;
    }
  return n > 0 ? T(sum / detail::accumulator_t<T>(n)) : std::numeric_limits<T>::quiet_NaN();
}

}  // namespace demps::diagnostics
