#pragma once
// The distance filter of PairView::for_each_neighbor_filtered, four entries at a time with AVX2 (3D,
// double): gathers the neighbours' positions, takes the minimum image, the squared distance and the
// in-range test for a chunk of a row, and packs the kept entries (index, r_ij, |r_ij|) into small arrays in
// the row's order. The visiting pass then calls its function on the packed entries in a plain loop: the
// kernel arithmetic stays generic and scalar, while the part that cost most (the distances of the list's
// skin entries and a branch on each that mispredicts) goes four wide and branch-free.
//
// Bit for bit what the scalar visit computes: the same IEEE operations in the same order per lane (x_j -
// x_i; the periodic fold as a blend of d - L where d > L/2 and d + L where d < -L/2; (dx dx + dy dy) + dz dz
// as Eigen's squaredNorm adds them; the correctly rounded square root), no FMA (the target is avx2 alone, so
// GCC cannot contract a multiply and an add), and the same keep test, NaN included: !(r2 >= re2) and
// r2 != 0. tests/mps/pair_filter_avx2.test.cpp compares the two visits entry by entry. Built the same way as
// the cell list's AVX2 kernel (neighbor/simd_pack.hpp): GCC only, for a baseline x86-64 translation unit,
// and chosen at run time when the CPU has AVX2; elsewhere the scalar visit runs.
#include "demps/core/types.hpp"
#include "demps/neighbor/simd_pack.hpp"

#include <cmath>
#include <cstdint>

#if defined(DEMPS_NEIGHBOR_AVX2_DISPATCH)
#define DEMPS_PAIR_FILTER_AVX2 1
#endif

namespace demps::mps::detail {

/// Entries of a row filtered per call: the packed arrays live on the visiting thread's stack.
inline constexpr int pair_chunk = 64;

/// The kept entries of one chunk, in row order.
struct PairChunk {
  alignas(32) double dx[pair_chunk], dy[pair_chunk], dz[pair_chunk], r[pair_chunk];
  alignas(32) Index j[pair_chunk];
};

/// What the filter needs of the box: per axis, whether it folds and its period.
struct PairFold {
  bool periodic[3] = {false, false, false};
  double length[3] = {0, 0, 0};
};

#if defined(DEMPS_PAIR_FILTER_AVX2)
/// d - L where d > h, d + L where d < -h (exclusive: the scalar else-if), d elsewhere.
__attribute__((target("avx2"))) inline __m256d fold_lanes_avx2(__m256d d, __m256d L, __m256d h, __m256d mh) noexcept {
  const __m256d gt = _mm256_cmp_pd(d, h, _CMP_GT_OQ), lt = _mm256_cmp_pd(d, mh, _CMP_LT_OQ);
  const __m256d folded = _mm256_blendv_pd(d, _mm256_sub_pd(d, L), gt);
  return _mm256_blendv_pd(folded, _mm256_add_pd(d, L), lt);
}

/// Filters row[0 .. m) (m <= pair_chunk) against the particle at xi: keeps 0 < |r_ij|^2 < re2 (NaN kept, as
/// the scalar visit does) into out. Returns the count.
__attribute__((target("avx2"))) inline int filter_pairs_avx2(const double* x, const Index* row, int m, const double* xi,
                                                       const PairFold& fold, double re2, PairChunk& out) {
  const __m256d xi0 = _mm256_set1_pd(xi[0]), xi1 = _mm256_set1_pd(xi[1]), xi2 = _mm256_set1_pd(xi[2]);
  const __m256d R2 = _mm256_set1_pd(re2), zero = _mm256_setzero_pd();
  const __m256d all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
  __m256d L[3], h[3], mh[3];
  for (int a = 0; a < 3; ++a) {
    L[a] = _mm256_set1_pd(fold.length[a]);
    h[a] = _mm256_set1_pd(0.5 * fold.length[a]);
    mh[a] = _mm256_set1_pd(-0.5 * fold.length[a]);
  }
  const __m128i three = _mm_set1_epi32(3);
  alignas(32) double tx[4], ty[4], tz[4], tr[4];
  int kept = 0, k = 0;
  for (; k + 4 <= m; k += 4) {
    const __m128i jv = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + k));
    const __m128i j3 = _mm_mullo_epi32(jv, three);  // Vec<3, double> is three packed doubles
    // (the masked gather with every lane on: the plain one leaves GCC 12 warning of an undefined source)
    __m256d dx = _mm256_sub_pd(_mm256_mask_i32gather_pd(zero, x, j3, all, 8), xi0);
    __m256d dy = _mm256_sub_pd(_mm256_mask_i32gather_pd(zero, x + 1, j3, all, 8), xi1);
    __m256d dz = _mm256_sub_pd(_mm256_mask_i32gather_pd(zero, x + 2, j3, all, 8), xi2);
    if (fold.periodic[0]) dx = fold_lanes_avx2(dx, L[0], h[0], mh[0]);
    if (fold.periodic[1]) dy = fold_lanes_avx2(dy, L[1], h[1], mh[1]);
    if (fold.periodic[2]) dz = fold_lanes_avx2(dz, L[2], h[2], mh[2]);
    const __m256d r2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
    const __m256d keep = _mm256_and_pd(_mm256_cmp_pd(r2, R2, _CMP_NGE_UQ), _mm256_cmp_pd(r2, zero, _CMP_NEQ_UQ));
    const unsigned mask = unsigned(_mm256_movemask_pd(keep));
    if (mask == 0) continue;
    _mm256_store_pd(tx, dx);
    _mm256_store_pd(ty, dy);
    _mm256_store_pd(tz, dz);
    _mm256_store_pd(tr, _mm256_sqrt_pd(r2));
    for (int l = 0; l < 4; ++l) {  // branch-free packing: every lane is written, the kept ones advance
      out.dx[kept] = tx[l];
      out.dy[kept] = ty[l];
      out.dz[kept] = tz[l];
      out.r[kept] = tr[l];
      out.j[kept] = row[k + l];
      kept += int(mask >> l & 1u);
    }
  }
  for (; k < m; ++k) {  // the last 0-3 entries, the scalar way
    const double* xj = x + 3 * static_cast<std::ptrdiff_t>(row[k]);
    double d[3];
    for (int a = 0; a < 3; ++a) {
      d[a] = xj[a] - xi[a];
      if (fold.periodic[a]) {
        if (d[a] > 0.5 * fold.length[a]) d[a] -= fold.length[a];
        else if (d[a] < -0.5 * fold.length[a]) d[a] += fold.length[a];
      }
    }
    const double r2 = (d[0] * d[0] + d[1] * d[1]) + d[2] * d[2];
    if (r2 >= re2 || r2 == 0.0) continue;
    out.dx[kept] = d[0];
    out.dy[kept] = d[1];
    out.dz[kept] = d[2];
    out.r[kept] = std::sqrt(r2);
    out.j[kept++] = row[k];
  }
  return kept;
}
#endif

}  // namespace demps::mps::detail
