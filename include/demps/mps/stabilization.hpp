#pragma once
// Stabilisation schemes (policy role: Stabilization), applied after the pressure correction.
//
// Dynamic stabilisation DS (Tsuruta, Khayyer & Gotoh 2013; eqs. 16-18 of the paper). For each pair with
// current separation r_ij = r_j - r_i, the separation at the end of the step if nothing is done is
// r*_ij = r_ij + dt (u_j - u_i). Split r*_ij into its part along r^_ij = r_ij/|r_ij| (r*_par, signed) and
// the rest (r*_perp). If |r*_ij| < d_ij = alpha_DS (d_i + d_j)/2 (eq. 17), the pair is pushed apart along
// r^_ij by delta = sqrt(d_ij^2 - |r*_perp|^2) - r*_par (eq. 18), shared in inverse proportion to density:
//   du_i = -rho_j/(rho_i + rho_j) delta/dt r^_ij ,  du_j = +rho_i/(rho_i + rho_j) delta/dt r^_ij ,
// so an isolated pair ends exactly at distance d_ij and rho_i du_i + rho_j du_j = 0 (pair momentum).
// In the paper's notation du_i = -(dt/rho_i) F^DS_ij with F^DS_ij = rho_i Pi_ij r^_ij; the printed minus
// sign in eq. (16) and the weight w_ij/n0 of eq. (14) do not give that separation (the sign with
// r_ij = r_j - r_i pulls the pair together; the weight scales the push down to a few percent), so demps
// applies the pairwise correction itself; tests/mps/stabilization.test.cpp settles it. A fixed (wall or
// dummy) neighbour takes no share: the fluid particle gets the whole delta. Each particle sums its pairs
// from the same state (Jacobi), which keeps the pass parallel and deterministic.
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"
#include "demps/kernel/lattice_reference.hpp"
#include "demps/mps/pair_view.hpp"

#include <cmath>
#include <concepts>
#include <span>

namespace demps::mps {

template <Scalar T>
struct StabilizationParams {
  T alpha_ds = T(0.8);  ///< eq. (17): d_ij = alpha_DS l0; the Courant number is then alpha_dt = 1 - alpha_DS
  T l0 = T(0);          ///< particle diameter (spacing)
};

template <class S, int D, class T>
concept StabilizationScheme = Scalar<T> && std::constructible_from<S, const StabilizationParams<T>&> &&
  requires(const S s, const PairView<D, T>& v, std::span<const Vec<D, T>> u, std::span<const T> rho, T dt,
           std::span<Vec<D, T>> du) {
    s.correction(v, u, rho, dt, du);
    { S::active } -> std::convertible_to<bool>;
    { S::name } -> std::convertible_to<const char*>;
  };

/// No stabilisation: an empty type; the solver skips the pass.
template <int D, Scalar T>
struct NoStabilization {
  static constexpr const char* name = "";
  static constexpr bool active = false;
  explicit NoStabilization(const StabilizationParams<T>&) {}
  void correction(const PairView<D, T>&, std::span<const Vec<D, T>>, std::span<const T>, T, std::span<Vec<D, T>>) const {}
};

template <int D, Scalar T>
  requires SpatialDimension<D>
class DynamicStabilization {
public:
  static constexpr const char* name = "DS";
  static constexpr bool active = true;
  explicit DynamicStabilization(const StabilizationParams<T>& p) : alpha_(p.alpha_ds), dij_(p.alpha_ds * p.l0) {
    check::in_left_open("alpha_ds", p.alpha_ds, T(0), T(1));
    check::positive("l0", p.l0);
  }
  T alpha() const noexcept { return alpha_; }
  T d_ij() const noexcept { return dij_; }
  /// The radius of the pairs correction() visits (PairView::for_each_neighbor_near): 2 d_ij. A pair farther
  /// apart would have to close 0.8 l0 in one step (alpha_DS = 0.8), twice what eq. (17)'s Courant number
  /// lets two particles approach.
  T visit_radius() const noexcept { return dij_ * T(2); }

  /// du_i for fluid particles (zero elsewhere). u is the velocity that will still move the particles from
  /// the positions of v this step: the end-of-step separation is r_ij + dt u_ij. (The fluid calls this
  /// after the predictor has already moved the particles by dt u*, so it passes u - u*.)
  void correction(const PairView<D, T>& v, std::span<const Vec<D, T>> u, std::span<const T> rho, T dt,
                  std::span<Vec<D, T>> du) const {
    const auto N = static_cast<std::ptrdiff_t>(v.size());
    const T d2 = dij_ * dij_;
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
    for (std::ptrdiff_t ii = 0; ii < N; ++ii) {
      const auto i = std::size_t(ii);
      du[i].setZero();
      if (v.kind_of(i) != ParticleKind::Fluid) continue;
      Vec<D, T> acc = Vec<D, T>::Zero();
      // most of a row lies beyond 2 d_ij: the near rows, or the filtered visit (pair_view.hpp)
      v.for_each_neighbor_near(i, visit_radius(), [&](std::size_t j, const Vec<D, T>& d, T r) {
        const Vec<D, T> rs = d + dt * (u[j] - u[i]);  // separation at the end of the step
        if (!(rs.squaredNorm() < d2)) return;          // eq. (16): zero beyond d_ij
        const Vec<D, T> e = d / r;
        const T par = rs.dot(e);
        const T perp2 = std::max(T(0), rs.squaredNorm() - par * par);
        const T delta = std::sqrt(std::max(T(0), d2 - perp2)) - par;  // eq. (18)
        if (!(delta > T(0))) return;
        const T share = v.kind_of(j) == ParticleKind::Fluid ? rho[j] / (rho[i] + rho[j]) : T(1);
        acc -= share * delta / dt * e;
      });
      du[i] = acc;
    }
  }

private:
  T alpha_, dij_;
};

/// Collision model (Koshizuka, Nobe & Oka 1998; Lee et al. 2011), an optional policy for the standard
/// MPS variant: a fluid particle closer than d_ij = alpha_DS l0 to a neighbour it approaches
/// (u_ij . r^_ij < 0) loses (1 + e) of the approaching normal relative velocity, shared as in DS
/// (rho_j/(rho_i + rho_j); a fixed neighbour gives the fluid particle the whole change), e = 0.2. Pair
/// momentum is conserved and the pair kinetic energy never grows (the normal relative velocity goes from
/// -v to +e v). Standard MPS without it lets two free-surface particles (p = 0, so no pressure pushes them
/// apart) overlap and pass through a bare wall at the dam-break front (docs/theory/mps.md). Unlike DS it
/// works on the particle velocity u, not on the end-of-step separation (uses_velocity).
template <int D, Scalar T>
  requires SpatialDimension<D>
class CollisionModel {
public:
  static constexpr const char* name = "CM";
  static constexpr bool active = true;
  static constexpr bool uses_velocity = true;
  static constexpr T restitution = T(0.2);  ///< Lee et al. (2011)
  explicit CollisionModel(const StabilizationParams<T>& p) : dij_(p.alpha_ds * p.l0) {
    check::in_left_open("alpha_ds", p.alpha_ds, T(0), T(1));
    check::positive("l0", p.l0);
  }
  T d_ij() const noexcept { return dij_; }

  /// du_i for fluid particles (zero elsewhere) from the velocities u at the positions of v.
  void correction(const PairView<D, T>& v, std::span<const Vec<D, T>> u, std::span<const T> rho, T,
                  std::span<Vec<D, T>> du) const {
    const auto N = static_cast<std::ptrdiff_t>(v.size());
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
    for (std::ptrdiff_t ii = 0; ii < N; ++ii) {
      const auto i = std::size_t(ii);
      du[i].setZero();
      if (v.kind_of(i) != ParticleKind::Fluid) continue;
      Vec<D, T> acc = Vec<D, T>::Zero();
      v.for_each_neighbor(i, dij_, [&](std::size_t j, const Vec<D, T>& d, T r) {
        const Vec<D, T> e = d / r;
        const T vn = (u[j] - u[i]).dot(e);  // < 0: approaching
        if (!(vn < T(0))) return;
        const T share = v.kind_of(j) == ParticleKind::Fluid ? rho[j] / (rho[i] + rho[j]) : T(1);
        acc += (T(1) + restitution) * share * vn * e;
      });
      du[i] = acc;
    }
  }

private:
  T dij_;
};

}  // namespace demps::mps
