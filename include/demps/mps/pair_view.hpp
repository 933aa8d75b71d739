#pragma once
// What every MPS pair operator reads: the box (for the minimum image), positions, the neighbour list and
// the particle kinds. A thin view, no ownership.
#include "demps/core/box.hpp"
#include "demps/core/types.hpp"
#include "demps/mps/particle_kind.hpp"
#include "demps/neighbor/neighbor_list.hpp"

#include <cstdint>
#include <span>

namespace demps::mps {

template <int D, Scalar T>
struct PairView {
  const Box<D, T>& box;
  std::span<const Vec<D, T>> x;
  const neighbor::NeighborList& list;  // a full list whose cutoff is >= re
  std::span<const std::uint8_t> kind;  // ParticleKind per particle

  std::size_t size() const noexcept { return x.size(); }
  ParticleKind kind_of(std::size_t i) const noexcept { return static_cast<ParticleKind>(kind[i]); }

  /// Calls f(j, r_ij, |r_ij|) for every neighbour j of i with 0 < |r_ij| < re, where r_ij = r_j - r_i
  /// under the minimum image (the paper's convention, text after eq. 13). Coincident pairs (r = 0) are
  /// skipped: no kernel direction exists for them (Fluid::initialize refuses pairs closer than
  /// Fluid::min_initial_separation; DS keeps pairs apart during the run, nothing reports one that forms).
  template <class F>
  void for_each_neighbor(std::size_t i, T re, F&& f) const {
    visit<true>(i, re, f);
  }

  /// The same pairs as for_each_neighbor, for passes that need no distance: f(j) only, no square root.
  template <class F>
  void for_each_neighbor_index(std::size_t i, T re, F&& f) const {
    visit<false>(i, re, f);
  }

private:
  template <bool WithDistance, class F>
  void visit(std::size_t i, T re, F& f) const {
    const Vec<D, T> xi = x[i];
    const T re2 = re * re;
    for (const Index jj : list.of(static_cast<Index>(i))) {
      const auto j = static_cast<std::size_t>(jj);
      const Vec<D, T> d = box.nearest_image(x[j] - xi);  // positions are wrapped after every move
      const T r2 = d.squaredNorm();
      if (r2 >= re2 || r2 == T(0)) continue;
      if constexpr (WithDistance)
        f(j, d, std::sqrt(r2));
      else
        f(j);
    }
  }
};

}  // namespace demps::mps
