// GrainProfileAccumulator: hand-computed means, rms, collision rate and force split on a few grains over
// two samples; the exclusion of fixed grains; concentrations on a simple cubic packing; the CSV file.
#include <catch2/catch.hpp>
#include <demps/diagnostics/grain_profile.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

using namespace demps;
using namespace demps::diagnostics;
using std::numbers::pi;
using V3 = Vec<3, double>;
using V2 = Vec<2, double>;

namespace {
struct Sample {
  std::vector<V3> x, v, fc, ff, fg;
  std::vector<double> r;
  std::vector<std::uint8_t> fixed;
  std::vector<std::int64_t> coll;
  void add(V3 xi, V3 vi, bool fx, V3 c, V3 f, V3 g, std::int64_t n, double ri = 0.1) {
    x.push_back(xi), v.push_back(vi), fixed.push_back(fx), fc.push_back(c), ff.push_back(f), fg.push_back(g);
    coll.push_back(n), r.push_back(ri);
  }
  void into(GrainProfileAccumulator<3, double>& acc, double dt) const {
    acc.add_sample(x, v, r, fixed, fc, ff, fg, coll, dt);
  }
};

std::filesystem::path temp_dir() {
  auto p = std::filesystem::temp_directory_path() / ("demps_diag_" + std::to_string(::getpid()));
  std::filesystem::create_directories(p);
  return p;
}
}  // namespace

TEST_CASE("grain profile: means, rms, collision rate and forces by hand over two samples", "[diagnostics][grain_profile]") {
  // Bins [0,1), [1,2), [2,3); slab volume = 1 * 2 * 3 = 6; all grains r = 0.1 at distinct x (all seen).
  const ChannelSection<double> sec{.x_lo = 0, .length = 2, .width = 3};
  GrainProfileAccumulator<3, double> acc(VerticalBins<double>(0, 1, 3), sec);
  const V3 O = V3::Zero();
  Sample s1, s2;
  // bin 0: A and B free, C fixed (huge values that must not show up), bin 1: D free.
  s1.add(V3(0.2, 0.5, 0.5), V3(1, 7, 0.5), false, V3(1, 0, 2), V3(0.5, 0, 1), V3(0.25, 0, -4), 2);       // A
  s1.add(V3(0.6, 0.5, 0.5), V3(3, 7, -0.5), false, V3(-1, 0, 0), V3(0.5, 0, 1), V3(0.25, 0, -4), 0);     // B
  s1.add(V3(1.0, 0.5, 0.5), V3(100, 0, 100), true, V3(1e3, 0, 1e3), V3(1e3, 0, 0), V3(1e3, 0, 0), 50);  // C
  s1.add(V3(1.4, 0.5, 1.5), V3(2, 0, 0), false, O, O, V3(0, 0, -1), 1);                                  // D
  s2 = s1;
  s2.v[0] = V3(2, 0, 1.5);  // A
  s2.v[1] = V3(4, 0, -1.5);  // B
  s2.coll = {1, 1, 50, 3};
  s2.fc[1] = V3(-3, 0, 0);
  s1.into(acc, 0.5);
  s2.into(acc, 0.5);
  REQUIRE(acc.samples() == 2);
  const auto rows = acc.rows();
  REQUIRE(rows.size() == 3);
  const auto& b0 = rows[0];
  CHECK(b0.z == 0.5);
  CHECK(b0.samples == 4);                      // A, B twice; C excluded
  CHECK(b0.u_mean == Approx(2.5));             // (1 + 3 + 2 + 4) / 4
  CHECK(b0.u_rms == Approx(std::sqrt(1.25)));  // sqrt((1 + 9 + 4 + 16) / 4 - 2.5^2)
  CHECK(b0.w_mean == Approx(0.0).margin(1e-15));
  CHECK(b0.w_rms == Approx(std::sqrt((0.25 + 0.25 + 2.25 + 2.25) / 4)));
  CHECK(b0.collision_rate == Approx(2.0));     // (2 + 0 + 1 + 1) collisions / (4 grain-samples * 0.5 s)
  CHECK(b0.f_contact_x == Approx(-0.5));       // (1 - 1 + 1 - 3) / 4
  CHECK(b0.f_fluid_x == Approx(0.5));
  CHECK(b0.f_gravity_x == Approx(0.25));
  CHECK(b0.f_total_x == Approx(0.25));         // -0.5 + 0.5 + 0.25
  CHECK(b0.f_total_z == Approx((2 + 1 - 4 + 0 + 1 - 4) / 2.0));  // A: -1, B: -3 each sample
  // concentrations include the fixed grain: 3 grains of volume V in a slab of 6
  const double V = 4.0 / 3 * pi * 1e-3;
  CHECK(b0.concentration == Approx(3 * V / 6).epsilon(1e-13));
  CHECK(b0.grains_mean == 3);
  CHECK(b0.visible_mean == 3);
  CHECK(b0.concentration_side == Approx(V * std::pow(3 / (2 * 0.93), 1.5)).epsilon(1e-13));  // A = 1 * 2
  const auto& b1 = rows[1];
  CHECK(b1.samples == 2);
  CHECK(b1.u_mean == 2);
  CHECK(b1.u_rms == 0);
  CHECK(b1.collision_rate == Approx(4.0));  // (1 + 3) / (2 * 0.5)
  CHECK(b1.f_total_z == -1);
  CHECK(b1.concentration == Approx(V / 6).epsilon(1e-13));
  const auto& b2 = rows[2];  // empty: no samples, statistics NaN, concentrations 0
  CHECK(b2.samples == 0);
  CHECK(std::isnan(b2.u_mean));
  CHECK(std::isnan(b2.collision_rate));
  CHECK(b2.concentration == 0);
  CHECK(b2.concentration_side == 0);

  acc.reset();
  CHECK(acc.samples() == 0);
  CHECK(acc.rows()[0].samples == 0);
  CHECK(std::isnan(acc.rows()[0].concentration));
}

TEST_CASE("grain profile: a grain hidden behind another counts in the true, not the side-view concentration",
          "[diagnostics][grain_profile]") {
  const ChannelSection<double> sec{.x_lo = 0, .length = 2, .width = 3};
  GrainProfileAccumulator<3, double> acc(VerticalBins<double>(0, 1, 1), sec, SideViewParameters<double>{.chi = 1});
  Sample s;
  const V3 O = V3::Zero();
  s.add(V3(1, 0.1, 0.5), O, false, O, O, O, 0);
  s.add(V3(1, 0.5, 0.5), O, false, O, O, O, 0);  // directly behind
  s.into(acc, 1.0);
  const auto r = acc.rows()[0];
  const double V = 4.0 / 3 * pi * 1e-3;
  CHECK(r.concentration == Approx(2 * V / 6).epsilon(1e-13));
  CHECK(r.visible_mean == 1);
  CHECK(r.concentration_side == Approx(V * std::pow(1 / 2.0, 1.5)).epsilon(1e-13));
  CHECK(acc.side_view_pixel() == Approx(0.1 / 4));
}

TEST_CASE("grain profile on a simple cubic packing: pi/6 true, pi/(6 chi^1.5) side view", "[diagnostics][grain_profile]") {
  const double d = 3.5e-3;
  const int nx = 8, ny = 5, nz = 6;
  Sample s;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        s.add(V3((i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d), V3(k, 0, 0), k == 0, V3::Zero(), V3::Zero(),
              V3::Zero(), 0, d / 2);
  const ChannelSection<double> sec{.x_lo = 0, .length = nx * d, .width = ny * d};
  GrainProfileAccumulator<3, double> acc(VerticalBins<double>(0, d, nz), sec);
  for (int t = 0; t < 3; ++t) s.into(acc, 0.1);
  for (const auto& r : acc.rows()) {
    CHECK(r.concentration == Approx(pi / 6).epsilon(1e-12));
    CHECK(r.concentration_side == Approx(pi / (6 * std::pow(0.93, 1.5))).epsilon(1e-12));
    CHECK(r.grains_mean == nx * ny);
    CHECK(r.visible_mean == nx);
  }
  CHECK(acc.rows()[0].samples == 0);  // the fixed layer
  CHECK(acc.rows()[3].u_mean == 3);
}

TEST_CASE("grain profile in 2D: area fraction and the centre count", "[diagnostics][grain_profile]") {
  const ChannelSection<double> sec{.x_lo = 0, .length = 4};
  GrainProfileAccumulator<2, double> acc(VerticalBins<double>(0, 1, 2), sec);
  std::vector<V2> x{V2(0.5, 0.5), V2(1.5, 0.5), V2(2.5, 1.5)}, v(3, V2(1, 0)), f(3, V2::Zero());
  std::vector<double> r{0.5, 0.5, 0.5};
  std::vector<std::uint8_t> fixed(3, 0);
  std::vector<std::int64_t> coll(3, 0);
  acc.add_sample(x, v, r, fixed, f, f, f, coll, 1.0);
  const auto rows = acc.rows();
  CHECK(rows[0].concentration == Approx(2 * pi * 0.25 / 4).epsilon(1e-13));
  CHECK(rows[0].concentration_side == Approx(2 * pi * 0.25 / 4).epsilon(1e-13));  // every disc is seen
  CHECK(rows[1].concentration == Approx(pi * 0.25 / 4).epsilon(1e-13));
}

TEST_CASE("grain profile: profiles.csv has the documented columns and the rows' values", "[diagnostics][grain_profile]") {
  const ChannelSection<double> sec{.x_lo = 0, .length = 2, .width = 3};
  GrainProfileAccumulator<3, double> acc(VerticalBins<double>(0, 1, 2), sec);
  Sample s;
  s.add(V3(1, 0.5, 0.5), V3(0.75, 0, 0.125), false, V3(1, 0, 0), V3(2, 0, 0), V3(0, 0, -3), 4);
  s.into(acc, 2.0);
  const auto path = temp_dir() / "profiles.csv";
  acc.write_csv(path);
  std::ifstream in(path);
  std::string header, row0, row1, extra;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  CHECK_FALSE(std::getline(in, extra));
  CHECK(header.rfind("z,u_mean,w_mean,u_rms,w_rms,concentration,concentration_side,collision_rate,f_contact_x,"
                     "f_fluid_x,f_gravity_x,f_total_x,f_total_z,samples",
                     0) == 0);
  std::vector<double> vals;
  std::stringstream ss(row0);
  for (std::string cell; std::getline(ss, cell, ',');) vals.push_back(std::stod(cell));
  REQUIRE(vals.size() == GrainProfileAccumulator<3, double>::csv_header().size());
  CHECK(vals[0] == 0.5);
  CHECK(vals[1] == 0.75);
  CHECK(vals[2] == 0.125);
  CHECK(vals[7] == 2.0);   // 4 collisions in 2 s
  CHECK(vals[11] == 3.0);  // f_total_x
  CHECK(vals[12] == -3.0);
  CHECK(vals[13] == 1.0);
  CHECK(row1.rfind("1.5,nan,nan", 0) == 0);
  std::filesystem::remove_all(path.parent_path());
}

TEST_CASE("grain profile refuses unequal spans, bad intervals and negative collision counts", "[diagnostics][grain_profile]") {
  const ChannelSection<double> sec{.x_lo = 0, .length = 2, .width = 3};
  GrainProfileAccumulator<3, double> acc(VerticalBins<double>(0, 1, 2), sec);
  Sample s;
  s.add(V3(1, 0.5, 0.5), V3::Zero(), false, V3::Zero(), V3::Zero(), V3::Zero(), 0);
  s.add(V3(1.5, 0.5, 0.5), V3::Zero(), false, V3::Zero(), V3::Zero(), V3::Zero(), 0);
  Sample bad = s;
  bad.ff.pop_back();
  CHECK_THROWS_WITH(bad.into(acc, 1.0), Catch::Contains("fluid_force") && Catch::Contains("positions"));
  CHECK_THROWS_WITH(s.into(acc, 0.0), Catch::Contains("sample_interval_seconds"));
  bad = s;
  bad.coll[1] = -1;
  CHECK_THROWS_WITH(bad.into(acc, 1.0), Catch::Contains("collisions_since_last_sample[1]"));
  CHECK(acc.samples() == 0);  // nothing half-added
  CHECK_THROWS_WITH((GrainProfileAccumulator<3, double>(VerticalBins<double>(0, 1, 2), ChannelSection<double>{.length = 1})),
                    Catch::Contains("section.width"));
}

TEST_CASE("grain profile in float: same code, double accumulators, pi/6 on the lattice", "[diagnostics][grain_profile]") {
  using V3f = Vec<3, float>;
  const float d = 3.5e-3f;
  std::vector<V3f> x, v, f;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 5; ++i) x.emplace_back((i + 0.5f) * d, (j + 0.5f) * d, (k + 0.5f) * d);
  v.assign(x.size(), V3f(0.25f, 0, 0));
  f.assign(x.size(), V3f::Zero());
  const std::vector<float> r(x.size(), d / 2);
  const std::vector<std::uint8_t> fixed(x.size(), 0);
  const std::vector<std::int64_t> coll(x.size(), 1);
  GrainProfileAccumulator<3, float> acc(VerticalBins<float>(0, d, 4),
                                        ChannelSection<float>{.x_lo = 0, .length = 5 * d, .width = 3 * d});
  for (int s = 0; s < 1000; ++s) acc.add_sample(x, v, r, fixed, f, f, f, coll, 1e-3f);
  for (const auto& row : acc.rows()) {
    CHECK(row.concentration == Approx(pi / 6).epsilon(1e-5));
    CHECK(row.u_mean == 0.25f);
    CHECK(row.collision_rate == Approx(1000).epsilon(1e-5));
  }
}

TEST_CASE("grain profile: the side-view window of eq. (24) averages the layers of a packing", "[diagnostics][grain_profile]") {
  // Simple cubic packing of spacing d seen face on, bins of d/4: only one bin in four holds the centres of a
  // layer, so per bin eq. (24) swings between 0 and 4^1.5 = 8 times the packing's value. A window of one
  // diameter (four bins) holds one layer wherever it is centred: pi/(6 chi^1.5) in every interior bin.
  const double d = 0.1, chi = 0.93;
  const int layers = 6, n = 8;
  const ChannelSection<double> sec{.x_lo = 0, .length = n * d, .width = n * d};
  std::vector<V3> x, v;
  std::vector<double> r;
  for (int k = 0; k < layers; ++k)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        x.push_back(V3((i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d));
        v.push_back(V3::Zero());
        r.push_back(d / 2);
      }
  const std::size_t N = x.size();
  const std::vector<V3> zero(N, V3::Zero());
  const std::vector<std::uint8_t> fixed(N, 0);
  const std::vector<std::int64_t> coll(N, 0);
  const double expect = pi / (6 * std::pow(chi, 1.5));
  SideViewParameters<double> bin_only, one_d;
  one_d.window = d;
  GrainProfileAccumulator<3, double> a(VerticalBins<double>(0, d / 4, 4 * layers), sec, bin_only);
  GrainProfileAccumulator<3, double> b(VerticalBins<double>(0, d / 4, 4 * layers), sec, one_d);
  a.add_sample(x, v, r, fixed, zero, zero, zero, coll, 0.1);
  b.add_sample(x, v, r, fixed, zero, zero, zero, coll, 0.1);
  const auto ra = a.rows(), rb = b.rows();
  double amin = 1e9, amax = 0;
  for (std::size_t k = 2; k + 2 < ra.size(); ++k) {  // away from the ends, where the window is clipped
    amin = std::min(amin, double(ra[k].concentration_side));
    amax = std::max(amax, double(ra[k].concentration_side));
    CHECK(rb[k].concentration_side == Approx(expect).epsilon(1e-12));
  }
  CHECK(amin == 0.0);                                     // bins between the layers
  CHECK(amax == Approx(8 * expect).epsilon(1e-12));       // a layer's bin, a quarter of the window
  SideViewParameters<double> bad;
  bad.window = -1;
  CHECK_THROWS_WITH(bad.validate(), Catch::Contains("side_view.window"));
}
