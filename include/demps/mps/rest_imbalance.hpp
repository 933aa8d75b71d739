#pragma once
// The acceleration a liquid at rest is left with on its present particle arrangement. A copy of the fluid
// with every fluid velocity set to zero takes one step; u / dt is then what gravity, the pressure gradient
// and DS fail to balance, in units of |g|. The fluid itself is not touched. An exact hydrostatic balance gives
// zero on any arrangement. The enhanced variant's stabilised GC gives 6-8 % of g per particle once a tank's
// lattice has given way, and nearly all of that comes from its minimum-pressure term
// (docs/theory/mps.md, "What the p^_i term costs at rest").
// Layers are bins of l0 in height along -g, counted from the lowest fluid particle.
#include "demps/core/errors.hpp"
#include "demps/core/fields.hpp"
#include "demps/core/types.hpp"
#include "demps/mps/particle_kind.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace demps::mps {

template <Scalar T>
struct RestImbalance {
  struct Layer {
    T height = 0;           ///< lower edge of the layer above the lowest fluid particle [l0]
    std::size_t count = 0;  ///< fluid particles in the layer
    T rms = 0;              ///< root mean square of |u| / (dt |g|)
    T mean_along_g = 0;     ///< mean of u . g^ / (dt |g|): > 0 when the layer falls
    T fluctuation = 0;      ///< root mean square of u / (dt |g|) about the layer's mean vector
  };
  T rms = 0;  ///< over all fluid particles
  std::vector<Layer> layers;
};

/// One step of a copy of `fluid` from rest (file comment). Throws InvalidParameter without gravity, and
/// whatever the step throws when the state is bad.
template <class Fluid>
RestImbalance<typename Fluid::scalar> rest_imbalance(const Fluid& fluid) {
  using T = typename Fluid::scalar;
  constexpr int D = Fluid::dim;
  const Vec<D, T> g = fluid.params().gravity;
  const T g_norm = g.norm();
  if (!(g_norm > T(0))) throw InvalidParameter("gravity", "0", "a nonzero vector (the imbalance is in units of |g|)");
  const Vec<D, T> down = g / g_norm;
  Fluid probe = fluid;
  auto& s = probe.particles();
  const auto& kind = s.template get<field::Kind>();
  auto& u = s.template get<demps::field::Velocity>();
  for (std::size_t i = 0; i < u.size(); ++i)
    if (kind[i] == std::uint8_t(ParticleKind::Fluid)) u[i].setZero();
  const T dt = probe.step();

  const auto& x = s.template get<demps::field::Position>();
  const T l0 = probe.params().l0;
  T lowest = std::numeric_limits<T>::max();
  for (std::size_t i = 0; i < x.size(); ++i)
    if (kind[i] == std::uint8_t(ParticleKind::Fluid)) lowest = std::min(lowest, -down.dot(x[i]));
  RestImbalance<T> out;
  std::vector<T> sum2;             // per layer: sum of |a|^2
  std::vector<Vec<D, T>> sum_vec;  // per layer: sum of a
  const T unit = dt * g_norm;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (kind[i] != std::uint8_t(ParticleKind::Fluid)) continue;
    const auto k = static_cast<std::size_t>(std::floor((-down.dot(x[i]) - lowest) / l0));
    if (k >= out.layers.size()) {
      out.layers.resize(k + 1);
      sum2.resize(k + 1, T(0));
      sum_vec.resize(k + 1, Vec<D, T>::Zero());
    }
    const Vec<D, T> a = u[i] / unit;
    sum2[k] += a.squaredNorm();
    sum_vec[k] += a;
    ++out.layers[k].count;
  }
  T total2 = 0;
  std::size_t total = 0;
  for (std::size_t k = 0; k < out.layers.size(); ++k) {
    auto& layer = out.layers[k];
    layer.height = T(k);
    total2 += sum2[k];
    total += layer.count;
    if (layer.count == 0) continue;
    const Vec<D, T> mean = sum_vec[k] / T(layer.count);
    layer.rms = std::sqrt(sum2[k] / T(layer.count));
    layer.mean_along_g = mean.dot(down);
    layer.fluctuation = std::sqrt(std::max(T(0), layer.rms * layer.rms - mean.squaredNorm()));
  }
  out.rms = total > 0 ? std::sqrt(total2 / T(total)) : T(0);
  return out;
}

}  // namespace demps::mps
