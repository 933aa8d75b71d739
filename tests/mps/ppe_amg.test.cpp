// The smoothed-aggregation preconditioner behind AmgConjugateGradient: the hierarchy coarsens and stays cheap,
// the V-cycle is a symmetric positive definite operator (what CG needs), it cuts the iteration count of
// CG+Jacobi several-fold, its reuse modes across steps keep converging and rebuild on schedule, and bad
// parameters are refused by name.
#include "../../benchmarks/ppe_matrix.hpp"

#include <demps/kernel/koshizuka_oka.hpp>
#include <demps/kernel/wendland.hpp>
#include <demps/mps/ppe_solvers/amg_conjugate_gradient.hpp>
#include <demps/mps/ppe_solvers/conjugate_gradient.hpp>

#include <catch2/catch.hpp>

using namespace demps;
using namespace demps::mps;
using ppe_test::mps_system;

TEST_CASE("AMG hierarchy coarsens to a small dense level with low operator complexity", "[ppe][amg]") {
  const auto A = mps_system<double, 3, kernel::KoshizukaOka>({20, 20, 19}, 2.1, 0.1, 5);
  AmgParams p;
  p.max_coarse = 100;
  AmgConjugateGradient<double> s(p);
  s.compute(A);
  const auto& levels = s.hierarchy().levels();
  REQUIRE(levels.size() >= 3);
  for (std::size_t l = 0; l + 1 < levels.size(); ++l) {
    CHECK(levels[l + 1].A.rows() * 4 <= levels[l].A.rows());  // aggregates of >= 4 unknowns
    CHECK(levels[l].P.rows() == levels[l].A.rows());
    CHECK(levels[l].P.cols() == levels[l + 1].A.rows());
    // Galerkin operators of a symmetric A are symmetric.
    const Eigen::SparseMatrix<float, Eigen::RowMajor, Index> At = levels[l + 1].A.transpose();
    CHECK((At - levels[l + 1].A).norm() <= 1e-5f * levels[l + 1].A.norm());
  }
  CHECK(levels.back().A.rows() <= 100);
  CHECK(s.hierarchy().operator_complexity() < 1.5);
  CHECK(s.hierarchy().cycle_spmv_equivalents() < 3.5);
}

TEST_CASE("AMG V-cycle is symmetric and positive definite", "[ppe][amg]") {
  const auto A = mps_system<double, 3, kernel::Wendland>({14, 14, 13}, 3.1, 0.15, 2);
  AmgParams p;
  p.max_coarse = 50;
  amg::Hierarchy<double> H(p);  // double levels: symmetry to round-off, not float
  H.set_fine(A);
  H.build();
  REQUIRE(H.levels().size() >= 2);
  const Index n = static_cast<Index>(A.rows());
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Eigen::VectorXd u = ppe_test::noisy_source<double>(n, seed).array() - 1.0;
    const Eigen::VectorXd v = ppe_test::noisy_source<double>(n, seed + 10).array() - 1.0;
    Eigen::VectorXd Mu(n), Mv(n);
    H.apply(u, Mu);
    H.apply(v, Mv);
    CHECK(std::abs(u.dot(Mv) - v.dot(Mu)) <= 1e-10 * u.norm() * Mv.norm());
    CHECK(u.dot(Mu) > 0);
  }
}

TEST_CASE("AMG preconditioning cuts CG+Jacobi iterations several-fold", "[ppe][amg]") {
  const auto A = mps_system<double, 3, kernel::KoshizukaOka>({22, 22, 21}, 2.1, 0.1, 8);
  const auto b = ppe_test::noisy_source<double>(static_cast<Index>(A.rows()), 3);
  PpeVector<double> x1 = PpeVector<double>::Zero(A.rows()), x2 = x1;
  ConjugateGradient<double, JacobiPreconditioner> cg;
  AmgConjugateGradient<double> amg;
  cg.compute(A);
  amg.compute(A);
  const auto s1 = cg.solve(b, x1, {1e-8, 2000});
  const auto s2 = amg.solve(b, x2, {1e-8, 2000});
  REQUIRE(s1.converged);
  REQUIRE(s2.converged);
  CHECK(s2.iterations * 4 <= s1.iterations);
  CHECK(s2.spmv_equivalents < s1.spmv_equivalents);
  CHECK((x1 - x2).norm() <= 1e-6 * x1.norm());
}

TEST_CASE("AMG with a system below max_coarse is a direct solve", "[ppe][amg]") {
  const auto A = mps_system<double, 2, kernel::Wendland>({12, 12}, 3.1, 0.1, 4);
  REQUIRE(A.rows() <= AmgParams{}.max_coarse);
  const auto b = ppe_test::noisy_source<double>(static_cast<Index>(A.rows()), 6);
  AmgConjugateGradient<double, double> s;
  s.compute(A);
  PpeVector<double> x = PpeVector<double>::Zero(A.rows());
  const auto st = s.solve(b, x, {1e-10, 10});
  CHECK(st.converged);
  CHECK(st.iterations == 1);
  CHECK(s.hierarchy().levels().size() == 1);
}

TEST_CASE("AMG reuse across steps: rebuild on schedule, keep converging with refreshed or kept levels",
          "[ppe][amg][reuse]") {
  for (AmgRefresh mode : {AmgRefresh::galerkin, AmgRefresh::fine_only}) {
    AmgParams p;
    p.rebuild_every = 3;
    p.refresh = mode;
    p.rebuild_growth = 100;  // only the schedule rebuilds here
    AmgConjugateGradient<double> s(p);
    auto lattice = ppe_test::jittered_lattice<3>({16, 16, 15}, 0.1, 31);
    const kernel::KoshizukaOka<3, double> k(2.1);
    const auto ref = kernel::lattice_reference(k, 1.0);
    PpeVector<double> x;
    std::vector<bool> rebuilt;
    int first_iterations = 0;
    for (int step = 0; step < 6; ++step) {
      ppe_test::drift<3>(lattice, 0.03, 100 + static_cast<std::uint64_t>(step));
      const auto A = ppe_test::negated_laplacian<double>(lattice, k, 6.0 / (ref.lambda * ref.n0));
      const auto b = ppe_test::noisy_source<double>(static_cast<Index>(A.rows()), 50 + static_cast<std::uint64_t>(step));
      const bool due = s.setup_due();  // what the fluid asks before it re-sorts (FluidParams::sort_every)
      s.compute(A);
      rebuilt.push_back(s.rebuilt());
      CHECK(due == s.rebuilt());
      x.setZero(A.rows());
      const auto st = s.solve(b, x, {1e-8, 200});
      CHECK(st.converged);
      CHECK(kernels::relative_residual(A, b, x) <= 1e-8);
      if (step == 0) first_iterations = st.iterations;
      // A kept hierarchy is a slightly stale preconditioner: allow a few more iterations, not a collapse.
      CHECK(st.iterations <= first_iterations + 5);
    }
    CHECK(rebuilt == std::vector<bool>{true, false, false, true, false, false});
    // A different number of unknowns forces a rebuild even inside the reuse window.
    const auto B = mps_system<double, 3, kernel::KoshizukaOka>({10, 10, 10}, 2.1, 0.1, 1);
    s.compute(B);
    CHECK(s.rebuilt());
    s.compute(B);
    CHECK_FALSE(s.rebuilt());
    CHECK_FALSE(s.setup_due());
    s.invalidate();
    CHECK(s.setup_due());
    s.compute(B);
    CHECK(s.rebuilt());
    CHECK_FALSE(s.setup_due());
  }
}

TEST_CASE("AMG rebuilds after a kept hierarchy needed many more iterations (reordered unknowns)",
          "[ppe][amg][reuse]") {
  const auto A = mps_system<double, 3, kernel::KoshizukaOka>({16, 16, 15}, 2.1, 0.1, 3);
  const Index n = static_cast<Index>(A.rows());
  // The same matrix with its unknowns in reversed order: the kept aggregates no longer match the rows.
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, Index> reverse(n);
  for (Index i = 0; i < n; ++i) reverse.indices()[i] = n - 1 - i;
  const PpeMatrix<double> Ar = (reverse * A * reverse.transpose()).eval();
  const auto b = ppe_test::noisy_source<double>(n, 9);
  AmgParams p;
  p.rebuild_every = 100;
  AmgConjugateGradient<double> s(p);
  PpeVector<double> x;
  s.compute(A);
  x.setZero(n);
  const int fresh = s.solve(b, x, {1e-8, 500}).iterations;
  s.compute(Ar);
  CHECK_FALSE(s.rebuilt());
  x.setZero(n);
  const auto stale = s.solve(b, x, {1e-8, 500});
  CHECK(stale.converged);  // a mismatched hierarchy is still an SPD preconditioner: slower, never wrong
  CHECK(stale.iterations > 1.5 * fresh + 2);
  CHECK(s.setup_due());  // the guard's rebuild is announced before the next compute
  s.compute(Ar);
  CHECK(s.rebuilt());
  x.setZero(n);
  CHECK(s.solve(b, x, {1e-8, 500}).iterations <= fresh + 2);
}

TEST_CASE("AMG parameters are validated with their names", "[ppe][amg][errors]") {
  auto with = [](auto edit) {
    AmgParams p;
    edit(p);
    return p;
  };
  CHECK_THROWS_WITH(AmgConjugateGradient<double>(with([](AmgParams& p) { p.strength = 1.0; })),
                    Catch::Contains("AmgParams::strength"));
  CHECK_THROWS_WITH(AmgConjugateGradient<double>(with([](AmgParams& p) { p.prolongator_omega = 2.0; })),
                    Catch::Contains("AmgParams::prolongator_omega"));
  CHECK_THROWS_WITH(AmgConjugateGradient<double>(with([](AmgParams& p) { p.post_sweeps = 2; })),
                    Catch::Contains("symmetric"));
  CHECK_THROWS_WITH(AmgConjugateGradient<double>(with([](AmgParams& p) { p.rebuild_every = 0; })),
                    Catch::Contains("AmgParams::rebuild_every"));
  CHECK_THROWS_WITH(AmgConjugateGradient<double>(with([](AmgParams& p) { p.max_levels = 1; })),
                    Catch::Contains("AmgParams::max_levels"));
  CHECK_THROWS_WITH(AmgConjugateGradient<double>(with([](AmgParams& p) { p.rebuild_growth = 0.5; })),
                    Catch::Contains("AmgParams::rebuild_growth"));
  CHECK_NOTHROW(AmgConjugateGradient<double>(AmgParams{}));
}
