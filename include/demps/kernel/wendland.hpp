#pragma once
// The fifth-order (quintic polynomial, C2) Wendland (1995) function, as the enhanced MPS of the paper uses
// (text after eq. 11): w(r) = (1 - q)^4 (1 + 4q), q = r/re < 1, unnormalised (MPS divides by n0).
// dw/dr = -20 q (1 - q)^3 / re ; d2w/dr2 = -20 (1 - q)^2 (1 - 4q) / re^2. All three vanish at q = 1, so the
// weight enters and leaves a neighbourhood smoothly; w is finite at r = 0 (w = 1).
#include "demps/core/errors.hpp"
#include "demps/core/types.hpp"

namespace demps::kernel {

template <int D, Scalar T>
  requires SpatialDimension<D>
class Wendland {
public:
  using scalar = T;
  static constexpr int dim = D;
  static constexpr const char* name = "Wendland";

  explicit Wendland(T re) : re_(re), inv_re_(T(1) / re) { check::positive("kernel radius re", re); }

  T radius() const noexcept { return re_; }
  T w(T r) const noexcept {
    if (!(r < re_)) return T(0);  // test r, not q: r * (1/re) may round below 1 at r = re
    const T q = r * inv_re_;
    const T a = T(1) - q, a2 = a * a;
    return a2 * a2 * (T(1) + T(4) * q);
  }
  T dw(T r) const noexcept {
    if (!(r < re_)) return T(0);  // test r, not q: r * (1/re) may round below 1 at r = re
    const T q = r * inv_re_;
    const T a = T(1) - q;
    return T(-20) * q * a * a * a * inv_re_;
  }
  T d2w(T r) const noexcept {
    if (!(r < re_)) return T(0);  // test r, not q: r * (1/re) may round below 1 at r = re
    const T q = r * inv_re_;
    const T a = T(1) - q;
    return T(-20) * a * a * (T(1) - T(4) * q) * inv_re_ * inv_re_;
  }
  /// w'/r = -20 (1 - q)^3 / re^2: a polynomial, no division (kernel_concept.hpp, dw_over_r).
  T dw_over_r(T r) const noexcept {
    if (!(r < re_)) return T(0);
    const T a = T(1) - r * inv_re_;
    return T(-20) * a * a * a * inv_re_ * inv_re_;
  }
  /// w'' + (D - 1) w'/r = -20 (1 - q)^2 (D - (D + 3) q) / re^2 (kernel_concept.hpp, radial_laplacian).
  T radial_laplacian(T r) const noexcept {
    if (!(r < re_)) return T(0);
    const T q = r * inv_re_;
    const T a = T(1) - q;
    return T(-20) * a * a * (T(D) - T(D + 3) * q) * inv_re_ * inv_re_;
  }

private:
  T re_, inv_re_;
};

}  // namespace demps::kernel
