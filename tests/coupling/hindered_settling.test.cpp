// Richardson-Zaki with Rowe's exponent (coupling/hindered_settling.hpp) and the voidage function of Di Felice
// (coupling/di_felice.hpp): their limits and values checked by hand.
#include <demps/coupling/di_felice.hpp>
#include <demps/coupling/hindered_settling.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace demps;

TEST_CASE("Rowe's exponent and the Richardson-Zaki velocity", "[coupling][reference]") {
  CHECK(coupling::rowe_exponent(0.0) == Approx(4.7));
  CHECK(coupling::rowe_exponent(1e12) == Approx(0.41 / 0.175).epsilon(1e-3));
  // the paper's grain: w0 = 0.2326 m/s, d = 3.5 mm, nu = 1e-6: Re = 814, Re^0.75 = 152.4
  const double n = coupling::rowe_exponent(0.2326 * 0.0035 / 1e-6);
  CHECK(n == Approx((4.7 + 0.41 * 152.4) / (1 + 0.175 * 152.4)).epsilon(1e-3));
  CHECK(coupling::richardson_zaki(0.2, 0.0, n) == Approx(0.2));
  CHECK(coupling::richardson_zaki(0.2, 0.3, 2.0) == Approx(0.2 * 0.49));
  CHECK_THROWS_AS(coupling::richardson_zaki(0.2, 1.0, n), InvalidParameter);
  CHECK_THROWS_AS(coupling::richardson_zaki(0.2, -0.1, n), InvalidParameter);
  CHECK_THROWS_AS(coupling::rowe_exponent(-1.0), InvalidParameter);
}

TEST_CASE("Di Felice's exponent and voidage factor", "[coupling][reference]") {
  CHECK(coupling::di_felice_exponent(1e-8) == Approx(3.7).epsilon(1e-6));
  CHECK(coupling::di_felice_exponent(1e9) == Approx(3.7).epsilon(1e-6));
  CHECK(coupling::di_felice_exponent(std::pow(10.0, 1.5)) == Approx(3.05));  // the dip
  CHECK(coupling::di_felice_exponent(800.0) == Approx(3.7 - 0.65 * std::exp(-std::pow(1.5 - std::log10(800.0), 2) / 2)));
  CHECK(coupling::di_felice_factor(1.0, 800.0) == Approx(1.0));  // one grain alone: the single-sphere drag
  CHECK(coupling::di_felice_factor(0.8, 32.0) == Approx(std::pow(0.8, -coupling::di_felice_exponent(32.0))));
  CHECK(coupling::di_felice_factor(0.01, 800.0) == Approx(coupling::di_felice_factor(0.1, 800.0)));  // clamped
  CHECK_THROWS_AS(coupling::di_felice_factor(0.0, 800.0), InvalidParameter);
  CHECK_THROWS_AS(coupling::di_felice_factor(1.2, 800.0), InvalidParameter);
}
