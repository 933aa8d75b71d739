// The lens volume of two balls against direct quadrature, its limits and its continuity; the fluid
// particle's ball has the volume l0^D.
#include <demps/coupling/overlap.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace demps;
using namespace demps::coupling;

namespace {
/// Midpoint-rule volume of the intersection of a ball of radius R at the origin and one of radius r at
/// (d, 0[, 0]), on an n^D grid over the lens' bounding box (x in [d - r, min(R, d + r)], |y|, |z| <= r).
template <int D>
double quadrature(double R, double r, double d, int n) {
  const double lo = std::max(d - r, -R), hx = (std::min(R, d + r) - lo) / n, h = 2 * r / n;
  double v = 0;
  if constexpr (D == 3) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          const double x = lo + (i + 0.5) * hx, y = -r + (j + 0.5) * h, z = -r + (k + 0.5) * h;
          if (x * x + y * y + z * z < R * R && (x - d) * (x - d) + y * y + z * z < r * r) v += hx * h * h;
        }
  } else {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double x = lo + (i + 0.5) * hx, y = -r + (j + 0.5) * h;
        if (x * x + y * y < R * R && (x - d) * (x - d) + y * y < r * r) v += hx * h;
      }
  }
  return v;
}
}  // namespace

TEST_CASE("lens volume agrees with quadrature in 3D", "[coupling][overlap]") {
  const double R = 0.5, r = fluid_particle_radius<3, double>(1.0);  // a grain of d = l0 and a fluid particle
  for (double d : {0.05, 0.2, 0.5, 0.8, 1.0}) {
    const double exact = lens_volume<3, double>(R, r, d);
    const double q = quadrature<3>(R, r, d, 160);
    INFO("d = " << d << " exact " << exact << " quadrature " << q);
    CHECK(exact == Approx(q).epsilon(4e-3));
  }
}

TEST_CASE("lens area agrees with quadrature in 2D", "[coupling][overlap]") {
  const double R = 0.5, r = fluid_particle_radius<2, double>(1.0);
  for (double d : {0.05, 0.3, 0.6, 0.9, 1.05}) {
    const double exact = lens_volume<2, double>(R, r, d);
    const double q = quadrature<2>(R, r, d, 2000);
    INFO("d = " << d << " exact " << exact << " quadrature " << q);
    CHECK(exact == Approx(q).epsilon(1e-3));
  }
}

TEMPLATE_TEST_CASE_SIG("lens volume limits and continuity", "[coupling][overlap]", ((int D), D), 2, 3) {
  const double R = 0.5, r = 0.3;
  CHECK(lens_volume<D, double>(R, r, R + r) == 0.0);
  CHECK(lens_volume<D, double>(R, r, 2.0) == 0.0);
  CHECK(lens_volume<D, double>(R, r, 0.0) == Approx(ball_volume<D, double>(r)));
  CHECK(lens_volume<D, double>(r, R, 0.1) == Approx(ball_volume<D, double>(r)));  // symmetric in the radii
  // continuous where the formula switches (contained -> lens -> apart)
  const double eps = 1e-7;
  CHECK(lens_volume<D, double>(R, r, R - r + eps) == Approx(ball_volume<D, double>(r)).epsilon(1e-5));
  CHECK(lens_volume<D, double>(R, r, R + r - eps) == Approx(0.0).margin(1e-9));
  // decreasing with distance
  double last = ball_volume<D, double>(r);
  for (double d = 0; d < R + r; d += 0.01) {
    const double v = lens_volume<D, double>(R, r, d);
    CHECK(v <= last + 1e-15);
    last = v;
  }
}

TEMPLATE_TEST_CASE_SIG("a fluid particle's ball has the volume l0^D", "[coupling][overlap]", ((int D), D), 2, 3) {
  for (double l0 : {0.001, 0.0035, 1.0})
    CHECK(ball_volume<D, double>(fluid_particle_radius<D, double>(l0)) == Approx(std::pow(l0, D)).epsilon(1e-12));
}
