// VerticalBins: which bin a height falls in, the bin geometry, and the validation of its parameters;
// ChannelSection's validation and slab cross-section.
#include <catch2/catch.hpp>
#include <demps/diagnostics/vertical_bins.hpp>

#include <cmath>
#include <limits>
#include <string>

using namespace demps;
using namespace demps::diagnostics;

TEST_CASE("bin_of: half-open bins from z0 + k dz to z0 + (k+1) dz, -1 outside", "[diagnostics][bins]") {
  const VerticalBins<double> b(0.25, 0.5, 4);  // [0.25, 2.25), exact binary fractions
  CHECK(b.bin_of(0.25) == 0);
  CHECK(b.bin_of(0.7499) == 0);
  CHECK(b.bin_of(0.75) == 1);
  CHECK(b.bin_of(2.2499) == 3);
  CHECK(b.bin_of(2.25) == -1);  // the top is excluded
  CHECK(b.bin_of(0.2499) == -1);
  CHECK(b.bin_of(-1e300) == -1);
  CHECK(b.bin_of(1e300) == -1);
  CHECK(b.bin_of(std::numeric_limits<double>::quiet_NaN()) == -1);
  CHECK(b.bin_of(std::numeric_limits<double>::infinity()) == -1);
  CHECK(b.centre(0) == 0.5);
  CHECK(b.centre(3) == 2.0);
  CHECK(b.lower(2) == 1.25);
  CHECK(b.upper(2) == 1.75);
  CHECK(b.top() == 2.25);
  CHECK(b.count() == 4);
}

TEST_CASE("bin_of in float: the value just below the top stays inside or is -1, never count", "[diagnostics][bins]") {
  const VerticalBins<float> b(0.1f, 0.1f, 7);
  const float below_top = std::nextafter(b.top(), 0.0f);
  const int k = b.bin_of(below_top);
  CHECK((k == 6 || k == -1));
  for (int i = 0; i < 7; ++i) CHECK(b.bin_of(b.centre(i)) == i);
}

TEST_CASE("VerticalBins refuses bad parameters, naming them and the allowed range", "[diagnostics][bins]") {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(VerticalBins<double>(0, 0, 3), Catch::Contains("bins.dz") && Catch::Contains("> 0"));
  CHECK_THROWS_AS(VerticalBins<double>(0, -1, 3), InvalidParameter);
  CHECK_THROWS_AS(VerticalBins<double>(0, nan, 3), InvalidParameter);
  CHECK_THROWS_AS(VerticalBins<double>(0, inf, 3), InvalidParameter);
  CHECK_THROWS_WITH(VerticalBins<double>(0, 1, 0), Catch::Contains("bins.count") && Catch::Contains(">= 1"));
  CHECK_THROWS_WITH(VerticalBins<double>(nan, 1, 2), Catch::Contains("bins.z0"));
  CHECK_THROWS_AS(VerticalBins<float>(0, 1e38f, 100), InvalidParameter);  // top overflows
  try {
    VerticalBins<double>(0, 1, -2);
    FAIL("no exception");
  } catch (const InvalidParameter& e) {
    CHECK(e.name() == "bins.count");
    CHECK(e.value() == "-2");
  }
}

TEST_CASE("ChannelSection: length always, width only in 3D", "[diagnostics][bins]") {
  ChannelSection<double> s{.x_lo = 0, .length = 2, .width = 0};
  CHECK_NOTHROW(s.validate<2>());
  CHECK_THROWS_WITH(s.validate<3>(), Catch::Contains("section.width"));
  s.width = 3;
  CHECK(s.cross_section<3>() == 6);
  CHECK(s.cross_section<2>() == 2);
  s.length = -1;
  CHECK_THROWS_WITH(s.validate<2>(), Catch::Contains("section.length"));
}
