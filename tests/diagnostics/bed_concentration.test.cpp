// bed_concentration: which bins count as the immobile bed, and their mean concentration; end to end on a
// packed lattice whose lower layers are still and upper layers move.
#include <catch2/catch.hpp>
#include <demps/diagnostics/bed_concentration.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

using namespace demps;
using namespace demps::diagnostics;
using std::numbers::pi;

namespace {
GrainProfileRow<double> row(double z, double u, double w, double c, std::int64_t samples) {
  GrainProfileRow<double> r{};
  r.z = z;
  r.u_mean = samples ? u : std::numeric_limits<double>::quiet_NaN();
  r.w_mean = samples ? w : std::numeric_limits<double>::quiet_NaN();
  r.concentration = c;
  r.samples = samples;
  return r;
}
}  // namespace

TEST_CASE("bed concentration: bins slower than the fraction of the fastest, fixed-only bins included",
          "[diagnostics][bed]") {
  // speeds |(u, w)|: fixed-only, 0.05, 0.08 (|(0.06, 0.08)| = 0.1: not below 0.1), 0.5, 1.0; an empty bin
  const std::vector<GrainProfileRow<double>> rows{
      row(0.5, 0, 0, 0.60, 0),       row(1.5, 0.03, 0.04, 0.58, 10), row(2.5, 0.06, 0.08, 0.56, 10),
      row(3.5, 0.5, 0.0, 0.30, 10),  row(4.5, 1.0, 0.0, 0.05, 10),   row(5.5, 0, 0, 0.0, 0)};
  const auto b = bed_concentration<double>(rows);  // fraction 0.1: threshold 0.1
  CHECK(b.max_speed == Approx(1.0));
  CHECK(b.speed_threshold == Approx(0.1));
  CHECK(b.bins == 2);
  CHECK(b.concentration == Approx((0.60 + 0.58) / 2));
  CHECK(b.z_top == 1.5);
  const auto wider = bed_concentration<double>(rows, {.speed_fraction = 0.2});
  CHECK(wider.bins == 3);
  CHECK(wider.concentration == Approx((0.60 + 0.58 + 0.56) / 3));
  const auto cut = bed_concentration<double>(rows, {.speed_fraction = 0.2, .z_min = 1.0});
  CHECK(cut.bins == 2);
  CHECK(cut.concentration == Approx((0.58 + 0.56) / 2));
}

TEST_CASE("bed concentration: a bin without samples above the bed (a sphere's cap at the top of the flow) is "
          "not immobile", "[diagnostics][bed]") {
  // the default sheetflow's profile, shortened: fixed-only bins below, a still bed, the sheet layer, and a
  // top bin that only the caps of grains centred below reach (no velocity sample there)
  const std::vector<GrainProfileRow<double>> rows{
      row(0.5, 0, 0, 0.65, 0),      row(1.5, 0, 0, 0.54, 0),       row(2.5, 0.001, 0, 0.60, 10),
      row(3.5, 0.002, 0, 0.58, 10), row(4.5, 0.4, 0, 0.20, 10),    row(5.5, 0.9, 0, 0.01, 10),
      row(6.5, 0, 0, 1e-4, 0)};
  const auto b = bed_concentration<double>(rows);
  CHECK(b.bins == 4);
  CHECK(b.concentration == Approx((0.65 + 0.54 + 0.60 + 0.58) / 4));
  CHECK(b.z_top == 3.5);
}

TEST_CASE("bed concentration: NaN when nothing qualifies; refuses a bad fraction", "[diagnostics][bed]") {
  const std::vector<GrainProfileRow<double>> empty{row(0.5, 0, 0, 0.0, 0)};
  const auto b = bed_concentration<double>(empty);
  CHECK(b.bins == 0);
  CHECK(std::isnan(b.concentration));
  CHECK_THROWS_WITH(bed_concentration<double>(empty, {.speed_fraction = 0}), Catch::Contains("bed.speed_fraction"));
  CHECK_THROWS_WITH(bed_concentration<double>(empty, {.speed_fraction = 2}), Catch::Contains("(0, 1]"));
}

TEST_CASE("bed concentration end to end: a cubic packing with a still lower half gives pi/6", "[diagnostics][bed]") {
  const double d = 1e-2;
  const int nx = 6, ny = 4, nz = 8;
  std::vector<Vec<3, double>> x, v, f;
  std::vector<double> r;
  std::vector<std::uint8_t> fixed;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        x.emplace_back((i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d);
        v.emplace_back(k < 4 ? 1e-4 * k : 0.1 * k, 0, 0);  // layers 0-3 creep, 4-7 move
        r.push_back(d / 2);
        fixed.push_back(k == 0);
      }
  // upper layers thinned out: every other grain of layers 6 and 7 removed (lower concentration)
  for (std::size_t i = x.size(); i-- > 0;)
    if (x[i][2] > 6 * d && (i % 2)) {
      x.erase(x.begin() + long(i)), v.erase(v.begin() + long(i)), r.erase(r.begin() + long(i));
      fixed.erase(fixed.begin() + long(i));
    }
  f.assign(x.size(), Vec<3, double>::Zero());
  const std::vector<std::int64_t> coll(x.size(), 0);
  GrainProfileAccumulator<3, double> acc(VerticalBins<double>(0, d, nz + 2),
                                         ChannelSection<double>{.x_lo = 0, .length = nx * d, .width = ny * d});
  acc.add_sample(x, v, r, fixed, f, f, f, coll, 0.01);
  const auto rows = acc.rows();
  const auto b = bed_concentration<double>(std::span<const GrainProfileRow<double>>(rows));
  CHECK(b.bins == 4);
  CHECK(b.concentration == Approx(pi / 6).epsilon(1e-12));
  CHECK(b.z_top == Approx(3.5 * d));
}
