#pragma once
// Grain centres for a suspension at a given volume concentration: a cubic lattice whose cells hold one grain
// each, fitted to a horizontal period, every grain jittered within its cell by no more than leaves it
// apart from its neighbours (also across the period). Deterministic for a seed. Used by
// examples/hindered_settling.
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

namespace demps::scene {

/// Centres of grains of diameter d at volume concentration c in the layer z in [z_lo, z_hi] of a column
/// [0, width)^2 (periodic or walled: the grains stay inside). The horizontal spacing fits the width a whole
/// number of times, the vertical one keeps the concentration exactly c over the layers filled; a
/// concentration that cannot be packed so in the width is refused.
template <Scalar T>
std::vector<Vec<3, T>> suspension_lattice(T c, T d, T width, T z_lo, T z_hi, std::uint32_t seed) {
  if (!(c > T(0) && c <= T(0.5)))  // a simple cubic lattice of touching spheres is c = pi/6 = 0.52
    throw InvalidParameter("suspension concentration", fmt::format("{}", c), "(0, 0.5]");
  check::positive("suspension grain diameter", d);
  const T cell = d * std::cbrt(std::numbers::pi_v<T> / (T(6) * c));  // one grain of volume pi d^3 / 6 per cell^3
  // horizontal cells: the smallest size >= d that fits the width a whole number of times and is <= cell (then
  // the vertical spacing az = cell^3 / a^2 >= cell >= d); if none is <= cell, as many cells of at least d as
  // fit, provided the vertical spacing that keeps c still holds a grain
  int nx = int(std::ceil(width / cell - T(1e-9)));
  if (nx < 1 || width / T(nx) < d) nx = int(std::floor(width / d + T(1e-9)));
  if (nx < 1)
    throw InvalidParameter("suspension width", fmt::format("{}", width), fmt::format(">= one grain diameter, {}", d));
  const T a = width / T(nx);
  const T az = cell * cell * cell / (a * a);  // keeps the concentration c
  if (az < d * (T(1) - T(1e-12)))
    throw InvalidParameter("suspension concentration", fmt::format("{}", c),
                           fmt::format("at most {} in a width of {} diameters", std::numbers::pi_v<T> / T(6) * d / a * d / a,
                                       width / d));
  const int nz = int(std::floor((z_hi - z_lo) / az));
  const T jx = std::max(T(0), (a - d) / 2), jz = std::max(T(0), (az - d) / 2);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<T> u(T(-1), T(1));
  std::vector<Vec<3, T>> x;
  x.reserve(std::size_t(nx) * std::size_t(nx) * std::size_t(std::max(nz, 0)));
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < nx; ++j)
      for (int i = 0; i < nx; ++i) {
        const T px = (T(i) + T(0.5)) * a + jx * u(rng), py = (T(j) + T(0.5)) * a + jx * u(rng);
        x.emplace_back(px, py, z_lo + (T(k) + T(0.5)) * az + jz * u(rng));
      }
  return x;
}

}  // namespace demps::scene
