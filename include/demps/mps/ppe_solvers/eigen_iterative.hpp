#pragma once
// Shared driver of the PPE policies that wrap an Eigen iterative solver (CG, BiCGSTAB). Eigen stops on its
// recursive residual; we then recompute the true residual |b - A x| / |b| and, if round-off let the two drift
// apart, restart from the current x while iterations remain. So converged = true always means the true
// residual met the tolerance.
#include "demps/core/timer.hpp"
#include "demps/mps/ppe_solver_concept.hpp"
#include "demps/mps/ppe_solvers/eigen_preconditioners.hpp"
#include "demps/mps/ppe_solvers/parallel_kernels.hpp"
#include "demps/mps/ppe_solvers/system_checks.hpp"

#include <Eigen/IterativeLinearSolvers>

#include <utility>
#if defined(_OPENMP)
#include <omp.h>
#endif

namespace demps::mps::detail {

/// Eigen runs a row-major sparse product in an OpenMP region of its own (dynamic schedule) whenever the
/// matrix has more than 20000 nonzeros, and the CG's other vector operations in one thread. Below
/// serial_below_nonzeros a product takes tens of microseconds and the region costs more than the second
/// thread saves. Measured on 2 idle threads (docs/results/mps.md, "The anchor"): the 2D anchor dam break
/// (7e4 nonzeros) spends 0.244 s in the enhanced PPE over 200 steps with Eigen's parallel product and 0.214 s
/// on one Eigen thread; the default sheetflow channel (~2e5 nonzeros) 0.68-0.69 s parallel against 0.70-0.74 s
/// serial over 215 steps. Such small systems are solved with Eigen on one thread; the setting is restored
/// afterwards.
inline constexpr Eigen::Index serial_below_nonzeros = 1 << 17;

class EigenThreadsFor {
public:
  explicit EigenThreadsFor(Eigen::Index nonzeros) {
#if defined(_OPENMP)
    if (nonzeros < serial_below_nonzeros && Eigen::nbThreads() > 1) {
      saved_ = Eigen::nbThreads();
      Eigen::setNbThreads(1);
    }
#else
    (void)nonzeros;
#endif
  }
  ~EigenThreadsFor() {
#if defined(_OPENMP)
    // 0 = follow OpenMP again (what Eigen does unless told a number); a number only if one had been set
    if (saved_ > 0) Eigen::setNbThreads(saved_ == omp_get_max_threads() ? 0 : saved_);
#endif
  }
  EigenThreadsFor(const EigenThreadsFor&) = delete;
  EigenThreadsFor& operator=(const EigenThreadsFor&) = delete;

private:
  int saved_ = 0;
};

/// Runs solver (an Eigen IterativeSolverBase already compute()d on A). Counting: Eigen's loop does
/// spmv_per_iteration products with A and as many preconditioner applications per iteration, one product and
/// one application for the initial residual, and we add one product for the true residual of every pass.
template <Scalar T, class EigenSolver>
PpeStats<T> run_eigen_iterative(EigenSolver& solver, const PpeMatrix<T>* A, const PpeVector<T>& b, PpeVector<T>& x,
                                const PpeSolveParams<T>& p, double spmv_per_iteration, double apply_cost,
                                double setup_equivalents) {
  check_system(A, b, x, p);
  Stopwatch clock;
  PpeStats<T> st;
  st.spmv_equivalents = setup_equivalents;
  if (b.size() == 0 || b.squaredNorm() == T(0)) {  // the solution of A x = 0 is x = 0
    x.setZero(b.size());
    st.converged = true;
    st.seconds = clock.seconds();
    return st;
  }
  solver.setTolerance(p.tolerance);
  const EigenThreadsFor threads(A->nonZeros());
  constexpr int max_passes = 4;  // a restart that does not help twice in a row will not help a third time
  for (int pass = 0; pass < max_passes; ++pass) {
    solver.setMaxIterations(p.max_iterations - st.iterations);
    x = solver.solveWithGuess(b, x);
    const int it = static_cast<int>(solver.iterations());
    st.iterations += it;
    st.spmv_equivalents += (1.0 + apply_cost) * (1.0 + spmv_per_iteration * it) + 1.0;
    st.residual = kernels::relative_residual(*A, b, x);
    st.converged = st.residual <= p.tolerance;
    if (st.converged || st.iterations >= p.max_iterations || it == 0) break;
  }
  st.seconds = clock.seconds();
  return st;
}

/// What ConjugateGradient and BiCGSTAB share: an Eigen iterative solver with preconditioner tag Pre, doing
/// SpmvPerIteration products with A per iteration. The policies add only their name.
template <Scalar T, EigenPreconditioner Pre, class EigenSolver, int SpmvPerIteration>
class EigenKrylovPolicy {
public:
  using scalar = T;
  using preconditioner = Pre;

  /// Factorises the preconditioner for A. A must outlive the following solve() calls.
  void compute(const PpeMatrix<T>& A) {
    check_square(A);
    A_ = &A;
    solver_.compute(A);
    setup_ = Pre::setup_cost(A, solver_.preconditioner());
    apply_ = Pre::apply_cost(A, solver_.preconditioner());
  }

  /// Counted cost: setup (once per compute, charged to the first solve after it) + per pass
  /// (1 + apply)(1 + SpmvPerIteration iterations) + 1 for the true residual.
  PpeStats<T> solve(const PpeVector<T>& b, PpeVector<T>& x, const PpeSolveParams<T>& p = {}) {
    const double setup = std::exchange(setup_, 0.0);
    return run_eigen_iterative<T>(solver_, A_, b, x, p, static_cast<double>(SpmvPerIteration), apply_, setup);
  }

private:
  EigenSolver solver_;
  const PpeMatrix<T>* A_ = nullptr;
  double setup_ = 0.0, apply_ = 0.0;
};

}  // namespace demps::mps::detail
