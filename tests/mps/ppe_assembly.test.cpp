// The PPE's row layouts (ppe_assembly.hpp): PpeRows::stable (a row per pressure particle, surface rows the
// identity) solves to the pressures of PpeRows::unknowns, and is what lets the AMG solver keep its hierarchy
// in a fluid whose free surface changes. PpeDensity::pair is the row form over rho for one density and
// symmetric with the pair coefficients across a density jump.
#include "lattice_fixture.hpp"
#include "tank_fixture.hpp"

#include <catch2/catch.hpp>
#include <demps/mps/ppe_solvers/amg_conjugate_gradient.hpp>

#include <cmath>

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
  CHECK(kept >= steps / 2);  // rebuilt every 10th step (AmgParams::rebuild_every) or after a sort, not every step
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
