// The PPE's row layouts (ppe_assembly.hpp): PpeRows::stable (a row per pressure particle, surface rows the
// identity) solves to the pressures of PpeRows::unknowns, and is what lets the AMG solver keep its hierarchy
// in a fluid whose free surface changes. PpeDensity::pair is the row form over rho for one density and
// symmetric with the pair coefficients across a density jump. The assembly holds every pair's coupling and
// no stored zero, and gives the same arrays on any thread count.
#include "lattice_fixture.hpp"
#include "tank_fixture.hpp"

#include <catch2/catch.hpp>
#include <demps/core/parallel.hpp>
#include <demps/mps/ppe_solvers/amg_conjugate_gradient.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace demps;

namespace {
/// CG+Jacobi asking the fluid for the stable layout: the same solver on the other system.
template <Scalar T>
struct StableRowsCg : mps::DefaultPpeSolver<T> {
  static constexpr bool stable_rows = true;
};

template <int D, class Solver>
using Enhanced = mps::EnhancedFluid<D, double, Solver>;

/// Gives the water of a tank a sideways slosh, so that particles join and leave the free surface from step
/// to step.
template <class Tank>
void slosh(Tank& tank) {
  auto& fs = tank.fluid.particles();
  const auto& x = fs.template get<field::Position>();
  auto& u = fs.template get<field::Velocity>();
  for (std::size_t i = 0; i < x.size(); ++i)
    if (fs.template get<mps::field::Kind>()[i] == std::uint8_t(mps::ParticleKind::Fluid)) u[i][0] = 0.3 * (1 - x[i][0] / 0.1);
}

/// Largest difference of the wall and fluid pressures of two runs, over rho g H (same particles by id).
template <class A, class B>
double pressure_difference(const A& a, const B& b, double scale) {
  const auto& pa = a.particles().template get<field::Pressure>();
  const auto& pb = b.particles().template get<field::Pressure>();
  const auto& ia = a.particles().template get<field::Id>();
  const auto& ib = b.particles().template get<field::Id>();
  std::vector<double> by_id(pa.size());
  for (std::size_t i = 0; i < pa.size(); ++i) by_id[std::size_t(ia[i])] = pa[i];
  double worst = 0;
  for (std::size_t i = 0; i < pb.size(); ++i) worst = std::max(worst, std::abs(pb[i] - by_id[std::size_t(ib[i])]) / scale);
  return worst;
}
}  // namespace

TEST_CASE("PPE rows: the stable layout gives the pressures of the unknowns-only layout", "[mps][ppe]") {
  static_assert(mps::Fluid<2, double, kernel::Wendland, mps::HigherOrderLaplacian, mps::HigherOrderSource,
                           mps::ErrorCompensation, mps::StabilizedCorrectedGradient, mps::DynamicStabilization,
                           StableRowsCg<double>>::ppe_rows == mps::PpeRows::stable);
  static_assert(mps::EnhancedFluid<2, double>::ppe_rows == mps::PpeRows::unknowns);
  test::Tank<Enhanced<2, mps::DefaultPpeSolver<double>>> plain(0.2, 0.1, 0.01);
  test::Tank<Enhanced<2, StableRowsCg<double>>> stable(0.2, 0.1, 0.01);
  slosh(plain);
  slosh(stable);
  double worst = 0;
  std::size_t surface_min = SIZE_MAX, surface_max = 0;
  for (int k = 0; k < 30; ++k) {
    plain.fluid.step();
    stable.fluid.step();
    const auto& s = plain.fluid.particles().template get<mps::field::Surface>();
    const auto n = std::size_t(std::count(s.begin(), s.end(), std::uint8_t(1)));
    surface_min = std::min(surface_min, n);
    surface_max = std::max(surface_max, n);
    worst = std::max(worst, pressure_difference(plain.fluid, stable.fluid, plain.rho_g_h));
  }
  INFO("surface particles " << surface_min << " ... " << surface_max << ", largest pressure difference "
                            << worst << " rho g H");
  CHECK(surface_max > surface_min);  // the surface did change
  CHECK(worst < 1e-5);               // both solved to 1e-8: equal to solver tolerance, not bit for bit
  CHECK(stable.fluid.ppe_stats().failures == 0);
}

TEST_CASE("PPE rows: the AMG solver in a fluid keeps its hierarchy across steps and matches CG+Jacobi",
          "[mps][ppe][amg]") {
  test::Tank<Enhanced<2, mps::DefaultPpeSolver<double>>> cg(0.2, 0.1, 0.01);
  test::Tank<Enhanced<2, mps::AmgConjugateGradient<double>>> amg(0.2, 0.1, 0.01);
  slosh(cg);
  slosh(amg);
  int kept = 0, steps = 30;
  double worst = 0;
  for (int k = 0; k < steps; ++k) {
    cg.fluid.step();
    amg.fluid.step();
    kept += amg.fluid.ppe_solver().rebuilt() ? 0 : 1;
    worst = std::max(worst, pressure_difference(cg.fluid, amg.fluid, cg.rho_g_h));
  }
  INFO("hierarchy kept in " << kept << " of " << steps << " steps; largest pressure difference " << worst
                            << " rho g H");
  CHECK(kept >= steps / 2);  // rebuilt every 30th step (AmgParams::rebuild_every) or after a sort, not every step
  CHECK(worst < 1e-4);
  CHECK(amg.fluid.ppe_stats().failures == 0);
}

TEST_CASE("PPE density: the pair form is the row form over rho for one density, and symmetric across a jump",
          "[mps][ppe]") {
  const double l0 = 0.01, re = 3.1 * l0;
  const auto L = test::make_lattice<2, double>(12, l0, 0.2, re);
  const kernel::Wendland<2, double> k(re);
  const auto ref = kernel::lattice_reference(k, l0);
  const mps::HigherOrderLaplacian<2, double> lap(ref);
  const auto v = L.view();
  const std::size_t n = L.x.size();
  std::vector<std::uint8_t> surface(n, 0);
  std::vector<double> src(n), p(n, 0.0), rho(n, 1000.0);
  for (std::size_t i = 0; i < n; ++i) {
    surface[i] = L.x[i][1] > 10.5 * l0 ? 1 : 0;
    src[i] = 1e-3 * std::sin(40.0 * L.x[i][0] + 70.0 * L.x[i][1]);
  }
  const double dt = 1e-3, inv_k = 1.0 / 2.2e9;
  auto assemble = [&](mps::PpeDensity form) {
    mps::PpeSystem<double> sys;
    mps::assemble_ppe(k, lap, v, std::span<const std::uint8_t>(surface), std::span<const double>(src),
                      std::span<const double>(rho), std::span<const double>(p), dt, inv_k, sys, mps::PpeRows::unknowns, form);
    return sys;
  };
  {
    const auto row = assemble(mps::PpeDensity::row), pair = assemble(mps::PpeDensity::pair);
    REQUIRE(row.A.nonZeros() == pair.A.nonZeros());
    CHECK((row.A / 1000.0 - pair.A).norm() < 1e-12 * pair.A.norm());
    CHECK((row.b / 1000.0 - pair.b).norm() < 1e-12 * pair.b.norm());
  }
  // A density jump: the left half three times heavier (the pore share next to pure water).
  for (std::size_t i = 0; i < n; ++i) rho[i] = L.x[i][0] < 5.5 * l0 ? 3000.0 : 1000.0;
  const auto pair = assemble(mps::PpeDensity::pair), row = assemble(mps::PpeDensity::row);
  const mps::PpeMatrix<double> At = pair.A.transpose();
  CHECK((pair.A - At).norm() < 1e-12 * pair.A.norm());
  int checked = 0;
  for (Eigen::Index r = 0; r < pair.A.outerSize(); ++r)
    for (mps::PpeMatrix<double>::InnerIterator it(pair.A, r); it; ++it) {
      if (it.col() == r) continue;
      const auto i = std::size_t(pair.particle[std::size_t(r)]), j = std::size_t(pair.particle[std::size_t(it.col())]);
      double rij = 0;
      v.for_each_neighbor(i, re, [&](std::size_t jj, const Vec<2, double>&, double d) { if (jj == j) rij = d; });
      REQUIRE(rij > 0);
      CHECK(it.value() == Approx(-lap.coefficient(k, rij) * 0.5 * (1.0 / rho[i] + 1.0 / rho[j])).epsilon(1e-12));
      ++checked;
    }
  CHECK(checked > 1000);
  // the row form puts the density on the right-hand side only: it is not symmetric in rho_i b_i terms, and its
  // rows of heavy particles ask three times the pressure curvature of the light ones for the same source
  CHECK(row.b.cwiseAbs().maxCoeff() > 2.0 * 1000.0 * pair.b.cwiseAbs().maxCoeff());
}

namespace {
/// The PPE row of eq. (10) applied to a vector, straight from the pairs (zero coefficients included):
/// y_r = (sum_{j not dummy} L_ij + c_i) x_r - sum_{j unknown} L_ij x_{row(j)}, the pair form's L_ij.
template <int D>
std::vector<double> ppe_times(const mps::PairView<D, double>& v, const kernel::Wendland<D, double>& k,
                              const mps::HigherOrderLaplacian<D, double>& lap, const mps::PpeSystem<double>& sys,
                              const std::vector<std::uint8_t>& surface, const std::vector<double>& rho,
                              const Eigen::VectorXd& x, double diag_shift) {
  std::vector<double> y(sys.particle.size());
  for (std::size_t r = 0; r < y.size(); ++r) {
    const auto i = std::size_t(sys.particle[r]);
    double s = diag_shift * x[Eigen::Index(r)];
    v.for_each_neighbor(i, k.radius(), [&](std::size_t j, const Vec<D, double>&, double rr) {
      if (v.kind_of(j) == mps::ParticleKind::Dummy) return;
      const double L = lap.coefficient(k, rr) * 0.5 * (1.0 / rho[i] + 1.0 / rho[j]);
      s += L * x[Eigen::Index(r)];
      if (sys.row_of[j] >= 0 && !surface[j]) s -= L * x[sys.row_of[j]];
    });
    y[r] = s;
  }
  return y;
}

template <int D>
void check_assembly_against_pairs(int n) {
  const double l0 = 0.01, re = 3.1 * l0;
  auto L = test::make_lattice<D, double>(n, l0, 0.15, re * 1.1);
  const std::size_t N = L.x.size();
  std::vector<std::uint8_t> surface(N, 0);
  std::vector<double> src(N), p(N, 0.0), rho(N);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t i = 0; i < N; ++i) {
    const double h = L.x[i][D - 1] / l0;
    surface[i] = h > n - 1.5 ? 1 : 0;
    if (h < 0.5) L.kind[i] = std::uint8_t(mps::ParticleKind::Dummy);
    else if (h < 1.5) L.kind[i] = std::uint8_t(mps::ParticleKind::Wall);
    rho[i] = 1000.0 * (1.0 + u(rng));
    src[i] = u(rng) - 0.5;
  }
  const kernel::Wendland<D, double> k(re);
  const mps::HigherOrderLaplacian<D, double> lap(kernel::lattice_reference(k, l0));
  const auto v = L.view();
  const double dt = 1e-3, inv_k = 1.0 / 2.2e9;
  const int threads_before = parallel::max_threads();
  auto assemble = [&](int threads) {
    parallel::set_threads(threads);
    mps::PpeSystem<double> sys;
    mps::assemble_ppe(k, lap, v, std::span<const std::uint8_t>(surface), std::span<const double>(src),
                      std::span<const double>(rho), std::span<const double>(p), dt, inv_k, sys);
    return sys;
  };
  const auto one = assemble(1);
  // every coupling of the pairs is in the matrix, and nothing else: A x equals the pair sum
  Eigen::VectorXd x(one.A.rows());
  for (Eigen::Index r = 0; r < x.size(); ++r) x[r] = u(rng) - 0.5;
  const Eigen::VectorXd Ax = one.A * x;
  const auto ref = ppe_times(v, k, lap, one, surface, rho, x, inv_k / (dt * dt));
  double worst = 0, scale = 0;
  for (Eigen::Index r = 0; r < x.size(); ++r) {
    worst = std::max(worst, std::abs(Ax[r] - ref[std::size_t(r)]));
    scale = std::max(scale, std::abs(ref[std::size_t(r)]));
  }
  CHECK(worst <= 1e-12 * scale);
  // no stored zeros (HL's clipped lobe, r < re/2 with Wendland in 3D, re * 0.4 in 2D), and they were there
  long zeros = 0, clipped = 0;
  for (Eigen::Index e = 0; e < one.A.nonZeros(); ++e) zeros += one.A.valuePtr()[e] == 0.0 ? 1 : 0;
  for (std::size_t r = 0; r < one.particle.size(); ++r)
    v.for_each_neighbor(std::size_t(one.particle[r]), re, [&](std::size_t j, const Vec<D, double>&, double rr) {
      clipped += one.row_of[j] >= 0 && !surface[j] && lap.coefficient(k, rr) == 0.0 ? 1 : 0;
    });
  INFO(D << "D: " << one.A.nonZeros() << " entries; " << clipped << " pairs with a zero coefficient left out");
  CHECK(zeros == 0);
  CHECK(clipped > one.A.nonZeros() / 20);
  // each thread stages its own rows: the same arrays on 1, 2 and 3 threads
  for (int threads : {2, 3}) {
    const auto many = assemble(threads);
    REQUIRE(many.A.nonZeros() == one.A.nonZeros());
    const auto rows = std::size_t(one.A.rows()), nnz = std::size_t(one.A.nonZeros());
    CHECK(std::equal(one.A.outerIndexPtr(), one.A.outerIndexPtr() + rows + 1, many.A.outerIndexPtr()));
    CHECK(std::equal(one.A.innerIndexPtr(), one.A.innerIndexPtr() + nnz, many.A.innerIndexPtr()));
    CHECK(std::equal(one.A.valuePtr(), one.A.valuePtr() + nnz, many.A.valuePtr()));
    CHECK(many.b == one.b);
  }
  parallel::set_threads(threads_before);
}
}  // namespace

TEST_CASE("PPE assembly: every pair's coupling, zero coefficients left out, the same on any thread count",
          "[mps][ppe]") {
  SECTION("2D") { check_assembly_against_pairs<2>(24); }
  SECTION("3D") { check_assembly_against_pairs<3>(10); }
}
