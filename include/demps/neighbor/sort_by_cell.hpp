#pragma once
// Reorder a whole particle storage into cell order, so that neighbour builds take the fast path and the
// particles that interact sit close together in memory.
#include "demps/core/fields.hpp"
#include "demps/core/types.hpp"
#include "demps/neighbor/cell_list.hpp"

#include <concepts>
#include <span>

namespace demps::neighbor {

/// Sorts a ParticleStorage (which must hold field::Position) by cell: every field is permuted with the same
/// permutation, so the particles stay whole. Positions are not wrapped (binning wraps a copy). Returns
/// whether any particle moved; storage already in cell order is left untouched (no field is copied), so a
/// caller can keep whatever it indexes by particle position (a neighbour list, a solver's setup).
template <class Storage, int D, Scalar T>
  requires(Storage::template has<field::Position>() && Storage::dim == D &&
           std::same_as<typename Storage::scalar, T>)
bool sort_by_cell(Storage& storage, CellList<D, T>& cells) {
  const auto& x = storage.template get<field::Position>();
  const std::span<const Index> perm = cells.sort_order(std::span<const Vec<D, T>>(x.data(), x.size()));
  if (cells.in_cell_order()) return false;
  storage.permute(perm);
  return true;
}

}  // namespace demps::neighbor
