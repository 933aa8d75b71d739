#pragma once
// Helpers of the example programs' end-to-end tests (and of the validation runs of them): run one, read its
// files, start from an empty directory.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace demps::test {

/// Runs build/examples/<example> --quiet <args>, output to log; the exit status.
inline int run_example(const std::string& example, const std::string& args, const std::filesystem::path& log) {
  const std::string cmd =
      std::string(DEMPS_EXAMPLES_DIR) + "/" + example + " --quiet " + args + " > " + log.string() + " 2>&1";
  return std::system(cmd.c_str());
}

/// A file's bytes as a string.
inline std::string text_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// A CSV file with a header line, as columns by name.
inline std::map<std::string, std::vector<double>> read_csv_columns(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::size_t k = 0;
    for (std::string c; std::getline(ls, c, ',') && k < names.size(); ++k) cols[names[k]].push_back(std::strtod(c.c_str(), nullptr));
  }
  return cols;
}

/// The number after "name": in a summary.json (the test fails if the key is missing).
inline double summary_metric(const std::string& json, const std::string& name) {
  const auto at = json.find("\"" + name + "\":");
  REQUIRE(at != std::string::npos);
  return std::stod(json.substr(at + name.size() + 3));
}

/// An empty directory <tmp>/name.
inline std::filesystem::path fresh_dir(const char* name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace demps::test
