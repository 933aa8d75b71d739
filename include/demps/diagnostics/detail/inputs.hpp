#pragma once
// Input checks shared by the diagnostics: spans that must be as long as the positions, with both names in
// the message, so a caller who passes a fluid array where a grain array belongs is told which one.
#include "demps/core/errors.hpp"

#include <cmath>
#include <cstddef>
#include <span>
#include <type_traits>
#include <fmt/format.h>

namespace demps::diagnostics::detail {

/// `name` must have exactly `want` entries, as many as `reference`.
inline void check_length(const char* name, std::size_t got, const char* reference, std::size_t want) {
  if (got != want)
    throw InvalidParameter(name, fmt::format("a span of {} entries", got),
                           fmt::format("{} entries, as many as '{}'", want, reference));
}

/// Every radius finite and > 0 (the message names the first bad grain).
template <class T>
void check_radii(std::span<const T> radii) {
  for (std::size_t i = 0; i < radii.size(); ++i)
    if (!(std::isfinite(static_cast<double>(radii[i])) && radii[i] > T(0)))
      throw InvalidParameter(fmt::format("radii[{}]", i), fmt::format("{}", radii[i]), "a finite value > 0");
}

/// Accumulators sum in double at least (long double stays long double): a float run still gets
/// statistics whose round-off does not grow with the number of samples.
template <class T>
using accumulator_t = std::conditional_t<(sizeof(T) > sizeof(double)), T, double>;

}  // namespace demps::diagnostics::detail
