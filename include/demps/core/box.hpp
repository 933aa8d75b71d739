#pragma once
// An axis-aligned domain box with per-axis periodic flags and the minimum-image convention.
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"

#include <array>
#include <cmath>

namespace demps {

template <int D, Scalar T>
  requires SpatialDimension<D>
class Box {
public:
  using VecT = Vec<D, T>;

  Box() : lo_(VecT::Zero()), hi_(VecT::Ones()), periodic_{} {}
  /// lo < hi on every axis (finite); periodic[a] makes axis a wrap around with period hi[a] - lo[a].
  Box(const VecT& lo, const VecT& hi, std::array<bool, D> periodic = {}) : lo_(lo), hi_(hi), periodic_(periodic) {
    for (int a = 0; a < D; ++a) {
      check::finite("box.lo", lo[a]);
      check::finite("box.hi", hi[a]);
      if (!(hi[a] > lo[a]))
        throw InvalidParameter(fmt::format("box.hi[{}]", a), fmt::format("{}", hi[a]),
                               fmt::format("> box.lo[{}] = {}", a, lo[a]));
    }
  }

  const VecT& lo() const noexcept { return lo_; }
  const VecT& hi() const noexcept { return hi_; }
  VecT length() const noexcept { return hi_ - lo_; }
  T length(int axis) const noexcept { return hi_[axis] - lo_[axis]; }
  bool periodic(int axis) const noexcept { return periodic_[axis]; }
  const std::array<bool, D>& periodic() const noexcept { return periodic_; }
  bool any_periodic() const noexcept {
    for (bool p : periodic_)
      if (p) return true;
    return false;
  }

  /// The shortest displacement equivalent to d under the periodic axes.
  VecT minimum_image(VecT d) const noexcept {
    for (int a = 0; a < D; ++a)
      if (periodic_[a]) {
        const T L = length(a);
        d[a] -= L * std::round(d[a] / L);
      }
    return d;
  }

  /// minimum_image for the displacement between two nearly wrapped positions (|d[a]| < 1.5 L on every
  /// periodic axis, as between particles wrapped after every move or at every list build): compares instead
  /// of dividing and rounding
  /// (std::round is a library call), for the pair loops. Bit-identical to minimum_image wherever
  /// |d[a]| != L/2, i.e. for every pair closer than half a period.
  VecT nearest_image(VecT d) const noexcept {
    for (int a = 0; a < D; ++a)
      if (periodic_[a]) {
        const T L = length(a);
        if (d[a] > T(0.5) * L) d[a] -= L;
        else if (d[a] < T(-0.5) * L) d[a] += L;
      }
    return d;
  }

  /// Displacement from a to b (b - a) under the minimum-image convention.
  VecT displacement(const VecT& a, const VecT& b) const noexcept { return minimum_image(b - a); }

  /// x with periodic coordinates brought into [lo, hi).
  VecT wrap(VecT x) const noexcept {
    for (int a = 0; a < D; ++a)
      if (periodic_[a]) {
        const T L = length(a);
        T s = x[a] - lo_[a];
        s -= L * std::floor(s / L);
        if (s >= L) s -= L;  // floor rounding can leave s == L
        x[a] = lo_[a] + s;
      }
    return x;
  }

  /// True when x lies in the box on the non-periodic axes (closed interval) and is finite.
  bool contains(const VecT& x) const noexcept {
    for (int a = 0; a < D; ++a) {
      if (!std::isfinite(x[a])) return false;
      if (!periodic_[a] && (x[a] < lo_[a] || x[a] > hi_[a])) return false;
    }
    return true;
  }

private:
  VecT lo_, hi_;
  std::array<bool, D> periodic_;
};

}  // namespace demps
