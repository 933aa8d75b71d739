#pragma once
// The grain concentration around each grain as a cell average, the way unresolved CFD-DEM evaluates the
// voidage of its drag closures: the domain box is cut into cells at least h wide (tiling periodic axes
// exactly); a cell's fluid volume is its fluid particles' count times their volume (so the part of a cell
// inside a wall or above the free surface does not count), its solid volume the volume of the grains whose
// centre lies in it. other_fraction(s) is the fraction of the other grains in grain s's cell: its own
// volume is taken out, so a lone grain sees none.
//
// Why a cell and not the fluid particles a grain overlaps: at l0 = d those particles are mostly the grain
// itself, and its neighbours overlap them little. In a suspension at c = 0.2 the other grains' overlap-
// weighted fraction there is about c/3 (docs/results/sheetflow.md, "Hindered settling").
#include "demps/core/box.hpp"
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"
#include "demps/mps/particle_kind.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace demps::coupling {

template <int D, Scalar T>
  requires SpatialDimension<D>
class CellConcentration {
public:
  using VecT = Vec<D, T>;

  /// x, kind: the fluid solver's particles (only ParticleKind::Fluid ones count), each of volume vf; grains:
  /// centres and volumes. Cells at least h wide.
  void build(const Box<D, T>& box, std::span<const VecT> x, std::span<const std::uint8_t> kind, T vf,
             std::span<const VecT> grains, std::span<const T> grain_volume, T h) {
    check::positive("voidage cell", h);
    check::positive("fluid particle volume", vf);
    if (grains.size() != grain_volume.size())
      throw InvalidParameter("grain volumes", fmt::format("{}", grain_volume.size()), fmt::format("{} (grains)", grains.size()));
    if (x.size() != kind.size())
      throw InvalidParameter("particle kinds", fmt::format("{}", kind.size()), fmt::format("{} (particles)", x.size()));
    box_ = box;
    vf_ = vf;
    std::size_t total = 1;
    for (int a = 0; a < D; ++a) {
      n_[a] = std::max<std::int64_t>(1, std::int64_t(std::floor(box.length(a) / h)));
      n_[a] = std::min<std::int64_t>(n_[a], 1 << 10);
      h_[a] = box.length(a) / T(n_[a]);
      total *= std::size_t(n_[a]);
    }
    fluid_count_.assign(total, 0);
    solid_.assign(total, T(0));
    for (std::size_t i = 0; i < x.size(); ++i)
      if (kind[i] == std::uint8_t(mps::ParticleKind::Fluid)) ++fluid_count_[cell_of(x[i])];
    grain_cell_.resize(grains.size());
    for (std::size_t s = 0; s < grains.size(); ++s) {
      grain_cell_[s] = cell_of(grains[s]);
      solid_[grain_cell_[s]] += grain_volume[s];
    }
  }

  std::array<std::int64_t, D> cells() const noexcept { return n_; }

  /// The other grains' volume in grain s's cell over the cell's fluid volume, in [0, 1] (0 for a cell without
  /// fluid particles).
  T other_fraction(std::size_t s, T own_volume) const noexcept {
    const std::size_t c = grain_cell_[s];
    if (fluid_count_[c] == 0) return T(0);
    return std::clamp((solid_[c] - own_volume) / (T(fluid_count_[c]) * vf_), T(0), T(1));
  }

private:
  std::size_t cell_of(const VecT& x) const noexcept {
    std::size_t c = 0, stride = 1;
    for (int a = 0; a < D; ++a) {
      auto k = std::int64_t(std::floor((x[a] - box_.lo()[a]) / h_[a]));
      k = std::clamp<std::int64_t>(k, 0, n_[a] - 1);  // a position on hi (or wrapped to it by round-off)
      c += std::size_t(k) * stride;
      stride *= std::size_t(n_[a]);
    }
    return c;
  }

  Box<D, T> box_;
  T vf_ = T(1);
  std::array<std::int64_t, D> n_{};
  std::array<T, D> h_{};
  std::vector<std::int64_t> fluid_count_;
  std::vector<T> solid_;
  std::vector<std::size_t> grain_cell_;
};

}  // namespace demps::coupling
