#pragma once
// PPE source schemes (policy role: Source) and the error-compensating add-on (policy role: Compensation).
//
// The PPE is solved in the form (eq. 10, both sides multiplied by rho_i / dt so that the matrix stays
// symmetric when the density varies per particle):
//     sum_j L_ij (p_j - p_i) = (rho_i / dt) s_i ,   s_i = source - S_ECS
// with s_i in 1/s. Sources (all at the predicted positions r* and velocities u*):
//   Standard (Koshizuka & Oka 1996):  s_i = -(omega/dt) (n*_i - n0) / n0, omega = 1 in the original. A
//     relaxation omega < 1 (SourceParams::relaxation) is what the most used open MPS code runs with (0.2);
//     it keeps the standard variant's dam break alive at L/40 and L/80 (docs/results/mps.md).
//   HS (Khayyer & Gotoh 2009, eq. 13): s_i = (1/n0) (Dn/Dt)^c_i = -(1/n0) sum (w'/r) r_ij . u*_ij
// Both make a compressed neighbourhood (n* > n0, or Dn/Dt > 0) raise the pressure.
// Normalisation: (1/n0) Dn/Dt approximates -div u only up to the lattice factor sum(-w' r)/(D n0) (1.86 in
// 2D at re = 2.1 l0 with Wendland, 1.29 at 3.1 l0); demps replaces 1/n0 there by D / sum(-w' r), which makes
// the HS source the exact divergence of a linear velocity field on the lattice, consistent with the
// lattice-normalised HL Laplacian (laplacian.hpp). The same factor scales the rate term of ECS.
// ECS (Khayyer & Gotoh 2011, eq. 11), with n^k and (Dn/Dt)^k of the start of the step:
//   S_ECS = |(n^k - n0)/n0| (1/n0)(Dn/Dt)^k + |(dt/n0)(Dn/Dt)^k| (1/dt)(n^k - n0)/n0
// subtracted from the source, so an over-dense or compressing particle gets extra pressure.
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"
#include "demps/kernel/lattice_reference.hpp"

#include <cmath>
#include <concepts>

namespace demps::mps {

/// Runtime parameters of a source scheme. Only a scheme constructible from (reference, SourceParams) reads
/// them; the fluid refuses a relaxation other than 1 for any other scheme (fluid.hpp).
template <Scalar T>
struct SourceParams {
  T relaxation = T(1);  ///< omega of the standard source, in (0, 1]
};

/// What a source scheme sees of particle i.
template <Scalar T>
struct SourceInputs {
  T n_star;     ///< number density at the predicted positions
  T rate_star;  ///< (Dn/Dt) from u* at the predicted positions (positive = compressing)
};

template <class S, class T>
concept SourceScheme = Scalar<T> && std::constructible_from<S, const kernel::LatticeReference<T>&> &&
  requires(const S s, SourceInputs<T> in, T dt) {
    { s.source(in, dt) } -> std::same_as<T>;
    { S::needs_rate } -> std::convertible_to<bool>;
    { S::name } -> std::convertible_to<const char*>;
  };

template <int D, Scalar T>
class StandardSource {
public:
  static constexpr const char* name = "standard";
  static constexpr bool needs_rate = false;
  explicit StandardSource(const kernel::LatticeReference<T>& ref, const SourceParams<T>& p = {})
      : n0_(ref.n0), relaxation_(p.relaxation) {
    check::in_left_open("source_relaxation", p.relaxation, T(0), T(1));
  }
  T relaxation() const noexcept { return relaxation_; }
  T source(SourceInputs<T> in, T dt) const noexcept { return -relaxation_ * (in.n_star - n0_) / (n0_ * dt); }

private:
  T n0_, relaxation_;
};

template <int D, Scalar T>
class HigherOrderSource {
public:
  static constexpr const char* name = "HS";
  static constexpr bool needs_rate = true;
  explicit HigherOrderSource(const kernel::LatticeReference<T>& ref) : rate_scale_(T(D) / ref.sum_mdw_r) {}
  T source(SourceInputs<T> in, T) const noexcept { return -in.rate_star * rate_scale_; }  // eqs. (10), (13)

private:
  T rate_scale_;
};

/// What a compensation term sees of particle i at the start of the step.
template <Scalar T>
struct CompensationInputs {
  T n_k;     ///< number density at r^k
  T rate_k;  ///< (Dn/Dt) from u^k at r^k
};

template <class C, class T>
concept CompensationScheme = Scalar<T> && std::constructible_from<C, const kernel::LatticeReference<T>&> &&
  requires(const C c, CompensationInputs<T> in, T dt) {
    { c.term(in, dt) } -> std::same_as<T>;
    { C::active } -> std::convertible_to<bool>;
    { C::name } -> std::convertible_to<const char*>;
  };

/// No compensation: an empty type; the solver skips the start-of-step pass entirely.
template <int D, Scalar T>
struct NoErrorCompensation {
  static constexpr const char* name = "";
  static constexpr bool active = false;
  explicit NoErrorCompensation(const kernel::LatticeReference<T>&) {}
  T term(CompensationInputs<T>, T) const noexcept { return T(0); }
};

template <int D, Scalar T>
class ErrorCompensation {
public:
  static constexpr const char* name = "ECS";
  static constexpr bool active = true;
  explicit ErrorCompensation(const kernel::LatticeReference<T>& ref)
      : n0_(ref.n0), rate_scale_(T(D) / ref.sum_mdw_r) {}
  T term(CompensationInputs<T> in, T dt) const noexcept {  // eq. (11)
    const T dev = (in.n_k - n0_) / n0_;
    const T rate = in.rate_k * rate_scale_;  // (1/n0)(Dn/Dt)^k, lattice-normalised as in HS
    const T alpha = std::abs(dev);
    const T beta = std::abs(dt * rate);
    return alpha * rate + beta * dev / dt;
  }

private:
  T n0_, rate_scale_;
};

}  // namespace demps::mps
