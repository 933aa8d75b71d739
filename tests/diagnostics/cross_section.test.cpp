// cross_section_mean_velocity: the mean streamwise velocity of the free grains (Fig. 2's time series).
#include <catch2/catch.hpp>
#include <demps/diagnostics/cross_section.hpp>

#include <cmath>
#include <vector>

using namespace demps;
using namespace demps::diagnostics;

TEST_CASE("cross-section mean velocity: free grains only, streamwise component", "[diagnostics][cross_section]") {
  const std::vector<Vec<3, double>> v{{1, 5, 5}, {2, -5, 9}, {60, 0, 0}, {0.5, 0, 0}};
  const std::vector<std::uint8_t> fixed{0, 0, 1, 0};
  CHECK(cross_section_mean_velocity<3, double>(v, fixed) == Approx(3.5 / 3));
  const std::vector<Vec<2, float>> v2{{1.f, 9.f}, {3.f, -9.f}};
  CHECK(cross_section_mean_velocity<2, float>(v2, std::vector<std::uint8_t>{0, 0}) == Approx(2.f));
}

TEST_CASE("cross-section mean velocity: NaN without free grains, refuses unequal spans", "[diagnostics][cross_section]") {
  const std::vector<Vec<3, double>> v{{1, 0, 0}};
  CHECK(std::isnan(cross_section_mean_velocity<3, double>(v, std::vector<std::uint8_t>{1})));
  CHECK(std::isnan(cross_section_mean_velocity<3, double>({}, {})));
  CHECK_THROWS_WITH((cross_section_mean_velocity<3, double>(v, std::vector<std::uint8_t>{0, 0})),
                    Catch::Contains("fixed") && Catch::Contains("velocities"));
}
