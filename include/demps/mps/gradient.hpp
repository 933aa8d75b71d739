#pragma once
// Pressure-gradient schemes (policy role: Gradient). All sum over fluid and wall neighbours (dummy
// particles carry no pressure) with r_ij = r_j - r_i, and see the free-surface flags of the step:
// Standard (Koshizuka & Oka 1996), with the local minimum p^_i = min(p_i, p_j) that keeps the pair force
//   repulsive:  <grad p>_i = (D/n0) sum (p_j - p^_i) r_ij w_ij / r_ij^2
// Gradient-corrected GC (Khayyer & Gotoh 2011; eqs. 14-15 of the paper):
//   <grad p>_i = (D/n0) sum (p_j - p_i) C_i r_ij w_ij / r_ij^2 ,  C_i = ( (D/n0) sum r_ij (x) r_ij w_ij / r_ij^2 )^-1
//   Eq. (15) prints C_i = (1/D)(sum V_i r (x) r w / r^2)^-1 with V_i = 1/sum_j w_ij; with that V_i the
//   gradient of a linear field comes out scaled by n_i/n0, not exact. V_i = 1/n0 (the reference volume) is
//   the reading that makes GC exact, which tests/mps/gradient.test.cpp checks to round-off on perturbed
//   lattices. Where the matrix is ill-conditioned (a particle with neighbours on one side only, smallest
//   eigenvalue below gc_min_eigenvalue of the largest) C_i falls back to the identity.
// Stabilised GC (what the enhanced variant uses; docs/theory/mps.md "GC at the free surface"):
//   inner particles (not on the surface, no surface neighbour): C_i applied to the minimum-pressure form,
//     <grad p>_i = (D/n0) sum (p_j - p^_i) C_i r_ij w_ij / r_ij^2   (Khayyer & Gotoh's GC with p^_i)
//   surface particles and their neighbours: the standard gradient above.
//   Plain GC is neither antisymmetric nor repulsive pair by pair: a top-row particle of a tank at rest
//   develops an exponentially growing vertical velocity, and the flow it starts fills the tank (pressure
//   noise 25-37 % of rho g H). With p^_i every pair term pushes i away from j before C_i rotates it, and at
//   the one-sided surface support, where C_i is largest and least trustworthy, the standard repulsive form
//   is used. On a regular lattice the p^_i term vanishes (sum r_ij w_ij = 0), so the inner gradient of a
//   linear field stays exact there.
#include "demps/core/types.hpp"
#include "demps/kernel/kernel_concept.hpp"
#include "demps/kernel/lattice_reference.hpp"
#include "demps/mps/pair_view.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <concepts>
#include <cstdint>
#include <span>

namespace demps::mps {

template <class G, class K>
concept GradientScheme = kernel::Kernel<K> &&
  std::constructible_from<G, const kernel::LatticeReference<typename K::scalar>&> &&
  requires(const G g, const K k, const PairView<K::dim, typename K::scalar>& v,
           std::span<const typename K::scalar> p, std::span<const std::uint8_t> surface,
           std::span<Vec<K::dim, typename K::scalar>> out) {
    g.gradient(k, v, p, surface, out);
    { G::name } -> std::convertible_to<const char*>;
  };

namespace detail {
inline bool carries_pressure(ParticleKind k) noexcept { return k != ParticleKind::Dummy; }

/// out[i] = g(i) for fluid particles, zero elsewhere, in a static-schedule parallel loop.
template <int D, Scalar T, class G>
void for_fluid_particles(const PairView<D, T>& v, std::span<Vec<D, T>> out, G&& g) {
  const auto N = static_cast<std::ptrdiff_t>(v.size());
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
  for (std::ptrdiff_t ii = 0; ii < N; ++ii) {
    const auto i = std::size_t(ii);
    out[i] = v.kind_of(i) == ParticleKind::Fluid ? Vec<D, T>(g(i)) : Vec<D, T>::Zero();
  }
}
}  // namespace detail

namespace detail {
/// What one traversal of i's pressure-carrying neighbours gives every gradient scheme (c_ij = w_ij / r_ij^2):
///   dp = sum (p_j - p_i) c_ij r_ij,  c = sum c_ij r_ij,  p_min = min(p_i, p_j),
///   M = sum c_ij r_ij (x) r_ij (Moment only),  inner = no surface flag on i or a neighbour (Moment only).
/// The minimum-pressure sum follows without a second pass:
///   sum (p_j - p_min) c_ij r_ij = dp + (p_i - p_min) c
/// (min_pressure_sum). Differences to p_i keep the summands small (rho g l0 against rho g H).
template <int D, Scalar T>
struct PairSums {
  Vec<D, T> dp = Vec<D, T>::Zero(), c = Vec<D, T>::Zero();
  T p_i = 0, p_min = 0;
  Mat<D, T> M = Mat<D, T>::Zero();
  bool inner = true;
  Vec<D, T> min_pressure_sum() const { return dp + (p_i - p_min) * c; }
};

template <bool Moment, int D, Scalar T, kernel::Kernel K>
PairSums<D, T> pair_sums(const K& k, const PairView<D, T>& v, std::span<const T> p,
                         std::span<const std::uint8_t> surface, std::size_t i) {
  PairSums<D, T> s;
  s.p_i = s.p_min = p[i];
  if constexpr (Moment) s.inner = !surface[i];
  v.for_each_neighbor_stored(i, k.radius(), [&](std::size_t j, const Vec<D, T>& d, T r) {
    if (!carries_pressure(v.kind_of(j))) return;
    const T c = k.w(r) / (r * r);
    s.dp += ((p[j] - s.p_i) * c) * d;
    s.c += c * d;
    s.p_min = std::min(s.p_min, p[j]);
    if constexpr (Moment) {
      s.M.noalias() += c * d * d.transpose();
      s.inner = s.inner && !surface[j];
    }
  });
  return s;
}
}  // namespace detail

template <int D, Scalar T>
  requires SpatialDimension<D>
class StandardGradient {
public:
  static constexpr const char* name = "standard";
  explicit StandardGradient(const kernel::LatticeReference<T>& ref) : scale_(T(D) / ref.n0) {}

  /// Gradient at fluid particles; other entries are set to zero. The surface flags are not used.
  template <kernel::Kernel K>
  void gradient(const K& k, const PairView<D, T>& v, std::span<const T> p, std::span<const std::uint8_t>,
                std::span<Vec<D, T>> out) const {
    detail::for_fluid_particles(v, out, [&](std::size_t i) {
      return Vec<D, T>(scale_ * detail::pair_sums<false>(k, v, p, {}, i).min_pressure_sum());
    });
  }

private:
  T scale_;
};

template <int D, Scalar T>
  requires SpatialDimension<D>
class CorrectedGradient {
public:
  static constexpr const char* name = "GC";
  /// Below this ratio of smallest to largest eigenvalue of the moment matrix, C_i = I.
  static constexpr T gc_min_eigenvalue = T(0.05);
  explicit CorrectedGradient(const kernel::LatticeReference<T>& ref) : scale_(T(D) / ref.n0) {}

  /// Eq. (14) as printed (p_j - p_i), everywhere. The surface flags are not used (pair_sums reads them for
  /// its `inner`, which this scheme ignores).
  template <kernel::Kernel K>
  void gradient(const K& k, const PairView<D, T>& v, std::span<const T> p, std::span<const std::uint8_t> surface,
                std::span<Vec<D, T>> out) const {
    detail::for_fluid_particles(v, out, [&](std::size_t i) {
      const auto sums = detail::pair_sums<true>(k, v, p, surface, i);
      return Vec<D, T>(scale_ * correction(Mat<D, T>(scale_ * sums.M)) * sums.dp);
    });
  }

  /// C_i = M^-1 (eq. 15 with V_i = 1/n0), or I where M is ill-conditioned.
  static Mat<D, T> correction(const Mat<D, T>& M) {
    // M = sum c_ij r_ij (x) r_ij is positive semi-definite, so with trace t and eigenvalues 0 <= l_1 <= ...
    // <= l_D: l_D <= t, and the other D-1 multiply to at most (t / (D-1))^(D-1) (AM-GM), so
    // l_1 >= det M (D-1)^(D-1) / t^(D-1). Where that bound alone clears gc_min_eigenvalue t (with a 2 %
    // margin for round-off), l_1 > gc_min_eigenvalue l_D holds and the eigenvalues need not be computed:
    // the same decision, a sixtieth of the cost (a 3x3 eigensolve is ~65 ns, most of a particle's time).
    const T t = M.trace(), det = M.determinant();
    constexpr T spread = D == 3 ? T(4) : T(1);  // (D-1)^(D-1)
    if (t > T(0) && det * spread > T(1.02) * gc_min_eigenvalue * t * t * (D == 3 ? t : T(1))) return M.inverse();
    Eigen::SelfAdjointEigenSolver<Mat<D, T>> es;
    es.computeDirect(M, Eigen::EigenvaluesOnly);
    const auto ev = es.eigenvalues();
    if (!(ev.minCoeff() > gc_min_eigenvalue * ev.maxCoeff()) || !(ev.maxCoeff() > T(0))) return Mat<D, T>::Identity();
    return M.inverse();
  }

private:
  T scale_;
};

/// GC with the local minimum pressure at inner particles, the standard gradient at surface particles and
/// their neighbours (see the header comment). `surface` holds the free-surface flags of the step.
template <int D, Scalar T>
  requires SpatialDimension<D>
class StabilizedCorrectedGradient {
public:
  static constexpr const char* name = "GCmin";
  explicit StabilizedCorrectedGradient(const kernel::LatticeReference<T>& ref) : scale_(T(D) / ref.n0) {}

  /// True when neither i nor any pressure-carrying neighbour of i is a free-surface particle.
  template <kernel::Kernel K>
  static bool inner(const K& k, const PairView<D, T>& v, std::span<const std::uint8_t> surface, std::size_t i) {
    bool in = !surface[i];
    v.for_each_neighbor(i, k.radius(), [&](std::size_t j, const Vec<D, T>&, T) {
      if (detail::carries_pressure(v.kind_of(j)) && surface[j]) in = false;
    });
    return in;
  }

  template <kernel::Kernel K>
  void gradient(const K& k, const PairView<D, T>& v, std::span<const T> p, std::span<const std::uint8_t> surface,
                std::span<Vec<D, T>> out) const {
    detail::for_fluid_particles(v, out, [&](std::size_t i) {
      const auto sums = detail::pair_sums<true>(k, v, p, surface, i);  // one traversal (detail::PairSums)
      const Vec<D, T> g = scale_ * sums.min_pressure_sum();
      if (!sums.inner) return g;
      return Vec<D, T>(CorrectedGradient<D, T>::correction(Mat<D, T>(scale_ * sums.M)) * g);
    });
  }

private:
  T scale_;
};

}  // namespace demps::mps
