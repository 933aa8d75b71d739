#pragma once
// The examples' --ppe choice, shared by the MPS examples (mps_case.hpp) and the coupled ones
// (coupled_case.hpp, sheetflow): `amg` is the enhanced fluid with the AMG-preconditioned CG, whose setup is
// kept across steps (docs/results/ppe.md, "The AMG inside the fluid").
#include <demps/core/errors.hpp>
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

/// ppe_setup_rebuilds (full setups over the run) for a PPE solver that keeps a setup; nothing otherwise.
template <class Fluid>
void add_ppe_setup_metric(io::RunSummary& s, const Fluid& fluid) {
  if constexpr (requires { fluid.ppe_solver().rebuilds(); })
    s.metric("ppe_setup_rebuilds", double(fluid.ppe_solver().rebuilds()));
}

}  // namespace demps::examples
