#pragma once
// The named fluid variants the examples, tests and benchmarks compare, side by side.
//   standard   : Koshizuka & Oka (1996) MPS: KO kernel, standard Laplacian and source, standard gradient
//   standard-cm: the same with the collision model of Koshizuka et al. (1998) / Lee et al. (2011)
//   hl-hs-ecs  : Wendland, HL + HS + ECS, standard gradient, no DS
//   hl-hs-ecs-ds: the same with DS (the most stable composition at the free surface so far)
//   enhanced   : Wendland + HL + HS + ECS + GC + DS, the paper's liquid solver, with GC in its stabilised form
//                (p^_i, inner particles only; gradient.hpp, docs/theory/mps.md)
//   PlainGcFluid: the same with GC exactly as printed (p_j - p_i everywhere); unstable at the free surface,
//                kept for comparison (tests/mps/fluid.test.cpp)
#include "demps/kernel/koshizuka_oka.hpp"
#include "demps/kernel/wendland.hpp"
#include "demps/mps/fluid.hpp"
#include "demps/mps/ppe_solvers/conjugate_gradient.hpp"
#include "demps/mps/ppe_solvers/fused_conjugate_gradient.hpp"

namespace demps::mps {

/// CG + Jacobi in one parallel region per solve (fused_conjugate_gradient.hpp): on the 2D anchor dam break it
/// lets the standard variant gain from a second thread (Eigen's CG does not), and on the 120k-unknown anchor
/// system it is as fast as Eigen's on one thread and 23 % (re = 2.1 l0) / 9 % (3.1 l0) faster on two
/// (docs/results/ppe.md, "The fused CG").
template <Scalar T>
using DefaultPpeSolver = FusedConjugateGradient<T>;

template <int D, Scalar T, class Solver = DefaultPpeSolver<T>>
using StandardFluid = Fluid<D, T, kernel::KoshizukaOka, StandardLaplacian, StandardSource, NoErrorCompensation,
                            StandardGradient, NoStabilization, Solver>;

template <int D, Scalar T, class Solver = DefaultPpeSolver<T>>
using StandardCmFluid = Fluid<D, T, kernel::KoshizukaOka, StandardLaplacian, StandardSource, NoErrorCompensation,
                              StandardGradient, CollisionModel, Solver>;

template <int D, Scalar T, class Solver = DefaultPpeSolver<T>>
using HlHsEcsFluid = Fluid<D, T, kernel::Wendland, HigherOrderLaplacian, HigherOrderSource, ErrorCompensation,
                           StandardGradient, NoStabilization, Solver>;

template <int D, Scalar T, class Solver = DefaultPpeSolver<T>>
using HlHsEcsDsFluid = Fluid<D, T, kernel::Wendland, HigherOrderLaplacian, HigherOrderSource, ErrorCompensation,
                             StandardGradient, DynamicStabilization, Solver>;

template <int D, Scalar T, class Solver = DefaultPpeSolver<T>>
using EnhancedFluid = Fluid<D, T, kernel::Wendland, HigherOrderLaplacian, HigherOrderSource, ErrorCompensation,
                            StabilizedCorrectedGradient, DynamicStabilization, Solver>;

template <int D, Scalar T, class Solver = DefaultPpeSolver<T>>
using PlainGcFluid = Fluid<D, T, kernel::Wendland, HigherOrderLaplacian, HigherOrderSource, ErrorCompensation,
                           CorrectedGradient, DynamicStabilization, Solver>;

/// Kernel radius each variant is run with by default (re / l0).
template <class F>
inline constexpr double default_re_over_l0 = std::is_same_v<typename F::Kernel, kernel::KoshizukaOka<F::dim, typename F::scalar>> ? 2.1 : 3.1;

}  // namespace demps::mps
