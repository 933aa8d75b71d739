// PairView::for_each_neighbor_filtered (the AVX2 row filter, pair_filter_avx2.hpp) against the scalar visit: the same pairs, in the same
// order, with the same r_ij and |r_ij| to the last bit, on a box periodic along two axes, with rows longer
// than a chunk, rows too short for the filter, pairs across the periodic faces, and a NaN position.
#include <demps/core/box.hpp>
#include <demps/mps/pair_view.hpp>
#include <demps/neighbor/cell_list.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace demps;
using V = Vec<3, double>;

namespace {

struct Visit {
  std::vector<std::size_t> j;
  std::vector<V> d;
  std::vector<double> r;
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

Visit visit(const mps::PairView<3, double>& v, std::size_t i, double re, bool filtered) {
  Visit out;
  auto add = [&](std::size_t j, const V& d, double r) {
    out.j.push_back(j);
    out.d.push_back(d);
    out.r.push_back(r);
  };
  if (filtered)
    v.for_each_neighbor_filtered(i, re, add);
  else
    v.for_each_neighbor(i, re, add);
  return out;
}

}  // namespace

TEST_CASE("for_each_neighbor_filtered visits what for_each_neighbor does, bit for bit", "[mps][pair_view][simd]") {
#if !defined(DEMPS_PAIR_FILTER_AVX2)
  WARN("this build has no AVX2 row filter (not GCC on baseline x86-64): both visits are the scalar one");
#else
  if (!neighbor::detail::cpu_has_avx2()) WARN("this CPU has no AVX2: both visits are the scalar one");
#endif
  const double l0 = 0.01, re = 3.1 * l0, cutoff = re + 0.3 * l0;
  const int n = 14;
  // Periodic along x and y, closed along z; particles fill the periodic axes up to the faces.
  const Box<3, double> box(V(0, 0, -2 * l0), V(n * l0, n * l0, (n + 6) * l0), {true, true, false});
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<V> x;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        x.push_back(box.wrap(V((i + 0.5 + jitter(rng)) * l0, (j + 0.5 + jitter(rng)) * l0, (k + jitter(rng)) * l0)));
  x.push_back(V(0.5 * l0, 0.5 * l0, (n + 2.2) * l0));  // a lone particle above the block: a short row
  std::vector<std::uint8_t> kind(x.size(), std::uint8_t(mps::ParticleKind::Fluid));
  neighbor::NeighborList list;
  neighbor::CellList<3, double> cells(box, cutoff);
  cells.build(std::span<const V>(x), neighbor::FullList{}, list);
  // A NaN position after the list is built: the scalar visit passes its pairs on (NaN distances), and so
  // must the filter (the fluid's health check is what reports it).
  const std::size_t bad = std::size_t(n * n * n / 2);
  x[bad][2] = std::numeric_limits<double>::quiet_NaN();

  mps::PairView<3, double> wide{box, std::span<const V>(x), list, std::span<const std::uint8_t>(kind)};
  auto scalar = wide;
  scalar.wide_simd = false;
  std::size_t pairs = 0, across = 0, long_rows = 0, short_rows = 0, nan_pairs = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto rows = list.count(Index(i));
    long_rows += rows > mps::detail::pair_chunk;
    short_rows += rows < 8;
    for (const double radius : {re, 0.5 * re}) {  // a radius that rejects most of the row too
      const Visit a = visit(wide, i, radius, true), b = visit(scalar, i, radius, false);
      CHECK(visit(scalar, i, radius, true).j == b.j);  // wide_simd = false: the scalar visit
      REQUIRE(a.j == b.j);
      for (std::size_t k = 0; k < a.j.size(); ++k) {
        for (int c = 0; c < 3; ++c) CHECK(same_bits(a.d[k][c], b.d[k][c]));
        CHECK(same_bits(a.r[k], b.r[k]));
        if (std::isnan(a.r[k])) ++nan_pairs;
        if (std::abs(x[a.j[k]][0] - x[i][0]) > 0.5 * box.length(0)) ++across;
      }
      pairs += a.j.size();
    }
  }
  CHECK(pairs > 100 * x.size());  // the cases the test is meant to cover did occur
  CHECK(across > 1000);
  CHECK(long_rows > 1000);
  CHECK(short_rows >= 1);
  CHECK(nan_pairs > 0);
}
