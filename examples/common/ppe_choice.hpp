#pragma once
// The examples' --ppe choice, shared by the MPS examples (mps_case.hpp) and the coupled ones
// (coupled_case.hpp, sheetflow): `amg` is the enhanced fluid with the AMG-preconditioned CG, whose setup is
// kept across steps (docs/results/ppe.md, "The AMG inside the fluid"). And --ppe-tolerance, the relative
// residual every solver stops at (mps::PpeSolveParams; its cost and its effect: docs/results/ppe.md,
// "Session 21: the PPE tolerance").
#include <demps/core/errors.hpp>
#include <demps/io/cli.hpp>
#include <demps/io/summary.hpp>
#include <demps/mps/ppe_solvers/amg_conjugate_gradient.hpp>
#include <demps/mps/variants.hpp>

#include <fmt/format.h>

#include <string>

namespace demps::examples {

template <int D>
using AmgEnhancedFluid = mps::EnhancedFluid<D, double, mps::AmgConjugateGradient<double>>;

/// --ppe amg exists for the enhanced variant only; refused by name (call before any output).
inline void check_ppe_choice(const std::string& ppe, const std::string& variant) {
  if (ppe == "amg" && variant != "enhanced")
    throw InvalidParameter("--ppe", ppe, fmt::format("cg-jacobi with --variant {} (amg: enhanced only)", variant));
}

/// --ppe-tolerance into `tolerance` (|b - A x| <= tolerance |b|), in the range mps::validate accepts.
inline void add_ppe_tolerance_flag(io::CommandLine& cli, double& tolerance) {
  cli.add("--ppe-tolerance", tolerance, "PPE stop: relative residual |b - A x| / |b| (mps::PpeSolveParams)")
      .greater_than(0.0)
      .less_than(1.0);
}

/// ppe_setup_rebuilds (full setups over the run) for a PPE solver that keeps a setup; nothing otherwise.
template <class Fluid>
void add_ppe_setup_metric(io::RunSummary& s, const Fluid& fluid) {
  if constexpr (requires { fluid.ppe_solver().rebuilds(); })
    s.metric("ppe_setup_rebuilds", double(fluid.ppe_solver().rebuilds()));
}

}  // namespace demps::examples
