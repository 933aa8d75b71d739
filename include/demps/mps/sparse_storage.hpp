#pragma once
// Sizing the nonzero storage of a compressed-row matrix that is refilled every step (the PPE matrix, the
// multigrid's float copy of it).
#include "demps/core/types.hpp"

#include <Eigen/SparseCore>

namespace demps::mps {

/// Sets the nonzero count of A (compressed, its rows already sized) to nnz for a refill: every entry is about
/// to be overwritten. When the storage has to grow it is allocated afresh with 5 % to spare and nothing is
/// copied. Eigen's resizeNonZeros alone allocates exactly nnz and copies the old entries across, so every
/// step whose nnz topped the largest so far paid a fresh allocation, its page faults and a copy of the old
/// matrix: at paper scale ~200 MB, serial, 2-3 % of the fluid's step (benchmarks/README.md, "Session 20").
template <class S>
void resize_nonzeros_for_refill(Eigen::SparseMatrix<S, Eigen::RowMajor, Index>& A, Index nnz) {
  if (A.data().allocatedSize() < nnz) {
    A.data().clear();  // size 0: the reallocation below copies nothing
    A.data().reserve(nnz + nnz / 20);
  }
  A.resizeNonZeros(nnz);
}

}  // namespace demps::mps
