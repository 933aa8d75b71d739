#pragma once
// The hydrostatic pressure line of a fluid at rest: a least-squares fit p(z) = a + b z over the interior
// fluid particles of a vertical band, pooled over the samples of a run, and the mean height of the band's
// free-surface particles. It separates the three things a single wall probe mixes (docs/results/mps.md,
// "Where the wall probe's bias comes from"):
//   * the interior gradient -b against rho |g| (equilibrium of the fluid particles),
//   * where the line reaches p = 0 against the top row of particles (the effective free surface),
//   * the line at the wall against the wall particle's own pressure (the wall row's PPE equation).
// The vertical axis is the last one (D - 1) and gravity points down it.
#include "demps/core/errors.hpp"
#include "demps/core/fields.hpp"
#include "demps/diagnostics/line_fit.hpp"
#include "demps/mps/particle_kind.hpp"

#include <cmath>
#include <limits>

namespace demps::mps {

template <int D, Scalar T>
class HydrostaticLine {
public:
  using VecT = Vec<D, T>;
  /// band_lo/band_hi bound the horizontal coordinates (their last component is ignored); interior samples are
  /// fluid particles off the free surface with z >= z_min and z <= (mean surface height) - below_top.
  HydrostaticLine(const VecT& band_lo, const VecT& band_hi, T z_min, T below_top)
      : lo_(band_lo), hi_(band_hi), z_min_(z_min), below_top_(below_top) {
    for (int a = 0; a + 1 < D; ++a)
      if (!(band_lo[a] < band_hi[a]))
        throw InvalidParameter("hydrostatic_line.band", fmt::format("[{}, {}] on axis {}", band_lo[a], band_hi[a], a),
                               "lo < hi on every horizontal axis");
    check::finite("hydrostatic_line.z_min", z_min);
    check::non_negative("hydrostatic_line.below_top", below_top);
  }

  /// The rule the hydrostatic tank uses (examples/hydrostatic, tests/validation/hydrostatic.test.cpp): the
  /// middle half of the horizontal extent [lo, hi] of the water, off the bottom row (z >= l0) and more than
  /// 1.5 l0 below the mean top row. The second row carries the top row's one-sided gradient, about twice
  /// the hydrostatic step, so it is left out (docs/results/mps.md).
  static HydrostaticLine tank_interior(const VecT& lo, const VecT& hi, T l0) {
    return HydrostaticLine(lo + (hi - lo) / T(4), hi - (hi - lo) / T(4), l0, T(1.5) * l0);
  }

  /// Adds one sample of the fluid's state. A sample with no free-surface particle in the band is skipped.
  template <class Fluid>
  void sample(const Fluid& f) {
    const auto& x = f.particles().template get<demps::field::Position>();
    const auto& p = f.particles().template get<demps::field::Pressure>();
    const auto& kind = f.particles().template get<field::Kind>();
    const auto& surface = f.particles().template get<field::Surface>();
    double top = 0;
    std::size_t n_top = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (kind[i] == std::uint8_t(ParticleKind::Fluid) && surface[i] && in_band(x[i])) {
        top += double(x[i][D - 1]);
        ++n_top;
      }
    if (n_top == 0) return;
    top /= double(n_top);
    top_sum_ += top;
    ++samples_;
    const double z_hi = top - double(below_top_);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double z = double(x[i][D - 1]);
      if (kind[i] == std::uint8_t(ParticleKind::Fluid) && !surface[i] && in_band(x[i]) && z >= double(z_min_) && z <= z_hi)
        fit_.add(z, double(p[i]));
    }
  }

  const diagnostics::LineFit& fit() const noexcept { return fit_; }
  std::size_t samples() const noexcept { return samples_; }
  /// -dp/dz of the interior line (rho |g| at equilibrium).
  double gradient() const noexcept { return -fit_.slope(); }
  double pressure_at(double z) const noexcept { return fit_.value_at(z); }
  /// The height at which the interior line reaches p = 0.
  double zero_height() const noexcept { return fit_.value_at(0.0) / gradient(); }
  /// Mean height of the band's free-surface particles over the samples.
  double surface_particle_height() const noexcept {
    return samples_ ? top_sum_ / double(samples_) : std::numeric_limits<double>::quiet_NaN();
  }

private:
  bool in_band(const VecT& x) const noexcept {
    for (int a = 0; a + 1 < D; ++a)
      if (x[a] < lo_[a] || x[a] > hi_[a]) return false;
    return true;
  }
  VecT lo_, hi_;
  T z_min_, below_top_;
  diagnostics::LineFit fit_;
  double top_sum_ = 0;
  std::size_t samples_ = 0;
};

}  // namespace demps::mps
