// CellList against the brute-force oracle, and the conventions of the neighbour lists.
#include "neighbor_test_util.hpp"

#include <demps/core/parallel.hpp>
#include <demps/neighbor/brute_force.hpp>
#include <demps/neighbor/cell_list.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

using namespace demps;
using namespace demps::neighbor;
using demps_test::Case;

namespace {

template <int D, class T>
void require_same_as_brute_force(const Box<D, T>& box, T cutoff, const std::vector<Vec<D, T>>& x,
                                 bool wide_simd = true) {
  CellList<D, T> cells(box, cutoff);
  cells.use_wide_simd(wide_simd);
  BruteForce<D, T> brute(box, cutoff);
  const std::span<const Vec<D, T>> xs(x);
  NeighborList cf, ch, bf, bh;
  cells.build(xs, FullList{}, cf);
  cells.build(xs, HalfList{}, ch);
  brute.build(xs, FullList{}, bf);
  brute.build(xs, HalfList{}, bh);
  REQUIRE(cf.particles() == x.size());
  REQUIRE(bf.pairs() == 2 * bh.pairs());
  CHECK(demps_test::rows_well_formed(cf));
  CHECK(demps_test::rows_well_formed(ch));
  REQUIRE(cf.offsets == bf.offsets);
  REQUIRE(cf.indices == bf.indices);
  REQUIRE(ch.offsets == bh.offsets);
  REQUIRE(ch.indices == bh.indices);
  // The half list is the full list restricted to j > i.
  const NeighborList up = demps_test::upper_half(cf);
  REQUIRE(ch.offsets == up.offsets);
  REQUIRE(ch.indices == up.indices);
  // The same positions in cell order give the same pairs (fast path), permuted.
  const auto order = cells.sort_order(xs);
  const std::vector<Index> perm(order.begin(), order.end());  // the span is overwritten by the next build
  std::vector<Vec<D, T>> y(x.size());
  for (std::size_t s = 0; s < x.size(); ++s) y[s] = x[std::size_t(perm[s])];
  std::vector<Index> inv(x.size());
  for (std::size_t s = 0; s < x.size(); ++s) inv[std::size_t(perm[s])] = Index(s);
  NeighborList sf;
  cells.build(std::span<const Vec<D, T>>(y), FullList{}, sf);
  CHECK(demps_test::rows_well_formed(sf));
  REQUIRE(sf.pairs() == cf.pairs());
  NeighborList mapped;  // the unsorted full list, renumbered into cell order
  mapped.offsets.push_back(0);
  for (std::size_t s = 0; s < x.size(); ++s) {
    const auto b = mapped.indices.size();
    for (Index j : cf.of(perm[s])) mapped.indices.push_back(inv[std::size_t(j)]);
    std::sort(mapped.indices.begin() + std::ptrdiff_t(b), mapped.indices.end());
    mapped.offsets.push_back(Index(mapped.indices.size()));
  }
  REQUIRE(sf.offsets == mapped.offsets);
  REQUIRE(sf.indices == mapped.indices);
}

template <int D, class T>
Box<D, T> unit_box(T length, std::array<bool, D> periodic) {
  return Box<D, T>(Vec<D, T>::Constant(T(-0.25) * length), Vec<D, T>::Constant(T(0.75) * length), periodic);
}

}  // namespace

TEMPLATE_TEST_CASE("CellList finds the same neighbours as brute force on random points", "[neighbor][cell_list]",
                   (Case<2, float>), (Case<2, double>), (Case<3, float>), (Case<3, double>)) {
  constexpr int D = TestType::dim;
  using T = typename TestType::scalar;
  // Enough points for many cells, few enough that each has at most ~60 neighbours (brute force is O(N^2)
  // and the suite also runs under the sanitizers).
  const double ball = D == 2 ? 3.14159 : 4.18879;  // area / volume of the unit ball
  std::array<bool, D> none{}, all{}, mixed{};
  for (int a = 0; a < D; ++a) {
    all[a] = true;
    mixed[a] = a % 2 == 0;
  }
  const T L = T(1);
  int seed = 1;
  for (const auto& per : {none, all, mixed})
    // 0.5 = L/2 is the largest periodic cutoff (one cell on a periodic axis); 0.3 gives two cells; the
    // small ones give many cells, with and without particles in each.
    for (T rc : {T(0.03), T(0.0731), T(0.13), T(0.3), T(0.5)}) {
      const auto box = unit_box<D, T>(L, per);
      const int n = std::clamp(int(60.0 / (ball * std::pow(double(rc), D))), 150, 450);
      const auto x = demps_test::random_points(box, n, unsigned(seed++));
      INFO("cutoff " << rc << " periodic axis 0 " << per[0]);
      require_same_as_brute_force(box, rc, x);
    }
}

TEMPLATE_TEST_CASE("CellList on non-cubic boxes with periodic axes of two and three cells", "[neighbor][cell_list]",
                   (Case<2, double>), (Case<3, float>), (Case<3, double>)) {
  constexpr int D = TestType::dim;
  using T = typename TestType::scalar;
  Vec<D, T> lo, hi;
  std::array<bool, D> per{};
  for (int a = 0; a < D; ++a) {
    lo[a] = T(0.5) * T(a);
    hi[a] = lo[a] + T(0.25) * T(a + 1);
    per[a] = a != 1;
  }
  const Box<D, T> box(lo, hi, per);
  // period 0.25: rc = 0.1 gives two cells on axis 0 (no duplicates allowed), rc = 0.08 three.
  for (T rc : {T(0.125), T(0.1), T(0.08), T(0.05)}) {
    const auto x = demps_test::random_points(box, 400, 42u);
    INFO("cutoff " << rc);
    require_same_as_brute_force(box, rc, x);
  }
}

TEMPLATE_TEST_CASE("CellList: particles exactly on cell faces and periodic boundaries", "[neighbor][cell_list]",
                   (Case<2, float>), (Case<2, double>), (Case<3, float>), (Case<3, double>)) {
  constexpr int D = TestType::dim;
  using T = typename TestType::scalar;
  // Integer lattice in [0, 8)^D, spacing 1 (exact in both float and double), periodic on every axis.
  std::array<bool, D> all{};
  all.fill(true);
  const Box<D, T> box(Vec<D, T>::Zero(), Vec<D, T>::Constant(8), all);
  std::vector<Vec<D, T>> x;
  std::array<int, D> k{};
  for (;;) {
    Vec<D, T> p;
    for (int a = 0; a < D; ++a) p[a] = T(k[a]);
    x.push_back(p);
    int a = 0;
    while (a < D && ++k[a] == 8) k[a++] = 0;
    if (a == D) break;
  }
  const std::span<const Vec<D, T>> xs(x);
  SECTION("neighbours at exactly the cutoff are excluded (strict <)") {
    CellList<D, T> cells(box, T(1));
    NeighborList l;
    cells.build(xs, FullList{}, l);
    CHECK(l.pairs() == 0);
  }
  SECTION("cells of width exactly 2: every other lattice plane lies on a cell face") {
    CellList<D, T> cells(box, T(1.9));
    // Axes 1.. have cells of 8 / 4 = 2; axis 0 is cut CellGrid::x_sub = 4 times finer (0.5).
    for (int a = 1; a < D; ++a) REQUIRE(cells.cells_per_axis()[std::size_t(a)] == 4);
    REQUIRE(cells.cells_per_axis()[0] == 4 * detail::CellGrid<D, T>::x_sub);
    NeighborList l;
    cells.build(xs, FullList{}, l);
    // within 1.9: the axis neighbours (1), the face diagonals (sqrt 2), in 3D the body diagonals (sqrt 3)
    const Index expected = D == 2 ? 8 : 26;
    for (Index i = 0; i < Index(x.size()); ++i) REQUIRE(l.count(i) == expected);
    require_same_as_brute_force(box, T(1.9), x);
  }
  SECTION("just above the lattice spacing: the 2D nearest neighbours, periodic images included") {
    CellList<D, T> cells(box, std::nextafter(T(1), T(2)));
    NeighborList l;
    cells.build(xs, FullList{}, l);
    for (Index i = 0; i < Index(x.size()); ++i) REQUIRE(l.count(i) == 2 * D);
    // The corner particle (all zero) sees the particles at coordinate 7 through the periodic faces.
    const auto row = l.of(0);
    CHECK(std::find(row.begin(), row.end(), Index(7)) != row.end());
  }
  SECTION("just above sqrt(2) the face diagonals join: 2D + 2D(D-1) neighbours") {
    CellList<D, T> cells(box, T(1.415));
    NeighborList l;
    cells.build(xs, FullList{}, l);
    for (Index i = 0; i < Index(x.size()); ++i) REQUIRE(l.count(i) == 2 * D + 2 * D * (D - 1));
  }
  SECTION("x == lo, x just below hi, and x == hi (which wraps onto lo)") {
    std::vector<Vec<D, T>> y;
    Vec<D, T> p = Vec<D, T>::Constant(3);
    p[0] = T(0);
    y.push_back(p);  // 0: on the lower face
    p[0] = std::nextafter(T(8), T(0));
    y.push_back(p);  // 1: just below the upper face: a neighbour of 0 through the boundary
    p[0] = T(8);
    y.push_back(p);  // 2: on the upper face: the same place as 0
    p[0] = T(4);
    y.push_back(p);  // 3: far from all of them
    CellList<D, T> cells(box, T(0.5));
    NeighborList l;
    cells.build(std::span<const Vec<D, T>>(y), FullList{}, l);
    CHECK(std::vector<Index>(l.of(0).begin(), l.of(0).end()) == std::vector<Index>{1, 2});
    CHECK(std::vector<Index>(l.of(1).begin(), l.of(1).end()) == std::vector<Index>{0, 2});
    CHECK(l.count(3) == 0);
    require_same_as_brute_force(box, T(0.5), y);
  }
  SECTION("the lattice against brute force at and around the spacing") {
    require_same_as_brute_force(box, T(1), x);
    require_same_as_brute_force(box, std::nextafter(T(1), T(2)), x);
    require_same_as_brute_force(box, T(2), x);
  }
}

TEMPLATE_TEST_CASE("CellList: empty set, one particle, all in one cell", "[neighbor][cell_list]", float, double) {
  using T = TestType;
  const Box<3, T> box(Vec<3, T>::Zero(), Vec<3, T>::Constant(4), {true, false, true});
  CellList<3, T> cells(box, T(0.5));
  NeighborList l;
  std::vector<Vec<3, T>> x;
  cells.build(std::span<const Vec<3, T>>(x), FullList{}, l);
  CHECK(l.particles() == 0);
  CHECK(l.pairs() == 0);
  CHECK(l.offsets == std::vector<Index>{0});
  CHECK(cells.sort_order(std::span<const Vec<3, T>>(x)).empty());

  x.push_back(Vec<3, T>(T(1), T(2), T(3)));
  cells.build(std::span<const Vec<3, T>>(x), HalfList{}, l);
  CHECK(l.particles() == 1);
  CHECK(l.pairs() == 0);

  // 50 particles inside one cell: width 4/7 on axes 1 and 2 (cell 1 is [0.571, 1.143)), and about 4/32 on
  // axis 0 (cut x_sub = 4 times finer, a little less for the rounding margin): inside cell 5 of axis 0.
  // The diagonal (< 0.37) is below the cutoff: every pair is a neighbour.
  const Index n0 = cells.cells_per_axis()[0];
  REQUIRE(n0 >= 28);
  REQUIRE(n0 <= 32);
  REQUIRE(cells.cells_per_axis()[1] == 7);
  REQUIRE(cells.cells_per_axis()[2] == 7);
  const T w0 = T(4) / T(n0);
  x = demps_test::random_points(
      Box<3, T>(Vec<3, T>(T(5.1) * w0, T(0.65), T(0.65)), Vec<3, T>(T(5.9) * w0, T(0.9), T(0.9))), 50, 7u);
  cells.build(std::span<const Vec<3, T>>(x), FullList{}, l);
  CHECK(l.pairs() == 50u * 49u);
  cells.build(std::span<const Vec<3, T>>(x), HalfList{}, l);
  CHECK(l.pairs() == 50u * 49u / 2u);
  for (Index i = 0; i < 50; ++i) CHECK(l.count(i) == 49 - i);
}

TEMPLATE_TEST_CASE("CellList: positions outside the box on periodic axes are wrapped", "[neighbor][cell_list]",
                   (Case<2, double>), (Case<3, float>), (Case<3, double>)) {
  constexpr int D = TestType::dim;
  using T = typename TestType::scalar;
  std::array<bool, D> per{};
  per[0] = true;
  const Box<D, T> box(Vec<D, T>::Zero(), Vec<D, T>::Ones(), per);
  auto x = demps_test::random_points(box, 400, 3u);
  for (std::size_t i = 0; i < x.size(); i += 3) x[i][0] += T(i % 2 ? 1 : -2);  // one or two periods away
  require_same_as_brute_force(box, T(0.11), x);
}

TEST_CASE("CellList and BruteForce refuse a cutoff above half a periodic length", "[neighbor][errors]") {
  using V = Vec<3, double>;
  const Box<3, double> box(V(0, 0, 0), V(1, 2, 4), {false, true, false});
  CHECK_NOTHROW(CellList<3, double>(box, 1.0));  // exactly half the period of axis 1
  CHECK_THROWS_AS((CellList<3, double>(box, 1.0001)), InvalidParameter);
  CHECK_THROWS_WITH((CellList<3, double>(box, 1.5)),
                    Catch::Contains("'cutoff' = 1.5") && Catch::Contains("(0, 1]") &&
                        Catch::Contains("periodic axis 1"));
  CHECK_THROWS_WITH((BruteForce<3, double>(box, 1.5)), Catch::Contains("'cutoff' = 1.5"));
  CHECK_THROWS_AS((CellList<3, double>(box, 0.0)), InvalidParameter);
  CHECK_THROWS_AS((CellList<3, double>(box, -1.0)), InvalidParameter);
  CHECK_THROWS_AS((CellList<3, double>(box, std::numeric_limits<double>::infinity())), InvalidParameter);
  CHECK_THROWS_AS((CellList<3, double>(box, std::nan(""))), InvalidParameter);
  // On a non-periodic axis any cutoff is fine: the whole axis is one cell.
  CHECK_NOTHROW(CellList<3, double>(Box<3, double>(V(0, 0, 0), V(1, 1, 1)), 10.0));
}

TEST_CASE("CellList names the particle that is outside the box or not finite", "[neighbor][errors]") {
  using V = Vec<2, double>;
  const Box<2, double> box(V(0, 0), V(1, 1), {true, false});
  CellList<2, double> cells(box, 0.1);
  BruteForce<2, double> brute(box, 0.1);
  NeighborList l;
  std::vector<V> x{V(0.5, 0.5), V(3.5, 0.5), V(0.5, 1.0), V(0.5, 1.0 + 1e-9), V(0.2, 0.2)};
  // 1 is outside on the periodic axis (fine), 2 on the closed face (fine), 3 just outside: refused.
  try {
    cells.build(std::span<const V>(x), FullList{}, l);
    FAIL("no exception");
  } catch (const NumericalFailure& e) {
    CHECK(e.particle() == 3);
    CHECK_THAT(std::string(e.what()), Catch::Contains("outside the box"));
  }
  CHECK_THROWS_AS(cells.sort_order(std::span<const V>(x)), NumericalFailure);
  CHECK_THROWS_AS(brute.build(std::span<const V>(x), HalfList{}, l), NumericalFailure);
  x[3] = V(std::numeric_limits<double>::quiet_NaN(), 0.5);
  x[4] = V(std::numeric_limits<double>::infinity(), 0.5);
  try {
    cells.build(std::span<const V>(x), HalfList{}, l);
    FAIL("no exception");
  } catch (const NumericalFailure& e) {
    CHECK(e.particle() == 3);  // the first bad one
  }
}

TEST_CASE("CellList: sort_order is a stable permutation that makes cells contiguous", "[neighbor][cell_list]") {
  using V = Vec<3, double>;
  const Box<3, double> box(V(-1, 0, 0), V(1, 1.5, 0.7), {true, true, false});
  CellList<3, double> cells(box, 0.1);
  auto x = demps_test::random_points(box, 3000, 11u);
  for (int k = 0; k < 200; ++k) x[std::size_t(k)] = x[std::size_t(1000 + k % 7)];  // repeated cells
  const auto perm = cells.sort_order(std::span<const V>(x));
  REQUIRE(perm.size() == x.size());
  std::vector<Index> sorted(perm.begin(), perm.end());
  std::sort(sorted.begin(), sorted.end());
  std::vector<Index> iota(x.size());
  std::iota(iota.begin(), iota.end(), 0);
  REQUIRE(sorted == iota);
  // Cell of each particle computed here independently from the grid size (random points avoid faces).
  const auto n = cells.cells_per_axis();
  auto cell = [&](const V& p) {
    const V w = box.wrap(p);
    long c = 0;
    for (int a = 2; a >= 0; --a) {
      long k = long(std::floor((w[a] - box.lo()[a]) / box.length(a) * n[std::size_t(a)]));
      k = std::clamp(k, 0L, long(n[std::size_t(a)]) - 1);
      c = c * n[std::size_t(a)] + k;
    }
    return c;
  };
  // Cells at least one cutoff wide, except along axis 0, which is cut x_sub times finer.
  for (int a = 1; a < 3; ++a) CHECK(box.length(a) / n[std::size_t(a)] >= 0.1);
  CHECK(box.length(0) / n[0] >= 0.1 / detail::CellGrid<3, double>::x_sub);
  CHECK(box.length(0) / n[0] < 0.1);
  for (std::size_t s = 1; s < x.size(); ++s) {
    const long c0 = cell(x[std::size_t(perm[s - 1])]), c1 = cell(x[std::size_t(perm[s])]);
    REQUIRE(c0 <= c1);
    if (c0 == c1) REQUIRE(perm[s - 1] < perm[s]);  // stable
  }
  // Sorting sorted data is the identity.
  std::vector<V> y(x.size());
  for (std::size_t s = 0; s < x.size(); ++s) y[s] = x[std::size_t(perm[s])];
  const auto again = cells.sort_order(std::span<const V>(y));
  CHECK(std::vector<Index>(again.begin(), again.end()) == iota);
}

TEST_CASE("CellList: same lists for any thread count, buffers reused", "[neighbor][cell_list][parallel]") {
  using V = Vec<3, double>;
  const Box<3, double> box(V(0, 0, 0), V(1, 1, 1), {true, true, false});
  CellList<3, double> cells(box, 0.09);
  auto x = demps_test::random_points(box, 5000, 5u);
  const auto perm = cells.sort_order(std::span<const V>(x));
  std::vector<V> y(x.size());
  for (std::size_t s = 0; s < x.size(); ++s) y[s] = x[std::size_t(perm[s])];
  const int max_threads = parallel::max_threads();
  for (const auto* pts : {&x, &y}) {  // unsorted (general path) and sorted (fast path)
    NeighborList ref, l;
    parallel::set_threads(1);
    cells.build(std::span<const V>(*pts), FullList{}, ref);
    for (int t : {2, 3, 4}) {
      parallel::set_threads(t);
      cells.build(std::span<const V>(*pts), FullList{}, l);
      REQUIRE(l.offsets == ref.offsets);
      REQUIRE(l.indices == ref.indices);
    }
    // Rebuilding the same list keeps its storage.
    const Index* before = l.indices.data();
    const Index* off_before = l.offsets.data();
    cells.build(std::span<const V>(*pts), FullList{}, l);
    CHECK(l.indices.data() == before);
    CHECK(l.offsets.data() == off_before);
  }
  parallel::set_threads(max_threads);
}

TEMPLATE_TEST_CASE("CellList far from the origin: wide rounding band, filter in T", "[neighbor][cell_list]",
                   (Case<2, float>), (Case<3, float>), (Case<3, double>)) {
  // Coordinates near 1000 with a cutoff of 0.03: in double the float pre-filter is too coarse and the
  // filter runs in double; in float the band is a sizeable fraction of the cutoff, so many pairs are
  // settled by the reference test. Both must still give the oracle's lists.
  constexpr int D = TestType::dim;
  using T = typename TestType::scalar;
  std::array<bool, D> per{};
  per[0] = true;
  const Box<D, T> box(Vec<D, T>::Constant(T(1000)), Vec<D, T>::Constant(T(1000.5)), per);
  const auto x = demps_test::random_points(box, 400, 17u);
  for (T rc : {T(0.03), T(0.1)}) {
    INFO("cutoff " << rc);
    require_same_as_brute_force(box, rc, x);
  }
}

TEMPLATE_TEST_CASE("CellList on closed faces, and a cutoff larger than a closed box", "[neighbor][cell_list]",
                   (Case<2, float>), (Case<3, double>)) {
  constexpr int D = TestType::dim;
  using T = typename TestType::scalar;
  const Box<D, T> box(Vec<D, T>::Constant(T(-1)), Vec<D, T>::Constant(T(1)));  // no periodic axis
  auto x = demps_test::random_points(box, 300, 23u);
  for (std::size_t i = 0; i < 40; ++i) {  // some exactly on the faces x == lo and x == hi
    x[i][int(i % D)] = i % 2 ? box.hi()[int(i % D)] : box.lo()[int(i % D)];
    x[i + 40] = x[i];                     // and some coincident pairs (distance 0: neighbours)
  }
  for (T rc : {T(0.2), T(1.5), T(5)}) {  // 5: one cell per axis, every pair a neighbour
    INFO("cutoff " << rc);
    require_same_as_brute_force(box, rc, x);
  }
  CellList<D, T> cells(box, T(5));
  NeighborList l;
  cells.build(std::span<const Vec<D, T>>(x), HalfList{}, l);
  CHECK(l.pairs() == x.size() * (x.size() - 1) / 2);
}

TEMPLATE_TEST_CASE("CellList baseline kernel (AVX2 dispatch off) matches brute force", "[neighbor][cell_list]",
                   (Case<2, float>), (Case<3, float>), (Case<3, double>)) {
  // On a CPU with AVX2 the other tests run the AVX2 kernel; this one forces the SSE2 / scalar baseline.
  constexpr int D = TestType::dim;
  using T = typename TestType::scalar;
  std::array<bool, D> mixed{};
  mixed[0] = true;
  int seed = 100;
  for (const auto& per : {std::array<bool, D>{}, mixed})
    for (T rc : {T(0.0731), T(0.3), T(0.5)}) {
      const auto box = unit_box<D, T>(T(1), per);
      const auto x = demps_test::random_points(box, 300, unsigned(seed++));
      INFO("cutoff " << rc);
      require_same_as_brute_force(box, rc, x, false);
    }
}

TEST_CASE("CellList with skip flags: skipped rows empty, every other row as in the full list",
          "[neighbor][cell_list][parallel]") {
  using V = Vec<3, double>;
  const Box<3, double> box(V(0, 0, 0), V(1, 0.8, 0.6), {true, false, false});
  CellList<3, double> cells(box, 0.11);
  const auto x = demps_test::random_points(box, 4000, 17u);
  const auto perm = cells.sort_order(std::span<const V>(x));
  std::vector<V> y(x.size());
  for (std::size_t s = 0; s < x.size(); ++s) y[s] = x[std::size_t(perm[s])];
  const std::vector<V>& sorted = y;
  const int max_threads = parallel::max_threads();
  for (const auto* pts : {&x, &sorted}) {  // unsorted (general path) and sorted (fast path)
    std::vector<std::uint8_t> skip(pts->size());
    for (std::size_t i = 0; i < skip.size(); ++i) skip[i] = (*pts)[i][2] < 0.2 || i % 7 == 3 ? 1 : 0;
    NeighborList full, part;
    cells.build(std::span<const V>(*pts), FullList{}, full);
    for (int t : {1, 2, 3}) {
      parallel::set_threads(t);
      cells.build(std::span<const V>(*pts), FullList{}, part, std::span<const std::uint8_t>(skip));
      REQUIRE(part.particles() == full.particles());
      CHECK(demps_test::rows_well_formed(part));
      std::size_t skipped = 0, kept_pairs = 0;
      for (std::size_t i = 0; i < skip.size(); ++i) {
        const auto a = part.of(Index(i)), b = full.of(Index(i));
        if (skip[i] != 0) {
          ++skipped;
          REQUIRE(a.empty());
        } else {
          kept_pairs += b.size();
          REQUIRE(std::vector<Index>(a.begin(), a.end()) == std::vector<Index>(b.begin(), b.end()));
        }
      }
      CHECK(part.pairs() == kept_pairs);
      CHECK(skipped > 500);  // the flags did skip rows, and skipped particles still appear in kept rows:
      CHECK(std::any_of(part.indices.begin(), part.indices.end(), [&](Index j) { return skip[std::size_t(j)] != 0; }));
    }
    // every row skipped, and all but the last one: the threads split the built rows, of which there are
    // none or one (every thread but one gets an empty block of cells)
    for (int t : {1, 2, 3}) {
      parallel::set_threads(t);
      std::vector<std::uint8_t> all(pts->size(), 1);
      cells.build(std::span<const V>(*pts), FullList{}, part, std::span<const std::uint8_t>(all));
      CHECK(part.pairs() == 0);
      CHECK(demps_test::rows_well_formed(part));
      all.back() = 0;
      cells.build(std::span<const V>(*pts), FullList{}, part, std::span<const std::uint8_t>(all));
      CHECK(part.pairs() == full.of(Index(all.size() - 1)).size());
      const auto last = part.of(Index(all.size() - 1)), want = full.of(Index(all.size() - 1));
      CHECK(std::vector<Index>(last.begin(), last.end()) == std::vector<Index>(want.begin(), want.end()));
    }
    parallel::set_threads(max_threads);
    // a later build without flags is the full list again
    cells.build(std::span<const V>(*pts), FullList{}, part);
    REQUIRE(part.offsets == full.offsets);
    REQUIRE(part.indices == full.indices);
  }
  std::vector<std::uint8_t> short_flags(x.size() - 1);
  NeighborList l;
  CHECK_THROWS_WITH(cells.build(std::span<const V>(x), FullList{}, l, std::span<const std::uint8_t>(short_flags)),
                    Catch::Contains("skip rows"));
}
