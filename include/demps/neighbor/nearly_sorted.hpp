#pragma once
// Ascending sort of a short run of indices that is usually almost in order: a neighbour row built from
// positions that drifted since the last sort by cell comes out in the old cell order, where only the few
// particles that changed cells since then are out of place. Insertion sort costs O(n + inversions) there,
// against O(n log n) for std::sort whatever the order. Its worst case, a row in random order (a build of
// shuffled positions), is bounded: past `budget_per_element` element moves per element it hands the rest
// to std::sort, so a row costs at most that many moves per element more than std::sort alone (a shuffled
// 3.1 l0 build: +15 %; a drifted one: -43 %; benchmarks/README.md, "rows between sorts").
#include <algorithm>
#include <cstddef>

namespace demps::neighbor {

/// Sorts [first, last) ascending (the same result as std::sort).
template <class It>
void sort_nearly_sorted(It first, It last, std::ptrdiff_t budget_per_element = 16) {
  const std::ptrdiff_t n = last - first;
  std::ptrdiff_t budget = budget_per_element * n;
  for (std::ptrdiff_t k = 1; k < n; ++k) {
    const auto v = first[k];
    std::ptrdiff_t m = k;
    while (m > 0 && v < first[m - 1]) {
      first[m] = first[m - 1];
      --m;
    }
    first[m] = v;
    budget -= k - m;
    if (budget < 0) {  // far from sorted: [first, last) still holds the same values
      std::sort(first, last);
      return;
    }
  }
}

}  // namespace demps::neighbor
