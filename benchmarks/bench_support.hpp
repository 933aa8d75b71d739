#pragma once
// What several benchmarks share: the median of repeated timings and a comma-separated list flag.
#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace demps::bench {

/// The median of v (the upper one of an even count), v taken by value and sorted.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// "1,2,4" -> {1, 2, 4}; std::stod throws on an item that is not a number.
inline std::vector<double> parse_list(const char* s) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(std::stod(item));
  return v;
}

}  // namespace demps::bench
