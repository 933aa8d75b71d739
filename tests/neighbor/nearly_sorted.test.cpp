// sort_nearly_sorted gives std::sort's result on rows of every degree of disorder: in order, a few
// elements out of place (a neighbour row after a drift), reversed and shuffled (past the move budget, the
// std::sort fallback), with duplicates, empty and single.
#include <demps/core/types.hpp>
#include <demps/neighbor/nearly_sorted.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

using demps::Index;
using demps::neighbor::sort_nearly_sorted;

namespace {
std::vector<Index> sorted_copy(std::vector<Index> v) {
  std::sort(v.begin(), v.end());
  return v;
}
}  // namespace

TEST_CASE("sort_nearly_sorted sorts rows of any order as std::sort does", "[neighbor][sort]") {
  std::mt19937 gen(5);
  for (const int n : {0, 1, 2, 7, 165, 400}) {
    std::vector<Index> base(static_cast<std::size_t>(n));
    std::iota(base.begin(), base.end(), Index(3));
    std::vector<std::vector<Index>> rows;
    rows.push_back(base);  // in order
    {
      auto v = base;  // a few particles moved a cell or two: local swaps
      std::uniform_int_distribution<int> at(0, std::max(0, n - 4));
      for (int k = 0; k < n / 20 && n >= 4; ++k) {
        const auto a = std::size_t(at(gen));
        std::swap(v[a], v[a + 3]);
      }
      rows.push_back(v);
    }
    rows.push_back(std::vector<Index>(base.rbegin(), base.rend()));  // reversed: the fallback
    {
      auto v = base;
      std::shuffle(v.begin(), v.end(), gen);
      rows.push_back(v);
    }
    {
      std::vector<Index> v(static_cast<std::size_t>(n));  // duplicates
      std::uniform_int_distribution<Index> small(0, 9);
      for (auto& e : v) e = small(gen);
      rows.push_back(v);
    }
    for (auto row : rows) {
      INFO("n = " << n);
      const auto expected = sorted_copy(row);
      sort_nearly_sorted(row.begin(), row.end());
      CHECK(row == expected);
    }
  }
  // a zero budget falls back at the first move and still sorts
  std::vector<Index> v{5, 4, 3, 2, 1, 0};
  sort_nearly_sorted(v.begin(), v.end(), 0);
  CHECK(v == std::vector<Index>{0, 1, 2, 3, 4, 5});
}
