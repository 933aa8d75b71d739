// resize_nonzeros_for_refill: the storage grows with spare room and keeps its allocation for refills that fit.
#include <demps/mps/sparse_storage.hpp>

#include <catch2/catch.hpp>

using demps::Index;
using demps::mps::resize_nonzeros_for_refill;

TEMPLATE_TEST_CASE("resize_nonzeros_for_refill grows with 5 % to spare and does not reallocate a refill that fits",
                   "[mps][sparse_storage]", float, double) {
  Eigen::SparseMatrix<TestType, Eigen::RowMajor, Index> A(10, 10);
  A.makeCompressed();
  resize_nonzeros_for_refill(A, 1000);
  CHECK(A.data().size() == 1000);  // (nonZeros() reads the row offsets, which the caller fills)
  CHECK(A.data().allocatedSize() == 1050);
  const TestType* values = A.valuePtr();
  const Index* columns = A.innerIndexPtr();
  for (Index nnz : {Index(1049), Index(10), Index(1050)}) {  // smaller, then up to the spare: same storage
    resize_nonzeros_for_refill(A, nnz);
    CHECK(A.data().size() == nnz);
    CHECK(A.valuePtr() == values);
    CHECK(A.innerIndexPtr() == columns);
  }
  resize_nonzeros_for_refill(A, 2000);  // beyond the spare: a fresh block, again 5 % over
  CHECK(A.data().size() == 2000);
  CHECK(A.data().allocatedSize() == 2100);
  CHECK(A.rows() == 10);
  CHECK(A.isCompressed());
}
