// PpeSolver and EigenPreconditioner: every PPE policy in both precisions passes; look-alikes do not, and a
// solver instantiated with a wrong preconditioner tag is rejected by its constraint.
#include <demps/mps/ppe_solvers/amg_conjugate_gradient.hpp>
#include <demps/mps/ppe_solvers/bicgstab.hpp>
#include <demps/mps/ppe_solvers/conjugate_gradient.hpp>
#include <demps/mps/ppe_solvers/fused_conjugate_gradient.hpp>

namespace {
using namespace demps::mps;

static_assert(PpeSolver<ConjugateGradient<double, JacobiPreconditioner>>);
static_assert(PpeSolver<FusedConjugateGradient<double>>);
static_assert(PpeSolver<FusedConjugateGradient<float>>);
static_assert(PpeSolver<ConjugateGradient<float, JacobiPreconditioner>>);
static_assert(PpeSolver<ConjugateGradient<double, IncompleteCholesky>>);
static_assert(PpeSolver<ConjugateGradient<float, IncompleteCholesky>>);
static_assert(PpeSolver<BiCGSTAB<double>> && PpeSolver<BiCGSTAB<float>>);
static_assert(PpeSolver<AmgConjugateGradient<double>> && PpeSolver<AmgConjugateGradient<float>>);
static_assert(PpeSolver<AmgConjugateGradient<double, double>>);
static_assert(std::is_same_v<AmgConjugateGradient<double>::hierarchy_scalar, float>);
static_assert(EigenPreconditioner<JacobiPreconditioner> && EigenPreconditioner<IncompleteCholesky>);

// Look-alikes: each misses one requirement.
struct NoName {
  using scalar = double;
  void compute(const PpeMatrix<double>&) {}
  PpeStats<double> solve(const PpeVector<double>&, PpeVector<double>&, PpeSolveParams<double>) { return {}; }
};
struct WrongStats {
  using scalar = double;
  [[maybe_unused]] static constexpr std::string_view name = "wrong";
  void compute(const PpeMatrix<double>&) {}
  PpeStats<float> solve(const PpeVector<double>&, PpeVector<double>&, PpeSolveParams<double>) { return {}; }
};
struct NoCompute {
  using scalar = double;
  [[maybe_unused]] static constexpr std::string_view name = "no compute";
  PpeStats<double> solve(const PpeVector<double>&, PpeVector<double>&, PpeSolveParams<double>) { return {}; }
};
struct IntegerScalar {
  using scalar = int;
  [[maybe_unused]] static constexpr std::string_view name = "int";
  void compute(const Eigen::SparseMatrix<int, Eigen::RowMajor, demps::Index>&) {}
};
struct ConstSolution {  // cannot write the solution back
  using scalar = double;
  [[maybe_unused]] static constexpr std::string_view name = "const x";
  void compute(const PpeMatrix<double>&) {}
  PpeStats<double> solve(const PpeVector<double>&, PpeVector<double>&&, PpeSolveParams<double>) { return {}; }
};
static_assert(!PpeSolver<NoName>);
static_assert(!PpeSolver<WrongStats>);
static_assert(!PpeSolver<NoCompute>);
static_assert(!PpeSolver<IntegerScalar>);
static_assert(!PpeSolver<ConstSolution>);
static_assert(!PpeSolver<double>);

struct NotAPreconditioner {
  [[maybe_unused]] static constexpr std::string_view name = "none";
};
static_assert(!EigenPreconditioner<NotAPreconditioner> && !EigenPreconditioner<int>);
template <class P>
concept CgAccepts = requires { typename ConjugateGradient<double, P>; };
static_assert(CgAccepts<JacobiPreconditioner> && !CgAccepts<NotAPreconditioner>);
static_assert(ConjugateGradient<double, IncompleteCholesky>::name == "CG+IC");
static_assert(BiCGSTAB<float>::name == "BiCGSTAB+Jacobi");
static_assert(AmgConjugateGradient<double>::name == "CG+SA-AMG");
template <class T>
concept AmgAccepts = requires { typename AmgConjugateGradient<T>; };
static_assert(AmgAccepts<double> && !AmgAccepts<int>);
}  // namespace
