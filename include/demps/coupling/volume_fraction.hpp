#pragma once
// The paper's Lagrange-Lagrange coupling (eqs. 3-9), in the form docs/theory/coupling.md derives:
//
//  before the fluid step (projection, eqs. 3-5), for every fluid particle i with overlaps V_is:
//    phi_i   = sum_s V_is / l0^D
//    rho_i   = rho_l (1 - phi_i) + sum_s rho_s V_is / l0^D                         eq. (3)
//    mu_i    = mu_l  (1 - phi_i) + mu_s phi_i                                      eq. (4)
//    u_i    <- u_i (1 - phi_i) + sum_s (u_s + omega_s x (x_i - x_s)) V_is / l0^D   eq. (5)
//  and the mixture carries the liquid's weight only: the extra acceleration (rho_l / rho_i - 1) g makes
//  rho_i Du/Dt = -grad p + mu_i lap u + rho_l g, so that the pressure is the liquid's and the grains' weight
//  goes through the DEM (eq. 6 with the mixture density would make a resting bed weightless);
//
//  after the fluid step (eqs. 6-7; F_int of eq. 9 is the velocity projection above, and it cancels from
//  rho Du/Dt - F_int), the force per volume that the mixture received besides gravity,
//    f_i = rho_i (u_i^{k+1} - u_i^{proj}) / dt - rho_l g   (= -grad p + mu lap u, + the DS correction),
//  is integrated over each grain's overlapped volume:
//    F_s = sum_i V_is f_i,   T_s = sum_i V_is (x_i - x_s) x f_i,
//  which the grains add to their weight and contact forces over the DEM sub-steps.
#include "demps/core/errors.hpp"
#include "demps/core/timer.hpp"
#include "demps/coupling/projection.hpp"
#include "demps/dem/external_force.hpp"
#include "demps/dem/fields.hpp"
#include "demps/dem/rotation.hpp"
#include "demps/mps/particle_kind.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace demps::coupling {

/// Runtime parameters of the volume-fraction coupling.
template <class T>
struct VolumeFractionParams {
  /// mu_s of eq. (4) [Pa s]; negative = the liquid's viscosity (the paper gives no value; docs/theory/coupling.md).
  T solid_viscosity = T(-1);
  /// Scale each grain's overlaps so that it projects exactly its own volume (projection.hpp).
  bool conserve_volume = true;
};

/// Per-step numbers of the projection, for diagnostics.
template <class T>
struct ProjectionStats {
  std::size_t overlaps = 0;       ///< fluid-grain pairs that overlap
  std::size_t mixed = 0;          ///< fluid particles with phi > 0
  std::size_t clipped = 0;        ///< fluid particles whose phi was scaled back to 1
  T max_fraction = T(0);          ///< largest phi
};

struct VolumeFraction {
  static constexpr const char* name = "volume-fraction";

  template <class Fluid, class Grains>
  class bind {
  public:
    using T = typename Fluid::scalar;
    static constexpr int D = Fluid::dim;
    using VecT = Vec<D, T>;
    using Parameters = VolumeFractionParams<T>;
    static_assert(Grains::has_external,
                  "coupling::VolumeFraction needs grains that take a fluid force: "
                  "dem::Grains<..., dem::FluidForcing>");

    bind() = default;
    explicit bind(const Parameters& p) : p_(p) {
      if (!(p.solid_viscosity < T(0))) check::non_negative("coupling.solid_viscosity", p.solid_viscosity);
    }

    const Parameters& parameters() const noexcept { return p_; }
    const OverlapList<D, T>& overlaps() const noexcept { return list_; }
    const ProjectionStats<T>& last_projection() const noexcept { return stats_; }
    double seconds() const noexcept { return seconds_; }

    /// Projection of the grains onto the fluid particles (eqs. 3-5). Returns the extra fluid acceleration
    /// indexed by particle id.
    const std::vector<VecT>* before_fluid(Fluid& fluid, Grains& grains) {
      ScopedTimer timer(seconds_);
      auto& fs = fluid.particles();
      const auto& xf = fs.template get<demps::field::Position>();
      auto& uf = fs.template get<demps::field::Velocity>();
      const auto& kind = fs.template get<mps::field::Kind>();
      const auto& id = fs.template get<demps::field::Id>();
      auto& rho = fs.template get<mps::field::Density>();
      auto& mu = fs.template get<mps::field::Viscosity>();
      const auto& gs = grains.storage();
      const auto& xg = gs.template get<dem::field::Position>();
      const auto& vg = gs.template get<dem::field::Velocity>();
      const auto& rg = gs.template get<dem::field::Radius>();
      const auto& mg = gs.template get<dem::field::Mass>();
      const std::size_t nf = xf.size();
      const auto& fp = fluid.params();
      const T l0 = fp.l0, vf = ball_volume<D, T>(fluid_particle_radius<D, T>(l0));
      const T rho_l = fp.density, mu_l = fp.viscosity;
      const T mu_s = p_.solid_viscosity < T(0) ? mu_l : p_.solid_viscosity;

      take_.resize(nf);
      for (std::size_t i = 0; i < nf; ++i) take_[i] = kind[i] == std::uint8_t(mps::ParticleKind::Fluid) ? 1 : 0;
      build_overlaps<D, T>(grains.box(), std::span<const VecT>(xf), std::span<const std::uint8_t>(take_),
                           std::span<const VecT>(xg), std::span<const T>(rg), l0, p_.conserve_volume, bins_, list_);

      std::int64_t max_id = -1;
      for (auto v : id) max_id = std::max<std::int64_t>(max_id, v);
      accel_.assign(std::size_t(max_id + 1), VecT::Zero());
      row_id_.resize(nf);
      row_rho_.resize(nf);
      row_u_.resize(nf);
      row_x_.resize(nf);
      stats_ = ProjectionStats<T>{list_.entries(), 0, list_.clipped, T(0)};
      for (std::size_t i = 0; i < nf; ++i) {
        row_id_[i] = id[i];
        if (!take_[i]) continue;
        const T phi = list_.fraction[i];
        const auto kb = std::size_t(list_.offsets[i]), ke = std::size_t(list_.offsets[i + 1]);
        if (kb == ke) {  // pure liquid (reset: the fields keep last step's mixture values)
          rho[i] = rho_l;
          mu[i] = mu_l;
          continue;
        }
        T solid_mass = 0;
        VecT solid_velocity = VecT::Zero();
        for (std::size_t k = kb; k < ke; ++k) {
          const auto s = std::size_t(list_.grain[k]);
          const T frac = list_.volume[k] / vf;
          const T rho_s = mg[s] / ball_volume<D, T>(rg[s]);
          VecT us = vg[s];
          if constexpr (Grains::rotates)  // rigid-body velocity at the fluid particle, eq. (5)
            us += dem::cross(gs.template get<dem::field::AngularVelocity>()[s],
                             VecT(grains.box().minimum_image(VecT(xf[i] - xg[s]))));
          solid_mass += rho_s * frac;
          solid_velocity += frac * us;
        }
        rho[i] = rho_l * (T(1) - phi) + solid_mass;        // eq. (3)
        mu[i] = mu_l * (T(1) - phi) + mu_s * phi;          // eq. (4)
        uf[i] = (T(1) - phi) * uf[i] + solid_velocity;     // eq. (5)
        accel_[std::size_t(id[i])] = (rho_l / rho[i] - T(1)) * fp.gravity;
        row_rho_[i] = rho[i];
        row_u_[i] = uf[i];
        row_x_[i] = xf[i];
        ++stats_.mixed;
        stats_.max_fraction = std::max(stats_.max_fraction, phi);
      }
      return &accel_;
    }

    /// Fluid force and torque on every grain from the step just taken (eqs. 6-7), written to the grains'
    /// external force (and torque).
    void after_fluid(Fluid& fluid, Grains& grains, T dt) {
      ScopedTimer timer(seconds_);
      const auto& fs = fluid.particles();
      const auto& uf = fs.template get<demps::field::Velocity>();
      const auto& id = fs.template get<demps::field::Id>();
      auto& gs = grains.storage();
      const auto& xg = gs.template get<dem::field::Position>();
      auto& F = gs.template get<dem::field::ExternalForce>();
      std::fill(F.begin(), F.end(), VecT::Zero());
      if constexpr (Grains::rotates) {
        auto& Q = gs.template get<dem::field::ExternalTorque>();
        if constexpr (D == 3)
          for (auto& q : Q) q.setZero();
        else
          std::fill(Q.begin(), Q.end(), T(0));
      }
      // the step may have re-sorted the fluid: find each projected row's particle by id
      index_of_id_.assign(accel_.size(), -1);
      for (std::size_t j = 0; j < id.size(); ++j) index_of_id_[std::size_t(id[j])] = std::int64_t(j);
      const T rho_l = fluid.params().density;
      const VecT g = fluid.params().gravity;
      const std::size_t nf = row_id_.size();
      for (std::size_t i = 0; i < nf; ++i) {
        const auto kb = std::size_t(list_.offsets[i]), ke = std::size_t(list_.offsets[i + 1]);
        if (kb == ke) continue;
        const auto j = std::size_t(index_of_id_[std::size_t(row_id_[i])]);
        const VecT f = row_rho_[i] * (uf[j] - row_u_[i]) / dt - rho_l * g;  // -grad p + mu lap u (+ DS)
        for (std::size_t k = kb; k < ke; ++k) {
          const auto s = std::size_t(list_.grain[k]);
          const VecT fs_k = list_.volume[k] * f;
          F[s] += fs_k;  // eq. (6)
          if constexpr (Grains::rotates)  // eq. (7)
            gs.template get<dem::field::ExternalTorque>()[s] +=
                dem::torque_of(VecT(grains.box().minimum_image(VecT(row_x_[i] - xg[s]))), fs_k);
        }
      }
    }

  private:
    Parameters p_{};
    GrainBins<D, T> bins_;
    OverlapList<D, T> list_;
    ProjectionStats<T> stats_{};
    std::vector<std::uint8_t> take_;
    std::vector<VecT> accel_, row_u_, row_x_;
    std::vector<T> row_rho_;
    std::vector<std::int64_t> row_id_, index_of_id_;
    double seconds_ = 0;
  };
};

}  // namespace demps::coupling
