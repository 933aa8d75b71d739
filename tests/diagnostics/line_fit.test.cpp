// LineFit: the least-squares line through pooled samples (diagnostics/line_fit.hpp).
#include <demps/diagnostics/line_fit.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using demps::diagnostics::LineFit;

TEST_CASE("LineFit recovers an exact line, far from the origin", "[diagnostics][line_fit]") {
  LineFit f;
  for (int k = 0; k < 50; ++k) {
    const double x = 1000.0 + 0.001 * k;  // heights far from the origin against their spread
    f.add(x, 3.0 - 2.5 * (x - 1000.0));
  }
  REQUIRE(f.defined());
  CHECK(f.count() == 50);
  CHECK(f.slope() == Approx(-2.5).epsilon(1e-9));
  CHECK(f.value_at(1000.0) == Approx(3.0).epsilon(1e-12));
  CHECK(f.value_at(1000.02) == Approx(3.0 - 0.05).epsilon(1e-12));
  // the residual comes from a difference of sums: exact to about sqrt(eps) of the spread of y (0.12 here)
  CHECK(f.residual_rms() == Approx(0.0).margin(1e-7));
}

TEST_CASE("LineFit: the least-squares line of scattered samples and its residual", "[diagnostics][line_fit]") {
  // y = 1 + 2 x with +-0.5 alternating about it at x = 0, 1, 2, 3: the alternation is not orthogonal to x, so
  // the fit is the normal equations' answer, computed by hand: slope 2 - 0.5*2*(sum of alternating x)/sxx.
  LineFit f;
  const double dy[] = {0.5, -0.5, 0.5, -0.5};
  for (int k = 0; k < 4; ++k) f.add(double(k), 1.0 + 2.0 * k + dy[k]);
  // sxx about the mean 1.5: 5; sum (x - 1.5) dy = (-1.5)(0.5) + (-0.5)(-0.5) + (0.5)(0.5) + (1.5)(-0.5) = -1
  CHECK(f.slope() == Approx(2.0 - 1.0 / 5.0));
  CHECK(f.value_at(1.5) == Approx(1.0 + 3.0));  // the line passes through the centroid
  // residuals y - (4 + 1.8 (x - 1.5)) = 0.2, -0.6, 0.6, -0.2 -> rms sqrt(0.8 / 4)
  CHECK(f.residual_rms() == Approx(std::sqrt(0.2)));
}

TEST_CASE("LineFit is undefined with one sample or a single x", "[diagnostics][line_fit]") {
  LineFit f;
  CHECK_FALSE(f.defined());
  CHECK(std::isnan(f.slope()));
  f.add(1.0, 2.0);
  CHECK_FALSE(f.defined());
  f.add(1.0, 3.0);
  CHECK_FALSE(f.defined());
  CHECK(std::isnan(f.value_at(0.0)));
  CHECK(std::isnan(f.residual_rms()));
  f.add(2.0, 3.0);
  CHECK(f.defined());
}
