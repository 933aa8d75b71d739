#pragma once
// PPE policy: conjugate gradient with the Jacobi preconditioner, the whole solve in one OpenMP parallel
// region. Each thread owns one contiguous block of rows (particles are sorted by cell, so a block is a
// compact piece of the fluid) for the whole solve; an iteration is three passes over its block separated
// by three barriers:
//   1. q = A p and the partial p.q            (reads all of p: the barrier of pass 3 made it complete)
//   2. x += alpha p, r -= alpha q, partial r.r and r.z with z = D^-1 r
//   3. p = z + beta p
// Partial sums sit in cache-line-padded slots, one per thread; after a barrier every thread adds them up in
// thread order itself, so all threads hold the same value, take the same branch, and a fixed thread count
// gives bit-identical results run to run. Passes 1 and 2 alternate between two slot arrays, so a slot is
// never rewritten while another thread may still read it.
//
// Why: Eigen's ConjugateGradient opens a parallel region per sparse product (and only above 20000
// nonzeros), and runs its vector updates and dot products on one thread. For the small systems of 2D cases
// (the anchor dam break: 2242 rows, one CG iteration ~10 us) a region per product costs more than the second
// thread saves (eigen_iterative.hpp, EigenThreadsFor), so the standard variant's PPE did not gain from a
// second thread at all. Here the threads are started once per solve and the per-iteration cost of
// parallelism is three barriers. Below parallel_from_rows the same code runs on the calling thread.
//
// Counting (PpeStats::spmv_equivalents): 1 product for the initial residual, 1 per iteration, 1 per true
// residual check; a Jacobi application counts rows/nnz(A), as for the Eigen policies.
#include "demps/core/parallel.hpp"
#include "demps/core/timer.hpp"
#include "demps/mps/ppe_solver_concept.hpp"
#include "demps/mps/ppe_solvers/parallel_kernels.hpp"
#include "demps/mps/ppe_solvers/system_checks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

namespace demps::mps {

template <Scalar T>
class FusedConjugateGradient {
public:
  using scalar = T;
  static constexpr std::string_view name = "CG+Jacobi (fused)";
  /// Systems with fewer rows are solved on the calling thread.
  static constexpr Index parallel_from_rows = 512;

  /// Stores A and the inverse of its diagonal (1 where the diagonal is not positive, as Eigen's
  /// DiagonalPreconditioner does for a zero). A must outlive the following solve() calls.
  void compute(const PpeMatrix<T>& A) {
    detail::check_square(A);
    A_ = &A;
    const Index n = static_cast<Index>(A.rows());
    inv_diag_.resize(n);
    const Index* outer = A.outerIndexPtr();
    const Index* col = A.innerIndexPtr();
    const T* val = A.valuePtr();
    for (Index i = 0; i < n; ++i) {
      T d = T(0);
      for (Index k = outer[i]; k < outer[i + 1]; ++k)
        if (col[k] == i) d = val[k];
      inv_diag_[i] = d > T(0) ? T(1) / d : T(1);
    }
    r_.resize(n);
    p_.resize(n);
    q_.resize(n);
    apply_cost_ = A.nonZeros() > 0 ? double(n) / double(A.nonZeros()) : 0.0;
  }

  PpeStats<T> solve(const PpeVector<T>& b, PpeVector<T>& x, const PpeSolveParams<T>& params = {}) {
    detail::check_system(A_, b, x, params);
    Stopwatch clock;
    PpeStats<T> st;
    const Index n = static_cast<Index>(A_->rows());
    int team = 1;
#if defined(_OPENMP)
    if (n >= parallel_from_rows) team = std::min(parallel::max_threads(), kernels::max_blocks);
#endif
    Outcome out;
#if defined(_OPENMP)
#pragma omp parallel num_threads(team) if (team > 1)
#endif
    {
      int nt = 1, t = 0;
#if defined(_OPENMP)
      nt = omp_get_num_threads();
      t = omp_get_thread_num();
#endif
      const Index lo = static_cast<Index>(static_cast<long long>(n) * t / nt);
      const Index hi = static_cast<Index>(static_cast<long long>(n) * (t + 1) / nt);
      const Outcome o = iterate(b, x, params, lo, hi, t, nt);
      if (t == 0) out = o;
    }
    st.iterations = out.iterations;
    st.converged = out.converged;
    st.spmv_equivalents = double(out.products) + apply_cost_ * double(out.applications);
    st.residual = out.bb == Acc(0) ? T(0) : static_cast<T>(std::sqrt(out.rr / out.bb));
    if (!std::isfinite(static_cast<double>(st.residual)) || !st.converged)
      st.residual = kernels::relative_residual(*A_, b, x);  // the true residual of what is returned
    st.seconds = clock.seconds();
    return st;
  }

private:
  using Acc = kernels::Accumulator<T>;
  static constexpr Index lanes = 4;  ///< interleaved partial sums of pass 2 (iterate)
  struct alignas(64) Slot {
    Acc a = 0, b = 0, c = 0;
  };
  struct Outcome {
    int iterations = 0;
    long products = 0, applications = 0;
    bool converged = false;
    Acc rr = 0, bb = 0;
  };

  static void barrier() {
#if defined(_OPENMP)
#pragma omp barrier
#endif
  }
  /// Writes this thread's slot, waits for all, and returns the sum of the slots in thread order.
  static Slot exchange(std::array<Slot, kernels::max_blocks>& slots, const Slot& mine, int t, int nt) {
    slots[std::size_t(t)] = mine;
    barrier();
    Slot s;
    for (int k = 0; k < nt; ++k) {
      s.a += slots[std::size_t(k)].a;
      s.b += slots[std::size_t(k)].b;
      s.c += slots[std::size_t(k)].c;
    }
    return s;
  }

  /// r = b - A x on [lo, hi); returns (r.r, r.z, b.b) partials; with restart also p = z there.
  Slot residual_rows(const PpeVector<T>& b, const PpeVector<T>& x, Index lo, Index hi, bool restart) {
    const PpeMatrix<T>& A = *A_;
    Slot s;
    for (Index i = lo; i < hi; ++i) {
      Acc ri = static_cast<Acc>(b[i]);
      for (Index k = A.outerIndexPtr()[i]; k < A.outerIndexPtr()[i + 1]; ++k)
        ri -= static_cast<Acc>(A.valuePtr()[k]) * static_cast<Acc>(x[A.innerIndexPtr()[k]]);
      r_[i] = static_cast<T>(ri);
      const T zi = inv_diag_[i] * r_[i];
      if (restart) p_[i] = zi;
      s.a += ri * ri;
      s.b += static_cast<Acc>(r_[i]) * zi;
      s.c += static_cast<Acc>(b[i]) * b[i];
    }
    return s;
  }

  /// The CG loop as run by thread t of nt on rows [lo, hi). Every thread returns the same Outcome.
  Outcome iterate(const PpeVector<T>& b, PpeVector<T>& x, const PpeSolveParams<T>& params, Index lo, Index hi,
                  int t, int nt) {
    std::array<Slot, kernels::max_blocks>& s1 = slots_[0];
    std::array<Slot, kernels::max_blocks>& s2 = slots_[1];
    const PpeMatrix<T>& A = *A_;
    Outcome o;
    Slot sum = exchange(s1, residual_rows(b, x, lo, hi, true), t, nt);
    o.products = 1;
    o.applications = 1;
    o.rr = sum.a;
    o.bb = sum.c;
    Acc rz = sum.b;
    if (o.bb == Acc(0)) {  // A x = 0: x = 0
      for (Index i = lo; i < hi; ++i) x[i] = T(0);
      o.rr = 0;
      o.converged = true;
      return o;
    }
    const Acc tol2 = static_cast<Acc>(params.tolerance) * static_cast<Acc>(params.tolerance) * o.bb;
    o.converged = o.rr <= tol2;
    barrier();  // p complete before the first product, s1 read by all before pass 2 rewrites it
    while (!o.converged && o.iterations < params.max_iterations) {
      Slot mine;  // pass 1: q = A p, p.q
      for (Index i = lo; i < hi; ++i) {
        q_[i] = kernels::row_dot(A, i, p_);
        mine.a += static_cast<Acc>(p_[i]) * q_[i];
      }
      const Acc pq = exchange(s2, mine, t, nt).a;
      ++o.products;
      ++o.iterations;
      if (!(pq > Acc(0)) || !(rz > Acc(0))) break;  // breakdown: A not positive definite (or NaN)
      const T alpha = static_cast<T>(rz / pq);
      // pass 2: x, r, r.r, r.z. The two sums run in `lanes` interleaved partial sums (row lo + m into
      // lane m % lanes, added in lane order at the end): a fixed order, so still deterministic, that the compiler
      // can keep in SIMD registers; one strict sequential sum per quantity could not be vectorised.
      std::array<Acc, std::size_t(lanes)> ra{}, rb{};
      const auto update = [&](Index k, Index l) {  // row k into lane l
        x[k] += alpha * p_[k];
        r_[k] -= alpha * q_[k];
        ra[std::size_t(l)] += static_cast<Acc>(r_[k]) * r_[k];
        rb[std::size_t(l)] += static_cast<Acc>(r_[k]) * (inv_diag_[k] * r_[k]);
      };
      Index i = lo;
      for (; i + lanes <= hi; i += lanes)
        for (Index l = 0; l < lanes; ++l) update(i + l, l);
      for (Index l = 0; i < hi; ++i, ++l) update(i, l);  // the last hi - i < lanes rows
      mine = Slot{};
      for (const Acc v : ra) mine.a += v;
      for (const Acc v : rb) mine.b += v;
      sum = exchange(s1, mine, t, nt);
      ++o.applications;
      o.rr = sum.a;
      if (o.rr <= tol2) {
        // Confirm with the true residual (x is complete: the exchange above was a barrier); if round-off
        // made the recursive one drift, restart from the true one.
        sum = exchange(s2, residual_rows(b, x, lo, hi, true), t, nt);
        ++o.products;
        ++o.applications;
        o.rr = sum.a;
        rz = sum.b;
        o.converged = o.rr <= tol2;
        barrier();  // p = z complete; s2 read by all
        continue;
      }
      const T beta = static_cast<T>(sum.b / rz);
      rz = sum.b;
      for (Index i = lo; i < hi; ++i) p_[i] = inv_diag_[i] * r_[i] + beta * p_[i];  // pass 3
      barrier();
    }
    return o;
  }

  const PpeMatrix<T>* A_ = nullptr;
  PpeVector<T> inv_diag_, r_, p_, q_;
  std::array<std::array<Slot, kernels::max_blocks>, 2> slots_{};
  double apply_cost_ = 0.0;
};

}  // namespace demps::mps
