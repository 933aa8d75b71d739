// How much of a velocity field's discrete divergence one HS projection removes: the source, the PPE and the
// gradient of the enhanced fluid applied once, outside the fluid, on a periodic jittered lattice (no walls,
// no surface). u -> u - (dt/rho) G p with L p = (rho/dt) s, s = -(D/sum(-w' r)) sum (w'/r) r_ij . u_ij (HS).
// An exact projection would leave no divergence and be idempotent. Because the divergence of the kick G p is
// not L p, this one is neither: it removes most of a smooth compression, but little of the divergence that a
// disordered lattice reads in a shear, whose continuum divergence is zero. That divergence comes back every
// step as the PPE's source, and it does not shrink with dt (in the duct of the sheetflow channel's section it
// stays at about 1/s, 2 % of its mean shear rate U/(W/2), for dt from 0.049 to 1.09 ms): docs/theory/mps.md, "The HS
// projection is not idempotent". This test pins the numbers quoted there (run it with -s to print).
#include <catch2/catch.hpp>
#include <demps/core/box.hpp>
#include <demps/kernel/lattice_reference.hpp>
#include <demps/kernel/wendland.hpp>
#include <demps/mps/gradient.hpp>
#include <demps/mps/laplacian.hpp>
#include <demps/mps/number_density.hpp>
#include <demps/mps/ppe_assembly.hpp>
#include <demps/mps/variants.hpp>
#include <demps/neighbor/cell_list.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace demps;

namespace {
constexpr int D = 3;
using V = Vec<D, double>;

/// A periodic n^3 lattice of spacing 1, each coordinate jittered by +-jitter, with the kernel support 3.1.
struct PeriodicLattice {
  int n;
  Box<D, double> box;
  kernel::Wendland<D, double> k{3.1};
  kernel::LatticeReference<double> ref = kernel::lattice_reference(k, 1.0);
  std::vector<V> x;
  std::vector<std::uint8_t> kind, surface;
  neighbor::NeighborList list;

  PeriodicLattice(int n_, double jitter)
      : n(n_), box(V::Zero(), V::Constant(double(n_)), {true, true, true}) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int c = 0; c < n; ++c)
      for (int b = 0; b < n; ++b)
        for (int a = 0; a < n; ++a) {
          V p(a + 0.5, b + 0.5, c + 0.5);
          for (int d = 0; d < D; ++d) p[d] += jitter * u(rng);
          x.push_back(box.wrap(p));
        }
    kind.assign(x.size(), std::uint8_t(mps::ParticleKind::Fluid));
    surface.assign(x.size(), 0);
    neighbor::CellList<D, double> cells(box, k.radius());
    cells.build(std::span<const V>(x), neighbor::FullList{}, list);
  }
  mps::PairView<D, double> view() const { return {box, std::span<const V>(x), list, std::span<const std::uint8_t>(kind)}; }

  /// The HS source of u at every particle [1/s] (source.hpp: the lattice-normalised divergence).
  std::vector<double> divergence(const std::vector<V>& u) const {
    std::vector<double> nd(x.size()), rate(x.size());
    mps::number_density_and_rate(k, view(), std::span<const V>(u), std::span<double>(nd), std::span<double>(rate));
    for (double& r : rate) r *= -double(D) / ref.sum_mdw_r;
    return rate;
  }
  static double rms(const std::vector<double>& v) {
    double s = 0;
    for (double a : v) s += a * a;
    return std::sqrt(s / double(v.size()));
  }

  /// One projection with dt = rho = 1 (the kick does not depend on them): returns u - G p.
  template <class Gradient>
  std::vector<V> project(const std::vector<V>& u) const {
    std::vector<double> s = divergence(u), rho(x.size(), 1.0), p0(x.size(), 0.0);
    double mean = 0;
    for (double a : s) mean += a / double(s.size());
    for (double& a : s) a -= mean;  // the periodic Laplacian's null space: a constant p
    mps::HigherOrderLaplacian<D, double> lap(ref);
    mps::PpeSystem<double> sys;
    mps::assemble_ppe(k, lap, view(), std::span<const std::uint8_t>(surface), std::span<const double>(s),
                      std::span<const double>(rho), std::span<const double>(p0), 1.0, 1e-9, sys);
    mps::DefaultPpeSolver<double> cg;
    cg.compute(sys.A);
    mps::PpeSolveParams<double> sp;
    sp.tolerance = 1e-10;
    sp.max_iterations = 5000;
    REQUIRE(cg.solve(sys.b, sys.x, sp).converged);
    std::vector<double> p(x.size());
    for (std::size_t r = 0; r < sys.particle.size(); ++r) p[std::size_t(sys.particle[r])] = sys.x[Eigen::Index(r)];
    std::vector<V> g(x.size()), out(x.size());
    Gradient(ref).gradient(k, view(), std::span<const double>(p), std::span<const std::uint8_t>(surface), std::span<V>(g));
    for (std::size_t i = 0; i < x.size(); ++i) out[i] = u[i] - g[i];
    return out;
  }
};

double rms_difference(const std::vector<V>& a, const std::vector<V>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]).squaredNorm();
  return std::sqrt(s / double(a.size()));
}
}  // namespace

TEST_CASE("HS projection: it removes most of a smooth compression's divergence", "[mps][projection]") {
  const PeriodicLattice L(12, 0.1);
  const double kw = 2 * std::numbers::pi / L.n;
  std::vector<V> u(L.x.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    const V& y = L.x[i];
    u[i] = V(std::sin(kw * y[0]) + std::cos(kw * y[1]), 0.5 * std::sin(kw * y[1] + 1), std::cos(kw * y[2]) * std::sin(kw * y[0]));
  }
  const double before = PeriodicLattice::rms(L.divergence(u));
  const double gc = PeriodicLattice::rms(L.divergence(L.project<mps::CorrectedGradient<D, double>>(u))) / before;
  const double gcmin = PeriodicLattice::rms(L.divergence(L.project<mps::StabilizedCorrectedGradient<D, double>>(u))) / before;
  INFO("divergence left: GC " << gc << ", GC with p^_i " << gcmin << " of " << before << " 1/s");
  CHECK(gc < 0.15);     // measured 0.095
  CHECK(gcmin < 0.35);  // measured 0.18: the minimum pressure p^_i spoils part of GC's exactness
}

TEST_CASE("HS projection: it leaves most of the divergence a disordered lattice reads in a shear", "[mps][projection]") {
  // u = sin(2 pi z / n) e_x: no continuum divergence. On the lattice the discrete divergence is zero; on a
  // jittered one it is not, and one projection removes only a fifth of it. Projecting the result again
  // kicks it nearly as hard as the first time: the projection is not idempotent.
  const PeriodicLattice L(12, 0.25);
  const double kw = 2 * std::numbers::pi / L.n;
  std::vector<V> u(L.x.size());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = V(std::sin(kw * L.x[i][2]), 0, 0);
  const double shear = kw;  // the largest du/dz
  const double before = PeriodicLattice::rms(L.divergence(u));
  using GCmin = mps::StabilizedCorrectedGradient<D, double>;
  const auto once = L.project<GCmin>(u);
  const auto twice = L.project<GCmin>(once);
  const double left = PeriodicLattice::rms(L.divergence(once)) / before;
  const double first_kick = rms_difference(once, u), second_kick = rms_difference(twice, once);
  INFO("divergence " << before << " 1/s = " << before / shear << " of the shear rate; left after one projection "
                     << left << "; kicks " << first_kick << " then " << second_kick);
  CHECK(before > 0.01 * shear);       // measured 0.022 of the shear rate
  CHECK(left > 0.6);                  // measured 0.81
  CHECK(second_kick > 0.5 * first_kick);  // measured 0.72: nearly the same kick again
  const PeriodicLattice ordered(12, 0.0);
  std::vector<V> u0(ordered.x.size());
  for (std::size_t i = 0; i < u0.size(); ++i) u0[i] = V(std::sin(kw * ordered.x[i][2]), 0, 0);
  CHECK(PeriodicLattice::rms(ordered.divergence(u0)) < 1e-12 * shear);  // the divergence is the disorder's
}
