#pragma once
// Cell-linked-list neighbour search: particles are binned in cells at least one cutoff wide (counting sort),
// and each particle is tested against the particles of its own and the adjacent cells only.
//
// Every build bins the given positions anew, so build() accepts any order; when the positions are already
// in cell order (sort_order / sort_by_cell) the sort is the identity and the build takes its fast path:
// rows are produced in place, in ascending order, with one branch-free loop per contiguous run of cells.
#include "demps/core/box.hpp"
#include "demps/core/types.hpp"
#include "demps/neighbor/cell_grid.hpp"
#include "demps/neighbor/nearly_sorted.hpp"
#include "demps/neighbor/neighbor_list.hpp"
#include "demps/neighbor/pair_criterion.hpp"
#include "demps/neighbor/simd_pack.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>
#include <type_traits>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace demps::neighbor {

template <int D, Scalar T>
  requires SpatialDimension<D>
class CellList {
public:
  static constexpr int dim = D;
  using scalar = T;

  /// cutoff > 0 finite; on every periodic axis the period must be >= 2 cutoff (InvalidParameter "cutoff").
  CellList(const Box<D, T>& box, T cutoff) : box_(box), cutoff_(cutoff) {
    detail::validate_cutoff(box, cutoff);
    cutoff2_ = cutoff * cutoff;
    grid_ = Grid::make(box_, cutoff_, 0.0, double(std::numeric_limits<T>::epsilon()) / 2);
  }

  T cutoff() const noexcept { return cutoff_; }
  const Box<D, T>& box() const noexcept { return box_; }
  /// Cells per axis used by the last sort_order or build (before any: those for positions inside the box).
  const std::array<Index, D>& cells_per_axis() const noexcept { return grid_.n; }

  /// Whether builds may use AVX2 packs when the CPU has them and GCC compiled the code for the x86-64
  /// baseline (default true). false forces the baseline kernel: for tests and side-by-side timings; the
  /// lists are the same either way.
  void use_wide_simd(bool on) noexcept { wide_simd_ = on; }

  /// Counting sort of particles by cell: returns perm with new[i] = old[perm[i]] (stable: particles of one
  /// cell keep their order). Positions on periodic axes are wrapped before binning; a position outside the
  /// box on a non-periodic axis, or non-finite, throws NumericalFailure naming the particle. The span stays
  /// valid until the next call of sort_order or build.
  std::span<const Index> sort_order(std::span<const Vec<D, T>> x) {
    bin(x);
    return std::span<const Index>(perm_.data(), perm_.size());
  }
  /// Whether the last sort_order or build found the positions already in cell order (its permutation is
  /// the identity: the build's fast path).
  bool in_cell_order() const noexcept { return identity_; }

  /// Neighbours with |box.minimum_image(x[j]-x[i])| < cutoff (strict), j != i: see pair_criterion.hpp for
  /// the exact criterion, which this reproduces pair for pair. Rows are sorted ascending.
  void build(std::span<const Vec<D, T>> x, FullList, NeighborList& out) {
    skip_ = {};
    run<false>(x, out);
  }
  /// The full list with the rows of particles i with skip[i] != 0 left empty; those particles still appear
  /// in the other rows, which are the same as build(x, FullList{}, out) gives. For particles whose own
  /// neighbours nobody reads (MPS dummy particles): their rows cost a scan each and are never used.
  /// skip.size() must equal x.size() (InvalidParameter "skip rows").
  void build(std::span<const Vec<D, T>> x, FullList, NeighborList& out, std::span<const std::uint8_t> skip) {
    if (skip.size() != x.size())
      throw InvalidParameter("skip rows", fmt::format("{} flags", skip.size()),
                             fmt::format("one per particle ({})", x.size()));
    skip_ = skip;
    run<false>(x, out);
    skip_ = {};
  }
  /// Each pair once, under its smaller index.
  void build(std::span<const Vec<D, T>> x, HalfList, NeighborList& out) {
    skip_ = {};
    run<true>(x, out);
  }

private:
  using Grid = detail::CellGrid<D, T>;

  /// A contiguous range [b, e) of sorted particles (cells adjacent along axis 0), all seen through the same
  /// periodic image: the neighbour's coordinates are compared with x_i + off.
  struct Run {
    Index b, e;
    std::array<T, D> off;
  };
  static constexpr int max_runs = D == 3 ? 18 : 6;

  /// A row of cells along axis 0 next to the current cell: the linear index of its cell 0 and the image
  /// offsets of axes 1..D-1.
  struct Row {
    Index base;
    std::array<T, D> off;
  };
  static constexpr int max_rows = D == 3 ? 9 : 3;

  struct Scratch {
    std::vector<Index> own;          // rows of this thread, in sorted order ...
    std::vector<Index>* buf = &own;  // ... or, for thread 0 in cell order, the output itself (no copy)
    Index used = 0;
    std::array<Run, max_runs> runs;
    std::array<Row, max_rows> rows;
  };

  // ------------------------------------------------------------------------------------------ binning
  void bin(std::span<const Vec<D, T>> x) {
    if (x.size() > static_cast<std::size_t>(std::numeric_limits<Index>::max()))
      throw InvalidParameter("particles", fmt::format("{}", x.size()),
                             fmt::format("at most {}", std::numeric_limits<Index>::max()));
    const auto n = static_cast<std::ptrdiff_t>(x.size());
    // One pass validates and finds the coordinate scale that sets the rounding band.
    std::ptrdiff_t bad = n;
    double smax = 0;
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) reduction(min : bad) reduction(max : smax)
#endif
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const auto& p = x[std::size_t(i)];
      if (!box_.contains(p)) {
        if (i < bad) bad = i;
        continue;
      }
      for (int a = 0; a < D; ++a) smax = std::max(smax, std::abs(double(p[a])));
    }
    if (bad < n) detail::throw_bad_position(box_, x, bad);
    // The fast filter runs in float when its rounding band stays below 1e-3 of the cutoff (S / cutoff up to
    // ~ 1e4 for double data): twice the lanes per pack, half the memory traffic. The band is re-checked in T.
    const double uf = double(std::numeric_limits<float>::epsilon()) / 2;
    filter_float_ = sizeof(T) > sizeof(float) && 128.0 * uf * std::max(smax, max_abs_box()) <= 1e-3 * double(cutoff_);
    grid_ = Grid::make(box_, cutoff_, smax, filter_float_ ? uf : double(std::numeric_limits<T>::epsilon()) / 2);

    wrapped_.resize(std::size_t(n));
    cell_of_.resize(std::size_t(n));
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const Vec<D, T> w = box_.wrap(x[std::size_t(i)]);
      std::array<Index, D> c;
      for (int a = 0; a < D; ++a) c[a] = grid_.coord(a, w[a], box_.lo()[a]);
      wrapped_[std::size_t(i)] = w;
      cell_of_[std::size_t(i)] = grid_.linear(c);
    }
    // Counting sort (serial: O(N + cells), a small part of a build, and trivially stable).
    cell_start_.assign(std::size_t(grid_.cells) + 1, 0);
    for (std::ptrdiff_t i = 0; i < n; ++i) ++cell_start_[std::size_t(cell_of_[std::size_t(i)]) + 1];
    for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
    fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
    perm_.resize(std::size_t(n));
    identity_ = true;
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const Index s = fill_[std::size_t(cell_of_[std::size_t(i)])]++;
      perm_[std::size_t(s)] = static_cast<Index>(i);
      identity_ = identity_ && s == i;
    }
  }

  double max_abs_box() const noexcept {
    double m = 0;
    for (int a = 0; a < D; ++a) m = std::max({m, std::abs(double(box_.lo()[a])), std::abs(double(box_.hi()[a]))});
    return m;
  }

  /// Sorted structure-of-arrays copy of the wrapped positions, in the filter type: the inner loop reads them
  /// contiguously. Padded by one pack of zeros (packed loads may read past the last particle).
  template <class F>
  void gather_into(std::array<std::vector<F>, D>& pos) {
    const auto n = static_cast<std::ptrdiff_t>(perm_.size());
    constexpr std::size_t pad = 16;
    for (int a = 0; a < D; ++a) {
      pos[a].resize(std::size_t(n) + pad);
      std::fill(pos[a].begin() + n, pos[a].end(), F(0));
    }
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
    for (std::ptrdiff_t s = 0; s < n; ++s) {
      const auto& w = wrapped_[std::size_t(perm_[std::size_t(s)])];
      for (int a = 0; a < D; ++a) pos[a][std::size_t(s)] = static_cast<F>(w[a]);
    }
  }
  void gather() {
    if (filter_float_)
      gather_into(posf_);
    else
      gather_into(pos_);
  }

  // ----------------------------------------------------------------------------------------- stencil
  struct Item {
    Index c;
    T off;
  };

  /// The cells along axis a next to cell coordinate c (each once), with the image offset of each.
  int axis_items(int a, Index c, std::array<Item, 3>& items) const noexcept {
    const Index na = grid_.n[a];
    int k = 0;
    if (grid_.fold[a]) {  // one or two cells: all of them, unshifted; the pair loop folds the image
      for (Index m = 0; m < na; ++m) items[k++] = {m, T(0)};
      return k;
    }
    const T L = box_.length(a);
    const bool per = box_.periodic(a);
    if (c > 0)
      items[k++] = {c - 1, T(0)};
    else if (per)
      items[k++] = {na - 1, L};  // below the lower face: the neighbour's image is x_j - L
    items[k++] = {c, T(0)};
    if (c + 1 < na)
      items[k++] = {c + 1, T(0)};
    else if (per)
      items[k++] = {0, -L};  // above the upper face: x_j + L
    std::sort(items.begin(), items.begin() + k, [](const Item& p, const Item& q) { return p.c < q.c; });
    return k;
  }

  /// The rows next to cell cc, in ascending linear order (so rows come out ascending); returns their number.
  int rows(const std::array<Index, D>& cc, std::array<Row, max_rows>& out) const noexcept {
    std::array<std::array<Item, 3>, D> items{};
    std::array<int, D> count{};
    for (int a = 1; a < D; ++a) count[a] = axis_items(a, cc[a], items[a]);
    int r = 0;
    std::array<int, D> k{};  // odometer over the items of axes 1..D-1, axis 1 fastest
    for (;;) {
      std::array<Index, D> c{};
      Row row{};
      for (int a = 1; a < D; ++a) {
        c[a] = items[a][k[a]].c;
        row.off[a] = items[a][k[a]].off;
      }
      row.base = grid_.linear(c);
      out[r++] = row;
      int a = 1;
      while (a < D && ++k[a] == count[a]) k[a++] = 0;
      if (a == D) break;
    }
    std::sort(out.begin(), out.begin() + r, [](const Row& p, const Row& q) { return p.base < q.base; });
    return r;
  }

  /// The runs of particle s (axis-0 coordinate w0): for every row, the axis-0 cells within reach of w0, with
  /// the periodic image of each part. Ascending in particle index. Returns their number.
  template <class F>
  int particle_runs(F w0, const Row* rw, int nr, std::array<Run, max_runs>& runs) const noexcept {
    struct Part {
      Index lo, hi;
      T off;
    };
    std::array<Part, 2> parts{};
    int np = 0;
    const Index n0 = grid_.n[0];
    if (grid_.fold[0]) {
      parts[np++] = {0, n0 - 1, T(0)};
    } else {
      const double t = double(w0) - double(box_.lo()[0]);
      const double r = grid_.reach, ih = grid_.inv_h[0];
      const double L = double(box_.length(0));
      const auto cell = [&](double u) {  // floor without a libm call
        const double v = u * ih;
        const auto k = static_cast<std::int64_t>(v);
        return k - std::int64_t(double(k) > v);
      };
      const std::int64_t lo = cell(t - r), hi = cell(t + r);
      if (!box_.periodic(0)) {
        parts[np++] = {Index(std::max<std::int64_t>(lo, 0)), Index(std::min<std::int64_t>(hi, n0 - 1)), T(0)};
      } else if (lo < 0) {  // reaches below the lower face: the top cells, seen at x_j - L
        parts[np++] = {0, Index(std::min<std::int64_t>(hi, n0 - 1)), T(0)};
        const std::int64_t wl = std::max(cell(t - r + L), hi + 1);
        if (wl <= n0 - 1) parts[np++] = {Index(wl), n0 - 1, box_.length(0)};
      } else if (hi > n0 - 1) {  // above the upper face: the bottom cells, seen at x_j + L
        const std::int64_t wh = std::min(cell(t + r - L), lo - 1);
        if (wh >= 0) parts[np++] = {0, Index(wh), -box_.length(0)};
        parts[np++] = {Index(lo), n0 - 1, T(0)};
      } else {
        parts[np++] = {Index(lo), Index(hi), T(0)};
      }
    }
    int k = 0;
    for (int q = 0; q < nr; ++q)
      for (int m = 0; m < np; ++m) {
        Run run;
        run.b = cell_start_[std::size_t(rw[q].base + parts[m].lo)];
        run.e = cell_start_[std::size_t(rw[q].base + parts[m].hi) + 1];
        run.off = rw[q].off;
        run.off[0] = parts[m].off;
        if (run.e > run.b) runs[k++] = run;
      }
    return k;
  }

  // ------------------------------------------------------------------------------------------- pairs
  template <class F>
  struct Fold {  // periodic axes with <= 2 cells: fold the displacement into [-L/2, L/2]
    std::array<F, D> L, half;
  };

#if defined(DEMPS_NEIGHBOR_AVX2_DISPATCH)
  // scan and scan_cells_impl are always inlined, so with AVX2 packs they only ever run inside the
  // target("avx2") wrapper: no __m256 value crosses a function boundary of another target.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
#endif
  /// Appends to out[n..] every j in [b, e) whose fast squared distance to q is below lo2, and those between
  /// lo2 and hi2 (the rounding band) that exact(j) accepts; returns the new n. Packed and branch-free except
  /// for the rare band. Reads up to one pack past e (the position arrays are padded) and writes up to one
  /// pack past the returned n.
  template <class P, class F, bool Folded, class Exact>
  [[gnu::always_inline]] static inline Index scan(const std::array<const F*, D>& p, const std::array<F, D>& q,
                                                  Index b, Index e, const Fold<F>& f, F lo2, F hi2, Index* out,
                                                  Index n, Exact&& exact) noexcept {
    constexpr int W = P::width;
    constexpr unsigned all = (1u << W) - 1u;
    typename P::V qv[D], Lv[D], hv[D];
    for (int a = 0; a < D; ++a) {
      qv[a] = P::set1(q[a]);
      if constexpr (Folded) {
        Lv[a] = P::set1(f.L[a]);
        hv[a] = P::set1(f.half[a]);
      }
    }
    const auto lo = P::set1(lo2), hi = P::set1(hi2);
    for (Index j = b; j < e; j += W) {
      auto d = P::sub(P::load(p[0] + j), qv[0]);
      if constexpr (Folded) d = P::fold(d, Lv[0], hv[0]);
      auto r2 = P::mul(d, d);
      for (int a = 1; a < D; ++a) {
        d = P::sub(P::load(p[a] + j), qv[a]);
        if constexpr (Folded) d = P::fold(d, Lv[a], hv[a]);
        r2 = P::add(r2, P::mul(d, d));
      }
      const unsigned valid = e - j >= W ? all : (1u << unsigned(e - j)) - 1u;
      unsigned in = P::less(r2, lo) & valid;
      const unsigned maybe = P::less(r2, hi) & valid;
      if (maybe != in) [[unlikely]] {
        for (unsigned band = maybe & ~in; band != 0; band &= band - 1) {
          const int k = std::countr_zero(band);
          if (exact(j + k)) in |= 1u << k;
        }
      }
      n += detail::append_lanes<W>(out + n, j, in);
    }
    return n;
  }

  static Index ensure(Scratch& sc, Index need) {
    const std::size_t want = std::size_t(sc.used) + std::size_t(need);
    std::vector<Index>& b = *sc.buf;
    if (want > b.size()) {
      // Grow in small steps while the capacity lasts (a resize zero-fills what it adds), geometrically after.
      std::size_t target = std::max(want, b.size() + b.size() / 16 + 1024);
      if (target > b.capacity()) target = want <= b.capacity() ? b.capacity() : std::max(want, b.size() + b.size() / 2);
      b.resize(target);
    }
    return sc.used;
  }

  /// The kernel for one block of cells, for pack type P (SSE2 / AVX / one lane, or AVX2 by run-time dispatch).
  template <class P, class F, bool Half, bool Folded, bool Identity>
  [[gnu::always_inline]] inline void scan_cells_impl(std::span<const Vec<D, T>> x, Index c_begin, Index c_end,
                                                     Scratch& sc, Index* offsets) {
    std::array<const F*, D> p;
    for (int a = 0; a < D; ++a) {
      if constexpr (std::is_same_v<F, T>)
        p[a] = pos_[a].data();
      else
        p[a] = posf_[a].data();
    }
    Fold<F> f;
    for (int a = 0; a < D; ++a) {
      f.L[a] = grid_.fold[a] ? F(box_.length(a)) : F(0);
      f.half[a] = grid_.fold[a] ? F(box_.length(a)) / F(2) : std::numeric_limits<F>::infinity();
    }
    const F lo2 = grid_.template lo2<F>(), hi2 = grid_.template hi2<F>();
    std::array<Index, D> cc{};
    {  // cell coordinates of c_begin
      Index l = c_begin;
      for (int a = 0; a < D; ++a) {
        cc[a] = l % grid_.n[a];
        l /= grid_.n[a];
      }
    }
    int nrows = 0;
    for (Index c = c_begin; c < c_end; ++c) {
      const Index s0 = cell_start_[std::size_t(c)], s1 = cell_start_[std::size_t(c) + 1];
      if (c == c_begin || cc[0] == 0) nrows = rows(cc, sc.rows);  // the rows depend on axes 1.. only
      if (s1 > s0) {
        for (Index s = s0; s < s1; ++s) {
          const Index io = Identity ? s : perm_[std::size_t(s)];
          if (!skip_.empty() && skip_[std::size_t(io)] != 0) {  // an empty row (build with skip flags)
            offsets[std::size_t(io) + 1] = 0;
            continue;
          }
          const int nr = particle_runs<F>(p[0][s], sc.rows.data(), nrows, sc.runs);
          Index bound = 2 * P::width;  // packed stores run up to one pack past the row
          for (int r = 0; r < nr; ++r) bound += sc.runs[r].e - sc.runs[r].b;
          const Index start = ensure(sc, bound);
          Index* out = sc.buf->data() + start;
          Index n = 0;
          // The reference test for pairs in the rounding band, on the caller's own positions.
          const auto exact = [&](Index j) {
            const Index jo = Identity ? j : perm_[std::size_t(j)];
            return detail::within_cutoff(box_, x[std::size_t(io)], x[std::size_t(jo)], cutoff2_);
          };
          for (int r = 0; r < nr; ++r) {
            const Run& run = sc.runs[r];
            std::array<F, D> q;
            for (int a = 0; a < D; ++a) q[a] = p[a][s] + F(run.off[a]);
            if constexpr (Half && Identity) {  // cell order: j > i is a suffix of the runs
              const Index b = std::max(run.b, s + 1);
              if (b < run.e) n = scan<P, F, Folded>(p, q, b, run.e, f, lo2, hi2, out, n, exact);
            } else if (run.b <= s && s < run.e) {  // only the unshifted own cell can hold s
              n = scan<P, F, Folded>(p, q, run.b, s, f, lo2, hi2, out, n, exact);
              n = scan<P, F, Folded>(p, q, s + 1, run.e, f, lo2, hi2, out, n, exact);
            } else {
              n = scan<P, F, Folded>(p, q, run.b, run.e, f, lo2, hi2, out, n, exact);
            }
          }
          if constexpr (!Identity) {  // any other order: back to the caller's indices, keep j > i for a half list, sort
            Index m = 0;
            for (Index k = 0; k < n; ++k) {
              const Index jo = perm_[std::size_t(out[k])];
              if (!Half || jo > io) out[m++] = jo;
            }
            n = m;
            sort_nearly_sorted(out, out + n);  // the old cell order: out of place only where cells changed
            row_begin_[std::size_t(s)] = start;
          }
          sc.used += n;
          offsets[std::size_t(perm_[std::size_t(s)]) + 1] = n;
        }
      }
      for (int a = 0; a < D && ++cc[a] == grid_.n[a]; ++a) cc[a] = 0;  // odometer to cell c + 1
    }
  }

#if defined(DEMPS_NEIGHBOR_AVX2_DISPATCH)
#pragma GCC diagnostic pop
#endif

  template <class F, bool Half, bool Folded, bool Identity>
  void scan_cells(std::span<const Vec<D, T>> x, Index c_begin, Index c_end, Scratch& sc, Index* offsets) {
    scan_cells_impl<detail::Pack<F>, F, Half, Folded, Identity>(x, c_begin, c_end, sc, offsets);
  }
#if defined(DEMPS_NEIGHBOR_AVX2_DISPATCH)
  template <class F, bool Half, bool Folded, bool Identity>
  __attribute__((target("avx2"), flatten)) void scan_cells_avx2(std::span<const Vec<D, T>> x, Index c_begin,
                                                                Index c_end, Scratch& sc, Index* offsets) {
    scan_cells_impl<detail::Avx2Pack<F>, F, Half, Folded, Identity>(x, c_begin, c_end, sc, offsets);
  }
#endif

  /// One instantiation per filter type, fold mode, order (cell order or not) and instruction set: the hot
  /// loop carries no run-time switches.
  template <bool Half>
  void dispatch(std::span<const Vec<D, T>> x, Index c0, Index c1, Scratch& sc, Index* offsets, bool folded) {
    const auto go = [&]<class F, bool Folded>() {
#if defined(DEMPS_NEIGHBOR_AVX2_DISPATCH)
      if constexpr (std::is_same_v<F, float> || std::is_same_v<F, double>) {
        if (wide_simd_ && detail::cpu_has_avx2()) {
          if (identity_)
            scan_cells_avx2<F, Half, Folded, true>(x, c0, c1, sc, offsets);
          else
            scan_cells_avx2<F, Half, Folded, false>(x, c0, c1, sc, offsets);
          return;
        }
      }
#endif
      if (identity_)
        scan_cells<F, Half, Folded, true>(x, c0, c1, sc, offsets);
      else
        scan_cells<F, Half, Folded, false>(x, c0, c1, sc, offsets);
    };
    if (filter_float_ && !std::is_same_v<T, float>) {
      if (folded)
        go.template operator()<float, true>();
      else
        go.template operator()<float, false>();
    } else {
      if (folded)
        go.template operator()<T, true>();
      else
        go.template operator()<T, false>();
    }
  }

  template <bool Half>
  void run(std::span<const Vec<D, T>> x, NeighborList& out) {
    bin(x);
    gather();
    const auto N = static_cast<Index>(x.size());
    out.offsets.resize(std::size_t(N) + 1);
    out.offsets[0] = 0;
    if (!identity_) row_begin_.resize(std::size_t(N));
    bool folded = false;
    for (int a = 0; a < D; ++a) folded = folded || grid_.fold[a];

    int threads = 1;
#if defined(_OPENMP)
    threads = omp_get_max_threads();
#endif
    if (scratch_.size() < std::size_t(threads)) scratch_.resize(std::size_t(threads));
    part_.assign(std::size_t(threads) + 1, 0);
    base_.assign(std::size_t(threads) + 1, 0);
    Index* offsets = out.offsets.data();
    std::int64_t total_pairs = 0;

    // Phase 1: each thread scans a contiguous block of cells holding about 1 / threads of the rows to be
    // built. Without skip flags that is N / threads particles; with them only the built rows count, so that
    // skipped rows bunched in a few cells (a tank's floor dummies sort first) do not leave one thread idle.
    const std::vector<Index>* split = &cell_start_;
    Index split_total = N;
    if (!skip_.empty()) {
      built_start_.resize(cell_start_.size());
      built_start_[0] = 0;
      for (std::size_t c = 0; c + 1 < cell_start_.size(); ++c) {
        Index built = 0;
        for (Index s = cell_start_[c]; s < cell_start_[c + 1]; ++s)
          built += skip_[std::size_t(identity_ ? s : perm_[std::size_t(s)])] == 0;
        built_start_[c + 1] = built_start_[c] + built;
      }
      split = &built_start_;
      split_total = built_start_.back();
    }
#if defined(_OPENMP)
#pragma omp parallel num_threads(threads)
#endif
    {
      int t = 0, nt = 1;
#if defined(_OPENMP)
      t = omp_get_thread_num();
      nt = omp_get_num_threads();
#endif
      Scratch& sc = scratch_[std::size_t(t)];
      sc.used = 0;
      sc.buf = t == 0 && identity_ ? &out.indices : &sc.own;
      auto cell_at = [&](int k) {
        const Index target = static_cast<Index>((std::int64_t(split_total) * k) / nt);
        return static_cast<Index>(std::lower_bound(split->begin(), split->end() - 1, target) - split->begin());
      };
      const Index c0 = t == 0 ? 0 : cell_at(t);
      const Index c1 = t == nt - 1 ? grid_.cells : cell_at(t + 1);
      part_[std::size_t(t)] = cell_start_[std::size_t(c0)];
      dispatch<Half>(x, c0, c1, sc, offsets, folded);
#if defined(_OPENMP)
#pragma omp barrier
#pragma omp single
#endif
      {
        part_[std::size_t(nt)] = N;
        std::int64_t total = 0;
        for (int k = 0; k < nt; ++k) {
          base_[std::size_t(k)] = total;
          total += scratch_[std::size_t(k)].used;
        }
        base_[std::size_t(nt)] = total;
        total_pairs = total;
        if (total <= std::numeric_limits<Index>::max()) {
          out.indices.resize(std::size_t(total));
          if (!identity_) {  // rows land in original order: one serial prefix sum
            for (std::size_t i = 1; i <= std::size_t(N); ++i) out.offsets[i] += out.offsets[i - 1];
          }
        }
      }
      // Phase 2: offsets and rows into place.
      if (base_[std::size_t(nt)] <= std::numeric_limits<Index>::max()) {
        const Index s0 = part_[std::size_t(t)], s1 = part_[std::size_t(t) + 1];
        if (identity_) {
          // Inclusive prefix over this thread's own rows: it touches offsets[s0+1 .. s1] only.
          Index acc = static_cast<Index>(base_[std::size_t(t)]);
          for (Index s = s0; s < s1; ++s) {
            acc += offsets[std::size_t(s) + 1];
            offsets[std::size_t(s) + 1] = acc;
          }
          if (sc.used > 0 && sc.buf != &out.indices)
            std::memcpy(out.indices.data() + base_[std::size_t(t)], sc.buf->data(),
                        std::size_t(sc.used) * sizeof(Index));
        } else {
          for (Index s = s0; s < s1; ++s) {
            const Index o = perm_[std::size_t(s)];
            const Index len = offsets[std::size_t(o) + 1] - offsets[std::size_t(o)];
            if (len > 0)
              std::memcpy(out.indices.data() + offsets[std::size_t(o)], sc.buf->data() + row_begin_[std::size_t(s)],
                          std::size_t(len) * sizeof(Index));
          }
        }
      }
    }
    if (total_pairs > std::numeric_limits<Index>::max())
      throw InvalidParameter("neighbour pairs", fmt::format("{}", total_pairs),
                             fmt::format("at most {} (Index is 32-bit)", std::numeric_limits<Index>::max()));
    out.offsets[std::size_t(N)] = static_cast<Index>(out.indices.size());
  }

  Box<D, T> box_;
  T cutoff_;
  T cutoff2_;
  Grid grid_;
  std::vector<Vec<D, T>> wrapped_;  // wrapped positions, original order
  std::vector<Index> cell_of_;      // linear cell of each particle, original order
  std::vector<Index> cell_start_;   // first sorted particle of each cell, size cells + 1
  std::vector<Index> built_start_;  // builds with skip flags: rows to build in the cells before each, size cells + 1
  std::vector<Index> fill_;
  std::vector<Index> perm_;  // new[s] = old[perm_[s]]
  bool identity_ = true;
  bool filter_float_ = false;
  bool wide_simd_ = true;
  std::array<std::vector<T>, D> pos_;       // sorted wrapped positions, one array per axis (filter in T)
  std::array<std::vector<float>, D> posf_;  // the same in float (filter in float)
  std::vector<Index> row_begin_;       // general order only: where row s starts in its thread's buffer
  std::span<const std::uint8_t> skip_;  // during a build with skip flags: rows left empty (caller's order)
  std::vector<Scratch> scratch_;
  std::vector<Index> part_;
  std::vector<std::int64_t> base_;
};

}  // namespace demps::neighbor
