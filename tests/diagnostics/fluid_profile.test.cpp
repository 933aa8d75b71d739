// FluidProfileAccumulator: TKE (eq. 25) and both Reynolds stresses (eq. 26 as printed, -rho u'v', and the
// channel-flow -rho u'w') from hand-made fluctuations and from a synthetic correlated field with known
// covariance; the spanwise band, the exclude mask, Galilean invariance, 2D, the CSV header.
#include <catch2/catch.hpp>
#include <demps/diagnostics/fluid_profile.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

using namespace demps;
using namespace demps::diagnostics;
using V3 = Vec<3, double>;
using V2 = Vec<2, double>;

TEST_CASE("fluid profile: TKE and Reynolds stresses of a hand-made pair of fluctuations", "[diagnostics][fluid_profile]") {
  // In bin 0, over two samples: (1 + a, b, -a) and (1 - a, -b, a): means (1, 0, 0), <u'^2> = <w'^2> = a^2,
  // <v'^2> = b^2, <u'v'> = a b, <u'w'> = -a^2. rho = 1000.
  const double a = 0.1, b = 0.05, rho = 1000;
  FluidProfileAccumulator<3, double> acc(VerticalBins<double>(0, 1, 2), rho);
  std::vector<V3> x{V3(0, 0, 0.5), V3(0, 0, 1.5)};
  acc.add_sample(x, std::vector<V3>{V3(1 + a, b, -a), V3(7, 7, 7)});
  acc.add_sample(x, std::vector<V3>{V3(1 - a, -b, a), V3(7, 7, 7)});
  const auto r = acc.rows();
  CHECK(r[0].samples == 2);
  CHECK(r[0].u_mean == Approx(1));
  CHECK(r[0].v_mean == Approx(0).margin(1e-15));
  CHECK(r[0].tke == Approx(0.5 * (2 * a * a + b * b)).epsilon(1e-12));
  CHECK(r[0].reynolds_uv == Approx(-rho * a * b).epsilon(1e-12));
  CHECK(r[0].reynolds_uw == Approx(rho * a * a).epsilon(1e-12));
  CHECK(r[0].u_rms == Approx(a).epsilon(1e-12));
  CHECK(r[0].v_rms == Approx(b).epsilon(1e-12));
  CHECK(r[1].tke == 0);  // constant velocity: no fluctuation
  CHECK(r[1].reynolds_uw == 0);
  CHECK(r[1].u_mean == 7);
}

TEST_CASE("fluid profile: a synthetic correlated field gives its known covariances", "[diagnostics][fluid_profile]") {
  // u = U(z) + s_u e1, w = c e1 + s_w e2, v = s_v e3 with independent unit normals e: <u'w'> = s_u c,
  // <w'^2> = c^2 + s_w^2, <u'v'> = 0. The mean U(z) varies between bins, not within (particles at centres).
  std::mt19937 gen(5);
  std::normal_distribution<double> N(0, 1);
  const double su = 0.2, c = -0.08, sw = 0.05, sv = 0.1, rho = 1000;
  FluidProfileAccumulator<3, double> acc(VerticalBins<double>(0, 0.01, 3), rho);
  const int n = 4000;
  std::vector<V3> x(3 * n), v(3 * n);
  for (int s = 0; s < 10; ++s) {
    for (int i = 0; i < 3 * n; ++i) {
      const int k = i % 3;
      x[std::size_t(i)] = V3(0, 0, (k + 0.5) * 0.01);
      const double e1 = N(gen), e2 = N(gen), e3 = N(gen);
      v[std::size_t(i)] = V3(0.5 * (k + 1) + su * e1, sv * e3, c * e1 + sw * e2);
    }
    acc.add_sample(x, v);
  }
  const double tke = 0.5 * (su * su + sv * sv + c * c + sw * sw);
  for (const auto& r : acc.rows()) {
    CHECK(r.samples == 10 * n);
    // standard errors with 40000 samples are about 0.5-1 % of these values; allow 5 %
    CHECK(r.tke == Approx(tke).epsilon(0.05));
    CHECK(r.reynolds_uw == Approx(-rho * su * c).epsilon(0.05));
    CHECK(std::abs(r.reynolds_uv) < 0.05 * rho * su * sv);
  }
  CHECK(acc.rows()[2].u_mean == Approx(1.5).epsilon(0.01));
}

TEST_CASE("fluid profile: fluctuations do not change when a uniform velocity is added (Galilean invariance)",
          "[diagnostics][fluid_profile]") {
  std::mt19937 gen(9);
  std::uniform_real_distribution<double> U(-1, 1);
  FluidProfileAccumulator<3, double> a(VerticalBins<double>(0, 1, 1), 1.0), b(VerticalBins<double>(0, 1, 1), 1.0);
  const V3 shift(3.0, -2.0, 0.5);
  for (int s = 0; s < 20; ++s) {
    std::vector<V3> x(50, V3(0, 0, 0.5)), v(50), w(50);
    for (std::size_t i = 0; i < v.size(); ++i) {
      v[i] = V3(U(gen), U(gen), U(gen));
      w[i] = v[i] + shift;
    }
    a.add_sample(x, v);
    b.add_sample(x, w);
  }
  const auto ra = a.rows()[0], rb = b.rows()[0];
  CHECK(rb.tke == Approx(ra.tke).epsilon(1e-10));
  CHECK(rb.reynolds_uv == Approx(ra.reynolds_uv).epsilon(1e-9));
  CHECK(rb.reynolds_uw == Approx(ra.reynolds_uw).epsilon(1e-9));
  CHECK(rb.u_mean == Approx(ra.u_mean + 3).epsilon(1e-12));
}

TEST_CASE("fluid profile: the spanwise band and the exclude mask select the particles", "[diagnostics][fluid_profile]") {
  // band [0, 0.01): the particle at y = 0.01 is outside; the kind mask (Fluid = 0, Wall = 1, Dummy = 2) drops
  // the wall and dummy particles
  FluidProfileAccumulator<3, double> near(VerticalBins<double>(0, 1, 1), 1.0, SpanwiseBand<double>{0.0, 0.01});
  FluidProfileAccumulator<3, double> all(VerticalBins<double>(0, 1, 1), 1.0);
  std::vector<V3> x{V3(0, 0.005, 0.5), V3(0, 0.01, 0.5), V3(0, 0.002, 0.5), V3(0, 0.003, 0.5)};
  std::vector<V3> v{V3(1, 0, 0), V3(3, 0, 0), V3(100, 0, 0), V3(100, 0, 0)};
  const std::vector<std::uint8_t> kind{0, 0, 1, 2};
  near.add_sample(x, v, kind);
  all.add_sample(x, v, kind);
  CHECK(near.rows()[0].samples == 1);
  CHECK(near.rows()[0].u_mean == 1);
  CHECK(all.rows()[0].samples == 2);
  CHECK(all.rows()[0].u_mean == 2);
  CHECK_THROWS_WITH(all.add_sample(x, v, std::vector<std::uint8_t>{0, 0}), Catch::Contains("exclude"));
  CHECK_THROWS_WITH(all.add_sample(x, std::vector<V3>(3)), Catch::Contains("velocities") && Catch::Contains("positions"));
  CHECK_THROWS_WITH((SpanwiseBand<double>{0.2, 0.1}.validate()), Catch::Contains("band.y_hi"));
  CHECK_THROWS_WITH((FluidProfileAccumulator<3, double>(VerticalBins<double>(0, 1, 1), 0.0)), Catch::Contains("density"));
}

TEST_CASE("fluid profile in 2D: no spanwise component, band must stay unbounded", "[diagnostics][fluid_profile]") {
  FluidProfileAccumulator<2, double> acc(VerticalBins<double>(0, 1, 1), 1000.0);
  acc.add_sample(std::vector<V2>{V2(0, 0.5), V2(1, 0.5)}, std::vector<V2>{V2(1, 0.1), V2(3, -0.1)});
  const auto r = acc.rows()[0];
  CHECK(r.v_mean == 0);
  CHECK(r.reynolds_uv == 0);
  CHECK(r.tke == Approx(0.5 * (1 + 0.01)).epsilon(1e-12));
  CHECK(r.reynolds_uw == Approx(-1000 * (-0.1)).epsilon(1e-12));  // <u'w'> = (-1)(0.1) + (1)(-0.1) over 2
  CHECK_THROWS_WITH((FluidProfileAccumulator<2, double>(VerticalBins<double>(0, 1, 1), 1.0, SpanwiseBand<double>{0, 1})),
                    Catch::Contains("2D"));
}

TEST_CASE("fluid profile CSV: the documented columns, NaN for empty bins", "[diagnostics][fluid_profile]") {
  FluidProfileAccumulator<3, double> acc(VerticalBins<double>(0, 1, 2), 1000.0);
  acc.add_sample(std::vector<V3>{V3(0, 0, 0.5)}, std::vector<V3>{V3(0.5, 0, 0)});
  const auto dir = std::filesystem::temp_directory_path() / ("demps_fluid_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  acc.write_csv(dir / "fluid_centre.csv");
  std::ifstream in(dir / "fluid_centre.csv");
  std::string header, row0, row1;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  CHECK(header.rfind("z,u_mean,v_mean,w_mean,tke,reynolds_uv,reynolds_uw,samples", 0) == 0);
  CHECK(row0.rfind("0.5,0.5,0,0,0,", 0) == 0);
  CHECK(row1.rfind("1.5,nan,nan,nan,nan,nan,nan,0", 0) == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("fluid profile in float: a large mean does not swamp a small fluctuation", "[diagnostics][fluid_profile]") {
  // u = 10 +- 1e-3: in float sums the variance 1e-6 would be lost against 100; the double accumulators keep it
  FluidProfileAccumulator<3, float> acc(VerticalBins<float>(0, 1, 1), 1000.0f);
  std::vector<Vec<3, float>> x(2, Vec<3, float>(0, 0, 0.5f)), v{Vec<3, float>(10.001f, 0, 0), Vec<3, float>(9.999f, 0, 0)};
  for (int s = 0; s < 10000; ++s) acc.add_sample(x, v);
  const double du = (double(10.001f) - double(9.999f)) / 2;
  CHECK(acc.rows()[0].tke == Approx(0.5 * du * du).epsilon(1e-3));
}
