#pragma once
// The smoothed-aggregation multigrid hierarchy used as the preconditioner of AmgConjugateGradient: levels
// A_0 = A, A_{l+1} = R_l A_l P_l (Galerkin, R = P^T), a damped Jacobi smoother on every level (or SPAI-0)
// and a dense LDLT on the coarsest. One application is a symmetric V(pre, post)-cycle, so the preconditioner is symmetric positive
// definite and CG applies. The hierarchy stores its matrices in scalar S (float by default in the policy):
// products with A are memory bound and a float preconditioner moves 8 instead of 12 bytes per nonzero, while
// the outer CG keeps the solution and the residual in the solver's scalar.
#include "demps/core/errors.hpp"
#include "demps/core/timer.hpp"
#include "demps/mps/ppe_solvers/amg/aggregation.hpp"
#include "demps/mps/ppe_solvers/amg/prolongator.hpp"
#include "demps/mps/ppe_solvers/amg/sparse_product.hpp"
#include "demps/mps/ppe_solvers/amg/spectral_radius.hpp"
#include "demps/mps/ppe_solvers/parallel_kernels.hpp"
#include "demps/mps/sparse_storage.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <utility>
#include <vector>

namespace demps::mps {

/// What compute() rebuilds on the steps between two full rebuilds (see AmgParams::rebuild_every).
enum class AmgRefresh {
  galerkin,   ///< keep aggregates and prolongators, recompute A_l = R A P on every level, smoothers, coarse LDLT
  fine_only,  ///< keep the whole coarse hierarchy, take the new fine matrix and its smoother only
};

/// Parameters of the smoothed-aggregation hierarchy, validated by validate().
struct AmgParams {
  double strength = 0.25;                ///< theta of the strength test, in (0, 1)
  /// omega rho of the prolongator smoothing, in [0, 2) (0: plain, unsmoothed aggregation). With the default rho bound (Gershgorin: 2 for these
  /// M-matrices, against a true rho(D^-1 A) of 1.31 at re = 2.1 l0 and 1.17 at 3.1 l0) 1.8 gives omega = 0.9;
  /// the textbook 4/3 / rho on that bound under-smooths P (16 instead of 14 iterations at re = 2.1 l0).
  double prolongator_omega = 1.8;
  /// Jacobi damping times rho(D^-1 A), in [0, 2); 0 (default): SPAI-0, a_ii / sum_j a_ij^2, which needs no
  /// estimate of rho and is close to undamped Jacobi for rows with many small off-diagonals.
  double smoother_omega = 0.0;
  /// Power iterations for rho(D^-1 A) per level; 0 (default): Gershgorin's bound, which costs nothing. The
  /// estimate converges slowly on these spectra (15 iterations still ~12 % low) and bought <= 2 iterations.
  int power_iterations = 0;
  Index max_coarse = 400;                ///< coarsest level solved by dense LDLT at or below this many rows
  int max_levels = 12;                   ///< including the fine level, >= 2
  int pre_sweeps = 1, post_sweeps = 1;   ///< smoother sweeps; equal counts keep the cycle symmetric
  /// Full rebuild at every k-th compute() (1: every step). Between rebuilds the hierarchy is refreshed as
  /// `refresh` says. Measured (docs/results/ppe.md): a hierarchy kept for 10 steps of a drifting lattice
  /// needs no more iterations than a fresh one, and the full setup costs ~15 counted (~77 measured)
  /// products with A, 2.7 solves at paper scale. In the coupled channel a hierarchy kept for 30 steps
  /// needs 3 % more iterations and the PPE takes 19 % less time than with 10 (docs/results/ppe.md,
  /// "Session 19"); rebuild_growth still rebuilds a hierarchy that has gone stale sooner.
  int rebuild_every = 30;
  AmgRefresh refresh = AmgRefresh::fine_only;
  /// Rebuild at the next compute() when a solve on a kept hierarchy needs more than
  /// rebuild_growth * (iterations of the first solve after the last rebuild) + 2 iterations: a guard for a
  /// matrix that changed more than a step's drift (e.g. particles reordered). In [1, inf).
  double rebuild_growth = 1.5;
};

inline void validate(const AmgParams& p) {
  check::in_right_open("AmgParams::strength", p.strength, 0.0, 1.0);
  check::in_right_open("AmgParams::prolongator_omega", p.prolongator_omega, 0.0, 2.0);
  check::in_right_open("AmgParams::smoother_omega", p.smoother_omega, 0.0, 2.0);
  if (p.power_iterations < 0 || p.power_iterations > 100)
    throw InvalidParameter("AmgParams::power_iterations", fmt::format("{}", p.power_iterations), "[0, 100]");
  if (p.max_coarse < 1)
    throw InvalidParameter("AmgParams::max_coarse", fmt::format("{}", p.max_coarse), "an integer >= 1");
  if (p.max_levels < 2)
    throw InvalidParameter("AmgParams::max_levels", fmt::format("{}", p.max_levels), "an integer >= 2");
  if (p.pre_sweeps < 1 || p.post_sweeps != p.pre_sweeps)
    throw InvalidParameter("AmgParams::pre_sweeps/post_sweeps", fmt::format("{}/{}", p.pre_sweeps, p.post_sweeps),
                           "equal counts >= 1 (a symmetric cycle, as CG needs)");
  if (p.rebuild_every < 1)
    throw InvalidParameter("AmgParams::rebuild_every", fmt::format("{}", p.rebuild_every), "an integer >= 1");
  if (!(p.rebuild_growth >= 1.0) || !std::isfinite(p.rebuild_growth))
    throw InvalidParameter("AmgParams::rebuild_growth", fmt::format("{}", p.rebuild_growth), "a finite value >= 1");
}

namespace amg {

template <Scalar S>
class Hierarchy {
public:
  using Matrix = CsrMatrix<S>;
  using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;

  /// Wall seconds of the phases of the last build/refresh (for the benchmark's breakdown).
  struct SetupTimes {
    double convert = 0, aggregate = 0, prolongator = 0, galerkin = 0, smoother = 0, coarse = 0;
  };

  struct Level {
    Matrix A, P, R;   // P, R: to and from the next coarser level (empty on the coarsest)
    Matrix AP;        // A P from the last Galerkin product, reused by the first post-smoothing sweep
    Vector smoother;  // omega / (rho a_ii), or SPAI-0: a_ii / sum_j a_ij^2 (Broeker & Grote 2002)
    S rho = S(0);     // estimate of rho(D^-1 A) from the last build
    Vector b, x, t;   // work vectors of the cycle
  };

  explicit Hierarchy(AmgParams p = {}) : p_(p) {
    validate(p_);
    levels_.reserve(static_cast<std::size_t>(p_.max_levels));  // references to levels stay valid while building
  }

  /// The fine matrix A_0 = A converted to S, into storage kept from the last step (Eigen 3.4's SparseMatrix
  /// has no move constructor: copies and fresh allocations of a 10^6-10^7 nonzero matrix would cost more
  /// than the products). Call one of build / refresh_galerkin / replace_fine after it.
  template <class T>
  void set_fine(const Eigen::SparseMatrix<T, Eigen::RowMajor, Index>& A) {
    if (levels_.empty()) levels_.emplace_back();
    Stopwatch clock;
    Matrix& F = levels_[0].A;
    const Index n = static_cast<Index>(A.rows());
    if (F.rows() != n || F.cols() != n) F.resize(n, n);
    resize_nonzeros_for_refill(F, static_cast<Index>(A.nonZeros()));
    fine_diag_.resize(n);
    fine_sq_.resize(n);
    // The smoother's row quantities come with the conversion: one pass over A instead of two.
    kernels::for_blocks(n, [&](Index lo, Index hi, int) {
      for (Index i = lo; i < hi; ++i) {
        F.outerIndexPtr()[i + 1] = A.outerIndexPtr()[i + 1];
        S diag = S(0), sq = S(0);
        for (Index k = A.outerIndexPtr()[i]; k < A.outerIndexPtr()[i + 1]; ++k) {
          const Index j = A.innerIndexPtr()[k];
          const S a = static_cast<S>(A.valuePtr()[k]);
          F.innerIndexPtr()[k] = j;
          F.valuePtr()[k] = a;
          sq += a * a;
          if (j == i) diag = a;
        }
        fine_diag_[i] = diag;
        fine_sq_[i] = sq;
      }
    });
    F.outerIndexPtr()[0] = 0;
    work_ = static_cast<double>(A.nonZeros());
    times_ = SetupTimes{};
    times_.convert = clock.seconds();
  }

  /// Full setup on the fine matrix given to set_fine: aggregates, prolongators, Galerkin products, smoothers,
  /// coarse factorisation.
  void build() {
    levels_.resize(1);
    const S theta = static_cast<S>(p_.strength);
    while (static_cast<int>(levels_.size()) < p_.max_levels && levels_.back().A.rows() > p_.max_coarse) {
      Level& L = levels_.back();
      Stopwatch clock;
      const auto m = row_max_offdiagonal(L.A);
      const Aggregates agg = aggregate(L.A, m, theta);
      work_ += 2.0 * static_cast<double>(L.A.nonZeros());
      times_.aggregate += clock.seconds();
      clock.restart();
      // Stop when aggregation no longer coarsens (the coarse level would cost as much as this one).
      if (agg.count == 0 || agg.count > L.A.rows() / 2) break;
      const auto d = filtered_diagonal(L.A, m, theta);
      estimate_rho(L, m, d, theta);
      const S omega = static_cast<S>(p_.prolongator_omega) / L.rho;
      L.P = smoothed_prolongator(L.A, agg, m, d, theta, omega, &work_);
      L.R = L.P.transpose();  // Eigen's transpose-and-compress: serial, O(nnz(P))
      work_ += 2.0 * static_cast<double>(L.A.nonZeros()) + static_cast<double>(L.P.nonZeros());
      times_.prolongator += clock.seconds();
      levels_.emplace_back();
      galerkin(L, levels_.back().A);
    }
    finish();
  }

  /// Keeps the prolongators and recomputes every coarse operator from the new fine matrix.
  void refresh_galerkin() {
    for (std::size_t l = 0; l + 1 < levels_.size(); ++l) galerkin(levels_[l], levels_[l + 1].A);
    finish();
  }

  /// Keeps every coarse level as it is and takes the new fine matrix (and its smoother) only.
  void replace_fine() {
    Stopwatch clock;
    make_smoother(levels_[0]);
    times_.smoother += clock.seconds();
  }

  const SetupTimes& setup_times() const noexcept { return times_; }

  /// True once build() has run (set_fine alone leaves a hierarchy without coarse levels).
  bool built() const noexcept { return built_; }

  Index rows() const noexcept { return levels_.empty() ? 0 : static_cast<Index>(levels_[0].A.rows()); }
  const std::vector<Level>& levels() const noexcept { return levels_; }
  const AmgParams& params() const noexcept { return p_; }

  /// Multiply-adds of the last build/refresh in units of nnz(A_0) (the counted setup cost).
  double setup_spmv_equivalents() const noexcept { return work_ / fine_nnz(); }

  /// Counted cost of one apply() in units of nnz(A_0): per level (pre + post - 1) products with A_l (the
  /// first pre-sweep from zero is free, the residual before restriction is not, the first post-sweep uses
  /// A P instead of A), P, R and A P once each, the dense coarse solve as n_c^2.
  double cycle_spmv_equivalents() const noexcept {
    double w = 0;
    for (std::size_t l = 0; l + 1 < levels_.size(); ++l) {
      const auto& L = levels_[l];
      w += static_cast<double>(p_.pre_sweeps + p_.post_sweeps - 1) * static_cast<double>(L.A.nonZeros()) +
           static_cast<double>(L.P.nonZeros() + L.R.nonZeros() + L.AP.nonZeros());
    }
    const double nc = static_cast<double>(levels_.back().A.rows());
    return (w + nc * nc) / fine_nnz();
  }

  /// sum_l nnz(A_l) / nnz(A_0): the memory and smoothing cost of the coarse levels relative to the fine one.
  double operator_complexity() const noexcept {
    double w = 0;
    for (const auto& L : levels_) w += static_cast<double>(L.A.nonZeros());
    return w / fine_nnz();
  }

  /// z = M r: one V-cycle from a zero initial guess.
  template <class VR, class VZ>
  void apply(const VR& r, VZ& z) {
    Level& F = levels_[0];
    const Index n = static_cast<Index>(F.A.rows());
    kernels::for_blocks(n, [&](Index lo, Index hi, int) {
      for (Index i = lo; i < hi; ++i) F.b[i] = static_cast<S>(r[i]);
    });
    cycle(0);
    kernels::for_blocks(n, [&](Index lo, Index hi, int) {
      for (Index i = lo; i < hi; ++i) z[i] = static_cast<typename VZ::Scalar>(F.x[i]);
    });
  }

private:
  double fine_nnz() const noexcept {
    return levels_.empty() || levels_[0].A.nonZeros() == 0 ? 1.0 : static_cast<double>(levels_[0].A.nonZeros());
  }

  void galerkin(Level& L, Matrix& coarse) {
    Stopwatch clock;
    Matrix AP = multiply(L.A, L.P, &work_);
    L.AP.swap(AP);
    Matrix RAP = multiply(L.R, L.AP, &work_);
    coarse.swap(RAP);
    times_.galerkin += clock.seconds();
  }

  void estimate_rho(Level& L, const std::vector<S>& m, const std::vector<S>& d, S theta) {
    if (p_.power_iterations > 0) {
      // The quotient approaches rho from below; 5 % over keeps the damped smoother on the safe side.
      L.rho = S(1.05) * spectral_radius_dinv_a(L.A, p_.power_iterations);
      work_ += static_cast<double>(p_.power_iterations) * static_cast<double>(L.A.nonZeros());
    } else {
      L.rho = filtered_gershgorin(L.A, m, d, theta);
    }
    if (!(L.rho > S(0))) L.rho = S(1);
  }

  void make_smoother(Level& L) {
    const Index n = static_cast<Index>(L.A.rows());
    const bool jacobi = p_.smoother_omega > 0;
    if (jacobi && !(L.rho > S(0))) {  // a level without a build-time estimate (the coarsest): estimate now
      L.rho = p_.power_iterations > 0 ? S(1.05) * spectral_radius_dinv_a(L.A, p_.power_iterations) : S(2);
      if (!(L.rho > S(0))) L.rho = S(1);
    }
    const S omega = static_cast<S>(p_.smoother_omega) / L.rho;
    if (L.smoother.size() != n) {
      L.smoother.resize(n);
      L.b.setZero(n);
      L.x.setZero(n);
      L.t.setZero(n);
    }
    const bool fine = &L == levels_.data();  // set_fine already has the row sums
    kernels::for_blocks(n, [&](Index lo, Index hi, int) {
      for (Index i = lo; i < hi; ++i) {
        S diag = S(0), sq = S(0);
        if (fine) {
          diag = fine_diag_[i];
          sq = fine_sq_[i];
        } else {
          for (Index k = L.A.outerIndexPtr()[i]; k < L.A.outerIndexPtr()[i + 1]; ++k) {
            const S a = L.A.valuePtr()[k];
            sq += a * a;
            if (L.A.innerIndexPtr()[k] == i) diag = a;
          }
        }
        if (jacobi)
          L.smoother[i] = diag != S(0) ? omega / diag : S(0);
        else
          L.smoother[i] = sq > S(0) ? diag / sq : S(0);
      }
    });
    if (!fine) work_ += static_cast<double>(L.A.nonZeros());
  }

  void finish() {
    built_ = true;
    Stopwatch clock;
    for (auto& L : levels_) make_smoother(L);
    times_.smoother += clock.seconds();
    clock.restart();
    const Matrix& C = levels_.back().A;
    const Eigen::MatrixXd dense = Eigen::MatrixXd(C.template cast<double>());
    coarse_.compute(dense);
    if (coarse_.info() != Eigen::Success)
      throw NumericalFailure("coarsest multigrid level is not positive semi-definite", -1, 0.0);
    const double nc = static_cast<double>(C.rows());
    work_ += nc * nc * nc / 3.0;
    times_.coarse += clock.seconds();
  }

  // x_l = (approximately) A_l^{-1} b_l; b_l and x_l are the level's work vectors.
  void cycle(std::size_t l) {
    Level& L = levels_[l];
    const Index n = static_cast<Index>(L.A.rows());
    if (l + 1 == levels_.size()) {
      const Eigen::VectorXd xc = coarse_.solve(L.b.template cast<double>());
      L.x = xc.template cast<S>();
      return;
    }
    // Pre-smoothing from x = 0: the first sweep is x = M b; later ones x += M (b - A x).
    kernels::for_blocks(n, [&](Index lo, Index hi, int) {
      for (Index i = lo; i < hi; ++i) L.x[i] = L.smoother[i] * L.b[i];
    });
    for (int s = 1; s < p_.pre_sweeps; ++s) sweep(L);
    // Residual, restricted to the coarse right-hand side.
    Level& C = levels_[l + 1];
    kernels::for_blocks(n, [&](Index lo, Index hi, int) {
      for (Index i = lo; i < hi; ++i) L.t[i] = L.b[i] - kernels::row_dot(L.A, i, L.x);
    });
    kernels::spmv(L.R, L.t, C.b);
    cycle(l + 1);
    // Prolongation and the first post-sweep in one pass without a product with A: after x += P e the
    // residual is b - A x - A P e = t - (A P) e, and A P (from the Galerkin product) has far fewer entries per
    // row than A (18 against 32 at re = 2.1 l0, ~35 against 116 at 3.1 l0). With AmgRefresh::fine_only, A P
    // is the previous matrix's: the residual seen by this sweep is then off by the step's change of A, which
    // the flexible CG absorbs (the returned residual is always recomputed from A).
    kernels::for_blocks(n, [&](Index lo, Index hi, int) {
      for (Index i = lo; i < hi; ++i)
        L.x[i] += kernels::row_dot(L.P, i, C.x) + L.smoother[i] * (L.t[i] - kernels::row_dot(L.AP, i, C.x));
    });
    for (int s = 1; s < p_.post_sweeps; ++s) sweep(L);
  }

  // One Jacobi-type sweep x <- x + M (b - A x), into t and swapped (an in-place update would be Gauss-Seidel
  // in an order set by the thread blocks: not symmetric and not thread-count independent).
  void sweep(Level& L) {
    kernels::for_blocks(static_cast<Index>(L.A.rows()), [&](Index lo, Index hi, int) {
      for (Index i = lo; i < hi; ++i) L.t[i] = L.x[i] + L.smoother[i] * (L.b[i] - kernels::row_dot(L.A, i, L.x));
    });
    L.x.swap(L.t);
  }

  AmgParams p_;
  std::vector<Level> levels_;
  Eigen::LDLT<Eigen::MatrixXd> coarse_;
  double work_ = 0;
  SetupTimes times_;
  Vector fine_diag_, fine_sq_;  // a_ii and sum_j a_ij^2 of the fine rows, from set_fine
  bool built_ = false;
};

}  // namespace amg
}  // namespace demps::mps
