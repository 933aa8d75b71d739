// PairView over InRangeRows (pair_view.hpp): the rows a number-density pass keeps are exactly the list's
// pairs within re, in the list's order, and every pass that reads them gives bit for bit what it gives on
// the whole list; a larger radius, or a row the pass did not measure, falls back to the list. The near part
// of each row (InRangeRows::near_radius) holds the row's pairs within that radius, which the dynamic
// stabilisation's visit reads.
#include "lattice_fixture.hpp"

#include <demps/kernel.hpp>
#include <demps/mps/gradient.hpp>
#include <demps/mps/number_density.hpp>
#include <demps/mps/ppe_assembly.hpp>
#include <demps/mps/laplacian.hpp>
#include <demps/mps/stabilization.hpp>

#include <catch2/catch.hpp>

#include <random>
#include <tuple>

using namespace demps;

TEMPLATE_TEST_CASE_SIG("in-range rows: the list's pairs within re, in order, and the same sums", "[mps][pair_view]",
                       ((int D), D), (2), (3)) {
  using T = double;
  using V = Vec<D, T>;
  const T l0 = 0.01, re = 3.1 * l0;
  // The list carries a skin of 0.3 l0, as the fluid's does, so a part of every row lies beyond re.
  auto L = test::make_lattice<D, T>(D == 2 ? 16 : 9, l0, T(0.25), re + T(0.3) * l0);
  for (std::size_t i = 0; i < L.x.size(); ++i)
    if (L.x[i][1] < 1.5 * l0) L.kind[i] = std::uint8_t(mps::ParticleKind::Dummy);
  const kernel::Wendland<D, T> k(re);
  const auto ref = kernel::lattice_reference(k, l0);
  const std::size_t N = L.x.size();
  std::mt19937 rng(5);
  std::uniform_real_distribution<T> vel(-0.5, 0.5);
  std::vector<V> u(N);
  for (auto& ui : u)
    for (int a = 0; a < D; ++a) ui[a] = vel(rng);

  const auto v = L.view();
  std::vector<T> n(N), rate(N), n2(N), rate2(N);
  mps::InRangeRows<T> rows;
  const mps::DynamicStabilization<D, T> ds(mps::StabilizationParams<T>{T(0.8), l0});
  rows.near_radius = T(1.05) * ds.visit_radius();  // as the fluid sets it
  mps::number_density_and_rate(k, v, std::span<const V>(u), std::span<T>(n), std::span<T>(rate), &rows);
  mps::number_density_and_rate(k, v, std::span<const V>(u), std::span<T>(n2), std::span<T>(rate2));
  CHECK(n == n2);  // keeping the pairs does not change the pass
  CHECK(rate == rate2);
  CHECK(rows.radius == re);

  auto vr = L.view();
  vr.in_range = &rows;
  std::size_t kept = 0, listed = 0, near_kept = 0;
  for (std::size_t i = 0; i < N; ++i) {
    std::vector<std::size_t> want, got, all;
    for (const Index j : L.list.of(Index(i))) all.push_back(std::size_t(j));
    v.for_each_neighbor(i, re, [&](std::size_t j, const V&, T) { want.push_back(j); });
    const auto b = std::size_t(L.list.offsets[i]);
    for (auto q = b; q < std::size_t(rows.end[i]); ++q) got.push_back(std::size_t(rows.indices[q]));
    if (L.kind[i] == std::uint8_t(mps::ParticleKind::Dummy)) {
      CHECK(got == all);  // not measured by the pass (dummy rows): copied whole
    } else {
      CHECK(got == want);
      kept += got.size();
      listed += all.size();
    }
    // A radius above the rows' one reads the list: the same pairs as the plain view.
    std::vector<std::size_t> wide, wide_plain;
    vr.for_each_neighbor(i, re + T(0.2) * l0, [&](std::size_t j, const V&, T) { wide.push_back(j); });
    v.for_each_neighbor(i, re + T(0.2) * l0, [&](std::size_t j, const V&, T) { wide_plain.push_back(j); });
    CHECK(wide == wide_plain);
    // for_each_neighbor_distance: the pairs and |r_ij| of the full visit, from the stored distances of a
    // measured row, recomputed elsewhere (dummy rows, the plain view), to the last bit
    std::vector<std::pair<std::size_t, T>> full, stored, plain;
    vr.for_each_neighbor(i, re, [&](std::size_t j, const V&, T r) { full.emplace_back(j, r); });
    vr.for_each_neighbor_distance(i, re, [&](std::size_t j, T r) { stored.emplace_back(j, r); });
    v.for_each_neighbor_distance(i, re, [&](std::size_t j, T r) { plain.emplace_back(j, r); });
    CHECK(stored == full);
    CHECK(plain == full);
    // for_each_neighbor_stored: the pairs, r_ij and |r_ij| of the full visit, bit for bit; and a radius
    // below the rows' (the stored path would have to drop pairs) visits like the plain view
    for (const T radius : {re, T(0.8) * re}) {
      std::vector<std::tuple<std::size_t, V, T>> with_stored, without;
      vr.for_each_neighbor_stored(i, radius, [&](std::size_t j, const V& d, T r) { with_stored.emplace_back(j, d, r); });
      v.for_each_neighbor(i, radius, [&](std::size_t j, const V& d, T r) { without.emplace_back(j, d, r); });
      CHECK(with_stored == without);
      std::vector<std::pair<std::size_t, T>> dist, dist_plain;
      vr.for_each_neighbor_distance(i, radius, [&](std::size_t j, T r) { dist.emplace_back(j, r); });
      v.for_each_neighbor_distance(i, radius, [&](std::size_t j, T r) { dist_plain.emplace_back(j, r); });
      CHECK(dist == dist_plain);
    }
    CHECK(bool(rows.measured[i]) == (L.kind[i] != std::uint8_t(mps::ParticleKind::Dummy)));
    // the near part of a measured row: the cut row's pairs within near_radius, in order; and the near
    // visit gives the plain visit's pairs, r_ij and |r_ij| to the last bit, from it or (a radius it does
    // not cover, a row not measured) from the row
    if (rows.measured[i]) {
      std::vector<std::size_t> near_want, near_got;
      for (const auto& [j, r] : full)
        if (r < rows.near_radius) near_want.push_back(j);
      for (auto q = b; q < std::size_t(rows.near_end[i]); ++q) near_got.push_back(std::size_t(rows.near_indices[q]));
      CHECK(near_got == near_want);
      near_kept += near_got.size();
    }
    for (const T radius : {ds.visit_radius(), rows.near_radius * T(1.1)}) {
      std::vector<std::tuple<std::size_t, V, T>> near, near_plain;
      vr.for_each_neighbor_near(i, radius, [&](std::size_t j, const V& d, T r) { near.emplace_back(j, d, r); });
      v.for_each_neighbor(i, radius, [&](std::size_t j, const V& d, T r) { near_plain.emplace_back(j, d, r); });
      CHECK(near == near_plain);
    }
    // row_length: what a visit scans, so a bound on what it reports (the assembly sizes its stage by it)
    CHECK(vr.row_length(i, re) == got.size());
    CHECK(v.row_length(i, re) == all.size());
    CHECK(vr.row_length(i, re + T(0.2) * l0) == all.size());
  }
  CHECK(double(kept) < 0.85 * double(listed));  // the skin's pairs are gone
  CHECK(double(kept) > 0.5 * double(listed));
  CHECK(near_kept > 0);  // the near parts: a small share of the cut rows (1.68 l0 against 3.1 l0)
  CHECK(double(near_kept) < (D == 2 ? 0.4 : 0.2) * double(kept));

  // Every pass that reads the rows gives what it gives on the list, to the last bit.
  std::vector<T> p(N), src(N), rho(N, T(1000));
  std::vector<std::uint8_t> surface(N, 0);
  for (std::size_t i = 0; i < N; ++i) {
    p[i] = T(1000) * T(9.81) * (T(0.2) - L.x[i][1]) + T(30) * vel(rng);
    src[i] = vel(rng);
    surface[i] = L.x[i][1] > T(D == 2 ? 13.5 : 7.5) * l0 ? 1 : 0;
  }
  const mps::StabilizedCorrectedGradient<D, T> gcm(ref);
  std::vector<V> g(N), g2(N);
  gcm.gradient(k, v, std::span<const T>(p), std::span<const std::uint8_t>(surface), std::span<V>(g));
  gcm.gradient(k, vr, std::span<const T>(p), std::span<const std::uint8_t>(surface), std::span<V>(g2));
  CHECK(g == g2);

  const mps::HigherOrderLaplacian<D, T> hl(ref);
  mps::PpeSystem<T> a, a2;
  mps::assemble_ppe(k, hl, v, std::span<const std::uint8_t>(surface), std::span<const T>(src), std::span<const T>(rho),
                    std::span<const T>(p), T(1e-3), T(0), a);
  mps::assemble_ppe(k, hl, vr, std::span<const std::uint8_t>(surface), std::span<const T>(src),
                    std::span<const T>(rho), std::span<const T>(p), T(1e-3), T(0), a2);
  REQUIRE(a.A.nonZeros() == a2.A.nonZeros());
  CHECK(std::equal(a.A.valuePtr(), a.A.valuePtr() + a.A.nonZeros(), a2.A.valuePtr()));
  CHECK(std::equal(a.A.innerIndexPtr(), a.A.innerIndexPtr() + a.A.nonZeros(), a2.A.innerIndexPtr()));
  CHECK(a.b == a2.b);

  std::vector<V> du(N), du2(N);
  ds.correction(v, std::span<const V>(u), std::span<const T>(rho), T(2e-3), std::span<V>(du));
  ds.correction(vr, std::span<const V>(u), std::span<const T>(rho), T(2e-3), std::span<V>(du2));
  CHECK(du == du2);
  std::size_t kicked = 0;
  for (const auto& d : du) kicked += d.squaredNorm() > 0 ? 1 : 0;
  CHECK(kicked > 0);  // the jitter brings pairs inside d_ij: DS has something to compare
}
