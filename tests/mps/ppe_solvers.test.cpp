// Every PPE solver policy on small MPS Laplacians (2D and 3D, float and double): reaches the tolerance on the
// true residual, returns at once from an exact warm start, reports a solve cut short as not converged with
// its numbers, and gives the same answer for 1 and 2 threads (within round-off) and bit-identical answers
// run to run for a fixed count. The systems come from the benchmark's helper, so tests and benchmark agree.
#include "../../benchmarks/ppe_matrix.hpp"

#include <demps/kernel/koshizuka_oka.hpp>
#include <demps/kernel/lattice_reference.hpp>
#include <demps/kernel/wendland.hpp>
#include <demps/mps/ppe_solvers/amg_conjugate_gradient.hpp>
#include <demps/mps/ppe_solvers/bicgstab.hpp>
#include <demps/mps/ppe_solvers/conjugate_gradient.hpp>
#include <demps/mps/ppe_solvers/fused_conjugate_gradient.hpp>

#include <Eigen/SparseCholesky>
#include <catch2/catch.hpp>

using namespace demps;
using namespace demps::mps;

namespace {

using ppe_test::mps_system;

// The residual recomputed here with Eigen's own product in double, independent of the solvers' kernels.
template <Scalar T>
double true_residual(const PpeMatrix<T>& A, const PpeVector<T>& b, const PpeVector<T>& x) {
  const Eigen::SparseMatrix<double, Eigen::RowMajor, Index> Ad = A.template cast<double>();
  const Eigen::VectorXd bd = b.template cast<double>(), xd = x.template cast<double>();
  return (bd - Ad * xd).norm() / bd.norm();
}

template <Scalar T>
T tolerance_for() {
  // In float the true residual of these systems bottoms out near 1e-5 (the rounding of x times |A| |x| / |b|).
  return std::is_same_v<T, float> ? T(1e-4) : T(1e-8);
}

}  // namespace

#define DEMPS_PPE_POLICIES                                                                                     \
  (ConjugateGradient<double, JacobiPreconditioner>), (ConjugateGradient<float, JacobiPreconditioner>),        \
      (ConjugateGradient<double, IncompleteCholesky>), (ConjugateGradient<float, IncompleteCholesky>),         \
      (BiCGSTAB<double>), (BiCGSTAB<float>), (AmgConjugateGradient<double>), (AmgConjugateGradient<double, double>), \
      (AmgConjugateGradient<float>), (FusedConjugateGradient<double>), (FusedConjugateGradient<float>)

TEMPLATE_TEST_CASE("PPE solver reaches the tolerance on the true residual (2D and 3D, KO and Wendland)", "[ppe]",
                   DEMPS_PPE_POLICIES) {
  using T = typename TestType::scalar;
  STATIC_REQUIRE(PpeSolver<TestType>);
  const T tol = tolerance_for<T>();
  SECTION("2D, Koshizuka-Oka, re = 3.1 l0") {
    const auto A = mps_system<T, 2, kernel::KoshizukaOka>({40, 30}, 3.1, 0.15, 7);
    const auto b = ppe_test::noisy_source<T>(static_cast<Index>(A.rows()), 11);
    PpeVector<T> x = PpeVector<T>::Zero(A.rows());
    TestType s;
    s.compute(A);
    const auto st = s.solve(b, x, {tol, 2000});
    CHECK(st.converged);
    CHECK(st.iterations > 1);
    CHECK(st.residual <= tol);
    CHECK(true_residual(A, b, x) <= 1.01 * tol);
    CHECK(std::abs(true_residual(A, b, x) - st.residual) <= 1e-3 * tol + 1e-6 * st.residual);
    CHECK(st.spmv_equivalents >= st.iterations);
  }
  SECTION("3D, Wendland, re = 2.1 l0") {
    const auto A = mps_system<T, 3, kernel::Wendland>({12, 11, 10}, 2.1, 0.1, 3);
    const auto b = ppe_test::noisy_source<T>(static_cast<Index>(A.rows()), 5);
    PpeVector<T> x = PpeVector<T>::Zero(A.rows());
    TestType s;
    s.compute(A);
    const auto st = s.solve(b, x, {tol, 2000});
    CHECK(st.converged);
    CHECK(true_residual(A, b, x) <= 1.01 * tol);
  }
}

TEMPLATE_TEST_CASE("PPE solver returns at once from an exact warm start", "[ppe]", DEMPS_PPE_POLICIES) {
  using T = typename TestType::scalar;
  const auto A = mps_system<T, 3, kernel::KoshizukaOka>({10, 10, 10}, 2.1, 0.1, 1);
  const auto b = ppe_test::noisy_source<T>(static_cast<Index>(A.rows()), 2);
  // The exact solution from a direct factorisation, in double, rounded to T.
  Eigen::SparseMatrix<double> Ad = A.template cast<double>();
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(Ad);
  REQUIRE(ldlt.info() == Eigen::Success);
  PpeVector<T> x = ldlt.solve(b.template cast<double>().eval()).template cast<T>();
  const double exact_residual = true_residual(A, b, x);
  TestType s;
  s.compute(A);
  const auto st = s.solve(b, x, {tolerance_for<T>(), 100});
  CHECK(st.converged);
  CHECK(st.iterations <= 1);
  CHECK(true_residual(A, b, x) <= std::max(1.01 * tolerance_for<T>(), 2 * exact_residual));
}

TEMPLATE_TEST_CASE("PPE solver cut short reports converged = false with its numbers", "[ppe]", DEMPS_PPE_POLICIES) {
  using T = typename TestType::scalar;
  const auto A = mps_system<T, 3, kernel::KoshizukaOka>({14, 14, 14}, 2.1, 0.2, 9);
  const auto b = ppe_test::noisy_source<T>(static_cast<Index>(A.rows()), 4);
  PpeVector<T> x = PpeVector<T>::Zero(A.rows());
  TestType s;
  s.compute(A);
  const auto st = s.solve(b, x, {tolerance_for<T>(), 2});
  CHECK_FALSE(st.converged);
  CHECK(st.iterations == 2);
  CHECK(st.residual > tolerance_for<T>());
  CHECK(std::isfinite(st.residual));
  CHECK(true_residual(A, b, x) == Approx(st.residual).epsilon(1e-3));
  CHECK(x.norm() > T(0));  // the two iterations did run
}

TEMPLATE_TEST_CASE("PPE solver: same answer for 1 and 2 threads, bit-identical run to run", "[ppe][threads]",
                   DEMPS_PPE_POLICIES) {
  using T = typename TestType::scalar;
  // Large enough (> kernels::serial_below rows) that the parallel paths run.
  const auto A = mps_system<T, 3, kernel::Wendland>({17, 17, 16}, 2.1, 0.1, 21);
  REQUIRE(A.rows() > kernels::serial_below);
  const auto b = ppe_test::noisy_source<T>(static_cast<Index>(A.rows()), 8);
  const int saved = parallel::max_threads();
  auto run = [&](int threads) {
    parallel::set_threads(threads);
    Eigen::setNbThreads(threads);
    PpeVector<T> x = PpeVector<T>::Zero(A.rows());
    TestType s;
    s.compute(A);
    const auto st = s.solve(b, x, {tolerance_for<T>(), 2000});
    CHECK(st.converged);
    return x;
  };
  const PpeVector<T> x1 = run(1), x2 = run(2), x2again = run(2);
  parallel::set_threads(saved);
  Eigen::setNbThreads(saved);
  CHECK((x2 - x2again).norm() == T(0));
  const double scale = x1.template cast<double>().norm();
  CHECK((x1 - x2).template cast<double>().norm() <= 10 * tolerance_for<T>() * scale);
}

TEMPLATE_TEST_CASE("PPE solver: zero source gives zero pressure; bad input is refused by name", "[ppe][errors]",
                   DEMPS_PPE_POLICIES) {
  using T = typename TestType::scalar;
  const auto A = mps_system<T, 2, kernel::Wendland>({8, 8}, 3.1, 0.1, 1);
  TestType s;
  PpeVector<T> x = PpeVector<T>::Ones(A.rows());
  const PpeVector<T> zero = PpeVector<T>::Zero(A.rows());
  CHECK_THROWS_WITH(s.solve(zero, x, {}), Catch::Contains("compute(A)"));
  s.compute(A);
  const auto st = s.solve(zero, x, {});
  CHECK(st.converged);
  CHECK(x.norm() == T(0));
  CHECK_THROWS_WITH(s.solve(zero, x, {T(0), 10}), Catch::Contains("tolerance"));
  CHECK_THROWS_WITH(s.solve(zero, x, {T(1e-6), -1}), Catch::Contains("max_iterations"));
  const PpeVector<T> short_b = PpeVector<T>::Ones(A.rows() - 1);
  CHECK_THROWS_AS(s.solve(short_b, x, {}), InvalidParameter);
  // A warm start of the wrong size is replaced by zeros, not read out of bounds.
  PpeVector<T> wrong = PpeVector<T>::Ones(3);
  const PpeVector<T> ones = PpeVector<T>::Ones(A.rows());
  CHECK(s.solve(ones, wrong, {tolerance_for<T>(), 1000}).converged);
  CHECK(wrong.size() == A.rows());
}

TEST_CASE("Eigen-based PPE solvers run small systems on one Eigen thread and restore the setting",
          "[ppe][threads]") {
#if defined(_OPENMP)
  const auto A = mps_system<double, 2, kernel::Wendland>({40, 40}, 3.1, 0.1, 5);  // ~2e4 nonzeros: serial
  REQUIRE(A.nonZeros() < detail::serial_below_nonzeros);
  const auto b = ppe_test::noisy_source<double>(static_cast<Index>(A.rows()), 3);
  const int saved = parallel::max_threads();
  parallel::set_threads(2);
  for (int eigen_threads : {0, 3}) {  // 0: Eigen follows OpenMP (2); 3: a number the caller chose
    Eigen::setNbThreads(eigen_threads);
    const int before = Eigen::nbThreads();
    ConjugateGradient<double, JacobiPreconditioner> s;
    s.compute(A);
    PpeVector<double> x = PpeVector<double>::Zero(A.rows());
    CHECK(s.solve(b, x, {1e-8, 2000}).converged);
    CHECK(Eigen::nbThreads() == before);
    parallel::set_threads(1);  // "follow OpenMP" must still follow it after the solve
    CHECK(Eigen::nbThreads() == (eigen_threads == 0 ? 1 : 3));
    parallel::set_threads(2);
  }
  Eigen::setNbThreads(0);
  parallel::set_threads(saved);
#else
  SUCCEED("no OpenMP: Eigen runs on one thread anyway");
#endif
}

TEST_CASE("fused CG: the iterations of Eigen's CG+Jacobi, and a second thread on a 2D-sized system", "[ppe][threads]") {
  // A system of the anchor dam break's size (2D, ~2300 rows): below kernels::serial_below, where the other
  // policies run serially, but above FusedConjugateGradient::parallel_from_rows.
  const auto A = mps_system<double, 2, kernel::KoshizukaOka>({48, 48}, 2.1, 0.1, 5);
  REQUIRE(A.rows() >= FusedConjugateGradient<double>::parallel_from_rows);
  REQUIRE(A.rows() < kernels::serial_below);
  const auto b = ppe_test::noisy_source<double>(static_cast<Index>(A.rows()), 3);
  const int saved = parallel::max_threads();
  auto run = [&](auto solver, int threads, int& iterations) {
    parallel::set_threads(threads);
    PpeVector<double> x = PpeVector<double>::Zero(A.rows());
    solver.compute(A);
    const auto st = solver.solve(b, x, {1e-8, 2000});
    CHECK(st.converged);
    iterations = st.iterations;
    return x;
  };
  int it_eigen = 0, it1 = 0, it2 = 0, it2b = 0;
  const PpeVector<double> xe = run(ConjugateGradient<double, JacobiPreconditioner>{}, 1, it_eigen);
  const PpeVector<double> x1 = run(FusedConjugateGradient<double>{}, 1, it1);
  const PpeVector<double> x2 = run(FusedConjugateGradient<double>{}, 2, it2);
  const PpeVector<double> x2b = run(FusedConjugateGradient<double>{}, 2, it2b);
  parallel::set_threads(saved);
  // The same algorithm as Eigen's (preconditioned CG, Jacobi): the same count up to round-off.
  CHECK(std::abs(it1 - it_eigen) <= 2);
  CHECK(it2 == it2b);
  CHECK((x2 - x2b).norm() == 0.0);  // bit-identical for a fixed thread count
  CHECK((x1 - xe).norm() <= 1e-7 * xe.norm());
  CHECK((x1 - x2).norm() <= 1e-7 * x1.norm());
}
