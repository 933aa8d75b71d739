// Laplacian schemes on known fields: exact for quadratics on the reference lattice, error and observed
// order vs resolution for a smooth field, and the printed eq. (12) shown to be inconsistent.
#include "lattice_fixture.hpp"

#include <demps/kernel.hpp>
#include <demps/mps/laplacian.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace demps;

namespace {
template <class Lap, class K, int D, class T, class F>
double max_rel_error(const test::Lattice<D, T>& L, const K& k, const Lap& lap, F phi, double exact_of_x(const Vec<D, T>&)) {
  double worst = 0;
  const auto v = L.view();
  for (std::size_t i : L.interior) {
    double s = 0;
    v.for_each_neighbor(i, k.radius(), [&](std::size_t j, const Vec<D, T>&, T r) {
      s += double(lap.coefficient(k, r)) * (phi(L.x[j]) - phi(L.x[i]));
    });
    const double ex = exact_of_x(L.x[i]);
    worst = std::max(worst, std::abs(s - ex) / std::max(1.0, std::abs(ex)));
  }
  return worst;
}

template <int D>
double quad(const Vec<D, double>& x) {
  double s = 0;
  for (int a = 0; a < D; ++a) s += double(a + 1) * x[a] * x[a];
  return s;
}
template <int D>
double quad_lap(const Vec<D, double>&) {
  return D == 2 ? 2.0 * (1 + 2) : 2.0 * (1 + 2 + 3);
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("standard and HL Laplacians are exact for quadratics on the reference lattice",
                       "[mps][laplacian]", ((int D, int RE10), D, RE10), (2, 21), (2, 31), (3, 21), (3, 31)) {
  const double RE = RE10 / 10.0;  // re / l0 (integer tenths: Clang 14 has no floating-point template arguments)
  const double l0 = 0.01;
  const int n = D == 2 ? 20 : 12;
  const auto L = test::make_lattice<D, double>(n, l0, 0.0, RE * l0);
  REQUIRE(!L.interior.empty());
  const kernel::Wendland<D, double> k(RE * l0);
  const auto ref = kernel::lattice_reference(k, l0);
  const mps::StandardLaplacian<D, double> stdlap(ref);
  const mps::HigherOrderLaplacian<D, double> hl(ref);
  const mps::RawHigherOrderLaplacian<D, double> raw(ref);
  CHECK(max_rel_error(L, k, stdlap, quad<D>, quad_lap<D>) < 1e-9);
  CHECK(max_rel_error(L, k, hl, quad<D>, quad_lap<D>) < 1e-9);
  CHECK(max_rel_error(L, k, raw, quad<D>, quad_lap<D>) < 1e-9);
  // Koshizuka-Oka with the standard scheme too (HL with KO is degenerate in 3D: w'' + 2w'/r = 0).
  const kernel::KoshizukaOka<D, double> ko(RE * l0);
  const mps::StandardLaplacian<D, double> stdko(kernel::lattice_reference(ko, l0));
  CHECK(max_rel_error(L, ko, stdko, quad<D>, quad_lap<D>) < 1e-9);
}

TEMPLATE_TEST_CASE_SIG("HL with the Wendland kernel: the raw form has negative near-neighbour coefficients",
                       "[mps][laplacian][paper]", ((int D), D), (2), (3)) {
  // w'' + (D-1) w'/r < 0 for r/re < D/(D+3). At re = 3.1 l0 the nearest neighbour (r = l0, q = 0.32) is
  // inside that lobe in 2D and 3D; at re = 2.1 l0 (q = 0.48) only in 3D. A negative pair coefficient makes
  // the PPE matrix lose diagonal dominance; the clipped HL (demps' HL) never goes negative.
  for (double re : {2.1, 3.1}) {
    const kernel::Wendland<D, double> k(re);
    const auto ref = kernel::lattice_reference(k, 1.0);
    const mps::RawHigherOrderLaplacian<D, double> raw(ref);
    const mps::HigherOrderLaplacian<D, double> hl(ref);
    const bool negative_expected = 1.0 / re < double(D) / (D + 3);
    CHECK((raw.coefficient(k, 1.0) < 0.0) == negative_expected);
    for (double r = 0.05; r < re; r += 0.05) CHECK(hl.coefficient(k, r) >= 0.0);
  }
}

TEST_CASE("the printed eq. (12) with dp/dr = p_ij/r overestimates the Laplacian (the reason for our reading)",
          "[mps][laplacian][paper]") {
  // L_printed = (w'/r + w'' - (D-1) w'/r) / n0 = (w'' - (D-2) w'/r)/n0. On the 2D lattice at re = 4.1 l0
  // (close to the continuum) it gives about 1.7x the exact Laplacian of x^2 + 2y^2; the consistent,
  // lattice-normalised HL gives it exactly.
  const double l0 = 1.0, re = 4.1;
  const auto L = test::make_lattice<2, double>(24, l0, 0.0, re);
  const kernel::Wendland<2, double> k(re);
  const auto ref = kernel::lattice_reference(k, l0);
  struct Printed {
    double inv_n0;
    double coefficient(const kernel::Wendland<2, double>& kk, double r) const { return kk.d2w(r) * inv_n0; }
  } printed{1.0 / ref.n0};
  const double err_printed = max_rel_error(L, k, printed, quad<2>, quad_lap<2>);
  CHECK(err_printed > 0.5);
  CHECK(max_rel_error(L, k, mps::HigherOrderLaplacian<2, double>(ref), quad<2>, quad_lap<2>) < 1e-9);
}

namespace {
// phi = sin(x/a) cos(y/a) [cos(z/a)], lap phi = -D/a^2 phi; relative L2 error over the interior.
template <template <int, class> class Lap, int D>
double smooth_error(double l0, double jitter) {
  const double a = 0.05;
  auto phi = [a](const Vec<D, double>& x) {
    double s = std::sin(x[0] / a) * std::cos(x[1] / a);
    if constexpr (D == 3) s *= std::cos(x[2] / a);
    return s;
  };
  const int n = static_cast<int>(std::lround((D == 2 ? 0.3 : 0.12) / l0));
  const auto L = test::make_lattice<D, double>(n, l0, jitter, 3.1 * l0);
  const kernel::Wendland<D, double> k(3.1 * l0);
  const Lap<D, double> lap(kernel::lattice_reference(k, l0));
  const auto v = L.view();
  double num = 0, den = 0;
  for (std::size_t i : L.interior) {
    double s = 0;
    v.for_each_neighbor(i, k.radius(), [&](std::size_t j, const Vec<D, double>&, double r) {
      s += lap.coefficient(k, r) * (phi(L.x[j]) - phi(L.x[i]));
    });
    const double ex = -double(D) / (a * a) * phi(L.x[i]);
    num += (s - ex) * (s - ex);
    den += ex * ex;
  }
  return std::sqrt(num / den);
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("Laplacian error of a smooth field on perturbed lattices and its order on regular ones",
                       "[mps][laplacian][convergence]", ((int D), D), (2), (3)) {
  // Kernel radius fixed at 3.1 l0 while l0 is halved.
  const double h1 = 0.01, h2 = h1 / 2;
  const double es1 = smooth_error<mps::StandardLaplacian, D>(h1, 0.0), es2 = smooth_error<mps::StandardLaplacian, D>(h2, 0.0);
  const double eh1 = smooth_error<mps::HigherOrderLaplacian, D>(h1, 0.0), eh2 = smooth_error<mps::HigherOrderLaplacian, D>(h2, 0.0);
  const double order_std = std::log2(es1 / es2), order_hl = std::log2(eh1 / eh2);
  INFO("regular lattice: standard " << es1 << " -> " << es2 << " (order " << order_std << "), HL " << eh1 << " -> "
                                    << eh2 << " (order " << order_hl << ")");
  CHECK(order_std > 1.5);
  CHECK(order_hl > 1.5);
  CHECK(es2 < 0.05);
  CHECK(eh2 < 0.05);
  // Perturbed lattice (jitter 0.1 l0): MPS Laplacians are not consistent on irregular points; the error must
  // stay bounded (reported in docs/results/mps.md), not blow up.
  const double ps = smooth_error<mps::StandardLaplacian, D>(h2, 0.1), ph = smooth_error<mps::HigherOrderLaplacian, D>(h2, 0.1);
  INFO("perturbed lattice (0.1 l0): standard " << ps << ", HL " << ph);
  CHECK(ps < 1.0);
  CHECK(ph < 1.0);
}
