// SteadyStateTest: the trend through batch means against hand-computed least squares, the Student t quantile
// against tables and closed forms, the coverage of the drift's interval on correlated noise (it must hold
// the true drift in about `confidence` of the series), the three verdicts, and the edge cases.
#include <catch2/catch.hpp>
#include <demps/diagnostics/steady_state.hpp>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

using namespace demps;
using namespace demps::diagnostics;

namespace {
// Portable standard normal from mt19937's raw output (Box-Muller), so the seeds give the same series everywhere.
struct Normal {
  std::mt19937 gen;
  explicit Normal(std::uint32_t seed) : gen(seed) {}
  double uniform() { return (double(gen()) + 0.5) / 4294967296.0; }
  double operator()() { return std::sqrt(-2 * std::log(uniform())) * std::cos(2 * M_PI * uniform()); }
};

// x_k = level (1 + drift (t_k - t_0) / W) + AR(1) noise of standard deviation sigma and coefficient phi,
// sampled at t_k = t0 + k dt, k = 0 .. n-1 (W = (n - 1) dt). The true relative drift over the window is
// `drift` relative to the level at the start; relative to the mean level it is drift / (1 + drift / 2).
SteadyStateTest<double> series(SteadyStateParameters<double> p, std::uint32_t seed, std::size_t n, double level,
                               double drift, double sigma, double phi, double t0 = 3.0, double dt = 0.01) {
  SteadyStateTest<double> test(p);
  Normal w(seed);
  double e = sigma * w();
  const double W = double(n - 1) * dt;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = t0 + double(k) * dt;
    test.add(t, level * (1 + drift * (t - t0) / W) + e);
    e = phi * e + std::sqrt(1 - phi * phi) * sigma * w();
  }
  return test;
}
}  // namespace

TEST_CASE("steady state: Student t quantile and CDF against tables and closed forms", "[diagnostics][steady_state]") {
  using detail::student_t_cdf;
  using detail::student_t_quantile;
  // tables (Abramowitz & Stegun 26.10): t_{0.975}(1), t_{0.975}(6), t_{0.95}(6), t_{0.995}(10), t_{0.975}(120)
  CHECK(student_t_quantile(0.975, 1) == Approx(12.7062047).epsilon(1e-8));
  CHECK(student_t_quantile(0.975, 6) == Approx(2.44691185).epsilon(1e-8));
  CHECK(student_t_quantile(0.95, 6) == Approx(1.94318028).epsilon(1e-8));
  CHECK(student_t_quantile(0.995, 10) == Approx(3.16927267).epsilon(1e-8));
  CHECK(student_t_quantile(0.975, 120) == Approx(1.97993041).epsilon(1e-8));
  CHECK(student_t_quantile(0.025, 6) == Approx(-2.44691185).epsilon(1e-8));
  CHECK(std::isnan(student_t_quantile(1.0, 6)));
  CHECK(std::isnan(student_t_quantile(0.5, 0)));
  for (double t : {-30.0, -2.0, -0.3, 0.0, 0.7, 4.0, 100.0}) {
    CHECK(student_t_cdf(t, 1) == Approx(0.5 + std::atan(t) / M_PI).margin(1e-13));        // Cauchy
    CHECK(student_t_cdf(t, 2) == Approx(0.5 + t / (2 * std::sqrt(2 + t * t))).margin(1e-13));  // nu = 2
    CHECK(student_t_cdf(t, 7.5) + student_t_cdf(-t, 7.5) == Approx(1.0).margin(1e-14));
  }
  CHECK(student_t_cdf(1.959963985, 1e6) == Approx(0.975).margin(1e-6));  // the normal limit
}

TEST_CASE("steady state: the trend through batch means equals hand-computed least squares",
          "[diagnostics][steady_state]") {
  SECTION("one sample per batch: the plain line through (0,1), (1,3), (2,2), (3,4)") {
    SteadyStateTest<double> test({.batches = 4, .tolerance = 0.1});
    for (auto [t, x] : {std::pair{0.0, 1.0}, {1.0, 3.0}, {2.0, 2.0}, {3.0, 4.0}}) test.add(t, x);
    const auto v = test.verdict();
    // b = 4 / 5; residuals -0.3, 0.9, -0.9, 0.3; s^2 = 1.8 / 2; se(b) = sqrt(0.9 / 5); W = 3; mean 2.5
    CHECK(v.mean == Approx(2.5));
    CHECK(v.window == Approx(3.0));
    CHECK(v.drift == Approx(0.8 * 3 / 2.5).epsilon(1e-13));
    CHECK(v.drift_error == Approx(std::sqrt(0.18) * 3 / 2.5).epsilon(1e-13));
    CHECK(v.half_width == Approx(detail::student_t_quantile(0.95, 2) * std::sqrt(0.18) * 3 / 2.5).epsilon(1e-12));
    CHECK(v.batch_lag1 == Approx(-1.35 / 1.8).epsilon(1e-13));
    CHECK(v.steadiness == Steadiness::undetermined);  // 0.96 +- 0.51 x 2.92 = 1.49 straddles 0.1
  }
  SECTION("uneven batches: x = t^2 at t = 0..9 in 3 batches of 3, 3 and 4 samples") {
    SteadyStateTest<double> test({.batches = 3, .tolerance = 10.0});
    for (int k = 0; k < 10; ++k) test.add(double(k), double(k * k));
    const auto v = test.verdict();
    // batch means (1, 5/3), (4, 50/3), (7.5, 57.5)
    const std::vector<double> tb{1, 4, 7.5}, xb{5.0 / 3, 50.0 / 3, 57.5};
    const double tm = (1 + 4 + 7.5) / 3, xm = (xb[0] + xb[1] + xb[2]) / 3;
    double stt = 0, stx = 0;
    for (int j = 0; j < 3; ++j) {
      stt += (tb[j] - tm) * (tb[j] - tm);
      stx += (tb[j] - tm) * (xb[j] - xm);
    }
    double srr = 0;
    for (int j = 0; j < 3; ++j) srr += std::pow(xb[j] - xm - stx / stt * (tb[j] - tm), 2);
    CHECK(v.mean == Approx(28.5));
    CHECK(v.drift == Approx(stx / stt * 9 / 28.5).epsilon(1e-13));
    CHECK(v.drift_error == Approx(std::sqrt(srr / 1 / stt) * 9 / 28.5).epsilon(1e-12));
  }
}

TEST_CASE("steady state: a noiseless line is judged by its exact drift", "[diagnostics][steady_state]") {
  for (double slope : {0.0, 0.01, 0.04, -0.04, 0.2}) {
    SteadyStateTest<double> test({.batches = 8, .tolerance = 0.1});
    for (int k = 0; k <= 400; ++k) test.add(4 + 0.01 * k, 1 + slope * (0.01 * k - 2));  // mean 1, window 4
    const auto v = test.verdict();
    CHECK(v.drift == Approx(4 * slope).margin(1e-12));
    CHECK(v.half_width == Approx(0).margin(1e-12));
    CHECK(v.steadiness == (std::abs(4 * slope) <= 0.1 ? Steadiness::steady : Steadiness::drifting));
  }
}

TEST_CASE("steady state: the drift's interval covers the true drift at its confidence on correlated noise",
          "[diagnostics][steady_state]") {
  // AR(1) with phi = 0.9 (integrated correlation time 19 samples) in batches of 100 samples: nearly
  // independent batch means. 400 series each; the binomial spread of the coverage is 0.015.
  const SteadyStateParameters<double> p{.batches = 8, .tolerance = 0.1, .confidence = 0.9};
  for (double drift : {0.0, 0.05}) {
    int covered = 0;
    const double true_rel = drift / (1 + drift / 2);
    for (std::uint32_t seed = 1; seed <= 400; ++seed) {
      const auto v = series(p, seed, 800, 1.0, drift, 0.05, 0.9).verdict();
      covered += std::abs(v.drift - true_rel) <= v.half_width;
    }
    INFO("drift " << drift << ": " << covered << " of 400 intervals cover it");
    CHECK(covered >= 342);  // 0.855 = 0.9 - 3 spreads
    CHECK(covered <= 378);  // 0.945
  }
}

TEST_CASE("steady state: steady, drifting and undetermined as the noise and the drift say",
          "[diagnostics][steady_state]") {
  const SteadyStateParameters<double> p{.batches = 8, .tolerance = 0.1};
  int undetermined = 0;
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    CAPTURE(seed);
    CHECK(series(p, seed, 800, 1.0, 0.0, 0.01, 0.9).verdict().steadiness == Steadiness::steady);
    CHECK(series(p, seed, 800, 1.0, 0.4, 0.01, 0.9).verdict().steadiness == Steadiness::drifting);
    // sigma 0.3: the interval is wider than the tolerance, so never steady; a chance drift of the noise
    // beyond 0.1 + h happens in a few per cent of the series (it is then called drifting)
    const auto noisy = series(p, seed, 800, 1.0, 0.0, 0.3, 0.9).verdict();
    CHECK(noisy.half_width > 0.1);
    CHECK(noisy.steadiness != Steadiness::steady);
    undetermined += noisy.steadiness == Steadiness::undetermined;
  }
  CHECK(undetermined >= 17);
  // a negative level: the drift is measured against |mean|
  const auto v = series(p, 3, 800, -2.0, 0.4, 0.01, 0.9).verdict();
  CHECK(v.drift == Approx(-0.4 / 1.2).margin(0.02));
  CHECK(v.steadiness == Steadiness::drifting);
}

TEST_CASE("steady state: batches shorter than the correlation time show in the residuals' lag-1 correlation",
          "[diagnostics][steady_state]") {
  const SteadyStateParameters<double> p{.batches = 32};
  double short_corr = 0, long_corr = 0;
  for (std::uint32_t seed = 1; seed <= 100; ++seed) {
    short_corr += series(p, seed, 3200, 1.0, 0.0, 0.05, 0.5).verdict().batch_lag1 / 100;   // batches 100 >> 3
    long_corr += series(p, seed, 3200, 1.0, 0.0, 0.05, 0.995).verdict().batch_lag1 / 100;  // 100 << 400
  }
  INFO("mean lag-1 correlation: " << short_corr << " (short correlation), " << long_corr << " (long)");
  CHECK(std::abs(short_corr) < 0.1);
  CHECK(long_corr > 0.4);
}

TEST_CASE("steady state: too few samples, the scale floor, reset and bad input", "[diagnostics][steady_state]") {
  SteadyStateTest<double> test({.batches = 4});
  CHECK(test.verdict().steadiness == Steadiness::too_few_samples);
  for (int k = 0; k < 3; ++k) test.add(double(k), 1.0);
  CHECK(test.verdict().steadiness == Steadiness::too_few_samples);
  CHECK(test.verdict().mean == Approx(1.0));
  test.add(3.0, 1.0);
  CHECK(test.verdict().steadiness == Steadiness::steady);
  CHECK(test.verdict().drift == 0.0);
  test.reset();
  CHECK(test.samples() == 0);

  // a series at 0 with a tiny drift: drifting against its own |mean| (1e-6 level), steady against a floor
  SteadyStateTest<double> bare({.batches = 4, .tolerance = 0.1}), floored({.batches = 4, .tolerance = 0.1, .scale_floor = 0.01});
  for (int k = 0; k < 40; ++k) {
    bare.add(double(k), 1e-6 + 1e-7 * k);
    floored.add(double(k), 1e-6 + 1e-7 * k);
  }
  CHECK(bare.verdict().steadiness == Steadiness::drifting);
  CHECK(floored.verdict().steadiness == Steadiness::steady);
  CHECK(floored.verdict().scale == 0.01);
  SteadyStateTest<double> zero({.batches = 3});
  for (int k = 0; k < 6; ++k) zero.add(double(k), 0.0);
  CHECK(zero.verdict().steadiness == Steadiness::too_few_samples);  // no level to measure a drift against

  CHECK_THROWS_WITH(SteadyStateTest<double>({.batches = 2}), Catch::Contains("steady.batches"));
  CHECK_THROWS_WITH(SteadyStateTest<double>({.tolerance = 0}), Catch::Contains("steady.tolerance"));
  CHECK_THROWS_WITH(SteadyStateTest<double>({.confidence = 1}), Catch::Contains("steady.confidence"));
  CHECK_THROWS_WITH(SteadyStateTest<double>({.scale_floor = -1}), Catch::Contains("steady.scale_floor"));
  CHECK_THROWS_WITH(test.add(0.0, std::nan("")), Catch::Contains("finite"));
  test.add(1.0, 1.0);
  CHECK_THROWS_WITH(test.add(1.0, 1.0), Catch::Contains("later"));
  CHECK(to_string(Steadiness::undetermined) == std::string("undetermined"));
}

TEST_CASE("steady state: float samples are judged like double ones", "[diagnostics][steady_state]") {
  SteadyStateTest<float> f({.batches = 8});
  SteadyStateTest<double> d({.batches = 8});
  Normal w(9);
  for (int k = 0; k < 800; ++k) {
    const float t = 1.0f + 0.01f * float(k), x = float(0.03 + 0.002 * w());
    f.add(t, x);
    d.add(double(t), double(x));
  }
  CHECK(f.verdict().drift == Approx(d.verdict().drift).margin(1e-5));
  CHECK(f.verdict().steadiness == d.verdict().steadiness);
}
