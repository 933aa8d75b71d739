#pragma once
// Runtime parameters of the MPS fluid, validated once before the first step.
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"
#include "demps/mps/free_surface.hpp"
#include "demps/mps/ppe_assembly.hpp"
#include "demps/mps/ppe_solver_concept.hpp"

#include <array>
#include <cmath>
#include <string>
#include <string_view>

namespace demps::mps {

enum class PpeFailure { warn, stop };

/// The velocity wall and dummy particles carry into the viscous Laplacian (all walls are at rest).
///   zero: their own, u = 0 (classical MPS; the paper does not say). A fluid row next to a wall then sees
///     zero velocity behind the face instead of the flow's continuation through it: the no-slip plane lies
///     ~0.8 l0 inside the wall; a film of 10 rows flows 20 % too fast, a duct 8 l0 wide 63 %
///     (docs/results/mps.md, "Film flow").
///   extrapolated (the default since session 16): 2 u_wall - u~ with u~ the kernel-weighted mean velocity of
///     the fluid around the fixed particle (Adami, Hu & Adams 2012, J. Comput. Phys. 231, eq. 22, with
///     u_wall = 0): the fluid's profile is continued antisymmetrically through the wall, which puts the
///     no-slip plane near the face (film 0.1 %, duct 11 %). One more pass over the fluid rows per step
///     (parallel; +2.6 % of the paper-scale sheetflow's step on two threads).
/// The number-density rate of ECS keeps the walls' true velocity (zero) in both cases.
enum class WallVelocity { zero, extrapolated };

/// The names of WallVelocity's values, indexed by the value: the one list that flags and summaries use.
inline constexpr std::array<std::string_view, 2> wall_velocity_names{"zero", "extrapolated"};

/// A name of wall_velocity_names to WallVelocity (set-up only); anything else is refused, naming `what`.
inline WallVelocity wall_velocity_from_name(std::string_view name, std::string_view what = "wall_velocity") {
  for (std::size_t i = 0; i < wall_velocity_names.size(); ++i)
    if (name == wall_velocity_names[i]) return static_cast<WallVelocity>(i);
  std::string allowed;
  for (std::size_t i = 0; i < wall_velocity_names.size(); ++i)
    allowed.append(i == 0 ? "" : " or ").append(wall_velocity_names[i]);
  throw InvalidParameter(std::string(what), std::string(name), allowed);
}
inline std::string wall_velocity_name(WallVelocity w) {
  return std::string(wall_velocity_names[static_cast<std::size_t>(w)]);
}

template <int D, Scalar T>
struct FluidParams {
  T l0 = T(0.01);           ///< particle spacing (= particle diameter) [m]
  T re_over_l0 = T(3.1);    ///< kernel support re / l0
  T density = T(1000);      ///< liquid density rho_l [kg/m3]
  T viscosity = T(1e-3);    ///< liquid dynamic viscosity mu_l [Pa s]
  Vec<D, T> gravity = Vec<D, T>::Zero();  ///< gravity vector [m/s2]; any direction (inclined channels)
  T alpha_ds = T(0.8);      ///< DS constant (eq. 17); used when the DS policy is composed
  T courant = T(0);         ///< alpha_dt; 0 = 1 - alpha_ds with DS, 0.2 without
  T source_relaxation = T(1);  ///< omega of the standard source (source.hpp), (0, 1]; other sources need 1
  T dt_max = T(1e-3);       ///< upper bound on dt [s]
  T skin_over_l0 = T(0.3);  ///< neighbour-list skin (rebuild test: neighbor/verlet_skin.hpp)
  /// Re-sort the particles by cell at the start of every sort_every-th step, besides the sorts at the list
  /// rebuilds that fall at the start of a step (most rebuilds come after the prediction and do not sort).
  /// A PPE solver that keeps a setup across steps (setup_due(): the AMG) is re-sorted when its setup is due
  /// instead, which costs it no extra setup. 0 = only at those rebuilds. Unsorted particles make every list
  /// build take the renumbering path and every pair pass gather from further away (docs/results/sheetflow.md,
  /// "Session 21").
  int sort_every = 10;
  FreeSurfaceParams<T> surface{};
  bool clamp_negative_pressure = true;  ///< p = max(p, 0) after the solve (free-surface flows cannot pull)
  T bulk_modulus = T(0);    ///< weak compressibility in the PPE [Pa]; 0 = incompressible
  /// A pair density (the default: the discrete div(grad p / rho) that the correction -dt grad p / rho_i
  /// projects with) or eq. (10)'s literal dt / rho_i per row (ppe_assembly.hpp). The same solution for one
  /// density; they differ where the coupling's densities vary.
  PpeDensity ppe_density = PpeDensity::pair;
  PpeSolveParams<T> ppe{};
  PpeFailure on_ppe_failure = PpeFailure::warn;
  WallVelocity wall_velocity = WallVelocity::extrapolated;  ///< what the walls carry into the viscous term (above)

  void validate() const {
    check::positive("l0", l0);
    check::in_closed("re_over_l0", re_over_l0, T(1.5), T(6));
    check::positive("density", density);
    check::non_negative("viscosity", viscosity);
    for (int a = 0; a < D; ++a) check::finite("gravity", gravity[a]);
    check::in_left_open("alpha_ds", alpha_ds, T(0), T(1));
    if (courant != T(0)) check::in_left_open("courant", courant, T(0), T(1));
    check::in_left_open("source_relaxation", source_relaxation, T(0), T(1));
    check::positive("dt_max", dt_max);
    check::in_closed("skin_over_l0", skin_over_l0, T(0), T(2));
    if (sort_every < 0) throw InvalidParameter("sort_every", fmt::format("{}", sort_every), ">= 0 (0: never)");
    surface.validate();
    check::non_negative("bulk_modulus", bulk_modulus);
    validate_ppe(ppe);
  }

private:
  static void validate_ppe(const PpeSolveParams<T>& p) { mps::validate(p); }
};

}  // namespace demps::mps
