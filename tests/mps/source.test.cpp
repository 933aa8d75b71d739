// Sources and signs: HS equals +div u* for linear velocity fields on the lattice (so compression raises the
// pressure), the standard source follows the density deviation, and ECS pushes an over-dense,
// compressing particle towards more pressure.
#include "lattice_fixture.hpp"

#include <demps/kernel.hpp>
#include <demps/mps/number_density.hpp>
#include <demps/mps/source.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace demps;

TEMPLATE_TEST_CASE_SIG("HS source is the exact divergence of a linear velocity field on the lattice",
                       "[mps][source]", ((int D, int RE10), D, RE10), (2, 21), (2, 31), (3, 21), (3, 31)) {
  const double RE = RE10 / 10.0;  // re / l0 (integer tenths: Clang 14 has no floating-point template arguments)
  const double l0 = 0.01;
  const auto L = test::make_lattice<D, double>(D == 2 ? 16 : 12, l0, 0.0, RE * l0);
  REQUIRE(!L.interior.empty());
  const kernel::Wendland<D, double> k(RE * l0);
  const auto ref = kernel::lattice_reference(k, l0);
  Mat<D, double> G = Mat<D, double>::Zero();
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) G(a, b) = 0.3 * (a + 1) - 0.2 * b;  // div = trace(G)
  std::vector<Vec<D, double>> u(L.x.size());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = G * L.x[i];
  std::vector<double> rate(u.size());
  mps::number_density_rate(k, L.view(), std::span<const Vec<D, double>>(u), std::span<double>(rate));
  const mps::HigherOrderSource<D, double> hs(ref);
  for (std::size_t i : L.interior) CHECK(hs.source({ref.n0, rate[i]}, 1e-3) == Approx(G.trace()).epsilon(1e-9));
  // Compression: u = -x gives a positive rate (n grows) and a negative source (div < 0) -> p rises.
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = -L.x[i];
  mps::number_density_rate(k, L.view(), std::span<const Vec<D, double>>(u), std::span<double>(rate));
  for (std::size_t i : L.interior) {
    CHECK(rate[i] > 0.0);
    CHECK(hs.source({ref.n0, rate[i]}, 1e-3) == Approx(-double(D)).epsilon(1e-9));
  }
}

TEST_CASE("number density on the lattice interior equals n0; standard source follows its deviation",
          "[mps][source]") {
  const double l0 = 0.01, dt = 2e-3;
  const auto L = test::make_lattice<3, double>(10, l0, 0.0, 2.1 * l0);
  REQUIRE(!L.interior.empty());
  const kernel::Wendland<3, double> k(2.1 * l0);
  const auto ref = kernel::lattice_reference(k, l0);
  std::vector<double> n(L.x.size());
  mps::number_density(k, L.view(), std::span<double>(n));
  for (std::size_t i : L.interior) CHECK(n[i] == Approx(ref.n0).epsilon(1e-12));
  const mps::StandardSource<3, double> st(ref);
  CHECK(st.source({ref.n0, 0.0}, dt) == 0.0);
  CHECK(st.source({1.01 * ref.n0, 0.0}, dt) == Approx(-0.01 / dt));
}

TEST_CASE("standard source relaxation: omega scales the deviation term; outside (0, 1] is refused",
          "[mps][source]") {
  kernel::LatticeReference<double> ref{10.0, 1.0, 10.0, 12, 20.0, 30.0, 20.0};
  const double dt = 2e-3;
  const mps::StandardSource<2, double> full(ref), relaxed(ref, mps::SourceParams<double>{0.2});
  CHECK(full.relaxation() == 1.0);
  CHECK(relaxed.relaxation() == 0.2);
  CHECK(relaxed.source({10.1, 0.0}, dt) == Approx(-0.2 * 0.01 / dt));
  CHECK(relaxed.source({10.1, 0.0}, dt) == Approx(0.2 * full.source({10.1, 0.0}, dt)));
  for (double bad : {0.0, -0.5, 1.5, std::nan("")})
    CHECK_THROWS_WITH((mps::StandardSource<2, double>(ref, mps::SourceParams<double>{bad})),
                      Catch::Contains("source_relaxation") && Catch::Contains("(0, 1]"));
}

TEST_CASE("ECS adds pressure where the particle is over-dense or compressing", "[mps][source][ecs]") {
  kernel::LatticeReference<double> ref{10.0, 1.0, 10.0, 12, 20.0, 30.0, 20.0};
  const mps::ErrorCompensation<2, double> ecs(ref);
  const double dt = 1e-3;
  CHECK(ecs.term({10.0, 0.0}, dt) == 0.0);        // at rest at n0: nothing to compensate
  CHECK(ecs.term({10.5, 0.0}, dt) == 0.0);        // beta = |dt rate| = 0 kills the density term alone
  CHECK(ecs.term({10.5, 200.0}, dt) > 0.0);       // over-dense and compressing: S_ECS > 0 -> source lowered
  CHECK(ecs.term({9.5, -200.0}, dt) < 0.0);       // under-dense and expanding: less pressure
  // eq. (11) by hand: dev = 0.05, rate' = 200 * 2/30, alpha = 0.05, beta = dt*rate'
  const double rate = 200.0 * 2.0 / 30.0, dev = 0.05;
  CHECK(ecs.term({10.5, 200.0}, dt) == Approx(dev * rate + dt * rate * dev / dt));
  STATIC_REQUIRE(std::is_empty_v<mps::NoErrorCompensation<2, double>>);
}
