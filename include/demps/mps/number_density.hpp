#pragma once
// Particle number density n_i = sum_{j != i} w_ij (eq. 10) and its Lagrangian rate
// (Dn/Dt)_i = sum_{j != i} (dw/dr)(r_ij) (r_ij / |r_ij|) . u_ij, with r_ij = r_j - r_i, u_ij = u_j - u_i.
// The rate is positive when the neighbourhood compresses; eq. (13) of the paper writes the correction-step
// source as its negative, (Dn/Dt)^c = -sum grad w_ij . u*_ij (see docs/theory/mps.md, "signs").
#include "demps/kernel/kernel_concept.hpp"
#include "demps/mps/pair_view.hpp"

#include <cstddef>
#include <optional>
#include <span>

namespace demps::mps {

/// Which rows a pass computes: every particle, or those that carry pressure (fluid and wall; a dummy
/// particle's own n and rate are never read by the fluid step: they get 0).
enum class Rows { all, carrying_pressure };

/// With `keep`, the pass also records the pairs it visits (InRangeRows, pair_view.hpp): the rows of the
/// particles it computes, cut to re; the others whole.
template <kernel::Kernel K, int D = K::dim, Scalar T = typename K::scalar>
void number_density(const K& k, const PairView<D, T>& v, std::span<T> n, Rows rows = Rows::all,
                    InRangeRows<T>* keep = nullptr) {
  const auto N = static_cast<std::ptrdiff_t>(v.size());
  const T re = k.radius();
  std::optional<InRangeWriter<T>> writer;
  if (keep) writer.emplace(v.list, *keep, re);
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
  for (std::ptrdiff_t ii = 0; ii < N; ++ii) {
    const auto i = std::size_t(ii);
    T s = 0;
    if (rows == Rows::all || v.kind_of(i) != ParticleKind::Dummy) {
      for_each_neighbor_keeping(v, writer ? &*writer : nullptr, i, re,
                                [&](std::size_t, const Vec<D, T>&, T r) { s += k.w(r); });
    } else if (writer) {
      writer->copy_row(i);
    }
    n[i] = s;
  }
}

template <kernel::Kernel K, int D = K::dim, Scalar T = typename K::scalar>
void number_density_rate(const K& k, const PairView<D, T>& v, std::span<const Vec<D, T>> u, std::span<T> rate) {
  const auto N = static_cast<std::ptrdiff_t>(v.size());
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
  for (std::ptrdiff_t i = 0; i < N; ++i) {
    const Vec<D, T> ui = u[std::size_t(i)];
    T s = 0;
    v.for_each_neighbor(std::size_t(i), k.radius(), [&](std::size_t j, const Vec<D, T>& d, T r) {
      s += kernel::dw_over_r(k, r) * d.dot(u[j] - ui);
    });
    rate[std::size_t(i)] = s;
  }
}

/// Both in one pass over the pairs, for the rows that carry pressure (Rows::carrying_pressure: dummies get
/// 0). What the fluid step uses: half the pair traversals of two separate calls, none for dummy rows.
/// Bit-identical to number_density and number_density_rate on the rows it computes. `keep` as in
/// number_density.
template <kernel::Kernel K, int D = K::dim, Scalar T = typename K::scalar>
void number_density_and_rate(const K& k, const PairView<D, T>& v, std::span<const Vec<D, T>> u, std::span<T> n,
                             std::span<T> rate, InRangeRows<T>* keep = nullptr) {
  const auto N = static_cast<std::ptrdiff_t>(v.size());
  const T re = k.radius();
  std::optional<InRangeWriter<T>> writer;
  if (keep) writer.emplace(v.list, *keep, re);
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
  for (std::ptrdiff_t ii = 0; ii < N; ++ii) {
    const auto i = std::size_t(ii);
    T s = 0, q = 0;
    if (v.kind_of(i) != ParticleKind::Dummy) {
      const Vec<D, T> ui = u[i];
      for_each_neighbor_keeping(v, writer ? &*writer : nullptr, i, re, [&](std::size_t j, const Vec<D, T>& d, T r) {
        s += k.w(r);
        q += kernel::dw_over_r(k, r) * d.dot(u[j] - ui);
      });
    } else if (writer) {
      writer->copy_row(i);
    }
    n[i] = s;
    rate[i] = q;
  }
}

}  // namespace demps::mps
