#pragma once
// A pressure sensor in a wall face: the fluid's pressure extrapolated to a point q of the face by a weighted
// least-squares plane p(x) = a + b . (x - q) through the fluid particles within a radius R of q; the
// reading is a.
//
// Why not the wall particle: the wall particle's centre lies l0/2 behind the face, and its pressure
// depends on how the bottom fluid row packed against the wall during the start-up (docs/results/mps.md,
// "Where the wall probe's bias comes from"). A sensor in an experiment sits in the face itself. The plane
// is exact for a linear pressure field (tests/mps/face_probe.test.cpp), so a hydrostatic field is read
// without the half-spacing offset and without a correction that would presume hydrostatics.
// Weights: Wendland's (1 - r/R)^4 (1 + 4 r/R), so that particles near q dominate; free-surface particles
// are included with their Dirichlet p = 0, wall and dummy particles are not.
#include "demps/core/errors.hpp"
#include "demps/core/fields.hpp"
#include "demps/mps/particle_kind.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <limits>

namespace demps::mps {

template <int D, Scalar T>
class FacePressureProbe {
public:
  using VecT = Vec<D, T>;

  /// q: the face point; radius R: the fit's support (a few l0; 3 l0 gives ~12 fluid particles in 2D).
  FacePressureProbe(const VecT& q, T radius) : q_(q), radius_(radius) {
    for (int a = 0; a < D; ++a) check::finite("face_probe.point", q[a]);
    check::positive("face_probe.radius", radius);
  }

  const VecT& point() const noexcept { return q_; }
  T radius() const noexcept { return radius_; }

  /// The extrapolated pressure at q; NaN when fewer than D + 1 fluid particles lie within R or they do not
  /// span a plane (a probe in dry air, or one particle row only).
  /// Fluid: anything with particles() (Position, Pressure, Kind) and box().
  template <class Fluid>
  double read(const Fluid& f) const {
    const auto& x = f.particles().template get<demps::field::Position>();
    const auto& p = f.particles().template get<demps::field::Pressure>();
    const auto& kind = f.particles().template get<field::Kind>();
    using M = Eigen::Matrix<double, D + 1, D + 1>;
    using V = Eigen::Matrix<double, D + 1, 1>;
    M A = M::Zero();
    V rhs = V::Zero();
    int count = 0;
    const double R = double(radius_);
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (kind[i] != std::uint8_t(ParticleKind::Fluid)) continue;
      const VecT d = f.box().displacement(q_, x[i]);
      const double r = double(d.norm());
      if (r >= R) continue;
      const double s = r / R, w = std::pow(1 - s, 4) * (1 + 4 * s);
      V phi;
      phi[0] = 1;
      for (int a = 0; a < D; ++a) phi[a + 1] = double(d[a]) / R;  // scaled: A stays O(1)
      A.noalias() += w * phi * phi.transpose();
      rhs += w * double(p[i]) * phi;
      ++count;
    }
    if (count < D + 1) return std::numeric_limits<double>::quiet_NaN();
    const Eigen::FullPivLU<M> lu(A);
    if (lu.rank() < D + 1) return std::numeric_limits<double>::quiet_NaN();
    return lu.solve(rhs)[0];
  }

private:
  VecT q_;
  T radius_;
};

}  // namespace demps::mps
