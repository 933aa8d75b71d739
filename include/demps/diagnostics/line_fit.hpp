#pragma once
// Least-squares straight line y = a + b x through samples (x, y), accumulated one sample at a time, so that a
// long run can pool every particle of every output step without storing them. Used for the hydrostatic
// pressure line p(z) of the fluid's interior (mps/hydrostatic_line.hpp).
// Sums are taken about the first sample (a shift), which keeps the normal equations well conditioned when
// x is large against its spread (heights in metres far from the origin).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace demps::diagnostics {

class LineFit {
public:
  void add(double x, double y) noexcept {
    if (n_ == 0) {
      x0_ = x;
      y0_ = y;
    }
    const double dx = x - x0_, dy = y - y0_;
    ++n_;
    sx_ += dx;
    sy_ += dy;
    sxx_ += dx * dx;
    sxy_ += dx * dy;
    syy_ += dy * dy;
  }
  std::size_t count() const noexcept { return n_; }
  /// False with fewer than two samples or when every x is the same: no line is defined.
  bool defined() const noexcept { return n_ >= 2 && sxx_ - sx_ * sx_ / double(n_) > 0; }
  /// Slope b; NaN when not defined().
  double slope() const noexcept {
    if (!defined()) return std::numeric_limits<double>::quiet_NaN();
    const double n = double(n_);
    return (sxy_ - sx_ * sy_ / n) / (sxx_ - sx_ * sx_ / n);
  }
  /// The line's value at x; NaN when not defined().
  double value_at(double x) const noexcept {
    const double b = slope();
    const double n = double(n_);
    return y0_ + sy_ / n + b * (x - x0_ - sx_ / n);
  }
  /// Root-mean-square distance of the samples from the line (in y); NaN when not defined(). From a difference
  /// of sums, so accurate to about sqrt(machine epsilon) times the spread of y, not better.
  double residual_rms() const noexcept {
    if (!defined()) return std::numeric_limits<double>::quiet_NaN();
    const double n = double(n_), b = slope();
    const double syy = syy_ - sy_ * sy_ / n, sxy = sxy_ - sx_ * sy_ / n;
    return std::sqrt(std::max(0.0, (syy - b * sxy) / n));
  }

private:
  std::size_t n_ = 0;
  double x0_ = 0, y0_ = 0, sx_ = 0, sy_ = 0, sxx_ = 0, sxy_ = 0, syy_ = 0;
};

}  // namespace demps::diagnostics
