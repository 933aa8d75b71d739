// Gradient schemes: GC exact to round-off for linear fields on perturbed lattices (also next to a cut,
// where the support is one-sided); the standard gradient is not, and its local-minimum form keeps a
// constant field at zero gradient.
#include "lattice_fixture.hpp"

#include <demps/kernel.hpp>
#include <demps/mps/gradient.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

using namespace demps;

namespace {
template <class G, int D, class T>
T max_gradient_error(const test::Lattice<D, T>& L, const G& g, const kernel::Wendland<D, T>& k, const Vec<D, T>& c,
                     bool interior_only) {
  std::vector<T> p(L.x.size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = T(3) + c.dot(L.x[i]);
  std::vector<Vec<D, T>> grad(L.x.size());
  const std::vector<std::uint8_t> surface(L.x.size(), 0);
  g.gradient(k, L.view(), std::span<const T>(p), std::span<const std::uint8_t>(surface), std::span<Vec<D, T>>(grad));
  T worst = 0;
  if (interior_only) {
    for (std::size_t i : L.interior) worst = std::max(worst, (grad[i] - c).norm() / c.norm());
  } else {
    for (std::size_t i = 0; i < p.size(); ++i) worst = std::max(worst, (grad[i] - c).norm() / c.norm());
  }
  return worst;
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("GC gradient of a linear field is exact on perturbed lattices", "[mps][gradient]",
                       ((int D, typename T), D, T), (2, double), (3, double), (2, float), (3, float)) {
  const T l0 = T(0.01);
  const auto L = test::make_lattice<D, T>(D == 2 ? 16 : 12, l0, T(0.2), T(3.1) * l0);
  REQUIRE(!L.interior.empty());
  const kernel::Wendland<D, T> k(T(3.1) * l0);
  const auto ref = kernel::lattice_reference(k, l0);
  Vec<D, T> c = Vec<D, T>::LinSpaced(T(1), T(2));
  c *= T(1000);
  const T tol = std::is_same_v<T, float> ? T(2e-4) : T(1e-10);
  // Everywhere, including the edge particles whose neighbours are all on one side.
  CHECK(max_gradient_error(L, mps::CorrectedGradient<D, T>(ref), k, c, false) < tol);
  // The standard gradient is off on the perturbed lattice even in the interior.
  CHECK(max_gradient_error(L, mps::StandardGradient<D, T>(ref), k, c, true) > T(0.01));
}

TEST_CASE("standard gradient is exact for linear fields only on the regular lattice interior", "[mps][gradient]") {
  const double l0 = 1.0;
  const auto L = test::make_lattice<2, double>(16, l0, 0.0, 2.1 * l0);
  const kernel::KoshizukaOka<2, double> k(2.1);
  const auto ref = kernel::lattice_reference(k, l0);
  // With p_j - p^_i (local minimum) the standard scheme is not linear in p; for a linear field on the
  // regular lattice the minimum shifts the sum by a term that cancels by symmetry, so it is exact there.
  std::vector<double> p(L.x.size());
  const Vec<2, double> c(2.0, -1.0);
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = c.dot(L.x[i]);
  std::vector<Vec<2, double>> g(L.x.size());
  const std::vector<std::uint8_t> none(L.x.size(), 0);
  mps::StandardGradient<2, double>(ref).gradient(k, L.view(), std::span<const double>(p), std::span<const std::uint8_t>(none), std::span<Vec<2, double>>(g));
  for (std::size_t i : L.interior) CHECK((g[i] - c).norm() < 1e-12);
  // A constant field has zero gradient with either scheme.
  std::fill(p.begin(), p.end(), 5.0);
  mps::StandardGradient<2, double>(ref).gradient(k, L.view(), std::span<const double>(p), std::span<const std::uint8_t>(none), std::span<Vec<2, double>>(g));
  for (const auto& gi : g) CHECK(gi.norm() == 0.0);
}

TEST_CASE("gradients skip dummy neighbours and are zero at fixed particles", "[mps][gradient]") {
  const double l0 = 1.0;
  auto L = test::make_lattice<2, double>(12, l0, 0.1, 3.1);
  // The bottom two rows become dummies: GC stays exact for the fluid above them (one-sided support).
  for (std::size_t i = 0; i < L.x.size(); ++i)
    if (L.x[i][1] < 1.5) L.kind[i] = std::uint8_t(mps::ParticleKind::Dummy);
  const kernel::Wendland<2, double> k(3.1);
  const auto ref = kernel::lattice_reference(k, l0);
  std::vector<double> p(L.x.size());
  const Vec<2, double> c(0.5, 4.0);
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = L.kind[i] ? -1e6 : c.dot(L.x[i]);  // dummy p must not leak in
  std::vector<Vec<2, double>> g(L.x.size());
  const std::vector<std::uint8_t> none(L.x.size(), 0);
  mps::CorrectedGradient<2, double>(ref).gradient(k, L.view(), std::span<const double>(p), std::span<const std::uint8_t>(none), std::span<Vec<2, double>>(g));
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (L.kind[i]) CHECK(g[i].norm() == 0.0);
    else CHECK((g[i] - c).norm() < 1e-9 * c.norm());
  }
}

TEST_CASE("stabilised GC: exact for linear fields in the regular interior, standard next to the free surface",
          "[mps][gradient]") {
  const double l0 = 1.0;
  const auto L = test::make_lattice<2, double>(16, l0, 0.0, 3.1);
  const kernel::Wendland<2, double> k(3.1);
  const auto ref = kernel::lattice_reference(k, l0);
  std::vector<double> p(L.x.size());
  const Vec<2, double> c(0.5, -4.0);
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = 100.0 + c.dot(L.x[i]);
  // The top row is the free surface.
  std::vector<std::uint8_t> surface(L.x.size(), 0);
  for (std::size_t i = 0; i < L.x.size(); ++i) surface[i] = L.x[i][1] > 14.5 ? 1 : 0;
  const auto span_p = std::span<const double>(p);
  const auto span_s = std::span<const std::uint8_t>(surface);
  std::vector<Vec<2, double>> gs(L.x.size()), gstd(L.x.size());
  mps::StabilizedCorrectedGradient<2, double>(ref).gradient(k, L.view(), span_p, span_s, std::span<Vec<2, double>>(gs));
  mps::StandardGradient<2, double>(ref).gradient(k, L.view(), span_p, span_s, std::span<Vec<2, double>>(gstd));
  int inner = 0, near_surface = 0;
  for (std::size_t i = 0; i < L.x.size(); ++i) {
    if (mps::StabilizedCorrectedGradient<2, double>::inner(k, L.view(), span_s, i)) {
      ++inner;
      // GC with p^_i: where the support is symmetric the p^_i term cancels and the gradient is exact. At
      // the other lattice edges (walls in a tank) it does not cancel: (p_i - p^_i) C_i sum r_ij w_ij / r^2.
      if (std::find(L.interior.begin(), L.interior.end(), i) != L.interior.end()) CHECK((gs[i] - c).norm() < 1e-9 * c.norm());
    } else {
      ++near_surface;  // the surface row and the rows within re of it: the standard (repulsive) form
      CHECK((gs[i] - gstd[i]).norm() == 0.0);
    }
  }
  CHECK(inner > 0);
  CHECK(near_surface >= 4 * 16);  // the surface row and the three rows within re = 3.1 l0 below it
}

TEMPLATE_TEST_CASE_SIG("one-pass gradients equal the two-pass minimum-pressure sums on a rough field with dummies",
                       "[mps][gradient]", ((int D), D), (2), (3)) {
  // The schemes traverse the neighbours once and form sum (p_j - p^_i) r w / r^2 as
  // sum (p_j - p_i) r w / r^2 + (p_i - p^_i) sum r w / r^2 (gradient.hpp, detail::PairSums). Checked here
  // against the direct two passes (p^_i first, then the sum) on a field that is not linear and jumps, next
  // to dummies whose pressure must not enter the minimum.
  using T = double;
  const T l0 = 0.01, re = 3.1 * l0;
  auto L = test::make_lattice<D, T>(D == 2 ? 14 : 9, l0, T(0.2), re);
  for (std::size_t i = 0; i < L.x.size(); ++i)
    if (L.x[i][1] < 1.5 * l0) L.kind[i] = std::uint8_t(mps::ParticleKind::Dummy);
  const kernel::Wendland<D, T> k(re);
  const auto ref = kernel::lattice_reference(k, l0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<T> noise(-50, 50);
  std::vector<T> p(L.x.size());
  std::vector<std::uint8_t> surface(L.x.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p[i] = L.kind[i] ? T(-1e6) : T(1000) * T(9.81) * (T(0.15) - L.x[i][1]) + noise(rng);
    surface[i] = L.x[i][1] > T(D == 2 ? 12.5 : 7.5) * l0 ? 1 : 0;
  }
  const auto v = L.view();
  const T scale = T(D) / ref.n0;
  std::vector<Vec<D, T>> g_std(p.size()), g_gcm(p.size());
  mps::StandardGradient<D, T>(ref).gradient(k, v, std::span<const T>(p), std::span<const std::uint8_t>(surface), std::span<Vec<D, T>>(g_std));
  mps::StabilizedCorrectedGradient<D, T>(ref).gradient(k, v, std::span<const T>(p), std::span<const std::uint8_t>(surface), std::span<Vec<D, T>>(g_gcm));
  int fluid = 0, corrected = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (L.kind[i] != std::uint8_t(mps::ParticleKind::Fluid)) continue;
    ++fluid;
    T pmin = p[i];
    bool in = !surface[i];
    Mat<D, T> M = Mat<D, T>::Zero();
    v.for_each_neighbor(i, re, [&](std::size_t j, const Vec<D, T>& d, T r) {
      if (L.kind[j] == std::uint8_t(mps::ParticleKind::Dummy)) return;
      pmin = std::min(pmin, p[j]);
      in = in && !surface[j];
      M += k.w(r) / (r * r) * d * d.transpose();
    });
    Vec<D, T> s = Vec<D, T>::Zero();
    v.for_each_neighbor(i, re, [&](std::size_t j, const Vec<D, T>& d, T r) {
      if (L.kind[j] != std::uint8_t(mps::ParticleKind::Dummy)) s += (p[j] - pmin) * k.w(r) / (r * r) * d;
    });
    const Vec<D, T> g = scale * s;
    const T tol = 1e-12 * (T(1000) * T(9.81) + T(1e4));  // round-off against |grad p| ~ rho g + the noise
    CHECK((g_std[i] - g).norm() < tol);
    const Vec<D, T> want = in ? Vec<D, T>(mps::CorrectedGradient<D, T>::correction(Mat<D, T>(scale * M)) * g) : g;
    CHECK((g_gcm[i] - want).norm() < tol);
    corrected += in ? 1 : 0;
  }
  CHECK(fluid > 50);
  CHECK(corrected > 0);
}

TEMPLATE_TEST_CASE_SIG("GC correction: the trace-determinant shortcut makes the eigenvalues' decision", "[mps][gradient]",
                       ((int D), D), (2), (3)) {
  // CorrectedGradient::correction skips the eigensolve where det M (D-1)^(D-1) / t^D clears
  // gc_min_eigenvalue (gradient.hpp). Moment matrices of every conditioning, from isotropic to a support
  // on one side, must get exactly what the eigenvalue test gives: M^-1 where l_min > 0.05 l_max, else I.
  using T = double;
  using G = mps::CorrectedGradient<D, T>;
  std::mt19937 rng(11);
  std::uniform_real_distribution<T> angle(0, T(6.283185307179586)), unit(0, 1);
  int inverted = 0, identity = 0, near_threshold = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    // M = R diag(l) R^T with l_min / l_max spread over [0, 0.3] (around 0.05) and [0.3, 1].
    Vec<D, T> l;
    for (int a = 0; a < D; ++a) l[a] = T(0.5) + unit(rng);
    const T ratio = trial % 2 ? T(0.3) * unit(rng) : T(0.3) + T(0.7) * unit(rng);
    l[0] = ratio * l.maxCoeff();
    Mat<D, T> R;
    if constexpr (D == 2) {
      const T a = angle(rng);
      R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    } else {
      R = (Eigen::AngleAxis<T>(angle(rng), Vec<D, T>(unit(rng), unit(rng), unit(rng) + T(0.1)).normalized()))
              .toRotationMatrix();
    }
    const Mat<D, T> M = T(37) * R * l.asDiagonal() * R.transpose();  // any scale: the test is scale-free
    Eigen::SelfAdjointEigenSolver<Mat<D, T>> es;
    es.computeDirect(M, Eigen::EigenvaluesOnly);
    const auto ev = es.eigenvalues();
    const bool well = ev.minCoeff() > G::gc_min_eigenvalue * ev.maxCoeff() && ev.maxCoeff() > T(0);
    const Mat<D, T> want = well ? Mat<D, T>(M.inverse()) : Mat<D, T>::Identity();
    const Mat<D, T> got = G::correction(M);
    CHECK(got == want);  // bit for bit: both paths return M.inverse() or I
    (well ? inverted : identity) += 1;
    near_threshold += std::abs(ev.minCoeff() / ev.maxCoeff() - G::gc_min_eigenvalue) < T(0.01) ? 1 : 0;
  }
  CHECK(inverted > 5000);
  CHECK(identity > 1000);
  CHECK(near_threshold > 100);
}
