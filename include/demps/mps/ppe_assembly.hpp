#pragma once
// Assembly of the pressure Poisson equation (eq. 10) as A p = b with A = -L (symmetric positive definite):
// one unknown per fluid or wall particle that is not on the free surface; surface particles are Dirichlet
// p = 0 (their column drops out, their coupling stays on the diagonal); dummy particles are not in the
// equation. Row i:  sum_{j carries p} L_ij p_i - sum_{j unknown} L_ij p_j + c_i p_i = -(rho_i/dt) s_i,
// where c_i = rho_i/(dt^2 K) is the optional weak-compressibility term (K the bulk modulus; 0 = off).
// The matrix is filled in compressed-row form in one parallel pass over the neighbours: each thread stages
// its contiguous block of rows, and the blocks are copied into A in order. A pair whose Laplacian coefficient
// is exactly zero (HL's clipped lobe: r < re/2 with Wendland in 3D, 15 % of the pairs) gets no entry.
//
// PpeDensity::pair divides each pair's coefficient by a pair density instead of scaling row i by rho_i:
// row i: sum_j L_ij beta_ij (p_i - p_j) + p_i / (dt^2 K) = -s_i / dt, beta_ij = (1/rho_i + 1/rho_j) / 2,
// the discrete div(grad p / rho): a pressure difference moves both particles of a pair, each by 1/rho. With
// one density it is the row form divided by rho (the same solution). Where densities jump (the coupling's
// PressureShare::pore: rho / (1 - phi) next to pure water) the row form lets a heavy particle's density
// error drive a pressure that mostly moves its light neighbours.
//
// PpeRows::stable keeps a row for every particle that carries pressure, surface ones included: a surface
// row is the identity with b = 0 and x = 0 (so p = 0 there, the same solution), and its column still drops
// out of the other rows. The rows are then the particles in storage order whatever the free surface does
// from step to step, which lets a solver keep a setup made for an earlier matrix (the AMG hierarchy: its
// aggregates are sets of rows). PpeRows::unknowns (the default) numbers only the unknowns: a smaller system.
#include "demps/core/parallel.hpp"
#include "demps/core/types.hpp"
#include "demps/kernel/kernel_concept.hpp"
#include "demps/mps/laplacian.hpp"
#include "demps/mps/pair_view.hpp"
#include "demps/mps/ppe_solver_concept.hpp"
#include "demps/mps/sparse_storage.hpp"

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

namespace demps::mps {

template <Scalar T>
struct PpeSystem {
  PpeMatrix<T> A;
  PpeVector<T> b;
  PpeVector<T> x;               ///< warm start on entry to the solver, solution after
  std::vector<Index> row_of;    ///< particle -> row, -1 if not an unknown
  std::vector<Index> particle;  ///< row -> particle
  std::vector<Index> row_nnz;   ///< scratch: nonzeros per row
  /// scratch, per particle: its column in the rows of its neighbours, or no_column (a Dirichlet
  /// neighbour: surface, or no row) or dummy_column (not in the equation at all). One lookup per pair for
  /// what took three (kind, row_of, surface).
  std::vector<Index> column;
  static constexpr Index no_column = -1, dummy_column = -2;
  std::vector<T> inv_rho;       ///< scratch: 1 / rho per particle (PpeDensity::pair)
  struct alignas(64) Stage {  // a cache line each (the threads write their own `used`)
    std::vector<Index> col;      // sized to the block's bound once, then reused: no push_back per entry
    std::vector<T> val;
    std::size_t used = 0;        // entries of this step
  };
  std::vector<Stage> stage;     ///< scratch: each thread's rows before they are copied into A
};

/// Which particles get a row of the PPE (file comment).
enum class PpeRows { unknowns, stable };

/// Where the density enters the PPE (file comment): eq. (10)'s dt / rho_i per row, or a pair density.
enum class PpeDensity { row, pair };

/// Builds the unknown map, the matrix, the right-hand side and the warm start (from p).
template <kernel::Kernel K, class Lap, int D = K::dim, Scalar T = typename K::scalar>
  requires LaplacianScheme<Lap, K>
void assemble_ppe(const K& k, const Lap& lap, const PairView<D, T>& v, std::span<const std::uint8_t> surface,
                  std::span<const T> source, std::span<const T> rho, std::span<const T> p, T dt,
                  T inv_bulk_modulus, PpeSystem<T>& sys, PpeRows layout = PpeRows::unknowns,
                  PpeDensity density = PpeDensity::pair) {
  const std::size_t N = v.size();
  const bool stable = layout == PpeRows::stable;
  sys.row_of.assign(N, -1);
  sys.particle.clear();
  for (std::size_t i = 0; i < N; ++i)
    if (v.kind_of(i) != ParticleKind::Dummy && (stable || !surface[i])) {
      sys.row_of[i] = static_cast<Index>(sys.particle.size());
      sys.particle.push_back(static_cast<Index>(i));
    }
  const auto rows = static_cast<std::ptrdiff_t>(sys.particle.size());
  const bool pair = density == PpeDensity::pair;
  if (pair) {
    sys.inv_rho.resize(N);
    const auto n = static_cast<std::ptrdiff_t>(N);
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
    for (std::ptrdiff_t i = 0; i < n; ++i) sys.inv_rho[std::size_t(i)] = T(1) / rho[std::size_t(i)];
  }
  sys.column.resize(N);
  {
    const auto n = static_cast<std::ptrdiff_t>(N);
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
    for (std::ptrdiff_t jj = 0; jj < n; ++jj) {
      const auto j = std::size_t(jj);
      sys.column[j] = v.kind_of(j) == ParticleKind::Dummy ? PpeSystem<T>::dummy_column
                      : (sys.row_of[j] < 0 || surface[j])  ? PpeSystem<T>::no_column
                                                            : sys.row_of[j];
    }
  }
  sys.row_nnz.assign(std::size_t(rows), 0);
  sys.b.resize(rows);
  sys.x.resize(rows);
  sys.stage.resize(std::size_t(parallel::max_threads()));
  PpeMatrix<T>& A = sys.A;
  Index* inner = nullptr;
  T* val = nullptr;
  const T re = k.radius();
#if defined(_OPENMP)
#pragma omp parallel
#endif
  {
    // Each thread builds its block of rows into its own stage, in order; the blocks are then copied into
    // A one after the other, so A does not depend on the thread count.
    const auto [lo, hi] = parallel::block_of(rows, parallel::thread_id(), parallel::team_size());
    auto& st = sys.stage[std::size_t(parallel::thread_id())];
    {  // at most one entry per pair visited, plus the diagonal
      std::size_t bound = 0;
      for (std::ptrdiff_t r = lo; r < hi; ++r) bound += v.row_length(std::size_t(sys.particle[std::size_t(r)]), re) + 1;
      if (st.col.size() < bound) {
        st.col.resize(bound + bound / 20);
        st.val.resize(bound + bound / 20);
      }
    }
    Index* const col = st.col.data();
    T* const value = st.val.data();
    std::size_t at = 0;
    for (std::ptrdiff_t r = lo; r < hi; ++r) {
      const auto i = std::size_t(sys.particle[std::size_t(r)]);
      const std::size_t first = at;
      if (surface[i]) {  // stable layout: p_i = 0 as an identity row
        col[at] = static_cast<Index>(r);
        value[at++] = T(1);
        sys.b[r] = T(0);
        sys.x[r] = T(0);
        sys.row_nnz[std::size_t(r)] = 1;
        continue;
      }
      // Neighbour rows are sorted by particle index and row_of is increasing, so columns come out sorted;
      // the diagonal is inserted at its place.
      std::size_t diag_pos = SIZE_MAX;
      const T inv_rho_i = pair ? sys.inv_rho[i] : T(0);
      T diag = (pair ? T(1) : rho[i]) * inv_bulk_modulus / (dt * dt);
      v.for_each_neighbor_distance(i, re, [&](std::size_t j, T rr) {
        const Index cj = sys.column[j];
        if (cj == PpeSystem<T>::dummy_column) return;
        const T c = lap.coefficient(k, rr);
        if (c == T(0)) return;  // no coupling (HL's clipped lobe, laplacian.hpp): no entry, no diagonal part
        const T L = pair ? c * T(0.5) * (inv_rho_i + sys.inv_rho[j]) : c;
        diag += L;
        if (cj < 0) return;  // a Dirichlet neighbour: its part stays on the diagonal
        if (diag_pos == SIZE_MAX && cj > r) {
          diag_pos = at;
          col[at++] = static_cast<Index>(r);
        }
        col[at] = cj;
        value[at++] = -L;
      });
      if (diag_pos == SIZE_MAX) {
        diag_pos = at;
        col[at++] = static_cast<Index>(r);
      }
      value[diag_pos] = diag;
      sys.row_nnz[std::size_t(r)] = static_cast<Index>(at - first);
      sys.b[r] = -(pair ? T(1) : rho[i]) / dt * source[i];
      sys.x[r] = p[i];
    }
    st.used = at;
#if defined(_OPENMP)
#pragma omp barrier
#pragma omp single
#endif
    {
      A.resize(rows, rows);  // keeps A's storage (size 0)
      Index nnz = 0;
      for (std::ptrdiff_t r = 0; r < rows; ++r) nnz += sys.row_nnz[std::size_t(r)];
      resize_nonzeros_for_refill(A, nnz);
      Index* outer = A.outerIndexPtr();
      outer[0] = 0;
      for (std::ptrdiff_t r = 0; r < rows; ++r) outer[r + 1] = outer[r] + sys.row_nnz[std::size_t(r)];
      inner = A.innerIndexPtr();
      val = A.valuePtr();
    }  // (implicit barrier)
    if (lo < hi) {
      const auto to = std::size_t(A.outerIndexPtr()[lo]);
      std::copy(col, col + st.used, inner + to);
      std::copy(value, value + st.used, val + to);
    }
  }
}

}  // namespace demps::mps
