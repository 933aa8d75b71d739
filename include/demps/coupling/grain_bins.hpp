#pragma once
// Grains binned on a uniform cell grid (counting sort) for the fluid-grain overlap search: each fluid
// particle visits the 3^D cells around it. Separate from the fluid's and the grains' own Verlet lists
// because the query is between two particle sets with a cutoff (grain radius + fluid radius) that neither
// list knows. Periodic axes wrap; an axis with fewer than three cells is scanned whole, once.
#include "demps/core/box.hpp"
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace demps::coupling {

template <int D, Scalar T>
  requires SpatialDimension<D>
class GrainBins {
public:
  using VecT = Vec<D, T>;

  /// Bins the grain centres x with cells at least `reach` wide (reach = largest grain radius + fluid radius).
  void build(const Box<D, T>& box, std::span<const VecT> x, T reach) {
    check::positive("overlap reach", reach);
    box_ = box;
    std::int64_t total = 1;
    for (int a = 0; a < D; ++a) {
      const T L = box.length(a);
      if (box.periodic(a) && L < T(2) * reach)
        throw InvalidParameter(fmt::format("periodic length of axis {}", a), fmt::format("{}", L),
                               fmt::format(">= 2 x (grain radius + fluid particle radius) = {}", T(2) * reach));
      n_[a] = std::max<std::int64_t>(1, std::int64_t(std::floor(L / reach)));
      n_[a] = std::min<std::int64_t>(n_[a], 1 << 10);
      h_[a] = L / T(n_[a]);
      total *= n_[a];
    }
    start_.assign(std::size_t(total) + 1, 0);
    cell_.resize(x.size());
    for (std::size_t s = 0; s < x.size(); ++s) {
      cell_[s] = cell_index(coords(x[s]));
      ++start_[std::size_t(cell_[s]) + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    order_.resize(x.size());
    std::vector<std::int64_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t s = 0; s < x.size(); ++s) order_[std::size_t(fill[std::size_t(cell_[s])]++)] = Index(s);
  }

  /// Calls f(s) for every grain s binned in the cells around position y (a superset of the grains within
  /// `reach` of y), in a fixed order.
  template <class F>
  void for_each_candidate(const VecT& y, F&& f) const {
    const auto c = coords(y);
    std::array<std::int64_t, D> lo{}, cnt{};
    for (int a = 0; a < D; ++a) {
      if (n_[a] < 3) {
        lo[a] = 0;
        cnt[a] = n_[a];
      } else {
        lo[a] = c[a] - 1;
        cnt[a] = 3;
      }
    }
    std::array<std::int64_t, D> k{};
    for (;;) {
      std::array<std::int64_t, D> cc{};
      bool inside = true;
      for (int a = 0; a < D; ++a) {
        std::int64_t v = lo[a] + k[a];
        if (box_.periodic(a)) {
          v = (v % n_[a] + n_[a]) % n_[a];
        } else if (v < 0 || v >= n_[a]) {
          inside = false;
        }
        cc[a] = v;
      }
      if (inside) {
        const auto id = std::size_t(cell_index(cc));
        for (std::int64_t q = start_[id]; q < start_[id + 1]; ++q) f(std::size_t(order_[std::size_t(q)]));
      }
      int a = 0;
      while (a < D && ++k[a] == cnt[a]) k[a++] = 0;
      if (a == D) break;
    }
  }

private:
  std::array<std::int64_t, D> coords(const VecT& x) const noexcept {
    std::array<std::int64_t, D> c{};
    for (int a = 0; a < D; ++a) {
      T s = x[a] - box_.lo()[a];
      if (box_.periodic(a)) s -= box_.length(a) * std::floor(s / box_.length(a));
      c[a] = std::clamp<std::int64_t>(std::int64_t(std::floor(s / h_[a])), 0, n_[a] - 1);
    }
    return c;
  }
  std::int64_t cell_index(const std::array<std::int64_t, D>& c) const noexcept {
    std::int64_t id = 0;
    for (int a = D - 1; a >= 0; --a) id = id * n_[a] + c[a];
    return id;
  }

  Box<D, T> box_;
  std::array<std::int64_t, D> n_{};
  std::array<T, D> h_{};
  std::vector<std::int64_t> start_, cell_;
  std::vector<Index> order_;
};

}  // namespace demps::coupling
