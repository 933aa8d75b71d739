// The fused number density + rate pass the fluid step uses: bit-identical to the two separate passes on
// the rows that carry pressure, and zero (not computed) on dummy rows.
#include "lattice_fixture.hpp"

#include <catch2/catch.hpp>
#include <demps/kernel/wendland.hpp>
#include <demps/mps/number_density.hpp>

#include <random>

using namespace demps;

TEMPLATE_TEST_CASE_SIG("fused number density and rate equal the separate passes", "[mps][number_density]",
                       ((int D), D), 2, 3) {
  const double l0 = 0.01;
  const kernel::Wendland<D, double> k(3.1 * l0);
  auto L = test::make_lattice<D, double>(D == 2 ? 16 : 8, l0, 0.2, k.radius());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vec<D, double>> vel(L.x.size());
  for (std::size_t i = 0; i < L.x.size(); ++i) {
    for (int a = 0; a < D; ++a) vel[i][a] = u(rng);
    L.kind[i] = std::uint8_t(i % 5 == 0 ? mps::ParticleKind::Dummy : i % 5 == 1 ? mps::ParticleKind::Wall : mps::ParticleKind::Fluid);
  }
  const auto v = L.view();
  std::vector<double> n(L.x.size()), rate(L.x.size()), nf(L.x.size(), -1), rf(L.x.size(), -1), np(L.x.size(), -1);
  mps::number_density(k, v, std::span<double>(n));
  mps::number_density_rate(k, v, std::span<const Vec<D, double>>(vel), std::span<double>(rate));
  mps::number_density_and_rate(k, v, std::span<const Vec<D, double>>(vel), std::span<double>(nf), std::span<double>(rf));
  mps::number_density(k, v, std::span<double>(np), mps::Rows::carrying_pressure);
  std::size_t dummies = 0;
  for (std::size_t i = 0; i < L.x.size(); ++i) {
    if (L.kind[i] == std::uint8_t(mps::ParticleKind::Dummy)) {
      ++dummies;
      REQUIRE(nf[i] == 0.0);
      REQUIRE(rf[i] == 0.0);
      REQUIRE(np[i] == 0.0);
    } else {
      REQUIRE(nf[i] == n[i]);  // exactly: the same sums in the same order
      REQUIRE(rf[i] == rate[i]);
      REQUIRE(np[i] == n[i]);
      REQUIRE(n[i] > 0.0);
    }
  }
  CHECK(dummies > 10);
}
