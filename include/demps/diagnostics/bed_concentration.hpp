#pragma once
// A single number for the packing of the immobile bed: the mean true concentration over the bins whose
// grains barely move. The paper reads the immobile bed off Fig. 3 (z < 10 cm, grains at rest) and Fig. 6
// (the concentration plateau below the sheetflow layer); this is that plateau, from a grain profile.
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"
#include "demps/diagnostics/grain_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace demps::diagnostics {

template <Scalar T>
struct BedConcentrationParameters {
  /// A bin is immobile when its mean grain speed is below this fraction of the largest over the profile.
  T speed_fraction = T(0.1);
  /// Bins with a centre below z_min are skipped (e.g. the ones cut by the bottom wall or the fixed layer).
  T z_min = -std::numeric_limits<T>::infinity();

  void validate() const {
    check::in_left_open("bed.speed_fraction", speed_fraction, T(0), T(1));
    if (std::isnan(z_min)) throw InvalidParameter("bed.z_min", "nan", "a number or -inf");
  }
};

template <Scalar T>
struct BedConcentration {
  T concentration = std::numeric_limits<T>::quiet_NaN();  ///< mean concentration of the immobile bins
  int bins = 0;                                           ///< how many bins were averaged
  T max_speed = std::numeric_limits<T>::quiet_NaN();      ///< largest mean grain speed over the profile
  T speed_threshold = std::numeric_limits<T>::quiet_NaN();  ///< speed_fraction * max_speed
  T z_top = std::numeric_limits<T>::quiet_NaN();          ///< centre of the highest immobile bin
};

/// The mean grain speed of a bin is |(u_mean, w_mean)|, the magnitude of its mean velocity. A bin counts
/// as immobile when it holds grains (concentration > 0), its centre is at or above z_min, and either its
/// speed is below speed_fraction * max speed, or it has no free grain-sample and lies below the lowest bin
/// that has one (the fixed layer under the bed). A bin without samples above that - the top of the flow,
/// reached by the spheres of grains whose centres are in the bin below - is not the bed: counting it
/// (as this function did before 2026-12-13) put a near-zero concentration into the bed's mean (0.537
/// instead of 0.565 in the default sheetflow run). Every such bin is averaged, with equal weight; bins
/// holding no grain are ignored. NaN when none qualifies.
template <Scalar T>
BedConcentration<T> bed_concentration(std::span<const GrainProfileRow<T>> rows,
                                      const BedConcentrationParameters<T>& p = {}) {
  p.validate();
  BedConcentration<T> out;
  const auto speed = [](const GrainProfileRow<T>& r) { return std::hypot(r.u_mean, r.w_mean); };
  T vmax = 0;
  bool any = false;
  for (const auto& r : rows)
    if (r.samples > 0 && std::isfinite(speed(r))) {
      vmax = std::max(vmax, speed(r));
      any = true;
    }
  if (!any) vmax = 0;  // only fixed grains: every occupied bin is immobile
  out.max_speed = vmax;
  out.speed_threshold = p.speed_fraction * vmax;
  T lowest_sampled = std::numeric_limits<T>::infinity();
  for (const auto& r : rows)
    if (r.samples > 0) lowest_sampled = std::min(lowest_sampled, r.z);
  T sum = 0;
  for (const auto& r : rows) {
    if (!(r.concentration > T(0)) || r.z < p.z_min) continue;
    if (r.samples > 0 ? !(speed(r) < out.speed_threshold) : !(r.z < lowest_sampled)) continue;
    sum += r.concentration;
    ++out.bins;
    out.z_top = std::isnan(out.z_top) ? r.z : std::max(out.z_top, r.z);
  }
  if (out.bins > 0) out.concentration = sum / T(out.bins);
  return out;
}

}  // namespace demps::diagnostics
