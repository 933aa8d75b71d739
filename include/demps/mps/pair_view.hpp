#pragma once
// What every MPS pair operator reads: the box (for the minimum image), positions, the neighbour list and
// the particle kinds. A thin view, no ownership.
#include "demps/core/box.hpp"
#include "demps/core/types.hpp"
#include "demps/mps/pair_filter_avx2.hpp"
#include "demps/mps/particle_kind.hpp"
#include "demps/neighbor/neighbor_list.hpp"

#include <algorithm>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

namespace demps::mps {

/// The rows of a neighbour list cut to the pairs within `radius` at one set of positions, in the list's
/// order: row i is indices[list.offsets[i] .. end[i]) (the list's own offsets, so rows are filled in
/// parallel without a count pass). A row the filling pass did not measure is copied whole. The Verlet
/// list carries its skin, 0.3 l0 on re = 3.1 l0: a quarter of its entries lie outside re, and every pass
/// over it pays their distance and a branch that mispredicts; the passes that share the positions of the
/// filling pass read these rows instead (Fluid::step, between the number density at r* and the
/// correction). Same pairs, same order, so bit-identical sums (tests/mps/pair_view.test.cpp). Beside each
/// kept pair the filling pass stores |r_ij|, 8 bytes per list entry: the PPE assembly (it needs no
/// direction) reads it instead of gathering x_j and taking the root again (-7 % on that phase at paper
/// scale), and the GC gradients instead of the root and the range test (1.87x on that pass;
/// docs/results/sheetflow.md, "Session 21" and "Session 22").
template <Scalar T>
struct InRangeRows {
  std::vector<Index> indices;  ///< sized like the list's indices; row i's pairs start at list.offsets[i]
  std::vector<Index> end;      ///< one past row i's last pair
  std::vector<T> distance;     ///< |r_ij| of each kept pair, at the same place as its index
  std::vector<std::uint8_t> measured;  ///< 1: the pass filled row i (distance holds it); 0: copied whole
  T radius = T(0);             ///< the pairs kept: 0 < |r_ij| < radius
  /// Optional, set by the owner before the filling pass (0 = none): each measured row also keeps, in
  /// near_indices from list.offsets[i] to near_end[i], its pairs with |r_ij| < near_radius, in the same
  /// order. The dynamic stabilisation's visit (PairView::for_each_neighbor_near) reads these ~18 entries
  /// instead of the ~125 of the cut row.
  T near_radius = T(0);
  std::vector<Index> near_indices;
  std::vector<Index> near_end;
};

template <int D, Scalar T>
struct PairView {
  const Box<D, T>& box;
  std::span<const Vec<D, T>> x;
  const neighbor::NeighborList& list;  // a full list whose cutoff is >= re
  std::span<const std::uint8_t> kind;  // ParticleKind per particle
  /// Optional (nullptr = the whole list): list's rows cut to radius at these very positions. Visits with
  /// re <= in_range->radius read them; larger radii read the list.
  const InRangeRows<T>* in_range = nullptr;
  /// Whether for_each_neighbor_filtered may use the AVX2 filter (false: the scalar visit always).
  bool wide_simd = true;

  std::size_t size() const noexcept { return x.size(); }
  ParticleKind kind_of(std::size_t i) const noexcept { return static_cast<ParticleKind>(kind[i]); }

  /// Calls f(j, r_ij, |r_ij|) for every neighbour j of i with 0 < |r_ij| < re, where r_ij = r_j - r_i
  /// under the minimum image (the paper's convention, text after eq. 13). Coincident pairs (r = 0) are
  /// skipped: no kernel direction exists for them (Fluid::initialize refuses pairs closer than
  /// Fluid::min_initial_separation; DS keeps pairs apart during the run, nothing reports one that forms).
  template <class F>
  void for_each_neighbor(std::size_t i, T re, F&& f) const {
    visit<true>(i, re, f);
  }

  /// for_each_neighbor for the passes over the whole list, whose rows carry the list's skin (a quarter of
  /// the entries beyond re): the list's rows of 8 or more entries go through the AVX2 filter when the build
  /// and the CPU have it (pair_filter_avx2.hpp; the same pairs, r_ij, |r_ij| and order as the scalar visit,
  /// bit for bit), everything else through the scalar visit. Opt-in per pass, measured at paper scale
  /// (benchmarks/README.md, "Session 20"): the prediction's pass (viscosity, n and Dn/Dt at r^k) is 13 %
  /// faster with it. As the default visit it made the passes over cut rows (nothing to reject) 5-20 %
  /// slower, since every caller carries a second copy of f and GCC inlined less. The number-density pass
  /// that keeps the cut rows was 5 % slower with it at start-up (each kept pair is handled twice) but is
  /// faster in a developed flow, so it uses it too (for_each_neighbor_keeping).
  template <class F>
  void for_each_neighbor_filtered(std::size_t i, T re, F&& f) const {
    if (reads_cut_rows(re))
      visit<true>(i, re, f);
    else
      visit_filtered(i, re, f);
  }

  /// for_each_neighbor for passes whose radius keeps a small part of every row they read, cut rows
  /// included: the dynamic stabilisation looks for pairs within 2 d_ij = 1.6 l0 in rows cut to re = 3.1 l0,
  /// and keeps about one entry in seven. A measured row whose near part covers the radius
  /// (InRangeRows::near_radius > radius) is read from the near part only: it holds every pair of the row
  /// within near_radius, in order, so the visit's own test keeps the same pairs. Any other row goes
  /// through the AVX2 filter as in for_each_neighbor_filtered, cut or not. Either way the same pairs, r_ij,
  /// |r_ij| and order as the scalar visit, bit for bit.
  template <class F>
  void for_each_neighbor_near(std::size_t i, T radius, F&& f) const {
    if (in_range && in_range->near_radius > radius && in_range->near_end.size() == size() && in_range->measured[i]) {
      const auto b = static_cast<std::size_t>(list.offsets[i]);
      scan<true>(i, std::span<const Index>(in_range->near_indices.data() + b, static_cast<std::size_t>(in_range->near_end[i]) - b),
                 radius, f);
      return;
    }
    visit_filtered(i, radius, f);
  }

  /// The same pairs as for_each_neighbor, for passes that need no distance: f(j) only, no square root.
  template <class F>
  void for_each_neighbor_index(std::size_t i, T re, F&& f) const {
    visit<false>(i, re, f);
  }

  /// f(j, |r_ij|) over the same pairs as for_each_neighbor, in the same order: a measured cut row visited at
  /// the rows' own radius gives its stored distances (the filling pass took them from these very positions,
  /// so the same bits); any other row, or radius, computes them.
  template <class F>
  void for_each_neighbor_distance(std::size_t i, T re, F&& f) const {
    if (reads_stored(i, re)) {
      const auto entries = row(i, re);
      const T* r = in_range->distance.data() + list.offsets[i];  // beside the row's indices
      for (std::size_t k = 0; k < entries.size(); ++k) f(static_cast<std::size_t>(entries[k]), r[k]);
      return;
    }
    auto g = [&](std::size_t j, const Vec<D, T>&, T r) { f(j, r); };
    visit<true>(i, re, g);
  }

  /// for_each_neighbor, f(j, r_ij, |r_ij|), with |r_ij| from the stored distances of a measured cut row
  /// (the filling pass took them from these very positions, so the same bits) and no root or range test;
  /// any other row as for_each_neighbor. For the gradient, which needs r_ij and |r_ij| of every pair.
  template <class F>
  void for_each_neighbor_stored(std::size_t i, T re, F&& f) const {
    if (reads_stored(i, re)) {
      const auto entries = row(i, re);
      const T* r = in_range->distance.data() + list.offsets[i];
      const Vec<D, T> xi = x[i];
      for (std::size_t k = 0; k < entries.size(); ++k) {
        const auto j = static_cast<std::size_t>(entries[k]);
        f(j, Vec<D, T>(box.nearest_image(x[j] - xi)), r[k]);
      }
      return;
    }
    visit<true>(i, re, f);
  }

  /// How many entries a visit of row i with radius re scans: a bound on the pairs it can report.
  std::size_t row_length(std::size_t i, T re) const noexcept { return row(i, re).size(); }

private:
  bool reads_cut_rows(T re) const noexcept { return in_range && re <= in_range->radius; }
  // Row i's stored distances answer a visit of radius re: the row was measured, at the very radius (a
  // smaller one would still have to drop the pairs between the two).
  bool reads_stored(std::size_t i, T re) const noexcept {
    return in_range && re == in_range->radius && in_range->measured[i];
  }
  /// The entries a visit of row i with radius re scans: the cut row, or the list's row.
  std::span<const Index> row(std::size_t i, T re) const noexcept {
    if (!reads_cut_rows(re)) return list.of(static_cast<Index>(i));
    const auto b = static_cast<std::size_t>(list.offsets[i]);
    return std::span<const Index>(in_range->indices.data() + b, static_cast<std::size_t>(in_range->end[i]) - b);
  }
  template <bool WithDistance, class F>
  void visit(std::size_t i, T re, F& f) const {
    scan<WithDistance>(i, row(i, re), re, f);
  }
  // row(i, re) through the AVX2 filter where the build, the CPU and the row's length allow it.
  template <class F>
  void visit_filtered(std::size_t i, T re, F& f) const {
#if defined(DEMPS_PAIR_FILTER_AVX2)
    if constexpr (D == 3 && std::is_same_v<T, double>) {
      const auto entries = row(i, re);
      if (wide_simd && entries.size() >= 8 && neighbor::detail::cpu_has_avx2()) {
        scan_wide(i, entries, re, f);
        return;
      }
    }
#endif
    visit<true>(i, re, f);
  }
  template <bool WithDistance, class F>
  [[gnu::always_inline]] inline void scan(std::size_t i, std::span<const Index> entries, T re, F& f) const {
    const Vec<D, T> xi = x[i];
    const T re2 = re * re;
    for (const Index jj : entries) {
      const auto j = static_cast<std::size_t>(jj);
      const Vec<D, T> d = box.nearest_image(x[j] - xi);  // positions are wrapped after every move
      const T r2 = d.squaredNorm();
      if (r2 >= re2 || r2 == T(0)) continue;
      if constexpr (WithDistance)
        f(j, d, std::sqrt(r2));
      else
        f(j);
    }
  }
#if defined(DEMPS_PAIR_FILTER_AVX2)
  // The row in chunks: the AVX2 filter packs a chunk's kept entries, then f sees them in order.
  template <class F>
  void scan_wide(std::size_t i, std::span<const Index> entries, T re, F& f) const {
    static_assert(sizeof(Vec<3, double>) == 3 * sizeof(double), "positions must be packed triples");
    detail::PairFold fold;
    for (int a = 0; a < 3; ++a) {
      fold.periodic[a] = box.periodic(a);
      fold.length[a] = box.length(a);
    }
    const double* xs = x.data()->data();
    detail::PairChunk c;
    const auto m = entries.size();
    for (std::size_t b = 0; b < m; b += std::size_t(detail::pair_chunk)) {
      const int len = int(std::min(m - b, std::size_t(detail::pair_chunk)));
      const int kept = detail::filter_pairs_avx2(xs, entries.data() + b, len, xs + 3 * i, fold, re * re, c);
      for (int k = 0; k < kept; ++k) f(std::size_t(c.j[k]), Vec<3, double>(c.dx[k], c.dy[k], c.dz[k]), c.r[k]);
    }
  }
#endif
};

/// Fills an InRangeRows while a pass visits each row's pairs within `radius` (the pass's own radius: the
/// rows then hold exactly the pairs it saw): `auto r = writer.row(i); ... r.keep(j, |r_ij|) ...` in visiting order,
/// the row closes when r goes out of scope. Rows the pass does not visit are copied whole (copy_row).
template <Scalar T>
class InRangeWriter {
public:
  InRangeWriter(const neighbor::NeighborList& list, InRangeRows<T>& rows, T radius) : list_(list), rows_(rows) {
    rows_.indices.resize(list.indices.size());
    rows_.distance.resize(list.indices.size());
    rows_.end.resize(list.particles());
    rows_.measured.assign(list.particles(), 0);
    rows_.radius = radius;
    if (rows_.near_radius > T(0)) {
      rows_.near_indices.resize(list.indices.size());
      rows_.near_end.resize(list.particles());
    }
  }
  void copy_row(std::size_t i) const noexcept {
    const auto b = static_cast<std::size_t>(list_.offsets[i]), e = static_cast<std::size_t>(list_.offsets[i + 1]);
    std::copy(list_.indices.begin() + std::ptrdiff_t(b), list_.indices.begin() + std::ptrdiff_t(e),
              rows_.indices.begin() + std::ptrdiff_t(b));
    rows_.end[i] = list_.offsets[i + 1];
    rows_.measured[i] = 0;
  }
  class Row {
  public:
    Row(InRangeRows<T>& rows, std::size_t i, Index start)
        : at_(rows.indices.data() + start), r_(rows.distance.data() + start), first_(at_), end_(rows.end[i]),
          start_(start), near_radius_(rows.near_radius),
          near_at_(near_radius_ > T(0) ? rows.near_indices.data() + start : nullptr), near_first_(near_at_),
          near_end_(near_radius_ > T(0) ? &rows.near_end[i] : nullptr) {}
    Row(const Row&) = delete;
    Row& operator=(const Row&) = delete;
    ~Row() {
      end_ = start_ + static_cast<Index>(at_ - first_);
      if (near_end_) *near_end_ = start_ + static_cast<Index>(near_at_ - near_first_);
    }
    void keep(std::size_t j, T r) noexcept {
      *r_++ = r;
      *at_++ = static_cast<Index>(j);
      if (r < near_radius_) *near_at_++ = static_cast<Index>(j);  // near_radius_ = 0: never
    }

  private:
    Index* at_;
    T* r_;
    Index* const first_;
    Index& end_;
    const Index start_;
    const T near_radius_;
    Index* near_at_;
    Index* const near_first_;
    Index* const near_end_;
  };
  Row row(std::size_t i) const noexcept {
    rows_.measured[i] = 1;
    return Row(rows_, i, list_.offsets[i]);
  }

private:
  const neighbor::NeighborList& list_;
  InRangeRows<T>& rows_;
};

/// v.for_each_neighbor(i, re, f); with a writer (not null), row i of its InRangeRows also gets the pairs
/// visited, in order. The passes that fill the rows (number_density.hpp) visit through this. With a writer
/// the rows are the whole list's, skin and all, so they go through the AVX2 filter (same pairs, order and
/// bits). From the paper-scale channel's 1.8 s checkpoint the assembly phase, relative to the prediction's,
/// fell by 15 % with the filter, where session 20 had measured it 5 % slower on start-up steps
/// (benchmarks/README.md, "Session 24"). The likely reason, not measured: the scalar visit's range test
/// mispredicts once the pattern of kept entries differs from row to row, while on the start-up lattice it
/// repeats.
template <int D, Scalar T, class F>
void for_each_neighbor_keeping(const PairView<D, T>& v, const InRangeWriter<T>* writer, std::size_t i, T re, F&& f) {
  if (!writer) {
    v.for_each_neighbor(i, re, f);
    return;
  }
  auto row = writer->row(i);
  v.for_each_neighbor_filtered(i, re, [&](std::size_t j, const Vec<D, T>& d, T r) {
    f(j, d, r);
    row.keep(j, r);
  });
}

}  // namespace demps::mps
