#pragma once
// OpenMP when demps::demps was linked with it; a serial fallback otherwise. Loops that use these helpers
// use static schedules so that a fixed thread count gives the same result run to run.
#if defined(_OPENMP)
#include <omp.h>
#endif

namespace demps::parallel {

inline int max_threads() noexcept {
#if defined(_OPENMP)
  return omp_get_max_threads();
#else
  return 1;
#endif
}

inline void set_threads(int n) noexcept {
#if defined(_OPENMP)
  if (n > 0) omp_set_num_threads(n);
#else
  (void)n;
#endif
}

inline int thread_id() noexcept {
#if defined(_OPENMP)
  return omp_get_thread_num();
#else
  return 0;
#endif
}

/// Threads of the current team (1 outside a parallel region).
inline int team_size() noexcept {
#if defined(_OPENMP)
  return omp_get_num_threads();
#else
  return 1;
#endif
}

/// The contiguous block [begin, end) of n items that thread t of a team of nt takes: the split of a
/// static schedule without a chunk size, so a thread's rows stay together in order.
struct Block {
  long long begin, end;
};
inline Block block_of(long long n, int t, int nt) noexcept {
  return {n * t / nt, n * (t + 1) / nt};
}

inline constexpr bool openmp_enabled() noexcept {
#if defined(_OPENMP)
  return true;
#else
  return false;
#endif
}

}  // namespace demps::parallel
