#pragma once
// The few packed operations the cell-list distance filter needs: load, subtract, multiply, add, compare to
// a bit mask. SSE2 (every x86-64) or AVX when the translation unit is compiled for it; one lane otherwise.
// The filter is a pre-test only: its decisions near the cutoff are re-checked with the reference criterion,
// so the lane width never changes which pairs are found.
#include <cstdint>

#if defined(__AVX__) || defined(__SSE2__)
#include <immintrin.h>
#endif

namespace demps::neighbor::detail {

/// Compress table for packs of W lanes: for a lane mask m, lane[m] lists the set lanes first (the rest is
/// padding) and count[m] is their number. Appending the accepted indices of a pack j..j+W-1 is then one
/// W-wide store of j + lane[m] and one add, instead of W dependent scalar steps.
template <int W>
struct Compress {
  alignas(32) std::int32_t lane[1 << W][W]{};
  std::int32_t count[1 << W]{};
  constexpr Compress() {
    for (int m = 0; m < (1 << W); ++m) {
      int c = 0;
      for (int k = 0; k < W; ++k)
        if (m >> k & 1) lane[m][c++] = k;
      for (int k = c; k < W; ++k) lane[m][k] = W - 1;
      count[m] = c;
    }
  }
};
template <int W>
inline constexpr Compress<W> compress_table{};

/// out[0 .. W) = j + lane[m] (the first count[m] entries matter); returns count[m].
template <int W>
inline int append_lanes(std::int32_t* out, std::int32_t j, unsigned m) noexcept {
  const auto& t = compress_table<W>;
#if defined(__SSE2__)
  if constexpr (W == 4) {
    const __m128i v = _mm_add_epi32(_mm_set1_epi32(j), _mm_load_si128(reinterpret_cast<const __m128i*>(t.lane[m])));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), v);
    return t.count[m];
  } else if constexpr (W == 8) {
    const __m128i jj = _mm_set1_epi32(j);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out),
                     _mm_add_epi32(jj, _mm_load_si128(reinterpret_cast<const __m128i*>(t.lane[m]))));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 4),
                     _mm_add_epi32(jj, _mm_load_si128(reinterpret_cast<const __m128i*>(t.lane[m] + 4))));
    return t.count[m];
  }
#endif
  for (int k = 0; k < W; ++k) out[k] = j + t.lane[m][k];
  return t.count[m];
}

/// One lane: the portable fallback (and long double).
template <class F>
struct Pack {
  using V = F;
  static constexpr int width = 1;
  static V set1(F a) noexcept { return a; }
  static V load(const F* p) noexcept { return *p; }
  static V sub(V a, V b) noexcept { return a - b; }
  static V add(V a, V b) noexcept { return a + b; }
  static V mul(V a, V b) noexcept { return a * b; }
  /// a with L subtracted where a > h and added where a < -h (the minimum image of a in [-h, h]).
  static V fold(V a, V L, V h) noexcept {
    a = a > h ? a - L : a;
    return a < -h ? a + L : a;
  }
  static unsigned less(V a, V b) noexcept { return a < b ? 1u : 0u; }
};

#if defined(__AVX__)
template <>
struct Pack<double> {
  using V = __m256d;
  static constexpr int width = 4;
  static V set1(double a) noexcept { return _mm256_set1_pd(a); }
  static V load(const double* p) noexcept { return _mm256_loadu_pd(p); }
  static V sub(V a, V b) noexcept { return _mm256_sub_pd(a, b); }
  static V add(V a, V b) noexcept { return _mm256_add_pd(a, b); }
  static V mul(V a, V b) noexcept { return _mm256_mul_pd(a, b); }
  static V fold(V a, V L, V h) noexcept {
    a = _mm256_sub_pd(a, _mm256_and_pd(_mm256_cmp_pd(a, h, _CMP_GT_OQ), L));
    const V mh = _mm256_sub_pd(_mm256_setzero_pd(), h);
    return _mm256_add_pd(a, _mm256_and_pd(_mm256_cmp_pd(a, mh, _CMP_LT_OQ), L));
  }
  static unsigned less(V a, V b) noexcept { return unsigned(_mm256_movemask_pd(_mm256_cmp_pd(a, b, _CMP_LT_OQ))); }
};
template <>
struct Pack<float> {
  using V = __m256;
  static constexpr int width = 8;
  static V set1(float a) noexcept { return _mm256_set1_ps(a); }
  static V load(const float* p) noexcept { return _mm256_loadu_ps(p); }
  static V sub(V a, V b) noexcept { return _mm256_sub_ps(a, b); }
  static V add(V a, V b) noexcept { return _mm256_add_ps(a, b); }
  static V mul(V a, V b) noexcept { return _mm256_mul_ps(a, b); }
  static V fold(V a, V L, V h) noexcept {
    a = _mm256_sub_ps(a, _mm256_and_ps(_mm256_cmp_ps(a, h, _CMP_GT_OQ), L));
    const V mh = _mm256_sub_ps(_mm256_setzero_ps(), h);
    return _mm256_add_ps(a, _mm256_and_ps(_mm256_cmp_ps(a, mh, _CMP_LT_OQ), L));
  }
  static unsigned less(V a, V b) noexcept { return unsigned(_mm256_movemask_ps(_mm256_cmp_ps(a, b, _CMP_LT_OQ))); }
};
#elif defined(__SSE2__)
template <>
struct Pack<double> {
  using V = __m128d;
  static constexpr int width = 2;
  static V set1(double a) noexcept { return _mm_set1_pd(a); }
  static V load(const double* p) noexcept { return _mm_loadu_pd(p); }
  static V sub(V a, V b) noexcept { return _mm_sub_pd(a, b); }
  static V add(V a, V b) noexcept { return _mm_add_pd(a, b); }
  static V mul(V a, V b) noexcept { return _mm_mul_pd(a, b); }
  static V fold(V a, V L, V h) noexcept {
    a = _mm_sub_pd(a, _mm_and_pd(_mm_cmpgt_pd(a, h), L));
    return _mm_add_pd(a, _mm_and_pd(_mm_cmplt_pd(a, _mm_sub_pd(_mm_setzero_pd(), h)), L));
  }
  static unsigned less(V a, V b) noexcept { return unsigned(_mm_movemask_pd(_mm_cmplt_pd(a, b))); }
};
template <>
struct Pack<float> {
  using V = __m128;
  static constexpr int width = 4;
  static V set1(float a) noexcept { return _mm_set1_ps(a); }
  static V load(const float* p) noexcept { return _mm_loadu_ps(p); }
  static V sub(V a, V b) noexcept { return _mm_sub_ps(a, b); }
  static V add(V a, V b) noexcept { return _mm_add_ps(a, b); }
  static V mul(V a, V b) noexcept { return _mm_mul_ps(a, b); }
  static V fold(V a, V L, V h) noexcept {
    a = _mm_sub_ps(a, _mm_and_ps(_mm_cmpgt_ps(a, h), L));
    return _mm_add_ps(a, _mm_and_ps(_mm_cmplt_ps(a, _mm_sub_ps(_mm_setzero_ps(), h)), L));
  }
  static unsigned less(V a, V b) noexcept { return unsigned(_mm_movemask_ps(_mm_cmplt_ps(a, b))); }
};
#endif

// Run-time dispatch to AVX2 when the translation unit is built for the x86-64 baseline (no -mavx) and the
// CPU has AVX2: the kernel is compiled a second time for AVX2 (target attribute) and chosen per build.
// Nothing here changes which pairs are found (the band re-check is exact either way).
// GCC only: Clang refuses (an error, not -Wpsabi) the __m256 arguments of the always-inline kernel
// instantiated for these packs, because the kernel itself is not a target("avx2") function before
// inlining; under Clang the baseline packs above are used.
#if (defined(__x86_64__) || defined(__i386__)) && defined(__GNUC__) && !defined(__clang__) && !defined(__AVX__) && \
    defined(__SSE2__)
#define DEMPS_NEIGHBOR_AVX2_DISPATCH 1

template <class F>
struct Avx2Pack;
template <>
struct Avx2Pack<double> {
  using V = __m256d;
  static constexpr int width = 4;
  __attribute__((target("avx2"))) static V set1(double a) noexcept { return _mm256_set1_pd(a); }
  __attribute__((target("avx2"))) static V load(const double* p) noexcept { return _mm256_loadu_pd(p); }
  __attribute__((target("avx2"))) static V sub(V a, V b) noexcept { return _mm256_sub_pd(a, b); }
  __attribute__((target("avx2"))) static V add(V a, V b) noexcept { return _mm256_add_pd(a, b); }
  __attribute__((target("avx2"))) static V mul(V a, V b) noexcept { return _mm256_mul_pd(a, b); }
  __attribute__((target("avx2"))) static V fold(V a, V L, V h) noexcept {
    a = _mm256_sub_pd(a, _mm256_and_pd(_mm256_cmp_pd(a, h, _CMP_GT_OQ), L));
    const V mh = _mm256_sub_pd(_mm256_setzero_pd(), h);
    return _mm256_add_pd(a, _mm256_and_pd(_mm256_cmp_pd(a, mh, _CMP_LT_OQ), L));
  }
  __attribute__((target("avx2"))) static unsigned less(V a, V b) noexcept {
    return unsigned(_mm256_movemask_pd(_mm256_cmp_pd(a, b, _CMP_LT_OQ)));
  }
};
template <>
struct Avx2Pack<float> {
  using V = __m256;
  static constexpr int width = 8;
  __attribute__((target("avx2"))) static V set1(float a) noexcept { return _mm256_set1_ps(a); }
  __attribute__((target("avx2"))) static V load(const float* p) noexcept { return _mm256_loadu_ps(p); }
  __attribute__((target("avx2"))) static V sub(V a, V b) noexcept { return _mm256_sub_ps(a, b); }
  __attribute__((target("avx2"))) static V add(V a, V b) noexcept { return _mm256_add_ps(a, b); }
  __attribute__((target("avx2"))) static V mul(V a, V b) noexcept { return _mm256_mul_ps(a, b); }
  __attribute__((target("avx2"))) static V fold(V a, V L, V h) noexcept {
    a = _mm256_sub_ps(a, _mm256_and_ps(_mm256_cmp_ps(a, h, _CMP_GT_OQ), L));
    const V mh = _mm256_sub_ps(_mm256_setzero_ps(), h);
    return _mm256_add_ps(a, _mm256_and_ps(_mm256_cmp_ps(a, mh, _CMP_LT_OQ), L));
  }
  __attribute__((target("avx2"))) static unsigned less(V a, V b) noexcept {
    return unsigned(_mm256_movemask_ps(_mm256_cmp_ps(a, b, _CMP_LT_OQ)));
  }
};

/// True when the CPU running this has AVX2 (asked once).
inline bool cpu_has_avx2() noexcept {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}
#endif

}  // namespace demps::neighbor::detail
