// SteadyStateDetector on a relaxation curve U (1 - exp(-t / tau)) with and without noise: the verdict, the
// window means against their closed form (geometric sums), the sample at which it turns steady, and the
// edge cases (too few samples, a series at zero, bad parameters).
#include <catch2/catch.hpp>
#include <demps/diagnostics/steady_state.hpp>

#include <cmath>
#include <cstdint>
#include <random>

using namespace demps;
using namespace demps::diagnostics;

namespace {
constexpr double U = 1.0, tau = 1.0, dt = 0.01;
constexpr std::size_t W = 200;

double relax(std::size_t i) { return U * (1 - std::exp(-double(i) * dt / tau)); }

// Mean of exp(-t_i / tau) over the W samples starting at i0 (t_i = i dt): a geometric sum.
double mean_exp(std::size_t i0) {
  const double q = std::exp(-dt / tau);
  return std::exp(-double(i0) * dt / tau) * (1 - std::pow(q, double(W))) / (double(W) * (1 - q));
}

// Closed-form verdict after n samples of the noiseless curve.
bool steady_closed_form(std::size_t n, double tol) {
  const double prev = U * (1 - mean_exp(n - 2 * W)), last = U * (1 - mean_exp(n - W));
  return std::abs(last - prev) <= tol * std::abs(last + prev) / 2;
}

// Portable noise: uniform with standard deviation sigma from mt19937's raw output.
struct Noise {
  std::mt19937 gen{42};
  double sigma;
  double operator()() { return (double(gen()) / 4294967296.0 - 0.5) * sigma * std::sqrt(12.0); }
};
}  // namespace

TEST_CASE("steady state: window means and relative change equal the closed form of the relaxation",
          "[diagnostics][steady_state]") {
  SteadyStateDetector<double> det({.window = W, .tolerance = 0.01});
  for (std::size_t i = 0; i < 500; ++i) det.add(relax(i));
  const auto v = det.verdict();
  REQUIRE(v.ready);
  const double prev = U * (1 - mean_exp(100)), last = U * (1 - mean_exp(300));
  CHECK(v.mean_previous == Approx(prev).epsilon(1e-12));
  CHECK(v.mean_last == Approx(last).epsilon(1e-12));
  CHECK(v.scale == Approx((prev + last) / 2).epsilon(1e-12));
  CHECK(v.relative_change == Approx((last - prev) / ((prev + last) / 2)).epsilon(1e-10));
  CHECK_FALSE(v.steady);
  CHECK(v.samples == 500);
}

TEST_CASE("steady state: the noiseless curve turns steady at the sample the closed form predicts",
          "[diagnostics][steady_state]") {
  for (double tol : {0.05, 0.01, 0.002}) {
    SteadyStateDetector<double> det({.window = W, .tolerance = tol});
    std::size_t first_detected = 0, first_predicted = 0;
    for (std::size_t n = 1; n <= 3000; ++n) {
      det.add(relax(n - 1));
      if (!first_detected && det.steady()) first_detected = n;
      if (!first_predicted && n >= 2 * W && steady_closed_form(n, tol)) first_predicted = n;
    }
    INFO("tolerance " << tol);
    REQUIRE(first_predicted > 2 * W);
    CHECK(first_detected == first_predicted);
  }
}

TEST_CASE("steady state with noise: not yet steady at t = 5 tau, steady at t = 12 tau", "[diagnostics][steady_state]") {
  // sigma = 0.02: the difference of two 200-sample means has sd 0.02 sqrt(2/200) = 0.002, against a
  // threshold 0.01 * ~1 and a deterministic drift of 0.138 (t = 5) or 1.3e-4 (t = 12).
  Noise noise{.sigma = 0.02};
  SteadyStateDetector<double> det({.window = W, .tolerance = 0.01});
  for (std::size_t i = 0; i < 500; ++i) det.add(relax(i) + noise());
  auto v = det.verdict();
  CHECK_FALSE(v.steady);
  CHECK(v.relative_change > 0.1);
  for (std::size_t i = 500; i < 1200; ++i) det.add(relax(i) + noise());
  v = det.verdict();
  CHECK(v.steady);
  CHECK(v.relative_change < 0.01);
  CHECK(v.mean_last == Approx(U * (1 - mean_exp(1000))).margin(4 * 0.02 / std::sqrt(double(W))));
}

TEST_CASE("steady state: fewer than two windows is not ready; a constant is steady at once",
          "[diagnostics][steady_state]") {
  SteadyStateDetector<double> det({.window = 3, .tolerance = 1e-9});
  for (int i = 0; i < 5; ++i) det.add(2.5);
  CHECK_FALSE(det.verdict().ready);
  CHECK_FALSE(det.steady());
  CHECK(std::isnan(det.verdict().mean_last));
  det.add(2.5);
  CHECK(det.steady());
  CHECK(det.verdict().relative_change == 0);
}

TEST_CASE("steady state: the ring buffer keeps exactly the last two windows", "[diagnostics][steady_state]") {
  SteadyStateDetector<double> det({.window = 4, .tolerance = 0.5});
  for (int i = 0; i <= 100; ++i) det.add(double(i));  // last 8 values 93..100
  const auto v = det.verdict();
  CHECK(v.mean_previous == Approx((93 + 94 + 95 + 96) / 4.0));
  CHECK(v.mean_last == Approx((97 + 98 + 99 + 100) / 4.0));
  CHECK(v.steady);  // change 4 against a level of 96.5: 4 % < 50 %
}

TEST_CASE("steady state: a series at zero needs the scale floor", "[diagnostics][steady_state]") {
  // alternating +-1e-3 around 0: the level is 0, every change is infinitely large relative to it ...
  SteadyStateDetector<double> bare({.window = 3, .tolerance = 0.1});
  SteadyStateDetector<double> floored({.window = 3, .tolerance = 0.1, .scale_floor = 0.1});
  for (int i = 0; i < 7; ++i) {
    bare.add(i % 2 ? 1e-3 : -1e-3);
    floored.add(i % 2 ? 1e-3 : -1e-3);
  }
  CHECK_FALSE(bare.steady());
  // ... but judged against 0.1 the change (2/3 e-3 here) is small
  CHECK(floored.steady());
  CHECK(floored.verdict().scale == 0.1);
}

TEST_CASE("steady state refuses bad parameters and non-finite samples", "[diagnostics][steady_state]") {
  CHECK_THROWS_WITH(SteadyStateDetector<double>({.window = 0}), Catch::Contains("steady.window"));
  CHECK_THROWS_WITH(SteadyStateDetector<double>({.window = 2, .tolerance = 0}), Catch::Contains("steady.tolerance"));
  CHECK_THROWS_WITH(SteadyStateDetector<double>({.window = 2, .scale_floor = -1}), Catch::Contains("steady.scale_floor"));
  SteadyStateDetector<double> det({.window = 2});
  CHECK_THROWS_WITH(det.add(std::nan("")), Catch::Contains("finite"));
}
