#pragma once
// Student's t distribution: the CDF through the regularized incomplete beta function, and the quantile by
// bisection on the CDF. For the confidence interval of a trend fitted to a few batch means
// (diagnostics/steady_state.hpp), where the normal quantile would be too narrow.
//   F(t; nu) = 1 - I_x(nu/2, 1/2) / 2 for t >= 0, x = nu / (nu + t^2)   (Abramowitz & Stegun 26.7.1, 26.5.27)
//   I_x(a, b) by its continued fraction (A&S 26.5.8), evaluated with the modified Lentz method; for
//   x > (a + 1) / (a + b + 2) through the symmetry I_x(a, b) = 1 - I_{1-x}(b, a), where it converges fast.
#include <cmath>
#include <limits>

namespace demps::diagnostics::detail {

/// Regularized incomplete beta function I_x(a, b), a, b > 0, 0 <= x <= 1.
inline double incomplete_beta(double a, double b, double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  if (x > (a + 1) / (a + b + 2)) return 1 - incomplete_beta(b, a, 1 - x);
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) +
                                b * std::log1p(-x)) / a;
  constexpr double tiny = 1e-300, eps = 1e-15;
  // Lentz: f = 1 / (1 + d1 / (1 + d2 / (1 + ...))), d_{2m+1} = -(a+m)(a+b+m) x / ((a+2m)(a+2m+1)),
  // d_{2m} = m (b-m) x / ((a+2m-1)(a+2m))
  double c = 1, d = 1 - (a + b) * x / (a + 1);
  d = 1 / (std::abs(d) < tiny ? tiny : d);
  double f = d;
  for (int m = 1; m <= 500; ++m) {
    for (int half = 0; half < 2; ++half) {
      const double num = half == 0 ? m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m))
                                   : -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1));
      d = 1 + num * d;
      d = 1 / (std::abs(d) < tiny ? tiny : d);
      c = 1 + num / c;
      if (std::abs(c) < tiny) c = tiny;
      f *= c * d;
      if (half == 1 && std::abs(c * d - 1) < eps) return front * f;
    }
  }
  return front * f;  // not reached for the arguments used here (a, b <= 1e3)
}

/// P(T <= t) for Student's t with nu > 0 degrees of freedom.
inline double student_t_cdf(double t, double nu) {
  const double tail = 0.5 * incomplete_beta(nu / 2, 0.5, nu / (nu + t * t));
  return t >= 0 ? 1 - tail : tail;
}

/// The t with P(T <= t) = p, 0 < p < 1, nu > 0 (bisection to round-off; NaN outside that range).
inline double student_t_quantile(double p, double nu) {
  if (!(p > 0 && p < 1 && nu > 0)) return std::numeric_limits<double>::quiet_NaN();
  if (p < 0.5) return -student_t_quantile(1 - p, nu);
  double lo = 0, hi = 1;
  while (student_t_cdf(hi, nu) < p) hi *= 2;  // nu = 1, p = 1 - 1e-12 needs hi ~ 3e11: 40 doublings
  for (int k = 0; k < 200 && hi - lo > 1e-14 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, nu) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace demps::diagnostics::detail
