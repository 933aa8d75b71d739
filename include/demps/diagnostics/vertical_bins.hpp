#pragma once
// The geometry of a vertical profile: uniform bins in height (the vertical axis is the last coordinate,
// D - 1) and the channel section they span (streamwise length along x, spanwise width along y in 3D).
// Every profile of the paper's Figs. 5-13 is a function of z on such bins.
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace demps::diagnostics {

/// count bins [z0 + k dz, z0 + (k+1) dz), k = 0 .. count-1. Validated on construction.
template <Scalar T>
class VerticalBins {
public:
  /// z0 finite, dz finite and > 0, count >= 1, and the top z0 + count dz finite.
  VerticalBins(T z0, T dz, int count) : z0_(z0), dz_(dz), count_(count) {
    check::finite("bins.z0", z0);
    check::positive("bins.dz", dz);
    if (count < 1) throw InvalidParameter("bins.count", fmt::format("{}", count), "an integer >= 1");
    if (!std::isfinite(static_cast<double>(z0 + T(count) * dz)))
      throw InvalidParameter("bins.count", fmt::format("{}", count),
                             fmt::format("a value with z0 + count dz finite (dz = {})", dz));
  }

  T z0() const noexcept { return z0_; }
  T dz() const noexcept { return dz_; }
  int count() const noexcept { return count_; }
  /// Upper end of the last bin, z0 + count dz.
  T top() const noexcept { return z0_ + T(count_) * dz_; }
  T lower(int k) const noexcept { return z0_ + T(k) * dz_; }
  T upper(int k) const noexcept { return z0_ + T(k + 1) * dz_; }
  /// Centre of bin k, the z written to the profile files.
  T centre(int k) const noexcept { return z0_ + (T(k) + T(0.5)) * dz_; }

  /// The bin holding z, or -1 when z is below z0, at or above top(), or not finite.
  int bin_of(T z) const noexcept {
    const T s = (z - z0_) / dz_;
    if (!(s >= T(0) && s < T(count_))) return -1;  // also rejects NaN
    const int k = static_cast<int>(s);
    return k < count_ ? k : -1;  // s just below count may round up
  }

private:
  T z0_, dz_;
  int count_;
};

/// The channel section a profile averages over: the slab of bin k has volume dz * length * width (3D) or
/// area dz * length (2D). x_lo and periodic place the streamwise extent for the side-view raster (eq. 24).
template <Scalar T>
struct ChannelSection {
  T x_lo = 0;            ///< streamwise start of the domain [m]
  T length = 0;          ///< streamwise length L_x [m], > 0
  T width = 0;           ///< spanwise width L_y [m], > 0 in 3D; unused in 2D
  bool periodic_x = true;  ///< the streamwise axis wraps (the paper's periodic channel)

  template <int D>
  void validate() const {
    check::finite("section.x_lo", x_lo);
    check::positive("section.length", length);
    if constexpr (D == 3) check::positive("section.width", width);
  }
  /// Length x width in 3D, length in 2D: the slab measure per unit bin height.
  template <int D>
  T cross_section() const noexcept {
    if constexpr (D == 3)
      return length * width;
    else
      return length;
  }
};

}  // namespace demps::diagnostics
