#pragma once
// PPE policy: conjugate gradient preconditioned by one smoothed-aggregation V-cycle (amg::Hierarchy), our own
// header-only implementation with OpenMP row-parallel products and smoothers (static blocks, ordered
// reductions: bit-identical for a fixed thread count). The outer iteration is the flexible CG of Notay (2000)
// (Polak-Ribiere beta), which stays robust when the preconditioner is applied in float; its update needs no
// extra vector: beta = z_new . (r_new - r_old) / (r_old . z_old) = -alpha (z_new . q) / (r_old . z_old).
//
// Reuse across steps: the hierarchy is rebuilt in full at every AmgParams::rebuild_every-th compute(); in
// between, compute() keeps the aggregates and prolongators and refreshes only what AmgParams::refresh says.
// A kept hierarchy is still a convergent preconditioner, only possibly a slower one (exactly symmetric positive
// definite with AmgRefresh::galerkin; with fine_only the stored A P of the old matrix makes the cycle slightly
// non-symmetric, which the flexible CG absorbs), and the returned residual is always recomputed from A, so
// reuse is safe; it pays when row i stays particle i from step to step.
// A matrix of a different size, invalidate() (call it after reordering particles) or a solve that needed
// many more iterations than the one after the last rebuild (AmgParams::rebuild_growth) forces a rebuild.
#include "demps/core/timer.hpp"
#include "demps/mps/ppe_solver_concept.hpp"
#include "demps/mps/ppe_solvers/amg/hierarchy.hpp"
#include "demps/mps/ppe_solvers/parallel_kernels.hpp"
#include "demps/mps/ppe_solvers/system_checks.hpp"

#include <cmath>
#include <utility>

namespace demps::mps {

/// HierarchyScalar: the scalar the multigrid levels are stored in (float halves their memory traffic; the
/// Krylov vectors and the returned solution are in T).
template <Scalar T, Scalar HierarchyScalar = float>
class AmgConjugateGradient {
public:
  using scalar = T;
  using hierarchy_scalar = HierarchyScalar;
  static constexpr std::string_view name = "CG+SA-AMG";
  /// Asks mps::Fluid for a row per pressure particle whatever the free surface does (PpeRows::stable), so
  /// that a kept hierarchy still matches the matrix's rows from one step to the next.
  static constexpr bool stable_rows = true;

  explicit AmgConjugateGradient(AmgParams p = {}) : hierarchy_(p) {}

  /// Rebuilds or refreshes the hierarchy for A (see the file comment). A must outlive the solves after it.
  void compute(const PpeMatrix<T>& A) {
    detail::check_square(A);
    A_ = &A;
    const auto& p = hierarchy_.params();
    const bool rebuild = setup_due() || hierarchy_.rows() != A.rows();
    force_rebuild_ = false;
    hierarchy_.set_fine(A);
    if (rebuild) {
      hierarchy_.build();
      ++rebuilds_;
      since_rebuild_ = 0;
      rebuilt_ = true;
      first_solve_after_rebuild_ = true;
    } else {
      if (p.refresh == AmgRefresh::galerkin)
        hierarchy_.refresh_galerkin();
      else
        hierarchy_.replace_fine();
      ++since_rebuild_;
      rebuilt_ = false;
    }
    pending_setup_ = hierarchy_.setup_spmv_equivalents();
    cycle_cost_ = hierarchy_.cycle_spmv_equivalents();
    const Index n = static_cast<Index>(A.rows());
    r_.resize(n);
    z_.resize(n);
    p_.resize(n);
    q_.resize(n);
  }

  /// Counted cost: the setup of the last compute() (charged to the first solve after it; with rebuild_every
  /// = k the full build is charged to one step in k and the refreshes to the others, so the mean over a run is
  /// the amortised cost), then 1 + cycle per iteration and for the initial residual, and 1 per true-residual
  /// check.
  PpeStats<T> solve(const PpeVector<T>& b, PpeVector<T>& x, const PpeSolveParams<T>& params = {}) {
    detail::check_system(A_, b, x, params);
    using Acc = kernels::Accumulator<T>;
    Stopwatch clock;
    PpeStats<T> st;
    st.spmv_equivalents = std::exchange(pending_setup_, 0.0);
    const PpeMatrix<T>& A = *A_;
    const Index n = static_cast<Index>(A.rows());
    const Acc bb = kernels::dot<T>(b, b);
    if (n == 0 || bb == Acc(0)) {
      x.setZero(n);
      st.converged = true;
      st.seconds = clock.seconds();
      return st;
    }
    const Acc tol2 = static_cast<Acc>(params.tolerance) * static_cast<Acc>(params.tolerance) * bb;
    Acc rr = kernels::residual(A, b, x, r_);
    st.spmv_equivalents += 1.0;
    Acc rz = 0;
    auto restart = [&] {  // p = z = M r
      hierarchy_.apply(r_, z_);
      st.spmv_equivalents += cycle_cost_;
      p_ = z_;
      rz = kernels::dot<T>(r_, z_);
    };
    bool converged = rr <= tol2;
    if (!converged && params.max_iterations > 0) restart();
    while (!converged && st.iterations < params.max_iterations) {
      // q = A p and p . q in one pass over A.
      const Acc pq = kernels::sum_blocks<Acc>(n, [&](Index lo, Index hi) {
        Acc s = 0;
        for (Index i = lo; i < hi; ++i) {
          q_[i] = kernels::row_dot(A, i, p_);
          s += static_cast<Acc>(p_[i]) * q_[i];
        }
        return s;
      });
      st.spmv_equivalents += 1.0;
      ++st.iterations;
      if (!(pq > Acc(0)) || !(rz > Acc(0))) break;  // breakdown: A or M not positive definite (or NaN)
      const T alpha = static_cast<T>(rz / pq);
      rr = kernels::sum_blocks<Acc>(n, [&](Index lo, Index hi) {
        Acc s = 0;
        for (Index i = lo; i < hi; ++i) {
          x[i] += alpha * p_[i];
          r_[i] -= alpha * q_[i];
          s += static_cast<Acc>(r_[i]) * r_[i];
        }
        return s;
      });
      if (rr <= tol2) {
        // Confirm with the true residual; if round-off made the recursive one drift, go on from the true one.
        rr = kernels::residual(A, b, x, r_);
        st.spmv_equivalents += 1.0;
        converged = rr <= tol2;
        if (!converged && st.iterations < params.max_iterations) restart();
        continue;
      }
      hierarchy_.apply(r_, z_);
      st.spmv_equivalents += cycle_cost_;
      const auto rz_zq = kernels::sum_blocks<kernels::SumPair<Acc>>(n, [&](Index lo, Index hi) {
        kernels::SumPair<Acc> s;
        for (Index i = lo; i < hi; ++i) {
          s.first += static_cast<Acc>(r_[i]) * z_[i];
          s.second += static_cast<Acc>(z_[i]) * q_[i];
        }
        return s;
      });
      const Acc rz_new = rz_zq.first, zq = rz_zq.second;
      const T beta = static_cast<T>(-static_cast<Acc>(alpha) * zq / rz);
      rz = rz_new;
      kernels::for_blocks(n, [&](Index lo, Index hi, int) {
        for (Index i = lo; i < hi; ++i) p_[i] = z_[i] + beta * p_[i];
      });
    }
    st.residual = static_cast<T>(std::sqrt(rr / bb));
    if (!std::isfinite(static_cast<double>(st.residual)) || !converged)
      st.residual = kernels::relative_residual(A, b, x);  // report the true residual of what is returned
    st.converged = converged;
    // The rebuild guard: the first solve after a rebuild sets the reference count.
    if (first_solve_after_rebuild_) {
      reference_iterations_ = st.iterations;
      first_solve_after_rebuild_ = false;
    } else if (st.iterations > hierarchy_.params().rebuild_growth * reference_iterations_ + 2 || !converged) {
      force_rebuild_ = true;
    }
    st.seconds = clock.seconds();
    return st;
  }

  /// The next compute() rebuilds the hierarchy (call after reordering the unknowns).
  void invalidate() noexcept { force_rebuild_ = true; }
  /// Whether the next compute() rebuilds the hierarchy in full whatever A is (its schedule, invalidate() or
  /// the iteration guard; a matrix of another size forces one too). The fluid re-sorts its particles then
  /// (FluidParams::sort_every): the reordering costs no extra setup.
  bool setup_due() const noexcept {
    return force_rebuild_ || !hierarchy_.built() || since_rebuild_ + 1 >= hierarchy_.params().rebuild_every;
  }

  const amg::Hierarchy<HierarchyScalar>& hierarchy() const noexcept { return hierarchy_; }
  /// Whether the last compute() rebuilt the hierarchy (false: refreshed).
  bool rebuilt() const noexcept { return rebuilt_; }
  /// Full rebuilds so far (a run's setup cost: compare with its number of solves).
  long rebuilds() const noexcept { return rebuilds_; }

private:
  amg::Hierarchy<HierarchyScalar> hierarchy_;
  const PpeMatrix<T>* A_ = nullptr;
  PpeVector<T> r_, z_, p_, q_;
  double pending_setup_ = 0.0, cycle_cost_ = 0.0;
  int since_rebuild_ = 0, reference_iterations_ = 0;
  long rebuilds_ = 0;
  bool rebuilt_ = true, force_rebuild_ = false, first_solve_after_rebuild_ = true;
};

}  // namespace demps::mps
