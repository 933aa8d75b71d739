// The product with the PPE matrix, the PPE's inner kernel, at the paper-scale channel's size: the standard
// MPS Laplacian of a jittered cubic lattice (benchmarks/ppe_matrix.hpp) with the Wendland kernel at
// re = 3.1 l0, ~117 nonzeros per row, as the fluid assembles it. Times y = A x with the library's row kernel
// (mps::kernels::row_dot: one sum per row, in column order) for double values (the CG's matrix) and float
// values (the AMG's fine level), and the same product with two and four interleaved partial sums per row
// (what a fixed-order SIMD row sum would do; it changes the round-off). Prints the median time of 15
// products and the matrix bytes (values + column indices) streamed per second: whether the product is bound
// by memory bandwidth or by the latency of the row sum's additions.
//   bench_spmv [--n N] [--threads LIST]      (N^3 rows; default 57: 182k, the paper-scale channel's ~185k)
#include "bench_support.hpp"
#include "ppe_matrix.hpp"

#include <demps/core/parallel.hpp>
#include <demps/core/timer.hpp>
#include <demps/kernel/wendland.hpp>
#include <demps/mps/ppe_solvers/parallel_kernels.hpp>

#include <fmt/core.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

using namespace demps;

namespace {

template <class S>
using Csr = Eigen::SparseMatrix<S, Eigen::RowMajor, Index>;

/// Row i of A times x in Lanes interleaved partial sums (entry k into lane k mod Lanes), lanes added in order.
template <int Lanes, class S, class V>
S row_dot_lanes(const Csr<S>& A, Index i, const V& x) noexcept {
  const Index* outer = A.outerIndexPtr();
  const Index* col = A.innerIndexPtr();
  const S* val = A.valuePtr();
  S lane[Lanes] = {};
  Index k = outer[i];
  const Index e = outer[i + 1];
  for (; k + Lanes <= e; k += Lanes)
    for (int l = 0; l < Lanes; ++l) lane[l] += val[k + l] * x[col[k + l]];
  for (; k < e; ++k) lane[0] += val[k] * x[col[k]];
  S s = S(0);
  for (int l = 0; l < Lanes; ++l) s += lane[l];
  return s;
}

/// Median seconds of 15 products y = A x, rows by row_dot(A, i, x).
template <class S, class RowDot>
double median_product_seconds(const Csr<S>& A, RowDot&& row_dot) {
  const Eigen::Matrix<S, Eigen::Dynamic, 1> x = Eigen::Matrix<S, Eigen::Dynamic, 1>::Random(A.cols());
  Eigen::Matrix<S, Eigen::Dynamic, 1> y(A.rows());
  std::vector<double> t;
  for (int r = 0; r < 15; ++r) {
    Stopwatch clock;
    mps::kernels::for_blocks(static_cast<Index>(A.rows()), [&](Index lo, Index hi, int) {
      for (Index i = lo; i < hi; ++i) y[i] = row_dot(A, i, x);
    });
    t.push_back(clock.seconds());
  }
  return bench::median(t);
}

template <class S>
void rows_for(const Csr<S>& A, const char* scalar, int threads) {
  const double bytes = double(A.nonZeros()) * double(sizeof(S) + sizeof(Index));
  auto print = [&](const char* kernel, double s) {
    fmt::print("| {} | {} | {} | {:.2f} | {:.1f} |\n", scalar, kernel, threads, 1e3 * s, bytes / s / 1e9);
  };
  print("row_dot (the library's)",
        median_product_seconds(A, [](const Csr<S>& M, Index i, const auto& x) { return mps::kernels::row_dot(M, i, x); }));
  print("2 partial sums", median_product_seconds(A, [](const Csr<S>& M, Index i, const auto& x) { return row_dot_lanes<2>(M, i, x); }));
  print("4 partial sums", median_product_seconds(A, [](const Csr<S>& M, Index i, const auto& x) { return row_dot_lanes<4>(M, i, x); }));
}

}  // namespace

int main(int argc, char** argv) {
  int n = 57;
  std::vector<int> threads = {1, 2};
  for (int a = 1; a < argc; ++a) {
    const std::string flag = argv[a];
    if (a + 1 >= argc) {
      fmt::print(stderr, "{} needs a value\n", flag);
      return 2;
    }
    if (flag == "--n") {
      n = std::atoi(argv[++a]);
    } else if (flag == "--threads") {
      threads.clear();
      for (double t : bench::parse_list(argv[++a])) threads.push_back(static_cast<int>(t));
      if (threads.empty() || *std::min_element(threads.begin(), threads.end()) < 1) {
        fmt::print(stderr, "--threads needs a list of counts >= 1\n");
        return 2;
      }
    } else {
      fmt::print(stderr, "unknown flag {}\n", flag);
      return 2;
    }
  }
  if (n < 8 || n > 200) {
    fmt::print(stderr, "--n must be in [8, 200]\n");
    return 2;
  }
  const auto A = ppe_test::mps_system<double, 3, kernel::Wendland>({n, n, n}, 3.1, 0.2, 7);
  const Csr<float> Af = A.cast<float>();
  fmt::print("# y = A x: {} rows, {:.1f} nonzeros per row (Wendland, re = 3.1 l0, jitter 0.2 l0)\n", A.rows(),
             double(A.nonZeros()) / double(A.rows()));
  fmt::print("| values | row kernel | threads | ms per product | matrix GB/s |\n|---|---|---|---|---|\n");
  for (int t : threads) {
    parallel::set_threads(t);
    rows_for(A, "double", t);
    rows_for(Af, "float", t);
  }
  return 0;
}
