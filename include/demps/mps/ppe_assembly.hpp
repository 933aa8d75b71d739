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
  std::vector<T> inv_rho;       ///< scratch: 1 / rho per particle (PpeDensity::pair)
  struct alignas(64) Stage {  // a cache line each: every push_back writes the vector's end pointer
    std::vector<Index> col;
    std::vector<T> val;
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
    st.col.clear();
    st.val.clear();
    for (std::ptrdiff_t r = lo; r < hi; ++r) {
      const auto i = std::size_t(sys.particle[std::size_t(r)]);
      const std::size_t first = st.col.size();
      if (surface[i]) {  // stable layout: p_i = 0 as an identity row
        st.col.push_back(static_cast<Index>(r));
        st.val.push_back(T(1));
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
      v.for_each_neighbor(i, re, [&](std::size_t j, const Vec<D, T>&, T rr) {
        if (v.kind_of(j) == ParticleKind::Dummy) return;
        const T c = lap.coefficient(k, rr);
        if (c == T(0)) return;  // no coupling (HL's clipped lobe, laplacian.hpp): no entry, no diagonal part
        const T L = pair ? c * T(0.5) * (inv_rho_i + sys.inv_rho[j]) : c;
        diag += L;
        const Index cj = sys.row_of[j];
        if (cj < 0 || surface[j]) return;
        if (diag_pos == SIZE_MAX && cj > r) {
          diag_pos = st.col.size();
          st.col.push_back(static_cast<Index>(r));
          st.val.push_back(T(0));
        }
        st.col.push_back(cj);
        st.val.push_back(-L);
      });
      if (diag_pos == SIZE_MAX) {
        diag_pos = st.col.size();
        st.col.push_back(static_cast<Index>(r));
        st.val.push_back(T(0));
      }
      st.val[diag_pos] = diag;
      sys.row_nnz[std::size_t(r)] = static_cast<Index>(st.col.size() - first);
      sys.b[r] = -(pair ? T(1) : rho[i]) / dt * source[i];
      sys.x[r] = p[i];
    }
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
      const auto at = std::size_t(A.outerIndexPtr()[lo]);
      std::copy(st.col.begin(), st.col.end(), inner + at);
      std::copy(st.val.begin(), st.val.end(), val + at);
    }
  }
}

}  // namespace demps::mps
